#include "playmaker/world/world_config.h"

namespace playmaker::world {

void read(config::Node& n, RobotFilterConfig& c) {
  n.get("pos_sigma_m", c.pos_sigma_m, 1e-5, 1.0);
  n.get("heading_sigma_rad", c.heading_sigma_rad, 1e-5, 1.0);
  n.get("accel_sigma_mps2", c.accel_sigma_mps2, 1e-3, 100.0);
  n.get("angular_accel_sigma_radps2", c.angular_accel_sigma_radps2, 1e-3, 1000.0);
  n.get("commanded_accel_sigma_mps2", c.commanded_accel_sigma_mps2, 1e-3, 100.0);
  n.get("commanded_angular_accel_sigma_radps2", c.commanded_angular_accel_sigma_radps2, 1e-3,
        1000.0);
  n.get("max_substep_s", c.max_substep_s, 1e-4, 0.1);
  n.get("command_hold_s", c.command_hold_s, 0.0, 10.0);
  n.finish();
}

void read(config::Node& n, BallFilterConfig& c) {
  n.get("pos_sigma_m", c.pos_sigma_m, 1e-5, 1.0);
  n.get("accel_sigma_mps2", c.accel_sigma_mps2, 1e-3, 100.0);
  n.get("rolling_decel_mps2", c.rolling_decel_mps2, 0.0, 10.0);
  n.get("reset_sigmas", c.reset_sigmas, 1.0, 100.0);
  n.get("reset_min_jump_m", c.reset_min_jump_m, 0.0, 1.0);
  n.get("reset_vel_sigma_mps", c.reset_vel_sigma_mps, 0.01, 100.0);
  n.get("radius_m", c.radius_m, 0.001, 0.2);
  n.finish();
}

void read(config::Node& n, TrackingConfig& c) {
  n.get("robot_expiry_s", c.robot_expiry_s, 0.0, 60.0);
  n.get("ball_expiry_s", c.ball_expiry_s, 0.0, 60.0);
  n.get("robot_gate_m", c.robot_gate_m, 0.01, 20.0);
  n.get("ball_gate_m", c.ball_gate_m, 0.01, 20.0);
  n.get("max_ball_speed_mps", c.max_ball_speed_mps, 0.0, 50.0);
  n.get("outlier_persist_frames", c.outlier_persist_frames, 1, 1000);
  n.get("outlier_cluster_m", c.outlier_cluster_m, 0.0, 10.0);
  n.get("merge_window_s", c.merge_window_s, 0.0, 1.0);
  n.get("merge_radius_m", c.merge_radius_m, 0.0, 10.0);
  n.get("max_out_of_order_s", c.max_out_of_order_s, 0.0, 10.0);
  n.get("dribbler_zone_m", c.dribbler_zone_m, 0.0, 1.0);
  n.finish();
}

void read(config::Node& n, RefereeConfig& c) {
  n.get("ball_moved_m", c.ball_moved_m, 0.0, 10.0);
  n.get("ready_timeout_s", c.ready_timeout_s, 0.0, 3600.0);
  n.get("free_kick_timeout_s", c.free_kick_timeout_s, 0.0, 3600.0);
  n.finish();
}

void read(config::Node& n, PredicateConfig& c) {
  n.get("ball_dead_band_m", c.ball_dead_band_m, 0.0, 10.0);
  n.get("side_x_m", c.side_x_m, 0.0, 20.0);
  n.get("possession_radius_m", c.possession_radius_m, 0.0, 10.0);
  n.get("possession_hysteresis_m", c.possession_hysteresis_m, 0.0, 10.0);
  n.get("our_possession_s", c.our_possession_s, 0.0, 60.0);
  n.get("their_possession_s", c.their_possession_s, 0.0, 60.0);
  n.get("corner_margin_m", c.corner_margin_m, -10.0, 10.0);
  n.get("opponents_our_side_x_m", c.opponents_our_side_x_m, -20.0, 20.0);
  n.finish();
}

void read(config::Node& n, WorldConfig& c) {
  n.get("latency_s", c.latency_s, 0.0, 1.0);
  if (auto child = n.child("robot")) read(*child, c.robot);
  if (auto child = n.child("ball")) read(*child, c.ball);
  if (auto child = n.child("tracking")) read(*child, c.tracking);
  if (auto child = n.child("referee")) read(*child, c.referee);
  if (auto child = n.child("predicates")) read(*child, c.predicates);
  n.finish();
}

}  // namespace playmaker::world
