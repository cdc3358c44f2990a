#pragma once
// The Kalman filter of one robot: position, velocity, orientation and turn rate, in the vision
// frame. Our own robots are predicted through the commands we sent them (CMDragons' tracker fed
// with World::go): the robot accelerates toward the commanded velocity at its acceleration limit,
// which is how the world is predicted forward by the system latency. Copyable value.

#include <optional>

#include "playmaker/core/geometry.h"
#include "playmaker/world/kalman_axis.h"
#include "playmaker/world/world_config.h"

namespace playmaker::world {

// What a command asks of a robot: its velocity in the robot frame and its turn rate.
struct MotionTarget {
  Vec2 vel_robot_mps{0.0, 0.0};
  double angular_radps = 0.0;

  bool operator==(const MotionTarget&) const = default;
};

// The limits with which a robot follows a command (RobotModel's).
struct MotionLimits {
  double max_accel_mps2 = 3.0;
  double max_angular_accel_radps2 = 30.0;
};

class RobotFilter {
 public:
  RobotFilter() = default;
  explicit RobotFilter(const RobotFilterConfig& config) : config_(config) {}

  // Starts a track at a detection, at rest with a wide velocity uncertainty.
  void reset(const Vec2& pos_m, double theta_rad);

  // Advances by dt_s. With a target, the velocity approaches it at the limits (mean only; the
  // covariance grows with the commanded process noise); without, constant velocity.
  void predict(double dt_s, const std::optional<MotionTarget>& target, const MotionLimits& limits,
               bool with_covariance = true);

  // Squared Mahalanobis distance of a position measurement from the prediction.
  [[nodiscard]] double mahalanobis2(const Vec2& pos_m) const;
  void update(const Vec2& pos_m, double theta_rad, double weight = 1.0);

  [[nodiscard]] Pose2 pose() const { return {{x_.pos(), y_.pos()}, th_.pos()}; }
  [[nodiscard]] Vec2 vel_mps() const { return {x_.vel(), y_.vel()}; }
  [[nodiscard]] double angular_radps() const { return th_.vel(); }
  [[nodiscard]] const RobotFilterConfig& config() const { return config_; }

 private:
  RobotFilterConfig config_;
  KalmanAxis x_, y_, th_;
};

}  // namespace playmaker::world
