#include "playmaker/exec/shot_watch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "playmaker/tactics/evaluation.h"

namespace playmaker::exec {

bool ball_heading_into_their_goal(const world::World& world, const tactics::TacticsConfig& tactics,
                                  double min_speed_mps, int kicker_id) {
  const world::BallState& ball = world.ball;
  if (!ball.valid) return false;
  const Vec2& p = ball.pos_m;
  const Vec2& v = ball.vel_mps;
  const double speed = v.norm();
  if (!(speed >= min_speed_mps) || !(v.x() > 0.0)) return false;
  const double goal_x = world.field.half_length_m();
  const double dx = goal_x - p.x();
  if (!(dx > 0.0)) return false;
  // It reaches the goal line: the path to it is no longer than its rolling distance v^2 / 2a.
  const double path_m = dx * speed / v.x();
  const double decel = tactics.common.ball_rolling_decel_mps2;
  if (decel > 0.0 && speed * speed < 2.0 * decel * path_m) return false;
  // ... between the posts (narrowed by the ball's radius, as the shoot tactics aim) ...
  const Vec2 crossing{goal_x, p.y() + v.y() * dx / v.x()};
  const Segment goal = tactics::their_goal_target(world.field, tactics.common.ball_radius_m);
  if (crossing.y() < std::min(goal.a.y(), goal.b.y()) ||
      crossing.y() > std::max(goal.a.y(), goal.b.y()))
    return false;
  // ... past every robot but their goalie.
  const tactics::Obstacles obstacles =
      tactics::robot_obstacles(world, tactics.robot.radius_m + tactics.common.ball_radius_m,
                               kicker_id, world.game.their_goalie_id);
  return tactics::pass_lane_clear(p, crossing, obstacles.view());
}

namespace {

// A ball this close to a robot's body touches it: about the tracker's error. (The dribbler holds
// the ball on the flat front, inside the round body's circle.) 3 cm counted a shot that grazed
// past a defender as the defender's.
constexpr double kTouchMarginM = 0.01;

// The robot of `robots` nearest `p`, nullptr when there is none.
[[nodiscard]] const world::RobotState* nearest(const std::vector<world::RobotState>& robots,
                                               const Vec2& p, double* distance_m) {
  const world::RobotState* best = nullptr;
  *distance_m = std::numeric_limits<double>::infinity();
  for (const auto& r : robots) {
    const double d = (r.pose.pos_m - p).norm();
    if (d < *distance_m) {
      *distance_m = d;
      best = &r;
    }
  }
  return best;
}

}  // namespace

bool ShotWatch::update(const world::World& world, const tactics::TacticsConfig& tactics,
                       double min_speed_mps) {
  const world::BallState& ball = world.ball;
  if (!ball.valid) return false;
  // Who touches the ball: the nearer team's robot when within reach of its body. (Not the world
  // model's at-ball flags: their 18 cm radius counts a goalie the shot flies past as a touch.)
  const double reach_m = tactics.robot.radius_m + tactics.common.ball_radius_m + kTouchMarginM;
  double ours_m = 0.0;
  double theirs_m = 0.0;
  const world::RobotState* ours = nearest(world.us, ball.pos_m, &ours_m);
  (void)nearest(world.them, ball.pos_m, &theirs_m);
  if (theirs_m <= reach_m && theirs_m < ours_m) {
    last_touch_ = world::Side::kThem;
    reported_ = false;
    return false;
  }
  int kicker_id = -1;
  if (ours && ours_m <= reach_m) {
    last_touch_ = world::Side::kUs;
    // Held or dribbled: a new touch, a new shot. Leaving the robot fast: a kick, a shot from
    // this frame on (the robot is still within reach for a frame or two).
    const Vec2 away_mps = ball.vel_mps - ours->vel_mps;
    const bool kicked =
        away_mps.norm() >= min_speed_mps && away_mps.dot(ball.pos_m - ours->pose.pos_m) > 0.0;
    if (!kicked) {
      reported_ = false;
      return false;
    }
    kicker_id = ours->id;
  }
  if (reported_ || last_touch_ != world::Side::kUs || !world.game.running()) return false;
  if (!ball_heading_into_their_goal(world, tactics, min_speed_mps, kicker_id)) return false;
  reported_ = true;
  return true;
}

}  // namespace playmaker::exec
