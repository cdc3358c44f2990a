#include "playmaker/tactics/evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "playmaker/core/motion_profile.h"
#include "playmaker/tactics/tactics_config.h"

namespace playmaker::tactics {

Obstacles robot_obstacles(const world::World& world, double radius_m, int exclude_our_id,
                          int exclude_their_id) {
  Obstacles out;
  for (const auto& r : world.us)
    if (r.id != exclude_our_id) out.add({r.pose.pos_m, radius_m});
  for (const auto& r : world.them)
    if (r.id != exclude_their_id) out.add({r.pose.pos_m, radius_m});
  return out;
}

Segment their_goal_target(const FieldGeometry& field, double ball_radius_m) {
  Segment s = field.their_goal_line();
  const double inset = ball_radius_m + 0.01;
  s.a.y() += inset;
  s.b.y() -= inset;
  return s;
}

namespace {

// The open angular intervals of `target` seen from `from_m`, as angles relative to the direction
// of the segment's midpoint (`ref_rad`), so that the segment's interval never wraps around +-pi.
struct OpenIntervals {
  double ref_rad = 0.0;
  double lo = 0.0, hi = 0.0;  // what the segment subtends
  std::array<std::pair<double, double>, Obstacles::kMax + 1> open{};
  int count = 0;
  bool valid = false;  // false: degenerate (from on the segment, or a zero segment)
};

OpenIntervals open_intervals(const Vec2& from_m, const Segment& target,
                             std::span<const Circle> obstacles) {
  OpenIntervals out;
  const Vec2 mid = 0.5 * (target.a + target.b);
  const Vec2 line = target.b - target.a;
  if ((mid - from_m).norm() < 1e-9 || line.norm() < 1e-9) return out;
  out.valid = true;
  const double ref = angle_of(mid - from_m);
  out.ref_rad = ref;
  const double ta = angle_diff(angle_of(target.a - from_m), ref);
  const double tb = angle_diff(angle_of(target.b - from_m), ref);
  const double lo = std::min(ta, tb), hi = std::max(ta, tb);
  out.lo = lo;
  out.hi = hi;

  std::array<std::pair<double, double>, Obstacles::kMax> blocked{};
  int n = 0;
  const double side_from = cross(line, from_m - target.a);
  const double line_len = line.norm();
  for (const Circle& c : obstacles) {
    if (n >= Obstacles::kMax) break;
    const Vec2 rel = c.center - from_m;
    const double d = rel.norm();
    if (d <= c.radius_m) return out;  // we stand inside it: nothing is open
    // A disc entirely beyond the target line cannot be in the way.
    const double side_c = cross(line, c.center - target.a);
    if (side_c * side_from < 0.0 && std::abs(side_c) / line_len > c.radius_m) continue;
    const double phi = angle_diff(angle_of(rel), ref);
    const double half = std::asin(std::min(1.0, c.radius_m / d));
    const double b0 = std::max(lo, phi - half), b1 = std::min(hi, phi + half);
    if (b0 >= b1) continue;
    // Insertion keeps the intervals sorted by their start (a handful of robots).
    int k = n++;
    while (k > 0 && blocked[static_cast<std::size_t>(k - 1)].first > b0) {
      blocked[static_cast<std::size_t>(k)] = blocked[static_cast<std::size_t>(k - 1)];
      --k;
    }
    blocked[static_cast<std::size_t>(k)] = {b0, b1};
  }
  double cur = lo;
  auto add = [&](double a, double b) { out.open[static_cast<std::size_t>(out.count++)] = {a, b}; };
  for (int i = 0; i < n; ++i) {
    const auto& [b0, b1] = blocked[static_cast<std::size_t>(i)];
    if (b0 > cur) add(cur, b0);
    cur = std::max(cur, b1);
  }
  if (hi > cur) add(cur, hi);
  return out;
}

// The widest open interval: its width and its centre (0, 0 when nothing is open).
std::pair<double, double> widest_interval(const OpenIntervals& iv) {
  double best_w = 0.0, best_c = 0.0;
  for (int i = 0; i < iv.count; ++i) {
    const auto& [a, b] = iv.open[static_cast<std::size_t>(i)];
    if (b - a > best_w) {
      best_w = b - a;
      best_c = 0.5 * (a + b);
    }
  }
  return {best_w, best_c};
}

// Where the ray from `from_m` at `ref_rad + angle_rad` meets the target line.
std::optional<Vec2> on_target(const Vec2& from_m, const Segment& target, double ref_rad,
                              double angle_rad) {
  return intersect_lines(from_m, unit_vector(ref_rad + angle_rad), target.a, target.b - target.a);
}

// best_aim from the open intervals.
Aim widest_aim(const Vec2& from_m, const Segment& target, const OpenIntervals& iv) {
  Aim out;
  out.point_m = 0.5 * (target.a + target.b);
  if (!iv.valid) return out;
  out.total_angle_rad = iv.hi - iv.lo;
  const auto [best_w, best_c] = widest_interval(iv);
  out.open_angle_rad = best_w;
  if (best_w <= 0.0) return out;
  if (const auto p = on_target(from_m, target, iv.ref_rad, best_c)) out.point_m = *p;
  return out;
}

}  // namespace

Aim best_aim(const Vec2& from_m, const Segment& target, std::span<const Circle> obstacles) {
  return widest_aim(from_m, target, open_intervals(from_m, target, obstacles));
}

ShotOptions shot_options(const TacticsConfig& config, double speed_mps) {
  return {.speed_mps = speed_mps,
          .decel_mps2 = config.common.ball_rolling_decel_mps2,
          .touch_radius_m = config.robot.radius_m + config.common.ball_radius_m,
          .reaction_s = config.shoot.lead_reaction_s,
          .edge_margin_rad = config.shoot.lead_edge_margin_rad,
          .samples = config.shoot.lead_samples};
}

ShotAim best_shot(const Vec2& from_m, const Segment& target, std::span<const Circle> obstacles,
                  const ShotOptions& shot, std::span<const world::RobotState> opponents,
                  const RobotModel& model) {
  ShotAim out;
  const OpenIntervals iv = open_intervals(from_m, target, obstacles);
  out.aim = widest_aim(from_m, target, iv);
  if (!iv.valid || out.aim.open_angle_rad <= 0.0) return out;
  const double spacing = (iv.hi - iv.lo) / std::max(1, shot.samples);
  const double widest_c = widest_interval(iv).second;
  bool found = false;
  double best_lead = 0.0, best_off = 0.0;
  for (int i = 0; i < iv.count; ++i) {
    const auto& [a0, b0] = iv.open[static_cast<std::size_t>(i)];
    // The kicker's spread either side: an aim nearer an edge than that may hit the post or the
    // robot beside the gap.
    const double a = a0 + shot.edge_margin_rad, b = b0 - shot.edge_margin_rad;
    if (a > b) continue;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / std::max(1e-6, spacing))));
    for (int k = 0; k <= n; ++k) {
      const double ang = a + (b - a) * k / n;
      const auto p = on_target(from_m, target, iv.ref_rad, ang);
      if (!p) continue;
      // A point that falls below the best lead so far is not taken: its sampling stops there.
      // Leads beyond the cap are all safe: among them the point nearest the widest gap's
      // centre (with no keeper, the middle of the goal).
      const double lead =
          pass_lead_s(from_m, *p, shot.speed_mps, shot.decel_mps2, opponents, model,
                      shot.touch_radius_m, shot.reaction_s, shot.step_m, shot.lead_cap_s,
                      found ? best_lead - 1e-9 : -std::numeric_limits<double>::infinity());
      const double off = std::abs(ang - widest_c);
      if (!found || lead > best_lead + 1e-9 || (lead > best_lead - 1e-9 && off < best_off)) {
        found = true;
        best_lead = lead;
        best_off = off;
        out.aim.point_m = *p;
        out.aim.open_angle_rad = b0 - a0;
      }
    }
  }
  out.led = found;
  out.lead_s = best_lead;
  return out;
}

double pass_lane_clearance_m(const Vec2& from_m, const Vec2& to_m,
                             std::span<const Circle> obstacles) {
  double best = std::numeric_limits<double>::infinity();
  const Segment lane{from_m, to_m};
  for (const Circle& c : obstacles) best = std::min(best, distance(lane, c.center) - c.radius_m);
  return best;
}

double ball_stop_time_s(const Vec2& vel_mps, double decel_mps2) {
  return vel_mps.norm() / std::max(1e-6, decel_mps2);
}

Vec2 ball_position_at(const Vec2& pos_m, const Vec2& vel_mps, double decel_mps2, double t_s) {
  const double speed = vel_mps.norm();
  if (speed < 1e-9 || t_s <= 0.0) return pos_m;
  const double a = std::max(1e-6, decel_mps2);
  const double t = std::min(t_s, speed / a);
  return pos_m + vel_mps / speed * (speed * t - 0.5 * a * t * t);
}

double ball_travel_time_s(double distance_m, double speed_mps, double decel_mps2) {
  if (distance_m <= 0.0) return 0.0;
  const double a = std::max(1e-6, decel_mps2);
  const double disc = speed_mps * speed_mps - 2.0 * a * distance_m;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  return (speed_mps - std::sqrt(disc)) / a;
}

double pass_lead_s(const Vec2& from_m, const Vec2& to_m, double speed_mps, double decel_mps2,
                   std::span<const world::RobotState> opponents, const RobotModel& model,
                   double touch_radius_m, double reaction_s, double step_m, double ceiling_s,
                   double floor_s) {
  const Vec2 way = to_m - from_m;
  const double length = way.norm();
  const double arrive_s = ball_travel_time_s(length, speed_mps, decel_mps2);
  if (!std::isfinite(arrive_s)) return -std::numeric_limits<double>::infinity();
  const Vec2 dir = length > 1e-9 ? Vec2(way / length) : Vec2(1.0, 0.0);
  const Segment lane{from_m, to_m};
  const int steps = std::max(1, static_cast<int>(std::ceil(length / std::max(1e-3, step_m))));
  double lead = ceiling_s;
  // One opponent's least lead along the lane into `lead`; true once it is below the floor.
  const auto below_floor = [&](const world::RobotState& opp, double gap) {
    // Even at its top speed all the way it could not beat the lead found so far: skip it.
    const double fastest = std::max(model.max_speed_mps, opp.vel_mps.norm());
    if (gap >= (lead + arrive_s - reaction_s) * fastest) return false;
    // One standing on the lane does not have to react: the ball runs into it.
    const double react = gap <= 0.0 ? 0.0 : reaction_s;
    const auto lead_at = [&](int i) {
      const double s = length * i / steps;
      const Vec2 ball = from_m + dir * s;
      const Vec2 away = opp.pose.pos_m - ball;
      const double n = away.norm();
      const double opp_s =
          n <= touch_radius_m
              ? 0.0
              : react + time_to_reach_s(opp, Vec2(ball + away / n * touch_radius_m), model);
      return opp_s - ball_travel_time_s(s, speed_mps, decel_mps2);
    };
    // Where the lane passes nearest it first: usually the least lead there or near it, and so
    // the soonest below a floor.
    const double along = std::clamp((opp.pose.pos_m - from_m).dot(dir), 0.0, length);
    const int nearest = length > 1e-9 ? static_cast<int>(std::lround(along / length * steps)) : 0;
    lead = std::min(lead, lead_at(nearest));
    if (lead < floor_s) return true;
    for (int i = 0; i <= steps; ++i) {
      if (i == nearest) continue;
      lead = std::min(lead, lead_at(i));
      if (lead < floor_s) return true;
    }
    return false;
  };
  const auto gap_of = [&](const world::RobotState& opp) {
    return distance(lane, opp.pose.pos_m) - touch_radius_m;
  };
  // Nearest the lane first, so that the lead found early lets the far ones be skipped (the first
  // kMaxSorted; any beyond them, more than two teams' robots, after them as they come).
  constexpr std::size_t kMaxSorted = Obstacles::kMax;
  std::array<std::pair<double, std::size_t>, kMaxSorted> order{};
  const std::size_t sorted = std::min(opponents.size(), kMaxSorted);
  for (std::size_t i = 0; i < sorted; ++i) order[i] = {gap_of(opponents[i]), i};
  std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(sorted));
  for (std::size_t k = 0; k < sorted; ++k)
    if (below_floor(opponents[order[k].second], order[k].first)) return lead;
  for (std::size_t i = sorted; i < opponents.size(); ++i)
    if (below_floor(opponents[i], gap_of(opponents[i]))) return lead;
  return lead;
}

std::optional<ChipPlan> chip_over(const Vec2& from_m, const Vec2& to_m,
                                  std::span<const world::RobotState> opponents,
                                  const RobotModel& model, double touch_radius_m,
                                  double clearance_m, double max_landing_m) {
  if (model.max_chip_speed_mps <= 0.0) return std::nullopt;
  const Vec2 delta = to_m - from_m;
  const double d = delta.norm();
  if (d < 1e-6) return std::nullopt;
  const Vec2 dir = delta / d;
  const double tan_a = std::tan(chip_angle_rad(model));
  const double over_m = model.height_m + clearance_m;
  // The flight x tan(a) (1 - x / D) is at least `over_m` at x when D >= x / (1 - over_m / (x tan
  // a)).
  const auto landing_over = [&](double x) {
    const double rest = 1.0 - over_m / (x * tan_a);
    return rest > 0.0 ? x / rest : std::numeric_limits<double>::infinity();
  };
  double landing = 0.0;
  for (const auto& o : opponents) {
    const Vec2 rel = o.pose.pos_m - from_m;
    const double s = rel.dot(dir), l = std::abs(cross(dir, rel));
    if (l >= touch_radius_m || s + touch_radius_m <= 0.0 || s - touch_radius_m >= d) continue;
    // Its touch circle spans [s - w, s + w] of the track; the flight is concave, so the two ends
    // ask the most of it.
    const double w = std::sqrt(touch_radius_m * touch_radius_m - l * l);
    const double near = s - w, far = s + w;
    if (near <= 0.0) return std::nullopt;  // at the kicker: the ball cannot rise over it
    landing = std::max({landing, landing_over(near), landing_over(far)});
  }
  if (landing <= 0.0) return std::nullopt;
  const double max_m = std::min(max_landing_m, chip_distance_m(model, model.max_chip_speed_mps));
  if (!(landing <= max_m)) return std::nullopt;
  return ChipPlan{landing, chip_speed_mps(model, landing)};
}

double time_to_reach_s(const world::RobotState& robot, const Vec2& target_m,
                       const RobotModel& model) {
  const Vec2 delta = target_m - robot.pose.pos_m;
  const double d = delta.norm();
  const double vmax = model.max_speed_mps, amax = model.max_accel_mps2;
  if (d < 1e-9) return robot.vel_mps.norm() / amax;
  const Vec2 dir = delta / d;
  const double v_along = robot.vel_mps.dot(dir);
  const double v_across = std::abs(cross(dir, robot.vel_mps));
  // The sideways velocity has to be cancelled as well; the two run at once on a holonomic robot.
  return std::max(time_to_stop_at(d, v_along, vmax, amax), v_across / amax);
}

double time_to_turn_s(const world::RobotState& robot, double heading_rad, const RobotModel& model) {
  const double err = angle_diff(heading_rad, robot.pose.theta_rad);
  const double w_toward = err >= 0.0 ? robot.angular_radps : -robot.angular_radps;
  return time_to_stop_at(std::abs(err), w_toward, model.max_angular_speed_radps,
                         model.max_angular_accel_radps2);
}

double time_to_reach_s(const world::RobotState& robot, const Pose2& target,
                       const RobotModel& model) {
  return std::max(time_to_reach_s(robot, target.pos_m, model),
                  time_to_turn_s(robot, target.theta_rad, model));
}

Interception intercept_ball(const world::RobotState& robot, const Vec2& ball_pos_m,
                            const Vec2& ball_vel_mps, double decel_mps2, const RobotModel& model,
                            const Rect& area, double reach_m, double still_speed_mps) {
  Interception out;
  const double speed = ball_vel_mps.norm();
  auto still_meet = [&](const Vec2& ball) {
    Vec2 away = robot.pose.pos_m - ball;
    const double n = away.norm();
    away = n > 1e-9 ? Vec2(away / n) : Vec2(-1.0, 0.0);
    Interception r;
    r.ball_m = ball;
    r.robot_m = ball + away * reach_m;
    r.t_s = time_to_reach_s(robot, r.robot_m, model);
    return r;
  };
  if (speed < still_speed_mps) return still_meet(ball_pos_m);

  const Vec2 dir = ball_vel_mps / speed;
  const double t_stop = ball_stop_time_s(ball_vel_mps, decel_mps2);
  // The robot stands on the ball's path, in front of it, facing it.
  auto robot_at = [&](double t) {
    return Vec2(ball_position_at(ball_pos_m, ball_vel_mps, decel_mps2, t) + dir * reach_m);
  };
  auto slack = [&](double t) { return t - time_to_reach_s(robot, robot_at(t), model); };

  // Coarse steps, then bisection: ~40 steps for a 1 m/s ball (the role-assignment cost calls
  // this for every robot and role each frame: ~3 us), and the meeting time to ~0.2 ms. A 60 ms
  // step can miss only a meeting window shorter than that (a fast ball brushing past the robot).
  constexpr double kStepS = 0.06;
  constexpr double kHorizonS = 6.0;
  const double horizon = std::min(t_stop, kHorizonS);
  double prev_t = 0.0;
  double last_inside_t = 0.0;
  for (double t = 0.0; t <= horizon + 1e-9; t += kStepS) {
    const Vec2 b = ball_position_at(ball_pos_m, ball_vel_mps, decel_mps2, t);
    if (!area.contains(b)) break;
    last_inside_t = t;
    if (slack(t) >= 0.0) {
      // Bisect between the last miss and this hit for a precise meeting time.
      double t0 = prev_t, t1 = t;
      if (t > 0.0) {
        for (int i = 0; i < 8; ++i) {
          const double tm = 0.5 * (t0 + t1);
          (slack(tm) >= 0.0 ? t1 : t0) = tm;
        }
      }
      out.t_s = t1;
      out.ball_m = ball_position_at(ball_pos_m, ball_vel_mps, decel_mps2, t1);
      out.robot_m = robot_at(t1);
      out.caught_moving = true;
      return out;
    }
    prev_t = t;
  }
  // Not caught while it rolls: meet it where it stops (or where it was last inside the area).
  const double t_end = last_inside_t < horizon - kStepS ? last_inside_t : t_stop;
  const Vec2 end = ball_position_at(ball_pos_m, ball_vel_mps, decel_mps2, t_end);
  out = still_meet(end);
  out.t_s = std::max(out.t_s, t_end);
  return out;
}

}  // namespace playmaker::tactics
