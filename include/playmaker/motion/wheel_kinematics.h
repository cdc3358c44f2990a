#pragma once
// Omni-wheel kinematics of a robot with N >= 3 wheels (RobotModel::wheel_angles_deg,
// wheel_radius_m, wheel_distance_m). Wheel i sits at angle phi_i from the robot's +x at
// wheel_distance_m from the centre and rolls along the tangent (-sin phi_i, cos phi_i): a positive
// wheel speed turns the robot counter-clockwise. Robot frame: +x forward, +y left.

#include <vector>

#include "playmaker/core/geometry.h"
#include "playmaker/core/robot_model.h"

namespace playmaker::motion {

// Wheel speeds (rad/s) for a body velocity in the robot frame, into `out` (resized to the number
// of wheels; no allocation when it already has that size).
void wheel_speeds(const RobotModel& model, const Vec2& vel_robot_mps, double angular_radps,
                  std::vector<double>& out);
[[nodiscard]] std::vector<double> wheel_speeds(const RobotModel& model, const Vec2& vel_robot_mps,
                                               double angular_radps);

struct BodyVelocity {
  Vec2 vel_robot_mps{0.0, 0.0};
  double angular_radps = 0.0;

  bool operator==(const BodyVelocity&) const = default;
};

// The body velocity that best explains the wheel speeds (least squares: with four wheels the
// fourth is redundant, and slip shows as a residual). Empty or mismatched input gives zero.
[[nodiscard]] BodyVelocity body_velocity(const RobotModel& model,
                                         const std::vector<double>& wheel_speeds_radps);

}  // namespace playmaker::motion
