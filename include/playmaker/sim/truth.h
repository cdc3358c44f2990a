#pragma once
// What the simulator knows exactly (the vision frame, metres): the ground truth that
// the camera model observes with noise and that tests and the match runner check against.

#include <vector>

#include "playmaker/core/geometry.h"
#include "playmaker/core/team.h"

namespace playmaker::sim {

struct RobotTruth {
  TeamColor team = TeamColor::kBlue;
  int id = -1;
  Pose2 pose;
  Vec2 vel_mps{0.0, 0.0};  // vision frame
  double angular_radps = 0.0;
  bool has_ball = false;  // the dribbler holds the ball

  bool operator==(const RobotTruth&) const = default;
};

struct BallTruth {
  Vec2 pos_m{0.0, 0.0};
  Vec2 vel_mps{0.0, 0.0};
  // A chipped ball in the air: the gap under it (0 on the floor) and its vertical speed; and
  // whether it crossed a goal line above the goal (out of play, not a goal).
  double height_m = 0.0;
  double vel_z_mps = 0.0;
  bool over_goal = false;

  bool operator==(const BallTruth&) const = default;
};

struct TruthState {
  double t_s = 0.0;
  BallTruth ball;
  std::vector<RobotTruth> robots;  // blue first, then yellow, each by id

  bool operator==(const TruthState&) const = default;
};

// A goal the simulator saw: the ball fully over the goal line inside the goal.
struct GoalEvent {
  TeamColor scored_by = TeamColor::kBlue;
  double t_s = 0.0;
  bool in_positive_x_goal = true;

  bool operator==(const GoalEvent&) const = default;
};

}  // namespace playmaker::sim
