#include "playmaker/play/selection.h"

#include <fmt/format.h>

#include <cmath>

namespace playmaker::play {

Selection select_play(std::span<const double> weights, std::span<const std::uint8_t> applicable,
                      Rng& rng) {
  Selection sel;
  const std::size_t n = std::min(weights.size(), applicable.size());
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!applicable[i]) continue;
    const double w = std::isfinite(weights[i]) && weights[i] > 0.0 ? weights[i] : 0.0;
    sel.candidates.push_back({i, w, 0.0});
    total += w;
  }
  if (!(total > 0.0) || !std::isfinite(total)) return sel;
  for (auto& c : sel.candidates) c.probability = c.weight / total;

  const double r = rng.uniform() * total;
  double cumulative = 0.0;
  const SelectionCandidate* pick = nullptr;
  for (const auto& c : sel.candidates) {
    if (c.weight <= 0.0) continue;
    pick = &c;  // rounding: the last positive candidate when r reaches the total
    cumulative += c.weight;
    if (r < cumulative) break;
  }
  sel.chosen = pick->entry;
  sel.probability = pick->probability;
  return sel;
}

std::string describe(const Selection& selection, const Playbook& playbook) {
  const auto name = [&](std::size_t i) -> std::string_view {
    return i < playbook.entries.size() ? std::string_view(playbook.entries[i].name) : "?";
  };
  std::string out;
  if (selection.chosen)
    out = fmt::format("{} (p={:.3f}) from [", name(*selection.chosen), selection.probability);
  else
    out = "nothing from [";
  bool first = true;
  for (const auto& c : selection.candidates) {
    out += fmt::format("{}{} w={:.4g} p={:.3f}", first ? "" : ", ", name(c.entry), c.weight,
                       c.probability);
    first = false;
  }
  out += ']';
  return out;
}

}  // namespace playmaker::play
