#include "experiment/figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace playmaker::app::experiment {
namespace {

// The y range of an ESR panel: the bounds with a margin, as the paper draws them.
void fit_esr_range(LineChart& c, double lo, double hi) {
  const double margin = std::max(0.02, 0.15 * (hi - lo));
  c.y_min = std::max(0.0, lo - margin);
  c.y_max = std::min(1.0, hi + margin);
}

std::vector<double> moving_average(const std::vector<double>& y, std::size_t window) {
  std::vector<double> out(y.size(), 0.0);
  double sum = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    sum += y[i];
    if (i >= window) sum -= y[i - window];
    out[i] = sum / static_cast<double>(std::min(i + 1, window));
  }
  return out;
}

LineChart esr_panel(const AdaptReport& r, char letter) {
  LineChart c;
  c.title = fmt::format("({}) ESR against {}, {} rule", letter, name(r.defender), name(r.rule));
  c.x_label = "trial";
  c.y_label = "expected success rate";
  c.series.push_back({.label = "adaptation", .y = r.curve.esr, .colour = palette(0)});
  c.reference_lines = {{r.curve.random, fmt::format("random {:.3f}", r.curve.random)},
                       {r.curve.best, fmt::format("best play {:.3f}", r.curve.best)}};
  fit_esr_range(c, r.curve.random, r.curve.best);
  return c;
}

LineChart selection_panel(const AdaptReport& r, char letter) {
  LineChart c;
  c.title = fmt::format("({}) selection probability against {}", letter, name(r.defender));
  c.x_label = "trial";
  c.y_label = "probability of selecting the play";
  for (std::size_t i = 0; i < r.curve.selection.size() && i < kOffensePlays.size(); ++i)
    c.series.push_back({.label = std::string(label(kOffensePlays[i])),
                        .y = r.curve.selection[i],
                        .colour = palette(i)});
  return c;
}

}  // namespace

BarChart table2_chart(const PlaysResult& r) {
  BarChart c;
  c.title = fmt::format("Play comparison: success rate, {} trials per pair (seed {})",
                        r.trials_per_pair, r.seed);
  c.y_label = "success rate";
  for (OffensePlay p : kOffensePlays) c.bar_labels.emplace_back(label(p));
  for (Defender d : kDefenders) {
    c.groups.emplace_back(name(d));
    auto& v = c.values.emplace_back();
    auto& lo = c.lo.emplace_back();
    auto& hi = c.hi.emplace_back();
    auto& paper = c.markers.emplace_back();
    for (OffensePlay p : kOffensePlays) {
      const PairCount& n = r.pair(d, p);
      const Interval ci = wilson95(n.successes, n.trials);
      v.push_back(n.trials > 0 ? static_cast<double>(n.successes) / n.trials : 0.0);
      lo.push_back(ci.lo);
      hi.push_back(ci.hi);
      paper.push_back(paper_table2()[static_cast<std::size_t>(d)][static_cast<std::size_t>(p)]);
    }
  }
  c.marker_label = "the paper";
  return c;
}

std::vector<LineChart> figure1_panels(std::span<const AdaptReport> reports) {
  std::vector<LineChart> panels;
  char letter = 'a';
  for (const AdaptReport& r : reports) panels.push_back(esr_panel(r, letter++));
  if (!reports.empty()) panels.push_back(selection_panel(reports.front(), letter));
  return panels;
}

std::vector<LineChart> comparison_panels(const SuccessTable& table,
                                         std::span<const Defender> defenders,
                                         const std::vector<std::vector<AdaptCurve>>& curves) {
  std::vector<LineChart> panels;
  for (std::size_t d = 0; d < defenders.size() && d < curves.size(); ++d) {
    LineChart c;
    c.title = fmt::format("ESR against {} (table: {})", name(defenders[d]),
                          table.source == "paper" ? "paper" : "ours");
    c.x_label = "trial";
    c.y_label = "expected success rate";
    for (std::size_t k = 0; k < curves[d].size() && k < kRules.size(); ++k)
      c.series.push_back(
          {.label = std::string(name(kRules[k])), .y = curves[d][k].esr, .colour = palette(k)});
    const AdaptCurve& first = curves[d].front();
    c.reference_lines = {{first.random, fmt::format("random {:.3f}", first.random)},
                         {first.best, fmt::format("best play {:.3f}", first.best)}};
    fit_esr_range(c, first.random, first.best);
    panels.push_back(std::move(c));
  }
  return panels;
}

std::vector<LineChart> online_panels(const AdaptReport& online, const AdaptReport& table_driven) {
  LineChart c;
  c.title = fmt::format("(a) online against {}: {} runs, {} rule", name(online.defender),
                        online.curve.runs, name(online.rule));
  c.x_label = "trial";
  c.y_label = "success rate";
  c.series.push_back({.label = "", .y = online.curve.esr, .colour = {190, 190, 190}});
  c.series.push_back({.label = "online (10-trial mean)",
                      .y = moving_average(online.curve.esr, 10),
                      .colour = palette(0)});
  c.series.push_back({.label = "table-driven (" +
                               std::filesystem::path(table_driven.table).filename().string() + ")",
                      .y = table_driven.curve.esr,
                      .colour = palette(1),
                      .dashed = true});
  c.reference_lines = {
      {table_driven.curve.random, fmt::format("random {:.3f}", table_driven.curve.random)},
      {table_driven.curve.best, fmt::format("best play {:.3f}", table_driven.curve.best)}};
  return {c, selection_panel(online, 'b')};
}

}  // namespace playmaker::app::experiment
