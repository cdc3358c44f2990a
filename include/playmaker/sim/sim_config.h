#pragma once
// Settings of the simulator (DESIGN.md §5): physics step, ball, robots' kicker and dribbler
// contacts, camera model and auto-referee. Every field has its documented default and unit;
// `config/sim.yaml` repeats them. The robot's own limits (size, speed, acceleration, kicker,
// dribbler) come from RobotModel, the walls and goals from FieldGeometry.

#include "playmaker/core/config.h"
#include "playmaker/core/team.h"

namespace playmaker::sim {

struct PhysicsConfig {
  double frame_dt_s = 1.0 / 60.0;  // one control and camera frame; usually 1/60 s
  int substeps = 4;                // physics steps per frame; usually 4 (1/240 s each)
  int velocity_iterations = 8;     // Box2D solver iterations; usually 8
  int position_iterations = 3;     // usually 3

  bool operator==(const PhysicsConfig&) const = default;
};

struct BallConfig {
  double radius_m = 0.0215;  // SSL golf ball, 43 mm
  double mass_kg = 0.046;
  // Constant deceleration of a rolling ball on the carpet; usually 0.3-0.6 m/s^2.
  double rolling_decel_mps2 = 0.4;
  // Deceleration while the ball slides just after a kick, until its speed falls to
  // `rolling_speed_ratio` of the kick speed (a sliding sphere starts rolling at 5/7 of it).
  // 0 disables the sliding phase (a kicked ball rolls at once); measured carpets give 2-5 m/s^2.
  double sliding_decel_mps2 = 0.0;
  double rolling_speed_ratio = 5.0 / 7.0;
  double wall_restitution = 0.6;   // ball against walls and goal walls, 0..1
  double robot_restitution = 0.4;  // ball against a robot's body, 0..1
  double friction = 0.1;           // Coulomb friction of the ball against walls and robots
  // A chipped ball in the air: it flies over robots and goals lower than it (RobotModel::height_m,
  // FieldGeometry::wall_height_m) and meets the floor again keeping `bounce_restitution` of its
  // vertical speed and `bounce_speed_keep` of its speed along the floor, until a bounce would be
  // slower than `min_bounce_mps`, when it rolls.
  double bounce_restitution = 0.5;
  double bounce_speed_keep = 0.8;
  double min_bounce_mps = 0.3;

  bool operator==(const BallConfig&) const = default;
};

struct RobotSimConfig {
  // The ball counts as touching the kicker when its surface is within this of the flat front.
  double kicker_zone_depth_m = 0.01;
  // A dribbled ball pulled further than this from its held position is lost.
  double dribbler_release_distance_m = 0.02;
  // The kicker and dribbler reach a ball in the air only this low (the gap under it, m).
  double reach_height_m = 0.03;
  // Gaussian spread of the kick speed (0: every kick at exactly the commanded speed).
  double kick_speed_sigma_mps = 0.0;

  bool operator==(const RobotSimConfig&) const = default;
};

struct CameraConfig {
  // One camera above the field centre, or two each over one half (x < 0 and x > 0) with
  // `overlap_m` of the other half in view, which report the objects there twice.
  int count = 1;
  double overlap_m = 0.3;
  double rate_hz = 60.0;   // capture rate; one frame per control frame at 60 Hz
  double latency_s = 0.0;  // from capture to delivery; SSL-Vision with our loop: 0.02-0.04 s
  double ball_pos_sigma_m = 0.002;
  double robot_pos_sigma_m = 0.002;
  double robot_heading_sigma_rad = 0.01;
  double ball_miss_probability = 0.0;   // per ball per camera frame
  double robot_miss_probability = 0.0;  // per robot per camera frame
  // The ball is missed when a robot stands between it and the camera, seen from this height above
  // the camera's ground point (the field centre, or its half's centre).
  bool occlusion = true;
  double height_m = 4.0;

  bool operator==(const CameraConfig&) const = default;
};

// The radio between the controllers and the simulated robots.
struct RadioConfig {
  // A lost packet: per robot per frame, the frame's new command does not arrive and the robot
  // keeps its last one (as a real robot does until a later packet gets through). 0..1; a real
  // SSL radio in a crowded hall loses 1-5 %.
  double command_loss_probability = 0.0;

  bool operator==(const RadioConfig&) const = default;
};

// How the ball gets to a free kick's spot after it left the field.
enum class PlacementMode {
  kTeleport,  // the simulator moves it there during the STOP (no BALL_PLACEMENT is issued)
  kRobots,    // BALL_PLACEMENT_* for the team that takes the free kick: its robots carry it
};

struct RefereeConfig {
  bool enabled = true;  // off: no commands, no placement (goals are still listed)
  // True: the game starts with STOP and a kickoff; false: it starts running (FORCE_START at 0 s),
  // as scenarios want.
  bool start_with_kickoff = true;
  TeamColor first_kickoff = TeamColor::kBlue;  // kicks off the first half; the other the second
  bool blue_defends_positive_x = false;        // blue's goal is at +x in the first half
  // The teams change ends at half time, as in the SSL (the game controller's
  // blue_team_on_positive_half flips; the controllers follow it).
  bool swap_sides_at_half_time = true;
  double half_length_s = 300.0;     // the SSL's 5 min halves
  double half_time_break_s = 10.0;  // simulated: nothing happens in the break
  double stop_s = 2.0;              // STOP after a goal or the ball out, before the restart
  double prepare_kickoff_s = 3.0;   // PREPARE_KICKOFF until NORMAL_START
  // No progress of the ball for this long in running play is a restart at a neutral spot.
  double no_progress_s = 10.0;
  double no_progress_distance_m = 0.05;  // the ball moved less than this from where it stopped
  double restart_line_distance_m = 0.2;  // free kicks after the ball out are this far inside
  // kRobots: after the ball out, STOP, then BALL_PLACEMENT for the free kick's team, which has
  // placement_time_s (the rules' 30 s) to put the ball within 0.15 m of the spot; past it the
  // ball is moved there and the free kick goes to the other team. Kickoffs and neutral restarts
  // are placed by teleporting in both modes.
  PlacementMode placement = PlacementMode::kTeleport;
  double placement_time_s = 30.0;

  bool operator==(const RefereeConfig&) const = default;
};

struct SimConfig {
  PhysicsConfig physics;
  BallConfig ball;
  RobotSimConfig robot;
  CameraConfig camera;
  RadioConfig radio;
  RefereeConfig referee;

  [[nodiscard]] double physics_dt_s() const { return physics.frame_dt_s / physics.substeps; }

  bool operator==(const SimConfig&) const = default;
};

// Reads a sim configuration (the keys of config/sim.yaml: physics, ball, robot, camera, radio,
// referee, each optional) over the values `config` already holds. Throws config::ConfigError.
void read(config::Node& node, SimConfig& config);
void read(config::Node& node, PhysicsConfig& config);
void read(config::Node& node, BallConfig& config);
void read(config::Node& node, RobotSimConfig& config);
void read(config::Node& node, CameraConfig& config);
void read(config::Node& node, RadioConfig& config);
void read(config::Node& node, RefereeConfig& config);

// Reads the sim configuration at `path` over the defaults.
[[nodiscard]] SimConfig load_sim_config(const std::filesystem::path& path);
// Reads the sim configuration at `path` over `base` (an overlay such as config/sim_realistic.yaml
// changes only the keys it names).
[[nodiscard]] SimConfig load_sim_config(const std::filesystem::path& path, const SimConfig& base);

}  // namespace playmaker::sim
