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
  // A kick run whose target through the ball lies in their defense area stops at the area's
  // margin instead, with the kicker still armed, when the front reaches the ball from there
  // (within kick_run_edge_slack_m); further off, or with kick_at_area_edge off, the kick is
  // called off (tactic_base: kick_run_stop).
  bool kick_at_area_edge = true;
  double kick_run_edge_slack_m = 0.02;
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
  // ... seen within this long after the kicker was armed at the ball (a later fast ball was
  // kicked by someone else). Set with the first ball skill (00423e3), not tuned since.
  double kick_detect_window_s = 0.3;
  // Below this speed the ball counts as lying still (interception = where it lies).
  double ball_still_speed_mps = 0.1;
  // Navigation keeps a robot's centre its radius plus this from the walls (nav.yaml's
  // boundary_margin_m and a little tracking error): a ball skill only lines up where it can get.
  double wall_clearance_m = 0.01;
  // Today's kickoff rule for the body, not only the centre: until the ball is in play every
  // robot's target keeps its whole body in our half (the radius plus defense_area_margin_m from
  // the halfway line). Off in the 2002 configuration, whose seeded matches were measured without
  // it; on in the divisions' (config/div_a.yaml, div_b.yaml).
  bool kickoff_keep_own_half = false;
  // Today's rule for the keeper in a STOP or before their restart: 0.5 m from the ball like
  // everyone, found on the ball's circle inside our area when the area pulled its target back
  // within it (tactic_base keep_goalie_clear_of_ball). On in config/div_*.yaml; off for the 2002
  // matches, where it took the 20 acceptance matches from 166 - 90 (16 won, 2 lost) to 130 - 93
  // (13 won, 7 lost): on that field the circle's points inside the small area leave the goal.
  bool goalie_keeps_stop_clearance = false;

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
  // How `A` picks its point in the open gaps (evaluation.h best_shot). kWidest: the centre of the
  // widest (CMDragons', the 2002 field's). kLead: the point the ball reaches with the most time to
  // spare over every opponent's quickest touch (the keeper's above all), at least
  // lead_edge_margin_rad inside its gap, lead_samples points across the goal; opponents start
  // lead_reaction_s after the kick.
  enum class Aim { kWidest, kLead };
  Aim aim = Aim::kWidest;
  double lead_edge_margin_rad = 0.05;
  int lead_samples = 16;
  double lead_reaction_s = 0.05;
  // shoot D: the pass speed at the deflector.
  double deflect_kick_speed_mps = 3.5;
  // charge_ball: the loose alignment of a run straight through the ball at full speed (it
  // trades aim for time). Hand-tuned in the simulator with the first tactics (00423e3).
  double charge_aim_tolerance_rad = 0.25;
  double charge_lateral_tolerance_m = 0.05;
  double charge_abort_heading_rad = 0.5;
  double charge_abort_lateral_m = 0.1;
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
  // Waiting for the lane, in normal play (not at a restart, where the kicker may not touch the
  // ball twice): hold the ball, facing the receiver, until the pass would be safe_lead_s ahead of
  // every opponent all the way (evaluation.h pass_lead_s; opponents start opponent_reaction_s
  // after the kick unless one stands on the lane), at most max_wait_s from when the ball is first
  // held; then kick anyway. 0: kick at once (the paper's pass). Measured in the
  // pass-under-pressure scenario (pass_pressure_test.cpp, 100 seeds): received 56 at once, 62
  // waiting up to 0.5 s, 64 up to 1 s, 68 up to 2 s, 63 up to 3 s, 56 up to 5 s; safe_lead_s 0,
  // 0.1 or 0.2 s the same. There the lane itself seldom opens (the marker stands on it): the
  // gain is what the held ball does to the defenders, as the test's comment says.
  double max_wait_s = 2.0;
  double safe_lead_s = 0.1;
  double opponent_reaction_s = 0.1;
  // With a chipper (RobotModel::max_chip_speed_mps > 0): a pass that is not safe flat, with an
  // opponent on its way, is chipped over it at once (evaluation.h chip_over: the ball
  // chip_clearance_m above the opponents' tops, landing at most chip_max_beyond_m past the aim
  // point in front of the receiver). false: flat passes only. The world model predicts our chip's
  // flight and the receiver meets it after its landing (ReceiveConfig::chip_meet_after_landing_m):
  // in the pass-under-pressure scenario with the Division B robot (pass_pressure_test.cpp) 90 of
  // 100 received, 58 flat; 82 and 41 under the realistic preset. The clearance is set for the
  // kicker's spread there (0.03 m: 91 ideal, 73 realistic; the test lists the others).
  bool chip_over_blockers = true;
  double chip_clearance_m = 0.15;
  double chip_max_beyond_m = 0.5;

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
  // receive_pass before the kick: a teammate whose centre is within its radius plus this of the
  // ball is the passer, and the receiver waits for it (bb8b6ae, hand-tuned in the simulator's
  // 1.5 m pass scenario).
  double passer_near_ball_m = 0.2;
  // Our chip in the air (World's chip_landing_m): meet it, facing it, with the front this far past
  // its first landing. Measured in the Division B pass-under-pressure scenario (100 seeds, the
  // chip's clearance at 0.03 m): 0 m 92
  // received, 0.1 91, 0.2 89, 0.3 91, 0.5 83, 0.7 82 (the second bounce's end, 0.4 D past a
  // landing D away with the simulator's ball), 0.9 76; 0.3 leaves room for a chip that lands long.
  double chip_meet_after_landing_m = 0.3;
  // receive_deflection: the ball within the robot's reach plus this of its centre has been
  // touched (from then on a fast ball toward their goal completes the tactic). Hand-tuned in the
  // simulator (00423e3).
  double deflect_touch_m = 0.05;
  // receive_deflection faces the aim point unless that turns it more than this from facing the
  // ball (the ball would come in from the side or behind); then it faces halfway between.
  // Hand-tuned in the simulator (00423e3).
  double deflect_max_turn_rad = 1.0;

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
  // The clear aims at the widest open point of their end line, this far in from either corner
  // (a ball into the corner stays in play near their goal). Hand-tuned in the simulator
  // (00423e3).
  double end_line_margin_m = 0.1;
  // The kick run is given up only past this multiple of the clear's tolerances (or the shoot
  // abort limits when larger): a clear that needs only the general direction keeps going.
  // Hand-tuned in the simulator (00423e3).
  double abort_tolerance_scale = 2.0;

  bool operator==(const ClearConfig&) const = default;
};

// tactics/capture.yaml: how every ball-handling tactic gets the ball onto its dribbler, and the
// phase changes of the ball skill (skills.h BallSkill) that every kick shares. Unless said
// otherwise these were hand-tuned in the simulator scenarios with the first ball skill (00423e3)
// and have not been tuned since.
struct CaptureConfig {
  double dribbler = 1.0;                  // 0..1
  double approach_distance_m = 0.1;       // behind the contact point, before the final approach
  double final_approach_speed_mps = 0.6;  // slow enough that the ball does not bounce off
  // Behind the ball means within this angle of the line ball->target, seen from the ball.
  double behind_angle_rad = 0.35;
  // A moving ball is met where it will be this far ahead in time.
  double lead_time_s = 0.1;
  // ... when it is within the robot's reach plus this; farther, at its interception point.
  double intercept_beyond_m = 0.3;
  // Without a kick order (steal, dribbling, collecting): a ball faster than this rolling at the
  // robot (its path within the robot's radius plus the reach of the centre, ahead of it) is met
  // facing it, on its path, and turned toward the target once on the dribbler; the robot does not
  // walk around it to come from behind (off its path, letting it by). 0: off. Off because it
  // cost main.plb the press (40 matches, seeds 1-40): at 0.5 m/s main 140 - 151 the press
  // (17-6-17), at 1.5 m/s 128 - 136 (15-4-21), against 152 - 115 (22-8-10) off; at 0.5 the 20
  // acceptance matches went 153 - 68 (17 won, 3 lost; 166 - 90 off), deep_block 349 - 231
  // (312 - 249 off), counter 223 - 152 (205 - 116 off), and the pass under pressure's defenders
  // let 60 of 100 through (68 off).
  double meet_coming_ball_mps = 0.0;
  // Without a kick order (steal, dribbling, collecting): line up within this multiple of
  // common.heading_tolerance_rad and within lateral_tolerance_m of the ball->target line, and
  // give up the final approach past abort_heading_rad / abort_lateral_m.
  double aim_tolerance_scale = 2.0;
  double lateral_tolerance_m = 0.03;
  double abort_heading_rad = 0.4;
  double abort_lateral_m = 0.06;
  // The final approach starts within this multiple of the (kick or capture) tolerances, with the
  // centre at most final_entry_past_contact_m past the contact point and at most
  // final_entry_slack_m farther back than the approach point.
  double final_entry_tolerance_scale = 2.0;
  double final_entry_past_contact_m = 0.01;
  double final_entry_slack_m = 0.05;
  // It is given up (back to the approach) when the centre gets nearer the ball than this
  // fraction of the reach (it is beside the ball, not behind it) or final_abort_slack_m farther
  // back than the approach point.
  double final_abort_reach_fraction = 0.5;
  double final_abort_slack_m = 0.15;
  // Unarmed, the final approach aims the centre this far past the contact point (a gentle push
  // onto the dribbler); armed, the kick run aims this far past the ball (through it: the kicker
  // fires on contact).
  double push_past_contact_m = 0.01;
  double kick_through_m = 0.05;
  // The ball is on the front (holding) when the world says so or it lies within this of the
  // front's middle.
  double on_front_tolerance_m = 0.03;
  // A ball deep in a corner (skills.h, Lineup::cornered) is taken on the dribbler and the robot
  // backs out with it for corner_back_out_s: each frame its target is this far behind it, at
  // most this fast.
  double corner_back_out_m = 0.3;
  double corner_back_out_speed_mps = 0.25;
  double corner_back_out_s = 1.2;
  // A still ball against a wall, an opponent's body on our contact point (its centre nearer it
  // than two radii plus wall_yield_gap_m) and that opponent nearer the ball than we are: the two
  // bodies jam at the ball, each short of the only lines the wall leaves it, and the ball stays
  // pinned. After wall_yield_after_s of that we stand back wall_yield_back_m behind our approach
  // point for wall_yield_s, so that the nearer robot plays it (where its kick comes off the wall
  // is our side), then contest it again for at least wall_yield_contest_s. 0 s: never yield.
  // And a ball held facing a wall without a kick to make (a steal, a dribble's capture) and stuck
  // there (not moving) for wall_back_out_after_s is backed out with as in a corner
  // (corner_back_out_*) when wall_back_out. Both off today (tactics/capture.yaml says why; with
  // them a pinned ball gets out in 99 of 100 trials, tests/scenarios/pinned_ball_test.cpp).
  double wall_yield_gap_m = 0.02;
  double wall_yield_after_s = 0.3;
  double wall_yield_s = 0.0;
  double wall_yield_back_m = 0.2;
  double wall_yield_contest_s = 1.0;
  bool wall_back_out = false;
  double wall_back_out_after_s = 0.5;

  bool operator==(const CaptureConfig&) const = default;
};

// tactics/dribble.yaml (dribble_to_shoot, dribble_to_region, dribble_to_position, spin_to_region,
// steal).
struct DribbleConfig {
  double dribbler = 1.0;
  double max_speed_mps = 0.8;    // faster and the simulated dribbler loses the ball on turns
  double spin_radps = 3.0;       // spin_to_region: below the dribbler's 4 rad/s hold limit
  int shoot_region_samples = 9;  // dribble_to_shoot: candidate spots tried per frame
  // A held ball stays on the dribbler while the robot turns slower than the dribbler's limit; a
  // heading target only this far ahead of the robot's keeps the trapezoidal turn under it (peak
  // speed sqrt(2 * alpha * step) = 3 rad/s for the robot model's 30 rad/s^2). Every turn with
  // the ball held uses it: the ball skill's holding phase, dribbling, spin_to_region's spin.
  double held_turn_step_rad = 0.15;
  // Dribbling faces the way it carries the ball until the ball is within this of the goal point,
  // then the goal heading. Hand-tuned in the simulator (00423e3).
  double face_goal_within_m = 0.15;
  // spin_to_region starts its spin when the ball is within this of the region's centre.
  // Hand-tuned in the simulator (00423e3).
  double spin_within_m = 0.3;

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
  // Where that clear goes. kOpen: the centre of the widest gap between the robots (both teams)
  // on the far end line, as the clear tactic aims, so that it does not go straight into an
  // attacker waiting outside the area; straight out when no gap is wider than
  // clear_min_open_angle_rad. kStraight: straight out along the goal centre -> ball line (the
  // behaviour before; kept for comparison in tests).
  enum class ClearAim { kOpen, kStraight };
  ClearAim clear_aim = ClearAim::kOpen;
  double clear_min_open_angle_rad = 0.05;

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
  // ... and centres at least this far inside the side lines.
  double penalty_side_margin_m = 0.1;
  // switch_gain is relative to the current spot's score, but to at least this (a score near 0
  // would otherwise let any spot win).
  double switch_score_floor = 0.1;
  // The region tactics' scores. Hand-tuned in the simulator scenarios with the first tactics
  // (00423e3); the open angles are in radians and the weights convert metres into them.
  // position_for_loose_ball: minus the distance to the ball and this times the distance to us.
  double loose_ball_robot_weight = 0.2;
  // position_for_rebound: the open angle at their goal minus this times the distance to the
  // ball.
  double rebound_ball_weight_rad_per_m = 0.1;
  // position_for_pass / deflection: plus this times the pass lane's clearance (counted up to
  // pass_lane_cap_m), or minus blocked_lane_penalty_rad when the lane is blocked ...
  double pass_lane_weight_rad_per_m = 0.5;
  double pass_lane_cap_m = 0.3;
  double blocked_lane_penalty_rad = 1.0;
  // ... and for a deflection minus this times the turn between the ball and their goal.
  double deflection_turn_weight = 0.2;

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
// Reads a mapping of tactic families (`common:`, `dribble:`, ... as the folder's file names) over
// `c`, key by key: a configuration's `tactics_overrides` section.
void read_overrides(config::Node& node, TacticsConfig& c);

[[nodiscard]] TacticsConfig load_tactics_config(const std::filesystem::path& folder,
                                                const RobotModel& robot = {});

// tactics/ of the source tree.
[[nodiscard]] std::filesystem::path default_tactics_folder();

}  // namespace playmaker::tactics
