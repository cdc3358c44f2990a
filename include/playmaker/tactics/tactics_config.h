#pragma once
// The tunable numbers of every tactic, one struct per tactic (or family of tactics) with its
// documented default and unit; `tactics/<name>.yaml` overrides them. Loaded at start and between
// games (the integrator calls load_tactics_config and hands the result to the executor, which
// puts it in every tactic's Context). Defaults were tuned in the simulator scenarios of
// tests/scenarios/ on the 2002 F180 field and robot model; each says how where it matters.

#include <filesystem>

#include "playmaker/core/config.h"
#include "playmaker/core/robot_model.h"

namespace playmaker::tactics {

// tactics/common.yaml: what every tactic shares.
struct CommonConfig {
  // A position-type tactic is Completed within this of its target (CMDragons: 20 mm).
  double position_tolerance_m = 0.02;
  // ... and within this of its heading (only when it was given one).
  double heading_tolerance_rad = 0.1;
  // Field robots' targets are moved this far outside a defense area (beyond their radius), so
  // that the body never touches it even with a little tracking error and overshoot.
  double defense_area_margin_m = 0.05;
  // The goalie's centre is clamped this far inside its defense area's boundary.
  double goalie_area_margin_m = 0.02;
  // STOP: distance to keep from the ball (SSL rule 0.5 m) and the speed limit (1.5 m/s).
  double stop_ball_clearance_m = 0.5;
  double stop_max_speed_mps = 1.5;
  // Rolling deceleration of the ball on the carpet; the simulator's BallConfig default.
  double ball_rolling_decel_mps2 = 0.4;
  double ball_radius_m = 0.0215;
  // A ball faster than this, moving away from a robot that was about to kick it, was kicked.
  double kick_detect_speed_mps = 0.8;
  // Below this speed the ball counts as lying still (interception = where it lies).
  double ball_still_speed_mps = 0.1;
  // Navigation keeps a robot's centre its radius plus this from the walls (nav.yaml's
  // boundary_margin_m and a little tracking error): a ball skill only lines up where it can get.
  double wall_clearance_m = 0.01;

  bool operator==(const CommonConfig&) const = default;
};

// tactics/shoot.yaml (shoot A|N|D, and charge_ball's kick).
struct ShootConfig {
  double kick_speed_mps = 5.5;  // under the robot model's 6 m/s and the SSL's 6.5 m/s
  // Kick only when the heading is within this of the aim direction. The open interval past a
  // goalie on the 2002 field, seen from 1 m, is ~0.1-0.2 rad wide, so 0.04 rad keeps the ball
  // well inside it.
  double aim_tolerance_rad = 0.04;
  // ... and the robot's centre within this of the ball->aim line.
  double lateral_tolerance_m = 0.015;
  // Once committed, give up the kick run when the errors grow past these (hysteresis).
  double abort_heading_rad = 0.2;
  double abort_lateral_m = 0.05;
  // Where the robot lines up before the kick run: this far behind the contact point.
  double approach_distance_m = 0.1;
  // Speed of the final run into the ball with the kicker armed.
  double kick_run_speed_mps = 0.8;
  // With `A`, aim at the centre of the widest open interval; below this width the goal is
  // called closed and the shot goes at its centre anyway (the rebound may score).
  double min_open_angle_rad = 0.02;
  // Obstacles are grown by this (the ball's radius and some tracking error) for the aim.
  double aim_obstacle_margin_m = 0.03;
  // shoot D: the pass speed at the deflector.
  double deflect_kick_speed_mps = 3.5;
  // After a kick, shoot, clear, active_def and charge_ball go for the ball again this long
  // after it (the play keeps running a completed sequence, as in 2002, and there the robot layer
  // simply took the next command): a blocked shot is shot again. Negative: never.
  double kick_again_after_s = 0.5;

  bool operator==(const ShootConfig&) const = default;
};

// tactics/pass.yaml.
struct PassConfig {
  // The ball should reach the receiver at about this speed (a receiver's dribbler holds a ball
  // up to ~1.5 m/s), so the kick speed is sqrt(v_arrive^2 + 2 a d).
  double arrival_speed_mps = 1.2;
  double min_kick_speed_mps = 1.5;
  double max_kick_speed_mps = 4.0;
  double aim_tolerance_rad = 0.04;
  double lateral_tolerance_m = 0.015;
  // Aim at this point in front of the receiver's kicker (its centre + front distance + this).
  double lead_m = 0.0;

  bool operator==(const PassConfig&) const = default;
};

// tactics/receive.yaml (receive_pass, receive_deflection).
struct ReceiveConfig {
  double dribbler = 1.0;  // 0..1 while waiting for the ball
  // The ball within this of the front (between the ball's surface and the front) is received.
  double received_distance_m = 0.03;
  // A ball slower than this is not a pass any more: go and collect it.
  double pass_min_speed_mps = 0.3;
  // receive_deflection: kick speed of the one-touch shot at their goal.
  double deflect_kick_speed_mps = 5.0;

  bool operator==(const ReceiveConfig&) const = default;
};

// tactics/clear.yaml (clear, and active_def's clear).
struct ClearConfig {
  double kick_speed_mps = 4.5;
  double aim_tolerance_rad = 0.25;  // a clear only needs the general direction
  double lateral_tolerance_m = 0.03;
  // active_def clears when the ball is behind this x (metres, attack frame) and steals otherwise.
  double active_def_clear_x_m = 0.0;
  double active_def_hysteresis_m = 0.1;

  bool operator==(const ClearConfig&) const = default;
};

// tactics/capture.yaml: how every ball-handling tactic gets the ball onto its dribbler.
struct CaptureConfig {
  double dribbler = 1.0;                  // 0..1
  double approach_distance_m = 0.1;       // behind the contact point, before the final approach
  double final_approach_speed_mps = 0.6;  // slow enough that the ball does not bounce off
  // Behind the ball means within this angle of the line ball->target, seen from the ball.
  double behind_angle_rad = 0.35;
  // A moving ball is met where it will be this far ahead in time.
  double lead_time_s = 0.1;

  bool operator==(const CaptureConfig&) const = default;
};

// tactics/dribble.yaml (dribble_to_shoot, dribble_to_region, dribble_to_position, spin_to_region,
// steal).
struct DribbleConfig {
  double dribbler = 1.0;
  double max_speed_mps = 0.8;    // faster and the simulated dribbler loses the ball on turns
  double spin_radps = 3.0;       // spin_to_region: below the dribbler's 4 rad/s hold limit
  int shoot_region_samples = 9;  // dribble_to_shoot: candidate spots tried per frame

  bool operator==(const DribbleConfig&) const = default;
};

// tactics/goalie.yaml.
struct GoalieConfig {
  // Standing this far in front of the goal line (centre of the robot).
  double depth_m = 0.11;
  // A ball faster than this toward the goal is a shot: go to where it crosses the goalie line.
  double shot_speed_mps = 0.5;
  // The goalie's lateral range is the goal width grown by this (the posts need covering too).
  double post_margin_m = 0.0;
  // A ball lying still inside our defense area is cleared by the goalie.
  double clear_kick_speed_mps = 4.0;

  bool operator==(const GoalieConfig&) const = default;
};

// tactics/defend.yaml (defend_line, defend_point, defend_lane, block).
struct DefendConfig {
  // Never closer to the ball than this (centre to ball), so a defender is not run over.
  double keep_off_ball_m = 0.2;
  // block: sideways offset from the ball->goal line toward side_pref, in robot radii, so that
  // it covers one half of the goal and the goalie the other; 1.1 leaves two blockers on either
  // side (d_middle1: block 320 500 1 and block 320 500 -1) 2 cm apart instead of touching.
  double block_side_offset_radii = 1.1;

  bool operator==(const DefendConfig&) const = default;
};

// tactics/mark.yaml.
struct MarkConfig {
  double distance_m = 0.25;  // centre to centre from the marked opponent

  bool operator==(const MarkConfig&) const = default;
};

// tactics/position.yaml (position_for_* and restart positioning).
struct PositionConfig {
  int region_samples = 12;          // candidate spots per region evaluation
  double switch_gain = 0.1;         // a new spot must score this much better (relative) to switch
  double kick_behind_m = 0.15;      // position_for_kick: centre this far behind the ball
  double penalty_behind_m = 0.45;   // position_for_penalty: behind the ball (rule: 0.4 m)
  double penalty_spacing_m = 0.25;  // ... and this far apart

  bool operator==(const PositionConfig&) const = default;
};

struct TacticsConfig {
  // Not from tactics/: the robot model of config/robots/ (for times and the kicker's reach).
  RobotModel robot;
  CommonConfig common;
  ShootConfig shoot;
  PassConfig pass;
  ReceiveConfig receive;
  ClearConfig clear;
  CaptureConfig capture;
  DribbleConfig dribble;
  GoalieConfig goalie;
  DefendConfig defend;
  MarkConfig mark;
  PositionConfig position;

  bool operator==(const TacticsConfig&) const = default;
};

void read(config::Node& node, CommonConfig& c);
void read(config::Node& node, ShootConfig& c);
void read(config::Node& node, PassConfig& c);
void read(config::Node& node, ReceiveConfig& c);
void read(config::Node& node, ClearConfig& c);
void read(config::Node& node, CaptureConfig& c);
void read(config::Node& node, DribbleConfig& c);
void read(config::Node& node, GoalieConfig& c);
void read(config::Node& node, DefendConfig& c);
void read(config::Node& node, MarkConfig& c);
void read(config::Node& node, PositionConfig& c);

// Reads `folder`/<name>.yaml for each of common, shoot, pass, receive, clear, capture, dribble,
// goalie, defend, mark, position over the defaults; an absent file keeps its defaults. Any other
// *.yaml in the folder, an unknown key or a value out of range throws config::ConfigError naming
// the file, line and column. `robot` is copied into the result. A caller reloading between games
// keeps its last good config when this throws.
[[nodiscard]] TacticsConfig load_tactics_config(const std::filesystem::path& folder,
                                                const RobotModel& robot = {});

// tactics/ of the source tree.
[[nodiscard]] std::filesystem::path default_tactics_folder();

}  // namespace playmaker::tactics
