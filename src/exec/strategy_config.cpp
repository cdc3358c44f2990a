#include "playmaker/exec/strategy_config.h"

#include "playmaker/exec/play_executor.h"

namespace playmaker::exec {
namespace {

// Checks that the text at `key` is one tactic line, with the parser's message at the key.
void check_tactic(config::Node& node, std::string_view key, const std::string& text) {
  std::string error;
  if (!parse_tactic_text(text, std::string(key), &error)) throw node.error(key, error);
}

}  // namespace

void read(config::Node& node, ExecutorConfig& cfg) {
  node.get_enum("assignment", cfg.assignment,
                {{"greedy", AssignmentMethod::kGreedy}, {"optimal", AssignmentMethod::kOptimal}});
  if (node.has("optimal_tier_ends")) {
    node.get("optimal_tier_ends", cfg.optimal_tier_ends);
    for (std::size_t i = 0; i < cfg.optimal_tier_ends.size(); ++i) {
      if (cfg.optimal_tier_ends[i] < 1 ||
          (i > 0 && cfg.optimal_tier_ends[i] <= cfg.optimal_tier_ends[i - 1]))
        throw node.error("optimal_tier_ends", "expected increasing role counts >= 1");
    }
  }
  node.get("role_switching", cfg.role_switching);
  node.get("role_switch_bias_s", cfg.role_switch_bias_s, 0.0, 100.0);
  node.get("fixed_roles", cfg.fixed_roles);
  node.get("opportunism", cfg.opportunism);
  node.get("opportunism_time_s", cfg.opportunism_time_s, 0.0, 100.0);
  node.get("opportunism_bias_s", cfg.opportunism_bias_s, 0.0, 100.0);
  node.get("opportunism_min_open_angle_rad", cfg.opportunism_min_open_angle_rad, 0.0, 3.2);
  if (node.has("opportunism_min_shot_lead_s")) {
    double lead = 0.0;
    node.get("opportunism_min_shot_lead_s", lead, -5.0, 5.0);
    cfg.opportunism_min_shot_lead_s = lead;
  }
  node.get("offense_opportunity", cfg.offense_opportunity);
  check_tactic(node, "offense_opportunity", cfg.offense_opportunity);
  node.get("defense_opportunity", cfg.defense_opportunity);
  check_tactic(node, "defense_opportunity", cfg.defense_opportunity);
  node.get("goalie_tactic", cfg.goalie_tactic);
  check_tactic(node, "goalie_tactic", cfg.goalie_tactic);
  node.get("extra_robot_tactics", cfg.extra_robot_tactics);
  for (const auto& t : cfg.extra_robot_tactics) check_tactic(node, "extra_robot_tactics", t);
  node.get("default_timeout_s", cfg.default_timeout_s, 0.0, 1e6);
  node.get("map_done_outcomes", cfg.map_done_outcomes);
  node.get("end_on_sequence_completion", cfg.end_on_sequence_completion);
  node.get("goalie_stops_on_neutral_restart", cfg.goalie_stops_on_neutral_restart);
  node.finish();
}

void read(config::Node& node, CreditConfig& cfg) {
  node.get("credit_min_runtime_s", cfg.credit_min_runtime_s, 0.0, 1e6);
  node.get("responsible_min_runtime_s", cfg.responsible_min_runtime_s, 0.0, 1e6);
  node.get("responsible_max_runtime_s", cfg.responsible_max_runtime_s, 0.0, 1e6);
  node.get("shot_on_target_completes", cfg.shot_on_target_completes);
  node.get("shot_min_speed_mps", cfg.shot_min_speed_mps, 0.0, 100.0);
  node.finish();
}

void read(config::Node& node, StrategyConfig& cfg) {
  if (auto n = node.child("executor")) read(*n, cfg.executor);
  if (auto n = node.child("credit")) read(*n, cfg.credit);
  if (auto n = node.child("adaptation")) play::read(*n, cfg.adaptation);
  node.get("weights_path", cfg.weights_path);
  node.get("load_weights_at_start", cfg.load_weights_at_start);
  node.finish();
}

}  // namespace playmaker::exec
