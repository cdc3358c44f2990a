#include "playmaker/play/adaptation.h"

#include <algorithm>
#include <cmath>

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
  if (cfg.min_weight > cfg.max_weight)
    throw node.error("min_weight", "min_weight must not exceed max_weight");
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

void keep_in_range(const AdaptationConfig& cfg, std::span<double> weights) {
  for (double& w : weights) {
    if (std::isnan(w)) w = cfg.min_weight;
    if (std::isinf(w)) w = w > 0 ? cfg.max_weight : cfg.min_weight;
  }
  double max_w = 0.0;
  for (double w : weights) max_w = std::max(max_w, w);
  if (max_w > cfg.max_weight) {
    const double scale = cfg.max_weight / max_w;
    for (double& w : weights) w *= scale;
  }
  for (double& w : weights) w = std::clamp(w, cfg.min_weight, cfg.max_weight);
}

void adapt(const AdaptationConfig& cfg, std::span<double> weights, std::size_t index,
           double selected_probability, Outcome outcome) {
  if (index >= weights.size()) return;
  weights[index] = adapted_weight(cfg, weights[index], selected_probability, outcome);
  keep_in_range(cfg, weights);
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
