#include "log_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>

#include "experiment/plot.h"
#include "frame_record.h"
#include "playmaker/io/referee_codec.h"
#include "playmaker/io/ssl_log.h"

namespace playmaker::app {
namespace {

// One team's frame records as they stream by.
struct TeamTally {
  TeamLogReport report;
  std::map<std::string, std::size_t> index;  // play -> report.plays
  std::optional<double> last_t_s;
  std::string last_play;
  int our_score = 0;
  int their_score = 0;
  std::vector<double> ticks_s;

  PlayReport& play(const std::string& name) {
    const auto [it, inserted] = index.try_emplace(name, report.plays.size());
    if (inserted) report.plays.push_back({.name = name});
    return report.plays[it->second];
  }

  void take(const RecordedFrame& f, double t_s) {
    report.ours = true;
    ++report.frames;
    ticks_s.push_back(f.tick_s);
    for (const exec::PlayStats& s : f.plays) {
      PlayReport& p = play(s.name);
      if (p.weights.empty()) p.first_weight = s.weight;
      if (p.weights.empty() || p.weights.back().second != s.weight)
        p.weights.emplace_back(t_s, s.weight);
      p.selections = s.selections;
      p.succeeded = s.succeeded;
      p.completed = s.completed;
      p.aborted = s.aborted;
      p.failed = s.failed;
      p.uncredited = s.uncredited;
      p.weight = s.weight;
    }
    // The time since the last record, and a goal since it, go to the play that was running.
    if (!last_play.empty()) {
      PlayReport& p = play(last_play);
      if (last_t_s) p.time_run_s += std::max(0.0, f.now_s - *last_t_s);
      if (f.our_score > our_score) p.goals_for += f.our_score - our_score;
      if (f.their_score > their_score) p.goals_against += f.their_score - their_score;
    }
    our_score = f.our_score;
    their_score = f.their_score;
    last_t_s = f.now_s;
    last_play = f.play;
  }

  void finish() {
    if (ticks_s.empty()) return;
    std::sort(ticks_s.begin(), ticks_s.end());
    report.tick_max_s = ticks_s.back();
    report.tick_p99_s = ticks_s[std::min(ticks_s.size() - 1, ticks_s.size() * 99 / 100)];
  }
};

std::string outcome_cells(const PlayReport& p) {
  return fmt::format("{} | {} | {} | {} | {}", p.succeeded, p.completed, p.aborted, p.failed,
                     p.uncredited);
}

}  // namespace

LogReport make_log_report(const std::filesystem::path& path) {
  LogReport r;
  r.file = path.string();
  io::LogReader reader(path);
  FrameRecordDecoder frames;
  std::map<TeamColor, TeamTally> teams;
  teams[TeamColor::kBlue].report.color = TeamColor::kBlue;
  teams[TeamColor::kYellow].report.color = TeamColor::kYellow;
  std::optional<std::int64_t> t0_ns;
  std::int64_t last_ns = 0;
  std::optional<RefereeMessage> last_referee;
  while (auto rec = reader.next()) {
    ++r.records;
    if (rec->type == static_cast<std::int32_t>(io::LogMessageType::kIndex2021)) continue;
    if (!t0_ns) t0_ns = rec->timestamp_ns;
    last_ns = rec->timestamp_ns;
    const double t_s = 1e-9 * static_cast<double>(rec->timestamp_ns - *t0_ns);
    if (rec->type == static_cast<std::int32_t>(io::LogMessageType::kPlaymakerFrame)) {
      if (auto f = frames.decode(rec->payload)) teams[f->team].take(*f, t_s);
    } else if (rec->type == static_cast<std::int32_t>(io::LogMessageType::kRefbox2013)) {
      std::string error;
      const auto bytes = std::span(reinterpret_cast<const std::uint8_t*>(rec->payload.data()),
                                   rec->payload.size());
      auto m = io::decode_referee(bytes, t_s, &error);
      if (!m) continue;
      if (last_referee) {
        for (int k = last_referee->score_blue; k < m->score_blue; ++k)
          r.goals.push_back({t_s, TeamColor::kBlue});
        for (int k = last_referee->score_yellow; k < m->score_yellow; ++k)
          r.goals.push_back({t_s, TeamColor::kYellow});
      }
      last_referee = std::move(m);
    }
  }
  r.truncated = reader.truncated();
  if (t0_ns) r.duration_s = 1e-9 * static_cast<double>(last_ns - *t0_ns);
  for (auto& [color, t] : teams) t.finish();
  r.blue = std::move(teams[TeamColor::kBlue].report);
  r.yellow = std::move(teams[TeamColor::kYellow].report);
  r.blue.name = "blue";
  r.yellow.name = "yellow";
  if (last_referee) {
    r.score_blue = last_referee->score_blue;
    r.score_yellow = last_referee->score_yellow;
    if (!last_referee->blue_team_name.empty()) r.blue.name = last_referee->blue_team_name;
    if (!last_referee->yellow_team_name.empty()) r.yellow.name = last_referee->yellow_team_name;
  }
  r.blue.goals = r.score_blue;
  r.yellow.goals = r.score_yellow;
  return r;
}

std::string to_markdown(const LogReport& r, const std::vector<std::string>& plots) {
  std::string out = fmt::format("# Match report: {}\n\n", r.file);
  out += fmt::format("**{} {} – {} {}** over {:.1f} s of log ({} records{}).\n\n", r.blue.name,
                     r.score_blue, r.score_yellow, r.yellow.name, r.duration_s, r.records,
                     r.truncated ? ", cut short" : "");
  if (!r.goals.empty()) {
    out += "Goals:";
    for (const GoalReport& g : r.goals)
      out += fmt::format(" {} at {:.1f} s;", to_string(g.scored_by), g.t_s);
    out.back() = '\n';
    out += "\n";
  }
  for (const TeamLogReport* t : {&r.blue, &r.yellow}) {
    out += fmt::format("## {} ({}): {} goals\n\n", t->name, to_string(t->color), t->goals);
    if (!t->ours) {
      out += "No Playmaker frame records for this team (another team's log): no plays.\n\n";
      continue;
    }
    out += fmt::format("{} controller ticks, slowest {:.2f} ms, 99th percentile {:.2f} ms.\n\n",
                       t->frames, 1e3 * t->tick_max_s, 1e3 * t->tick_p99_s);
    out +=
        "| play | selected | succeeded | completed | aborted | failed | uncredited | time run (s) "
        "| goals for | goals against | weight (start → end) |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const PlayReport& p : t->plays) {
      out += fmt::format("| {} | {} | {} | {:.1f} | {} | {} | {:.3f} → {:.3f} |\n", p.name,
                         p.selections, outcome_cells(p), p.time_run_s, p.goals_for, p.goals_against,
                         p.first_weight, p.weight);
    }
    out += "\n";
    for (const std::string& plot : plots)
      if (plot.rfind(std::string(to_string(t->color)) + "-", 0) == 0)
        out += fmt::format("![{}]({})\n\n", plot, plot);
  }
  return out;
}

std::vector<std::string> write_report_plots(const LogReport& r, const std::filesystem::path& dir) {
  std::vector<std::string> written;
  for (const TeamLogReport* t : {&r.blue, &r.yellow}) {
    if (!t->ours) continue;
    const std::string colour(to_string(t->color));
    // Weights against time: each play's weight sampled every second (a step function).
    experiment::LineChart weights{.title = t->name + ": play weights",
                                  .x_label = "log time (s)",
                                  .y_label = "weight",
                                  .y_min = 0.0,
                                  .y_max = 0.0,
                                  .series = {},
                                  .reference_lines = {},
                                  .x_start = 0.0,
                                  .x_step = 1.0};
    const auto seconds = static_cast<std::size_t>(std::ceil(r.duration_s)) + 1;
    std::size_t colour_index = 0;
    for (const PlayReport& p : t->plays) {
      if (p.selections == 0) continue;  // never ran: its weight never moved
      experiment::Series s{.label = p.name, .y = {}, .colour = experiment::palette(colour_index++)};
      std::size_t k = 0;
      double w = p.first_weight;
      for (std::size_t i = 0; i < seconds; ++i) {
        while (k < p.weights.size() && p.weights[k].first <= static_cast<double>(i))
          w = p.weights[k++].second;
        s.y.push_back(w);
        weights.y_max = std::max(weights.y_max, w);
      }
      weights.series.push_back(std::move(s));
    }
    weights.y_max = weights.y_max > 0.0 ? weights.y_max * 1.1 : 1.0;
    if (!weights.series.empty()) {
      experiment::write_line_charts(dir / (colour + "-weights.png"), {weights});
      written.push_back(colour + "-weights.png");
    }
    // Outcomes per play, stacked.
    experiment::BarChart outcomes{
        .title = t->name + ": outcomes per play",
        .y_label = "runs",
        .y_max = 1.0,
        .groups = {},
        .bar_labels = {"succeeded", "completed", "aborted", "failed", "uncredited"},
        .values = {},
        .lo = {},
        .hi = {},
        .markers = {},
        .marker_label = {},
        .stacked = true};
    for (const PlayReport& p : t->plays) {
      if (p.selections == 0) continue;
      outcomes.groups.push_back(p.name);
      outcomes.values.push_back({double(p.succeeded), double(p.completed), double(p.aborted),
                                 double(p.failed), double(p.uncredited)});
      outcomes.y_max =
          std::max(outcomes.y_max,
                   double(p.succeeded + p.completed + p.aborted + p.failed + p.uncredited) * 1.1);
    }
    if (!outcomes.groups.empty()) {
      experiment::write_bar_chart(dir / (colour + "-outcomes.png"), outcomes);
      written.push_back(colour + "-outcomes.png");
    }
  }
  return written;
}

}  // namespace playmaker::app
