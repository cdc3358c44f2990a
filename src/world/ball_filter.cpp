#include "playmaker/world/ball_filter.h"

#include <cmath>

namespace playmaker::world {

namespace {
// Velocity uncertainty of a new ball track: a kick is up to 6.5 m/s.
constexpr double kInitialVelSigmaMps = 3.0;
// Two detections farther apart in time than this do not give a useful velocity.
constexpr double kMaxVelocityBaseS = 0.1;
}  // namespace

void BallFilter::reset(const Vec2& pos_m, double t_s) {
  const double pv = config_.pos_sigma_m * config_.pos_sigma_m;
  const double vv = kInitialVelSigmaMps * kInitialVelSigmaMps;
  x_.reset(pos_m.x(), pv, 0.0, vv);
  y_.reset(pos_m.y(), pv, 0.0, vv);
  last_meas_m_ = pos_m;
  last_meas_t_s_ = t_s;
}

void BallFilter::reset(const Vec2& pos_m, const Vec2& vel_mps, double t_s) {
  const double pv = config_.pos_sigma_m * config_.pos_sigma_m;
  const double vv = 0.1 * 0.1;
  x_.reset(pos_m.x(), pv, vel_mps.x(), vv);
  y_.reset(pos_m.y(), pv, vel_mps.y(), vv);
  last_meas_m_ = pos_m;
  last_meas_t_s_ = t_s;
}

void BallFilter::predict(double dt_s, bool with_covariance) {
  if (dt_s <= 0.0) return;
  const Vec2 p = pos_m();
  const Vec2 v = vel_mps();
  if (with_covariance) {
    x_.predict(dt_s, config_.accel_sigma_mps2);
    y_.predict(dt_s, config_.accel_sigma_mps2);
  }
  // Rolling friction: the speed falls linearly until the ball stops.
  const double speed = v.norm();
  const double decel = config_.rolling_decel_mps2;
  Vec2 p_next, v_next;
  if (speed <= 1e-9 || decel <= 0.0) {
    p_next = p + v * dt_s;
    v_next = v;
  } else {
    const Vec2 dir = v / speed;
    const double t_stop = speed / decel;
    const double t = std::min(dt_s, t_stop);
    const double s = speed * t - 0.5 * decel * t * t;
    p_next = p + dir * s;
    v_next = dir * (speed - decel * t);
  }
  x_.set_mean(p_next.x(), v_next.x());
  y_.set_mean(p_next.y(), v_next.y());
}

double BallFilter::mahalanobis2(const Vec2& z) const {
  const double r = config_.pos_sigma_m * config_.pos_sigma_m;
  const double ex = z.x() - x_.pos();
  const double ey = z.y() - y_.pos();
  return ex * ex / x_.innovation_var(r) + ey * ey / y_.innovation_var(r);
}

BallFilter::UpdateResult BallFilter::update(const Vec2& z, double t_s, double weight) {
  const double r = config_.pos_sigma_m * config_.pos_sigma_m / weight;
  const double jump = (z - pos_m()).norm();
  const double gate2 = config_.reset_sigmas * config_.reset_sigmas;
  UpdateResult result = UpdateResult::kUpdated;
  if (jump > config_.reset_min_jump_m && mahalanobis2(z) > gate2) {
    // A kick or a bounce: the old velocity is wrong. The velocity between the last detection and
    // this one is the best guess (it underestimates a kick that happened between them, never
    // overshoots), with a wide uncertainty so that the next detections settle it.
    const double base = t_s - last_meas_t_s_;
    Vec2 v{0.0, 0.0};
    if (base > 1e-4 && base < kMaxVelocityBaseS) v = (z - last_meas_m_) / base;
    const double vv = config_.reset_vel_sigma_mps * config_.reset_vel_sigma_mps;
    x_.reset(z.x(), r, v.x(), vv);
    y_.reset(z.y(), r, v.y(), vv);
    result = UpdateResult::kVelocityReset;
  } else {
    x_.update(z.x() - x_.pos(), r);
    y_.update(z.y() - y_.pos(), r);
  }
  last_meas_m_ = z;
  last_meas_t_s_ = t_s;
  return result;
}

}  // namespace playmaker::world
