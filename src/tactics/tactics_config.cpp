#include "playmaker/tactics/tactics_config.h"
#include "playmaker/source_tree.h"

#include <array>
#include <string>
#include <string_view>

namespace playmaker::tactics {

void read(config::Node& n, CommonConfig& c) {
  n.get("position_tolerance_m", c.position_tolerance_m, 0.001, 0.5);
  n.get("heading_tolerance_rad", c.heading_tolerance_rad, 0.001, kPi);
  n.get("defense_area_margin_m", c.defense_area_margin_m, 0.0, 1.0);
  n.get("kick_at_area_edge", c.kick_at_area_edge);
  n.get("kick_run_edge_slack_m", c.kick_run_edge_slack_m, 0.0, 0.5);
  n.get("goalie_area_margin_m", c.goalie_area_margin_m, 0.0, 0.5);
  n.get("stop_ball_clearance_m", c.stop_ball_clearance_m, 0.0, 2.0);
  n.get("stop_max_speed_mps", c.stop_max_speed_mps, 0.1, 10.0);
  n.get("ball_rolling_decel_mps2", c.ball_rolling_decel_mps2, 0.01, 10.0);
  n.get("ball_radius_m", c.ball_radius_m, 0.005, 0.1);
  n.get("kick_detect_speed_mps", c.kick_detect_speed_mps, 0.05, 10.0);
  n.get("kick_detect_window_s", c.kick_detect_window_s, 0.0, 5.0);
  n.get("ball_still_speed_mps", c.ball_still_speed_mps, 0.0, 2.0);
  n.get("wall_clearance_m", c.wall_clearance_m, 0.0, 1.0);
  n.get("kickoff_keep_own_half", c.kickoff_keep_own_half);
  n.get("goalie_keeps_stop_clearance", c.goalie_keeps_stop_clearance);
  n.finish();
}

void read(config::Node& n, ShootConfig& c) {
  n.get("kick_speed_mps", c.kick_speed_mps, 0.1, 10.0);
  n.get("aim_tolerance_rad", c.aim_tolerance_rad, 0.001, 1.0);
  n.get("lateral_tolerance_m", c.lateral_tolerance_m, 0.001, 0.2);
  n.get("abort_heading_rad", c.abort_heading_rad, 0.001, kPi);
  n.get("abort_lateral_m", c.abort_lateral_m, 0.001, 0.5);
  n.get("approach_distance_m", c.approach_distance_m, 0.0, 1.0);
  n.get("kick_run_speed_mps", c.kick_run_speed_mps, 0.05, 5.0);
  n.get("min_open_angle_rad", c.min_open_angle_rad, 0.0, 1.0);
  n.get("aim_obstacle_margin_m", c.aim_obstacle_margin_m, 0.0, 0.5);
  n.get_enum("aim", c.aim,
             {{"widest", ShootConfig::Aim::kWidest}, {"lead", ShootConfig::Aim::kLead}});
  n.get("lead_edge_margin_rad", c.lead_edge_margin_rad, 0.0, 0.5);
  n.get("lead_samples", c.lead_samples, 1, 100);
  n.get("lead_reaction_s", c.lead_reaction_s, 0.0, 2.0);
  n.get("deflect_kick_speed_mps", c.deflect_kick_speed_mps, 0.1, 10.0);
  n.get("charge_aim_tolerance_rad", c.charge_aim_tolerance_rad, 0.001, 1.5);
  n.get("charge_lateral_tolerance_m", c.charge_lateral_tolerance_m, 0.001, 0.2);
  n.get("charge_abort_heading_rad", c.charge_abort_heading_rad, 0.001, kPi);
  n.get("charge_abort_lateral_m", c.charge_abort_lateral_m, 0.001, 0.5);
  n.get("kick_again_after_s", c.kick_again_after_s, -1.0, 60.0);
  n.finish();
  if (c.abort_heading_rad < c.aim_tolerance_rad)
    throw n.error("abort_heading_rad", "must be at least aim_tolerance_rad");
  if (c.abort_lateral_m < c.lateral_tolerance_m)
    throw n.error("abort_lateral_m", "must be at least lateral_tolerance_m");
  if (c.charge_abort_heading_rad < c.charge_aim_tolerance_rad)
    throw n.error("charge_abort_heading_rad", "must be at least charge_aim_tolerance_rad");
  if (c.charge_abort_lateral_m < c.charge_lateral_tolerance_m)
    throw n.error("charge_abort_lateral_m", "must be at least charge_lateral_tolerance_m");
}

void read(config::Node& n, PassConfig& c) {
  n.get("arrival_speed_mps", c.arrival_speed_mps, 0.0, 10.0);
  n.get("min_kick_speed_mps", c.min_kick_speed_mps, 0.1, 10.0);
  n.get("max_kick_speed_mps", c.max_kick_speed_mps, 0.1, 10.0);
  n.get("aim_tolerance_rad", c.aim_tolerance_rad, 0.001, 1.0);
  n.get("lateral_tolerance_m", c.lateral_tolerance_m, 0.001, 0.2);
  n.get("lead_m", c.lead_m, -0.5, 0.5);
  n.get("max_wait_s", c.max_wait_s, 0.0, 10.0);
  n.get("safe_lead_s", c.safe_lead_s, -1.0, 2.0);
  n.get("opponent_reaction_s", c.opponent_reaction_s, 0.0, 1.0);
  n.get("chip_over_blockers", c.chip_over_blockers);
  n.get("chip_clearance_m", c.chip_clearance_m, 0.0, 1.0);
  n.get("chip_max_beyond_m", c.chip_max_beyond_m, 0.0, 5.0);
  n.finish();
  if (c.max_kick_speed_mps < c.min_kick_speed_mps)
    throw n.error("max_kick_speed_mps", "must be at least min_kick_speed_mps");
}

void read(config::Node& n, ReceiveConfig& c) {
  n.get("dribbler", c.dribbler, 0.0, 1.0);
  n.get("received_distance_m", c.received_distance_m, 0.0, 0.3);
  n.get("pass_min_speed_mps", c.pass_min_speed_mps, 0.0, 5.0);
  n.get("deflect_kick_speed_mps", c.deflect_kick_speed_mps, 0.1, 10.0);
  n.get("passer_near_ball_m", c.passer_near_ball_m, 0.0, 2.0);
  n.get("chip_meet_after_landing_m", c.chip_meet_after_landing_m, 0.0, 5.0);
  n.get("deflect_touch_m", c.deflect_touch_m, 0.0, 0.5);
  n.get("deflect_max_turn_rad", c.deflect_max_turn_rad, 0.0, kPi);
  n.finish();
}

void read(config::Node& n, ClearConfig& c) {
  n.get("kick_speed_mps", c.kick_speed_mps, 0.1, 10.0);
  n.get("aim_tolerance_rad", c.aim_tolerance_rad, 0.001, 1.5);
  n.get("lateral_tolerance_m", c.lateral_tolerance_m, 0.001, 0.2);
  n.get("active_def_clear_x_m", c.active_def_clear_x_m, -10.0, 10.0);
  n.get("active_def_hysteresis_m", c.active_def_hysteresis_m, 0.0, 2.0);
  n.get("end_line_margin_m", c.end_line_margin_m, 0.0, 2.0);
  n.get("abort_tolerance_scale", c.abort_tolerance_scale, 1.0, 10.0);
  n.finish();
}

void read(config::Node& n, CaptureConfig& c) {
  n.get("dribbler", c.dribbler, 0.0, 1.0);
  n.get("approach_distance_m", c.approach_distance_m, 0.0, 1.0);
  n.get("final_approach_speed_mps", c.final_approach_speed_mps, 0.05, 5.0);
  n.get("behind_angle_rad", c.behind_angle_rad, 0.01, kPi);
  n.get("lead_time_s", c.lead_time_s, 0.0, 2.0);
  n.get("intercept_beyond_m", c.intercept_beyond_m, 0.0, 5.0);
  n.get("meet_coming_ball_mps", c.meet_coming_ball_mps, 0.0, 10.0);
  n.get("aim_tolerance_scale", c.aim_tolerance_scale, 0.1, 10.0);
  n.get("lateral_tolerance_m", c.lateral_tolerance_m, 0.001, 0.2);
  n.get("abort_heading_rad", c.abort_heading_rad, 0.001, kPi);
  n.get("abort_lateral_m", c.abort_lateral_m, 0.001, 0.5);
  n.get("final_entry_tolerance_scale", c.final_entry_tolerance_scale, 0.1, 10.0);
  n.get("final_entry_past_contact_m", c.final_entry_past_contact_m, -0.2, 0.2);
  n.get("final_entry_slack_m", c.final_entry_slack_m, 0.0, 1.0);
  n.get("final_abort_reach_fraction", c.final_abort_reach_fraction, 0.0, 1.0);
  n.get("final_abort_slack_m", c.final_abort_slack_m, 0.0, 1.0);
  n.get("push_past_contact_m", c.push_past_contact_m, 0.0, 0.2);
  n.get("kick_through_m", c.kick_through_m, 0.0, 0.5);
  n.get("on_front_tolerance_m", c.on_front_tolerance_m, 0.0, 0.3);
  n.get("corner_back_out_m", c.corner_back_out_m, 0.0, 2.0);
  n.get("corner_back_out_speed_mps", c.corner_back_out_speed_mps, 0.05, 5.0);
  n.get("corner_back_out_s", c.corner_back_out_s, 0.0, 5.0);
  n.get("wall_yield_gap_m", c.wall_yield_gap_m, 0.0, 0.5);
  n.get("wall_yield_after_s", c.wall_yield_after_s, 0.0, 10.0);
  n.get("wall_yield_s", c.wall_yield_s, 0.0, 10.0);
  n.get("wall_yield_back_m", c.wall_yield_back_m, 0.0, 2.0);
  n.get("wall_yield_contest_s", c.wall_yield_contest_s, 0.0, 10.0);
  n.get("wall_back_out", c.wall_back_out);
  n.get("wall_back_out_after_s", c.wall_back_out_after_s, 0.0, 10.0);
  n.finish();
  if (c.abort_lateral_m < c.lateral_tolerance_m)
    throw n.error("abort_lateral_m", "must be at least lateral_tolerance_m");
  // Otherwise a robot could enter the final approach where it already gives it up.
  if (c.final_abort_slack_m < c.final_entry_slack_m)
    throw n.error("final_abort_slack_m", "must be at least final_entry_slack_m");
}

void read(config::Node& n, DribbleConfig& c) {
  n.get("dribbler", c.dribbler, 0.0, 1.0);
  n.get("max_speed_mps", c.max_speed_mps, 0.05, 10.0);
  n.get("spin_radps", c.spin_radps, 0.0, 50.0);
  n.get("shoot_region_samples", c.shoot_region_samples, 1, 100);
  n.get("held_turn_step_rad", c.held_turn_step_rad, 0.001, 1.0);
  n.get("face_goal_within_m", c.face_goal_within_m, 0.0, 2.0);
  n.get("spin_within_m", c.spin_within_m, 0.0, 2.0);
  n.finish();
}

void read(config::Node& n, GoalieConfig& c) {
  n.get("depth_m", c.depth_m, 0.0, 1.0);
  n.get("shot_speed_mps", c.shot_speed_mps, 0.0, 10.0);
  n.get("post_margin_m", c.post_margin_m, -0.5, 0.5);
  n.get("clear_kick_speed_mps", c.clear_kick_speed_mps, 0.1, 10.0);
  n.get_enum(
      "clear_aim", c.clear_aim,
      {{"open", GoalieConfig::ClearAim::kOpen}, {"straight", GoalieConfig::ClearAim::kStraight}});
  n.get("clear_min_open_angle_rad", c.clear_min_open_angle_rad, 0.0, 3.2);
  n.finish();
}

void read(config::Node& n, DefendConfig& c) {
  n.get("keep_off_ball_m", c.keep_off_ball_m, 0.0, 2.0);
  n.get("block_side_offset_radii", c.block_side_offset_radii, 0.0, 5.0);
  n.finish();
}

void read(config::Node& n, MarkConfig& c) {
  n.get("distance_m", c.distance_m, 0.0, 3.0);
  n.finish();
}

void read(config::Node& n, PositionConfig& c) {
  n.get("region_samples", c.region_samples, 1, 200);
  n.get("switch_gain", c.switch_gain, 0.0, 10.0);
  n.get("kick_behind_m", c.kick_behind_m, 0.0, 2.0);
  n.get("penalty_behind_m", c.penalty_behind_m, 0.0, 3.0);
  n.get("penalty_spacing_m", c.penalty_spacing_m, 0.0, 2.0);
  n.get("penalty_side_margin_m", c.penalty_side_margin_m, 0.0, 2.0);
  n.get("switch_score_floor", c.switch_score_floor, 0.0, 10.0);
  n.get("loose_ball_robot_weight", c.loose_ball_robot_weight, 0.0, 10.0);
  n.get("rebound_ball_weight_rad_per_m", c.rebound_ball_weight_rad_per_m, 0.0, 10.0);
  n.get("pass_lane_weight_rad_per_m", c.pass_lane_weight_rad_per_m, 0.0, 10.0);
  n.get("pass_lane_cap_m", c.pass_lane_cap_m, 0.0, 5.0);
  n.get("blocked_lane_penalty_rad", c.blocked_lane_penalty_rad, 0.0, 10.0);
  n.get("deflection_turn_weight", c.deflection_turn_weight, 0.0, 10.0);
  n.finish();
}

namespace {

template <typename T>
void read_file_if_present(const std::filesystem::path& folder, std::string_view name, T& out) {
  const auto path = folder / (std::string(name) + ".yaml");
  if (!std::filesystem::exists(path)) return;
  config::Node node = config::Node::load_file(path);
  read(node, out);
}

constexpr std::array<std::string_view, 11> kFiles{"common", "shoot",   "pass",    "receive",
                                                  "clear",  "capture", "dribble", "goalie",
                                                  "defend", "mark",    "position"};

}  // namespace

TacticsConfig load_tactics_config(const std::filesystem::path& folder, const RobotModel& robot) {
  if (!std::filesystem::is_directory(folder))
    throw config::ConfigError(folder.string(), 0, 0, "not a folder of tactic tunables");
  // A file nobody reads is a typo in its name: say so rather than silently keeping defaults.
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string stem = entry.path().stem().string();
    bool known = false;
    for (auto f : kFiles) known = known || f == stem;
    if (!known) {
      std::string list;
      for (auto f : kFiles) list += (list.empty() ? "" : ", ") + std::string(f);
      throw config::ConfigError(entry.path().string(), 0, 0,
                                "unknown tactics file; expected one of " + list);
    }
  }
  TacticsConfig c;
  c.robot = robot;
  read_file_if_present(folder, "common", c.common);
  read_file_if_present(folder, "shoot", c.shoot);
  read_file_if_present(folder, "pass", c.pass);
  read_file_if_present(folder, "receive", c.receive);
  read_file_if_present(folder, "clear", c.clear);
  read_file_if_present(folder, "capture", c.capture);
  read_file_if_present(folder, "dribble", c.dribble);
  read_file_if_present(folder, "goalie", c.goalie);
  read_file_if_present(folder, "defend", c.defend);
  read_file_if_present(folder, "mark", c.mark);
  read_file_if_present(folder, "position", c.position);
  return c;
}

void read_overrides(config::Node& node, TacticsConfig& c) {
  const auto family = [&](std::string_view name, auto& out) {
    if (auto n = node.child(name)) read(*n, out);
  };
  family("common", c.common);
  family("shoot", c.shoot);
  family("pass", c.pass);
  family("receive", c.receive);
  family("clear", c.clear);
  family("capture", c.capture);
  family("dribble", c.dribble);
  family("goalie", c.goalie);
  family("defend", c.defend);
  family("mark", c.mark);
  family("position", c.position);
  node.finish();
}

std::filesystem::path default_tactics_folder() {
  return std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "tactics";
}

}  // namespace playmaker::tactics
