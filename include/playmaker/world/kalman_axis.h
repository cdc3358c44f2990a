#pragma once
// One axis of a constant-velocity Kalman filter on Eigen: state (position, velocity), driven by
// white-noise acceleration, measured in position. The ball and robot filters run one per axis
// (x, y, and the robot's heading): with isotropic, axis-independent noise the covariance of the
// full filter is block diagonal, so three 2-state filters are that filter exactly, at a fraction
// of the cost. Copyable value.

#include <Eigen/Core>

namespace playmaker::world {

class KalmanAxis {
 public:
  void reset(double pos, double pos_var, double vel, double vel_var) {
    x_ << pos, vel;
    p_ << pos_var, 0.0, 0.0, vel_var;
  }

  // Advances the covariance by dt_s under continuous white-noise acceleration, and the mean with
  // constant velocity. Callers that model a known acceleration (a command, rolling friction) then
  // set the mean with set_mean. `accel_sigma` is the deviation of the acceleration averaged over
  // one kNominalStepS (a 60 Hz camera frame): the spectral density is accel_sigma² ·
  // kNominalStepS, so the filter behaves the same whether frames come at 60 Hz or, from two
  // unsynchronised cameras, at 120 Hz.
  static constexpr double kNominalStepS = 1.0 / 60.0;
  void predict(double dt_s, double accel_sigma) {
    if (dt_s <= 0.0) return;
    x_(0) += x_(1) * dt_s;
    Eigen::Matrix2d f;
    f << 1.0, dt_s, 0.0, 1.0;
    const double q = accel_sigma * accel_sigma * kNominalStepS;
    const double dt2 = dt_s * dt_s;
    Eigen::Matrix2d qm;
    qm << dt2 * dt_s * q / 3.0, 0.5 * dt2 * q, 0.5 * dt2 * q, dt_s * q;
    p_ = f * p_ * f.transpose() + qm;
  }

  // The variance of the innovation of a position measurement with variance meas_var.
  [[nodiscard]] double innovation_var(double meas_var) const { return p_(0, 0) + meas_var; }

  // Updates with a position measurement given as its innovation (measurement - pos()), so that
  // a wrapped angle's innovation can be passed in.
  void update(double innovation, double meas_var) {
    const double s = p_(0, 0) + meas_var;
    const Eigen::Vector2d k = p_.col(0) / s;
    x_ += k * innovation;
    // Joseph-free form is fine here: s is never small next to p_(0, 0) (meas_var > 0).
    p_ -= k * p_.row(0);
  }

  void set_mean(double pos, double vel) { x_ << pos, vel; }
  [[nodiscard]] double pos() const { return x_(0); }
  [[nodiscard]] double vel() const { return x_(1); }
  [[nodiscard]] const Eigen::Matrix2d& covariance() const { return p_; }

 private:
  Eigen::Vector2d x_{0.0, 0.0};
  Eigen::Matrix2d p_ = Eigen::Matrix2d::Identity();
};

}  // namespace playmaker::world
