#include "playmaker/motion/motion_controller.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace playmaker::motion {

void read(config::Node& n, MotionConfig& c) {
  n.get("frame_dt_s", c.frame_dt_s, 0.001, 0.1);
  n.get("speed_fraction", c.speed_fraction, 0.05, 1.0);
  n.get("accel_fraction", c.accel_fraction, 0.05, 1.0);
  n.get("angular_speed_fraction", c.angular_speed_fraction, 0.05, 1.0);
  n.get("angular_accel_fraction", c.angular_accel_fraction, 0.05, 1.0);
  n.get("min_corner_speed_fraction", c.min_corner_speed_fraction, 0.0, 1.0);
  n.get("position_tolerance_m", c.position_tolerance_m, 0.0, 0.1);
  n.get("heading_tolerance_rad", c.heading_tolerance_rad, 0.0, 0.2);
  n.finish();
}

double braking_speed(double distance_m, double arrival_speed_mps, double amax_mps2, double dt_s) {
  // Speeds v_k held for one frame each, falling by a·dt per frame, cover d = Σ v_k·dt. Solving
  // for the speed now that ends at the arrival speed gives the continuous curve
  // sqrt(v_f² + 2·a·d) shifted by half a frame's speed change.
  const double half = 0.5 * amax_mps2 * dt_s;
  const double d = std::max(0.0, distance_m);
  return std::max(0.0, -half + std::sqrt(half * half + arrival_speed_mps * arrival_speed_mps +
                                         2.0 * amax_mps2 * d));
}

MotionController::MotionController(const MotionConfig& config, const RobotModel& robot)
    : config_(config),
      robot_(robot),
      vmax_mps_(robot.max_speed_mps * config.speed_fraction),
      amax_mps2_(robot.max_accel_mps2 * config.accel_fraction),
      wmax_radps_(robot.max_angular_speed_radps * config.angular_speed_fraction),
      alpha_max_radps2_(robot.max_angular_accel_radps2 * config.angular_accel_fraction) {}

double MotionController::angular_command(double error_rad, double angular_radps) const {
  const double dt = config_.frame_dt_s;
  double desired = 0.0;
  if (std::abs(error_rad) > config_.heading_tolerance_rad || std::abs(angular_radps) > 0.05) {
    // The same discrete braking curve as the translation, on the heading error.
    desired = std::copysign(
        std::min(wmax_radps_, braking_speed(std::abs(error_rad), 0.0, alpha_max_radps2_, dt)),
        error_rad);
  }
  const double max_change = alpha_max_radps2_ * dt;
  return angular_radps + std::clamp(desired - angular_radps, -max_change, max_change);
}

Command MotionController::finish(const Pose2& pose, const Vec2& vel_field_mps,
                                 double angular_radps) const {
  Command c;
  c.vel_field_mps = vel_field_mps;
  c.angular_radps = angular_radps;
  // Into the robot frame at the heading the robot has halfway through the frame.
  const double mid_heading = pose.theta_rad + 0.5 * angular_radps * config_.frame_dt_s;
  c.vel_robot_mps = rotate(vel_field_mps, -mid_heading);
  return c;
}

Command MotionController::drive(const Pose2& pose, const Vec2& vel_mps, double angular_radps,
                                const Goal& goal) const {
  const double dt = config_.frame_dt_s;
  const double vmax =
      goal.max_speed_mps > 0.0 ? std::min(goal.max_speed_mps, vmax_mps_) : vmax_mps_;
  const Vec2 to_goal = goal.pos_m - pose.pos_m;
  const double dist = to_goal.norm();

  // The speed allowed on arrival at this waypoint.
  double arrival_speed = 0.0;
  Vec2 arrival_vel{0.0, 0.0};
  if (goal.final) {
    arrival_vel = goal.vel_mps;
    if (arrival_vel.norm() > vmax) arrival_vel *= vmax / arrival_vel.norm();
    arrival_speed = arrival_vel.norm();
  } else {
    const Vec2 next = goal.next_pos_m - goal.pos_m;
    double cos_turn = 1.0;
    if (dist > 1e-9 && next.norm() > 1e-9) cos_turn = to_goal.dot(next) / (dist * next.norm());
    arrival_speed = vmax * std::max(config_.min_corner_speed_fraction, cos_turn);
  }

  Vec2 desired{0.0, 0.0};
  if (goal.final && dist <= config_.position_tolerance_m && arrival_speed < 1e-3) {
    desired = Vec2(0.0, 0.0);
  } else if (dist > 1e-9) {
    const double speed = std::min(vmax, braking_speed(dist, arrival_speed, amax_mps2_, dt));
    desired = to_goal * (speed / dist);
    // Close to a goal with an arrival velocity (an intercept), blend toward that velocity.
    if (goal.final && arrival_speed > 0.0 && speed <= arrival_speed + 1e-9) desired = arrival_vel;
  } else {
    desired = arrival_vel;
  }

  // Limit the change of velocity to what the acceleration allows in one frame.
  Vec2 change = desired - vel_mps;
  const double max_change = amax_mps2_ * dt;
  if (change.norm() > max_change) change *= max_change / change.norm();
  Vec2 vel = vel_mps + change;
  if (vel.norm() > vmax_mps_) vel *= vmax_mps_ / vel.norm();

  const double w = angular_command(angle_diff(goal.heading_rad, pose.theta_rad), angular_radps);
  return finish(pose, vel, w);
}

Command MotionController::stop(const Pose2& pose, const Vec2& vel_mps, double angular_radps) const {
  const double dt = config_.frame_dt_s;
  Vec2 vel = vel_mps;
  const double speed = vel.norm();
  const double max_change = amax_mps2_ * dt;
  vel = speed <= max_change ? Vec2(0.0, 0.0) : Vec2(vel * ((speed - max_change) / speed));
  const double w_change = alpha_max_radps2_ * dt;
  const double w = std::abs(angular_radps) <= w_change
                       ? 0.0
                       : angular_radps - std::copysign(w_change, angular_radps);
  return finish(pose, vel, w);
}

std::vector<double> MotionController::wheel_speeds(const Vec2& v, double w) const {
  std::vector<double> out;
  out.reserve(robot_.wheel_angles_deg.size());
  for (const double deg : robot_.wheel_angles_deg) {
    const double phi = deg * kPi / 180.0;
    // Each wheel rolls along the tangent of the circle through it: (-sin φ, cos φ).
    const double surface_mps =
        -std::sin(phi) * v.x() + std::cos(phi) * v.y() + robot_.wheel_distance_m * w;
    out.push_back(surface_mps / robot_.wheel_radius_m);
  }
  return out;
}

Command MotionController::body_velocity(const std::vector<double>& wheel_speeds_radps) const {
  const auto n = static_cast<Eigen::Index>(robot_.wheel_angles_deg.size());
  Eigen::MatrixXd m(n, 3);
  Eigen::VectorXd s(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double phi = robot_.wheel_angles_deg[static_cast<std::size_t>(i)] * kPi / 180.0;
    m.row(i) << -std::sin(phi), std::cos(phi), robot_.wheel_distance_m;
    s(i) = i < static_cast<Eigen::Index>(wheel_speeds_radps.size())
               ? wheel_speeds_radps[static_cast<std::size_t>(i)] * robot_.wheel_radius_m
               : 0.0;
  }
  const Eigen::Vector3d body = m.colPivHouseholderQr().solve(s);
  Command c;
  c.vel_robot_mps = {body(0), body(1)};
  c.angular_radps = body(2);
  return c;
}

}  // namespace playmaker::motion
