#include "playmaker/sim/sim_config.h"

namespace playmaker::sim {

void read(config::Node& n, PhysicsConfig& c) {
  n.get("frame_dt_s", c.frame_dt_s, 0.001, 0.1);
  n.get("substeps", c.substeps, 1, 64);
  n.get("velocity_iterations", c.velocity_iterations, 1, 100);
  n.get("position_iterations", c.position_iterations, 1, 100);
  n.finish();
}

void read(config::Node& n, BallConfig& c) {
  n.get("radius_m", c.radius_m, 0.005, 0.2);
  n.get("mass_kg", c.mass_kg, 0.001, 2.0);
  n.get("rolling_decel_mps2", c.rolling_decel_mps2, 0.0, 20.0);
  n.get("sliding_decel_mps2", c.sliding_decel_mps2, 0.0, 50.0);
  n.get("rolling_speed_ratio", c.rolling_speed_ratio, 0.0, 1.0);
  n.get("wall_restitution", c.wall_restitution, 0.0, 1.0);
  n.get("robot_restitution", c.robot_restitution, 0.0, 1.0);
  n.get("friction", c.friction, 0.0, 2.0);
  n.get("bounce_restitution", c.bounce_restitution, 0.0, 0.95);
  n.get("bounce_speed_keep", c.bounce_speed_keep, 0.0, 1.0);
  n.get("min_bounce_mps", c.min_bounce_mps, 0.01, 10.0);
  n.finish();
}

void read(config::Node& n, RobotSimConfig& c) {
  n.get("kicker_zone_depth_m", c.kicker_zone_depth_m, 0.0, 0.1);
  n.get("dribbler_release_distance_m", c.dribbler_release_distance_m, 0.001, 0.2);
  n.get("reach_height_m", c.reach_height_m, 0.0, 0.2);
  n.get("kick_speed_sigma_mps", c.kick_speed_sigma_mps, 0.0, 5.0);
  n.finish();
}

void read(config::Node& n, CameraConfig& c) {
  n.get("count", c.count, 1, 2);
  n.get("overlap_m", c.overlap_m, 0.0, 10.0);
  n.get("rate_hz", c.rate_hz, 1.0, 1000.0);
  n.get("latency_s", c.latency_s, 0.0, 2.0);
  n.get("ball_pos_sigma_m", c.ball_pos_sigma_m, 0.0, 1.0);
  n.get("robot_pos_sigma_m", c.robot_pos_sigma_m, 0.0, 1.0);
  n.get("robot_heading_sigma_rad", c.robot_heading_sigma_rad, 0.0, 3.2);
  n.get("ball_miss_probability", c.ball_miss_probability, 0.0, 1.0);
  n.get("robot_miss_probability", c.robot_miss_probability, 0.0, 1.0);
  n.get("occlusion", c.occlusion);
  n.get("height_m", c.height_m, 0.5, 20.0);
  n.finish();
}

void read(config::Node& n, RadioConfig& c) {
  n.get("command_loss_probability", c.command_loss_probability, 0.0, 1.0);
  n.finish();
}

void read(config::Node& n, RefereeConfig& c) {
  n.get("enabled", c.enabled);
  n.get("start_with_kickoff", c.start_with_kickoff);
  n.get_enum("first_kickoff", c.first_kickoff,
             {{"blue", TeamColor::kBlue}, {"yellow", TeamColor::kYellow}});
  n.get("blue_defends_positive_x", c.blue_defends_positive_x);
  n.get("swap_sides_at_half_time", c.swap_sides_at_half_time);
  n.get("half_length_s", c.half_length_s, 1.0, 36000.0);
  n.get("half_time_break_s", c.half_time_break_s, 0.0, 3600.0);
  n.get("stop_s", c.stop_s, 0.0, 60.0);
  n.get("prepare_kickoff_s", c.prepare_kickoff_s, 0.0, 60.0);
  n.get("no_progress_s", c.no_progress_s, 0.1, 3600.0);
  n.get("no_progress_distance_m", c.no_progress_distance_m, 0.0, 5.0);
  n.get("restart_line_distance_m", c.restart_line_distance_m, 0.0, 2.0);
  n.get_enum("placement", c.placement,
             {{"teleport", PlacementMode::kTeleport}, {"robots", PlacementMode::kRobots}});
  n.get("placement_time_s", c.placement_time_s, 1.0, 600.0);
  n.finish();
}

void read(config::Node& n, SimConfig& c) {
  if (auto s = n.child("physics")) read(*s, c.physics);
  if (auto s = n.child("ball")) read(*s, c.ball);
  if (auto s = n.child("robot")) read(*s, c.robot);
  if (auto s = n.child("camera")) read(*s, c.camera);
  if (auto s = n.child("radio")) read(*s, c.radio);
  if (auto s = n.child("referee")) read(*s, c.referee);
  n.finish();
  // A physics step above 1/100 s lets a 6.5 m/s ball cross a robot's flat front between steps
  // often enough that continuous collision has to do all the work; keep it reasonable.
  if (c.physics_dt_s() > 0.01)
    throw n.error("physics", "the physics step frame_dt_s / substeps is above 0.01 s");
}

SimConfig load_sim_config(const std::filesystem::path& path) {
  return load_sim_config(path, SimConfig{});
}

SimConfig load_sim_config(const std::filesystem::path& path, const SimConfig& base) {
  config::Node n = config::Node::load_file(path);
  SimConfig c = base;
  read(n, c);
  return c;
}

}  // namespace playmaker::sim
