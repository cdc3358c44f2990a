#pragma once
// The world model's settings (config/world.yaml), with documented defaults and units. Defaults are
// for the SSL camera systems of our tests: about 2 mm position noise, 0.01 rad heading noise,
// 60 Hz, 35-100 ms latency.

#include "playmaker/core/config.h"
#include "playmaker/world/predicate_config.h"

namespace playmaker::world {

struct RobotFilterConfig {
  double pos_sigma_m = 0.002;       // measurement noise of a detected robot's centre
  double heading_sigma_rad = 0.01;  // measurement noise of its orientation
  // White-noise acceleration driving an uncommanded robot (an opponent, or ours before a command
  // arrives): a hard manoeuvre of an SSL robot is 3-4 m/s².
  double accel_sigma_mps2 = 4.0;
  double angular_accel_sigma_radps2 = 30.0;
  // The same for one of ours whose command we know: only how far it deviates from the command.
  double commanded_accel_sigma_mps2 = 1.5;
  double commanded_angular_accel_sigma_radps2 = 10.0;
  // Step of the prediction through commands (the velocity turns with the robot's heading). 10 ms
  // gives the same tracking figures as 5 ms (prediction at 100 ms latency: 1.91 vs 1.83 mm RMS)
  // at half the cost; the loop is most of BM_WorldUpdate.
  double max_substep_s = 0.01;
  // A command is followed for this long after it took effect; after that the robot's own radio
  // watchdog has stopped it and we predict with constant velocity.
  double command_hold_s = 0.25;

  bool operator==(const RobotFilterConfig&) const = default;
};

struct BallFilterConfig {
  double pos_sigma_m = 0.002;       // measurement noise of the ball's centre
  double accel_sigma_mps2 = 2.0;    // unmodelled acceleration (spin, bumps in the carpet)
  double rolling_decel_mps2 = 0.4;  // rolling friction of the ball on carpet, about 0.4 m/s²
  // A detection this many innovation standard deviations from the prediction (and farther than
  // reset_min_jump_m) is a kick or a bounce: the velocity is re-initialised from the last two
  // detections instead of being dragged over many frames (which would give a spike or a lag).
  double reset_sigmas = 6.0;
  double reset_min_jump_m = 0.01;
  double reset_vel_sigma_mps = 3.0;  // velocity uncertainty after such a reset
  double radius_m = 0.0215;          // an SSL golf ball

  bool operator==(const BallFilterConfig&) const = default;
};

struct TrackingConfig {
  double robot_expiry_s = 1.0;  // a robot not seen for longer is dropped
  double ball_expiry_s = 1.0;   // the same for the ball (unless it is held on a dribbler)
  // A detection farther than this (plus max speed × time since the last one) from its track is an
  // outlier, rejected unless it persists for outlier_persist_frames frames in the same place.
  double robot_gate_m = 0.3;
  double ball_gate_m = 0.3;
  double max_ball_speed_mps = 8.0;
  int outlier_persist_frames = 3;
  double outlier_cluster_m = 0.15;  // how close successive outliers must be to count as one
  // Frames from several cameras captured within this of each other are one observation; their
  // detections of the same object within merge_radius_m are averaged.
  double merge_window_s = 0.008;
  double merge_radius_m = 0.1;
  // A frame captured this much before the latest one already processed is too late to use.
  double max_out_of_order_s = 0.05;
  // The dribbler zone: the ball is at a robot's front when its centre is within this of the
  // point front_distance + ball radius ahead of the robot's centre.
  double dribbler_zone_m = 0.03;

  bool operator==(const TrackingConfig&) const = default;
};

struct RefereeConfig {
  // A prepared kickoff or penalty (after NORMAL_START) or a free kick is in play once the ball
  // has moved this far (SSL rules: 0.05 m), or after the timeout (rules: 10 s).
  double ball_moved_m = 0.05;
  double ready_timeout_s = 10.0;
  double free_kick_timeout_s = 10.0;

  bool operator==(const RefereeConfig&) const = default;
};

struct WorldConfig {
  // Capture to the moment a command sent now takes effect on the field: camera, vision,
  // processing, radio, and the robot's response. World::t_s is the latest capture plus this.
  // CMDragons 2002: LATENCY_DELAY 0.100 s.
  double latency_s = 0.1;
  RobotFilterConfig robot;
  BallFilterConfig ball;
  TrackingConfig tracking;
  RefereeConfig referee;
  PredicateConfig predicates;

  bool operator==(const WorldConfig&) const = default;
};

void read(config::Node& node, RobotFilterConfig& c);
void read(config::Node& node, BallFilterConfig& c);
void read(config::Node& node, TrackingConfig& c);
void read(config::Node& node, RefereeConfig& c);
void read(config::Node& node, PredicateConfig& c);
void read(config::Node& node, WorldConfig& c);

}  // namespace playmaker::world
