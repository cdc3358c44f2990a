#pragma once
// The Kalman filter of the ball: position and velocity in the vision frame, constant velocity with
// rolling friction. A detection far outside the innovation (a kick, a bounce off a robot or a
// wall) re-initialises the velocity from the last two detections rather than dragging the old
// velocity along, which gives a kicked ball's velocity within two or three frames and no spike
// after a bounce. Copyable value.

#include "playmaker/core/geometry.h"
#include "playmaker/world/kalman_axis.h"
#include "playmaker/world/world_config.h"

namespace playmaker::world {

class BallFilter {
 public:
  BallFilter() = default;
  explicit BallFilter(const BallFilterConfig& config) : config_(config) {}

  // Starts a track at a detection at time t_s, velocity unknown (or `vel_mps` with a small
  // uncertainty, when known: a ball placed at a dribbler moves with the robot).
  void reset(const Vec2& pos_m, double t_s);
  void reset(const Vec2& pos_m, const Vec2& vel_mps, double t_s);

  // Advances by dt_s: constant velocity slowed by rolling friction (never reversed).
  void predict(double dt_s, bool with_covariance = true);

  enum class UpdateResult { kUpdated, kVelocityReset };
  // A detection at time t_s (the filter must have been predicted to t_s).
  UpdateResult update(const Vec2& pos_m, double t_s, double weight = 1.0);

  [[nodiscard]] double mahalanobis2(const Vec2& pos_m) const;
  [[nodiscard]] Vec2 pos_m() const { return {x_.pos(), y_.pos()}; }
  [[nodiscard]] Vec2 vel_mps() const { return {x_.vel(), y_.vel()}; }
  [[nodiscard]] const BallFilterConfig& config() const { return config_; }

 private:
  BallFilterConfig config_;
  KalmanAxis x_, y_;
  Vec2 last_meas_m_{0.0, 0.0};
  double last_meas_t_s_ = -1e9;
};

}  // namespace playmaker::world
