#include "playmaker/motion/motion_controller.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>

#include "playmaker/motion/wheel_kinematics.h"

namespace playmaker::motion {

void read(config::Node& n, MotionConfig& c) {
  n.get("position_tolerance_m", c.position_tolerance_m, 0.0, 1.0);
  n.get("angle_tolerance_rad", c.angle_tolerance_rad, 0.0, 1.0);
  n.get("corner_speed_factor", c.corner_speed_factor, 0.0, 1.0);
  n.get("waypoint_reached_m", c.waypoint_reached_m, 0.0, 1.0);
  n.get("speed_fraction", c.speed_fraction, 0.01, 1.0);
  n.get("accel_fraction", c.accel_fraction, 0.01, 1.0);
  n.get("fill_wheel_speeds", c.fill_wheel_speeds);
  n.get("region_brake_fraction", c.region_brake_fraction, 0.01, 1.0);
  n.get("region_spin_accel_fraction", c.region_spin_accel_fraction, 0.0, 10.0);
  n.get("slow_to_speed_limit", c.slow_to_speed_limit);
  n.finish();
}

namespace {

// A centre on the wrong side of a region's boundary is driven back as if to stop this far beyond.
constexpr double kRegionReturn_m = 0.02;

// `v` with its component along the unit vector `n` raised to at least `lo` (lo may be negative:
// "at most -lo against n").
Vec2 with_at_least(const Vec2& v, const Vec2& n, double lo) {
  const double along = v.dot(n);
  return along < lo ? Vec2(v + (lo - along) * n) : v;
}

// The nearest point of any of `rects` from `pos`: its distance (0 inside one) and the unit
// vector toward it (zero inside); nullopt without rectangles.
struct NearestPoint {
  double distance_m;
  Vec2 toward;
};
std::optional<NearestPoint> nearest_point(const Vec2& pos, std::span<const Rect> rects) {
  std::optional<NearestPoint> best;
  for (const Rect& r : rects) {
    const Vec2 e = r.clamp(pos) - pos;
    const double d = e.norm();
    if (!best || d < best->distance_m)
      best = NearestPoint{d, d > 1e-9 ? Vec2(e / d) : Vec2(0.0, 0.0)};
  }
  return best;
}

// Near our own area (MotionInput::turn_limited_near_attack): within what the robot closes on it
// while its spin stops at `alpha` (and a frame), plus the braking of that closing speed at
// `brake`, plus 2 cm. There the brake toward it comes first (MotionConfig's
// region_spin_accel_fraction and slow_to_speed_limit say why).
bool near_turn_limited_area(const MotionInput& in, double brake, double alpha, double dt) {
  const std::optional<NearestPoint> b =
      nearest_point(in.pose_attack.pos_m, in.turn_limited_near_attack);
  if (!b) return false;
  const double closing = std::max(0.0, in.vel_attack_mps.dot(b->toward));
  return b->distance_m <= closing * (std::abs(in.angular_radps) / alpha + dt) +
                              closing * closing / (2.0 * brake) + kRegionReturn_m;
}

// The velocity the path asks for now: along it toward the first waypoint not yet passed, at
// the speed that still brakes to the end speed over the rest of the path and slows for the turn
// at that waypoint; `at_end` when within the position tolerance of the end.
struct PathVelocity {
  Vec2 v_des{0.0, 0.0};
  bool at_end = false;
};
PathVelocity path_velocity(const MotionInput& in, const MotionConfig& cfg, double vmax, double amax,
                           double dt) {
  const Vec2 pos = in.pose_attack.pos_m;
  const std::span<const Vec2> wps = in.waypoints;
  const bool has_path = wps.size() >= 2;
  const Vec2 end = has_path ? wps.back() : in.target_attack.pos_m;
  std::size_t k = 1;
  if (has_path) {
    // Passed: close to it, or already beyond the line through it across the next segment (a
    // robot that rounded the corner need not go back to it).
    while (k + 1 < wps.size() && ((wps[k] - pos).norm() <= cfg.waypoint_reached_m ||
                                  (pos - wps[k]).dot(wps[k + 1] - wps[k]) >= 0.0))
      ++k;
  }
  const Vec2 aim = has_path ? wps[k] : end;
  double rest_m = (aim - pos).norm();
  if (has_path) {
    for (std::size_t i = k + 1; i < wps.size(); ++i) rest_m += (wps[i] - wps[i - 1]).norm();
  }
  const double end_speed = std::min(vmax, in.target_vel_attack_mps.norm());

  PathVelocity out;
  const double to_aim = (aim - pos).norm();
  out.at_end = rest_m <= cfg.position_tolerance_m;
  if (out.at_end) {
    out.v_des = in.target_vel_attack_mps;
  } else if (to_aim > 1e-9) {
    const Vec2 dir = (aim - pos) / to_aim;
    double speed = discrete_profile_speed(rest_m, end_speed, vmax, amax, dt);
    if (has_path && k + 1 < wps.size()) {
      // Slow for the corner at `aim` by how sharply the path turns there.
      const Vec2 next = wps[k + 1] - aim;
      const double cos_turn = next.norm() > 1e-9 ? dir.dot(next.normalized()) : 1.0;
      const double corner = vmax * std::max(0.0, cos_turn) * cfg.corner_speed_factor;
      speed = std::min(speed, discrete_profile_speed(to_aim, corner, vmax, amax, dt));
    }
    out.v_des = speed * dir;
  }
  return out;
}

}  // namespace

Vec2 limit_to_regions(const Vec2& pos, Vec2 v, const RegionLimits& limits) {
  const double vmax = limits.max_speed_mps;
  const auto brake_speed = [&](double d) {
    return discrete_profile_speed(d, 0.0, vmax, limits.brake_accel_mps2, limits.dt_s);
  };
  for (const Circle& c : limits.keep_off_attack) {
    const Vec2 e = pos - c.center;
    const double d = e.norm();
    if (d < 1e-9) continue;
    v = with_at_least(v, e / d, -brake_speed(std::max(0.0, d - c.radius_m)));
  }
  for (const Rect& r : limits.keep_out_attack) {
    const Vec2 q = r.clamp(pos);
    const Vec2 e = pos - q;
    const double d = e.norm();
    if (d > 1e-9) {
      // Outside: toward the nearest point at most the speed that stops there.
      v = with_at_least(v, e / d, -brake_speed(d));
      continue;
    }
    // Inside: out by the nearest side.
    const double dist[4] = {pos.x() - r.min.x(), r.max.x() - pos.x(), pos.y() - r.min.y(),
                            r.max.y() - pos.y()};
    const Vec2 normal[4] = {{-1.0, 0.0}, {1.0, 0.0}, {0.0, -1.0}, {0.0, 1.0}};
    int k = 0;
    for (int i = 1; i < 4; ++i)
      if (dist[i] < dist[k]) k = i;
    v = with_at_least(v, normal[k], brake_speed(dist[k] + kRegionReturn_m));
  }
  if (limits.keep_in_attack) {
    const Rect& r = *limits.keep_in_attack;
    // Each side on its own: inside, toward it at most what stops there; beyond it, back.
    const double dist[4] = {pos.x() - r.min.x(), r.max.x() - pos.x(), pos.y() - r.min.y(),
                            r.max.y() - pos.y()};
    const Vec2 inward[4] = {{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}};
    for (int i = 0; i < 4; ++i) {
      const double lo =
          dist[i] >= 0.0 ? -brake_speed(dist[i]) : brake_speed(-dist[i] + kRegionReturn_m);
      v = with_at_least(v, inward[i], lo);
    }
  }
  if (v.norm() > vmax) v *= vmax / v.norm();
  return v;
}

double discrete_profile_speed(double d, double end_speed, double vmax, double a, double dt) {
  d = std::max(0.0, d);
  const double v = -a * dt + std::sqrt(a * a * dt * dt + 2.0 * a * d + end_speed * end_speed);
  return std::clamp(v, 0.0, vmax);
}

MotionController::MotionController(const RobotModel& model, const MotionConfig& cfg)
    : model_(model), cfg_(cfg) {}

MotionOutput MotionController::update(const MotionInput& in) const {
  MotionOutput out;
  update(in, out);
  return out;
}

void MotionController::update(const MotionInput& in, MotionOutput& out) const {
  const double dt = in.dt_s > 0.0 ? in.dt_s : 1.0 / 60.0;
  // The input's own limit as the controller's robot model with that top speed would have it.
  const double max_speed = in.max_speed_mps > 0.0 ? std::min(model_.max_speed_mps, in.max_speed_mps)
                                                  : model_.max_speed_mps;
  const double vmax = max_speed * cfg_.speed_fraction;
  const double amax = model_.max_accel_mps2 * cfg_.accel_fraction;
  const double wmax = model_.max_angular_speed_radps * cfg_.speed_fraction;
  const double alpha = model_.max_angular_accel_radps2 * cfg_.accel_fraction;
  const Vec2 pos = in.pose_attack.pos_m;

  // The path ahead: the first waypoint not yet reached, then the rest to the end.
  const auto [v_des, at_end] = path_velocity(in, cfg_, vmax, amax, dt);
  // The change of velocity this frame is at most amax·dt, as a vector.
  Vec2 dv = v_des - in.vel_attack_mps;
  const double dv_max = amax * dt;
  if (dv.norm() > dv_max) dv *= dv_max / dv.norm();
  Vec2 v_cmd = in.vel_attack_mps + dv;
  const bool near_area = (cfg_.region_spin_accel_fraction > 0.0 || cfg_.slow_to_speed_limit) &&
                         near_turn_limited_area(in, amax * cfg_.region_brake_fraction, alpha, dt);
  // Above a top speed just lowered (STOP's 1.5 m/s): down to it at once, or near our area at the
  // acceleration limit (slow_to_speed_limit), so that the brake toward it keeps the wheels' grip.
  const double top = cfg_.slow_to_speed_limit && near_area
                         ? std::max(vmax, in.vel_attack_mps.norm() - dv_max)
                         : vmax;
  if (v_cmd.norm() > top) v_cmd *= top / v_cmd.norm();
  if (!in.keep_out_attack.empty() || in.keep_in_attack || !in.keep_off_attack.empty()) {
    v_cmd = limit_to_regions(pos, v_cmd,
                             {.keep_out_attack = in.keep_out_attack,
                              .keep_in_attack = in.keep_in_attack,
                              .keep_off_attack = in.keep_off_attack,
                              .max_speed_mps = top,
                              .brake_accel_mps2 = amax * cfg_.region_brake_fraction,
                              .dt_s = dt});
  }

  // Rotation: the same profile in one dimension, slower at speed near our own area
  // (region_spin_accel_fraction).
  double w_top = wmax;
  const double speed = v_cmd.norm();
  if (cfg_.region_spin_accel_fraction > 0.0 && near_area && speed > 1e-3)
    w_top = std::min(wmax, cfg_.region_spin_accel_fraction * amax / speed);
  const double err = angle_diff(in.target_attack.theta_rad, in.pose_attack.theta_rad);
  double w_des = 0.0;
  if (std::abs(err) > cfg_.angle_tolerance_rad)
    w_des = std::copysign(discrete_profile_speed(std::abs(err), 0.0, w_top, alpha, dt), err);
  const double w_cmd =
      std::clamp(in.angular_radps + std::clamp(w_des - in.angular_radps, -alpha * dt, alpha * dt),
                 -wmax, wmax);

  // Robot frame at the mid-frame heading; 1/sinc restores the length the turning chord loses.
  const double half_turn = 0.5 * w_cmd * dt;
  const double sinc = std::abs(half_turn) > 1e-9 ? std::sin(half_turn) / half_turn : 1.0;
  out.command.vel_robot_mps = rotate(v_cmd, -(in.pose_attack.theta_rad + half_turn)) / sinc;
  out.command.angular_radps = w_cmd;
  out.vel_attack_mps = v_cmd;
  out.arrived = at_end && in.vel_attack_mps.norm() < 0.05 &&
                std::abs(err) <= std::max(cfg_.angle_tolerance_rad, 0.01);
  if (cfg_.fill_wheel_speeds) {
    wheel_speeds(model_, out.command.vel_robot_mps, w_cmd, out.command.wheel_speeds_radps);
  } else {
    out.command.wheel_speeds_radps.clear();
  }
}

}  // namespace playmaker::motion
