#include "playmaker/play/adaptation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace playmaker::play {

void read(config::Node& node, AdaptationConfig& cfg) {
  node.get("enabled", cfg.enabled);
  node.get_enum(
      "rule", cfg.rule,
      {{"competition", AdaptationRule::kCompetition}, {"normalized", AdaptationRule::kNormalized}});
  node.get("c_succeeded", cfg.c_succeeded, 1e-6, 1e6);
  node.get("c_completed", cfg.c_completed, 1e-6, 1e6);
  node.get("c_aborted", cfg.c_aborted, 1e-6, 1e6);
  node.get("c_failed", cfg.c_failed, 1e-6, 1e6);
  node.get("normalized_factor", cfg.normalized_factor, 1e-6, 1e6);
  node.get("min_probability", cfg.min_probability, 1e-300, 1.0);
  node.get("min_weight", cfg.min_weight, 1e-300, 1e300);
  node.get("max_weight", cfg.max_weight, 1e-300, 1e300);
  node.get("min_relative_weight", cfg.min_relative_weight, 0.0, 1.0);
  // A group's best is rescaled into [1, 2): the range must hold that.
  if (cfg.min_weight > 1.0)
    throw node.error("min_weight", "min_weight must be at most 1 (a rescaled group's best is 1-2)");
  if (cfg.max_weight < 2.0)
    throw node.error("max_weight",
                     "max_weight must be at least 2 (a rescaled group's best is 1-2)");
  node.finish();
}

double adapted_weight(const AdaptationConfig& cfg, double weight, double selected_probability,
                      Outcome outcome) {
  if (!cfg.enabled) return weight;
  switch (cfg.rule) {
    case AdaptationRule::kCompetition:
      switch (outcome) {
        case Outcome::kSucceeded:
          return weight * cfg.c_succeeded;
        case Outcome::kCompleted:
          return weight * cfg.c_completed;
        case Outcome::kAborted:
          return weight * cfg.c_aborted;
        case Outcome::kFailed:
          return weight * cfg.c_failed;
      }
      return weight;
    case AdaptationRule::kNormalized: {
      const double pr = std::clamp(selected_probability, cfg.min_probability, 1.0);
      switch (outcome) {
        case Outcome::kSucceeded:
          return weight * cfg.normalized_factor / pr;
        case Outcome::kFailed:
          return weight * pr / cfg.normalized_factor;
        case Outcome::kCompleted:
        case Outcome::kAborted:
          return weight;
      }
      return weight;
    }
  }
  return weight;
}

namespace {

// A weight the rules cannot give (not finite, or not > 0) as the nearer bound of the range.
[[nodiscard]] double sanitized(const AdaptationConfig& cfg, double w) {
  if (std::isnan(w) || w <= 0.0) return cfg.min_weight;
  if (std::isinf(w)) return cfg.max_weight;
  return w;
}

}  // namespace

PlayWeights::PlayWeights(const AdaptationConfig& cfg, std::vector<double> weights)
    : weights_(std::move(weights)),
      parent_(weights_.size()),
      scale_exp_(weights_.size(), 0),
      floored_(weights_.size(), 0) {
  for (std::size_t i = 0; i < weights_.size(); ++i) {
    parent_[i] = i;
    weights_[i] = sanitized(cfg, weights_[i]);
  }
}

std::size_t PlayWeights::root(std::size_t i) const {
  while (parent_[i] != i) i = parent_[i];
  return i;
}

std::size_t PlayWeights::unite(std::size_t a, std::size_t b) {
  a = root(a);
  b = root(b);
  if (a == b) return a;
  // Both groups to the smaller of their scales: the other's weights are multiplied by a power
  // of two <= 1 (exact, unless far below anything the floor lets a candidate keep).
  if (scale_exp_[a] < scale_exp_[b]) std::swap(a, b);
  const int down = scale_exp_[b] - scale_exp_[a];
  for (std::size_t i = 0; i < weights_.size(); ++i) {
    if (root(i) != a) continue;
    weights_[i] = std::max(std::ldexp(weights_[i], down), std::numeric_limits<double>::min());
  }
  parent_[a] = b;
  return b;
}

void PlayWeights::keep_in_range(const AdaptationConfig& cfg, std::size_t r) {
  double best = 0.0;
  for (std::size_t i = 0; i < weights_.size(); ++i)
    if (root(i) == r) best = std::max(best, weights_[i]);
  if (!(best > 0.0) || (best >= cfg.min_weight && best <= cfg.max_weight)) return;
  // best * 2^k in [1, 2).
  const int k = -std::ilogb(best);
  for (std::size_t i = 0; i < weights_.size(); ++i)
    if (root(i) == r) weights_[i] = std::ldexp(weights_[i], k);
  scale_exp_[r] += k;
}

void PlayWeights::prepare_selection(const AdaptationConfig& cfg,
                                    std::span<const std::uint8_t> applicable) {
  if (!cfg.enabled) return;
  const std::size_t n = std::min(applicable.size(), weights_.size());
  std::optional<std::size_t> group;
  for (std::size_t i = 0; i < n; ++i) {
    if (!applicable[i]) continue;
    group = group ? unite(*group, i) : root(i);
  }
  if (!group) return;
  double best = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (applicable[i]) best = std::max(best, weights_[i]);
  const double floor = cfg.min_relative_weight * best;
  for (std::size_t i = 0; i < n; ++i) {
    if (!applicable[i] || !(weights_[i] < floor)) continue;
    weights_[i] = floor;
    ++floored_[i];
  }
  keep_in_range(cfg, root(*group));
}

void PlayWeights::adapt(const AdaptationConfig& cfg, std::size_t index, double selected_probability,
                        Outcome outcome) {
  if (index >= weights_.size()) return;
  weights_[index] =
      sanitized(cfg, adapted_weight(cfg, weights_[index], selected_probability, outcome));
  keep_in_range(cfg, root(index));
}

void PlayWeights::set(const AdaptationConfig& cfg, std::size_t index, double weight) {
  if (index < weights_.size()) weights_[index] = sanitized(cfg, weight);
}

std::string_view to_string(AdaptationRule rule) {
  switch (rule) {
    case AdaptationRule::kCompetition:
      return "competition";
    case AdaptationRule::kNormalized:
      return "normalized";
  }
  return "?";
}

}  // namespace playmaker::play
