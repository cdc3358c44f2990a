#include "playmaker/world/robot_filter.h"

#include <algorithm>
#include <cmath>

namespace playmaker::world {

namespace {
// Velocity uncertainty of a new track: an SSL robot moves at up to about 3 m/s, 15 rad/s.
constexpr double kInitialVelSigmaMps = 2.0;
constexpr double kInitialAngularSigmaRadps = 10.0;
}  // namespace

void RobotFilter::reset(const Vec2& pos_m, double theta_rad) {
  const double pv = config_.pos_sigma_m * config_.pos_sigma_m;
  const double hv = config_.heading_sigma_rad * config_.heading_sigma_rad;
  x_.reset(pos_m.x(), pv, 0.0, kInitialVelSigmaMps * kInitialVelSigmaMps);
  y_.reset(pos_m.y(), pv, 0.0, kInitialVelSigmaMps * kInitialVelSigmaMps);
  th_.reset(wrap_angle(theta_rad), hv, 0.0, kInitialAngularSigmaRadps * kInitialAngularSigmaRadps);
}

void RobotFilter::predict(double dt_s, const std::optional<MotionTarget>& target,
                          const MotionLimits& limits, bool with_covariance) {
  if (dt_s <= 0.0) return;
  if (!target) {
    if (with_covariance) {
      x_.predict(dt_s, config_.accel_sigma_mps2);
      y_.predict(dt_s, config_.accel_sigma_mps2);
      th_.predict(dt_s, config_.angular_accel_sigma_radps2);
    } else {
      x_.set_mean(x_.pos() + x_.vel() * dt_s, x_.vel());
      y_.set_mean(y_.pos() + y_.vel() * dt_s, y_.vel());
      th_.set_mean(th_.pos() + th_.vel() * dt_s, th_.vel());
    }
    th_.set_mean(wrap_angle(th_.pos()), th_.vel());
    return;
  }
  // The mean through the command, in substeps: the commanded velocity is in the robot frame, so
  // its field direction turns with the robot. The heading's cosine and sine are turned step by
  // step with a short series (exact to 1e-9 for the turns of one substep) instead of calling
  // sincos each step: this loop is most of the world model's time (BM_WorldUpdate).
  Vec2 p{x_.pos(), y_.pos()};
  Vec2 v{x_.vel(), y_.vel()};
  double th = th_.pos();
  double w = th_.vel();
  double c = std::cos(th), s = std::sin(th);
  const int steps = std::max(1, static_cast<int>(std::ceil(dt_s / config_.max_substep_s)));
  const double h = dt_s / steps;
  const double dv_max = limits.max_accel_mps2 * h;
  const double dw_max = limits.max_angular_accel_radps2 * h;
  const double vx_r = target->vel_robot_mps.x(), vy_r = target->vel_robot_mps.y();
  for (int i = 0; i < steps; ++i) {
    Vec2 dv{c * vx_r - s * vy_r - v.x(), s * vx_r + c * vy_r - v.y()};
    const double n2 = dv.squaredNorm();
    if (n2 > dv_max * dv_max) dv *= dv_max / std::sqrt(n2);
    const Vec2 v_next = v + dv;
    const double w_next = w + std::clamp(target->angular_radps - w, -dw_max, dw_max);
    p += 0.5 * (v + v_next) * h;
    const double d = 0.5 * (w + w_next) * h;
    th += d;
    double cd, sd;
    if (std::abs(d) < 0.1) {
      const double d2 = d * d;
      cd = 1.0 - d2 * (0.5 - d2 / 24.0);
      sd = d * (1.0 - d2 * (1.0 / 6.0 - d2 / 120.0));
    } else {
      cd = std::cos(d);
      sd = std::sin(d);
    }
    const double c_next = c * cd - s * sd;
    s = s * cd + c * sd;
    c = c_next;
    v = v_next;
    w = w_next;
  }
  if (with_covariance) {
    x_.predict(dt_s, config_.commanded_accel_sigma_mps2);
    y_.predict(dt_s, config_.commanded_accel_sigma_mps2);
    th_.predict(dt_s, config_.commanded_angular_accel_sigma_radps2);
  }
  x_.set_mean(p.x(), v.x());
  y_.set_mean(p.y(), v.y());
  th_.set_mean(wrap_angle(th), w);
}

double RobotFilter::mahalanobis2(const Vec2& pos_m) const {
  const double r = config_.pos_sigma_m * config_.pos_sigma_m;
  const double ex = pos_m.x() - x_.pos();
  const double ey = pos_m.y() - y_.pos();
  return ex * ex / x_.innovation_var(r) + ey * ey / y_.innovation_var(r);
}

void RobotFilter::update(const Vec2& pos_m, double theta_rad, double weight) {
  // `weight` detections averaged into one (cameras' overlap) have 1/weight of the variance.
  const double r = config_.pos_sigma_m * config_.pos_sigma_m / weight;
  const double hr = config_.heading_sigma_rad * config_.heading_sigma_rad / weight;
  x_.update(pos_m.x() - x_.pos(), r);
  y_.update(pos_m.y() - y_.pos(), r);
  th_.update(angle_diff(theta_rad, th_.pos()), hr);
  th_.set_mean(wrap_angle(th_.pos()), th_.vel());
}

}  // namespace playmaker::world
