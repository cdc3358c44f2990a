#include "tactic_base.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace playmaker::tactics {

std::string_view to_string(Status s) {
  switch (s) {
    case Status::kInProgress:
      return "in_progress";
    case Status::kCompleted:
      return "completed";
    case Status::kSucceeded:
      return "succeeded";
    case Status::kFailed:
      return "failed";
    case Status::kAborted:
      return "aborted";
    case Status::kBusy:
      return "busy";
  }
  return "?";
}

namespace {

// Out of one (grown) defense area along the ray from its goal's centre through `p`: the target
// then moves continuously as the ball does (the nearest side would jump at the corners, and a
// robot following a jumping target cuts across the area).
Vec2 out_of(const Rect& r, const Vec2& p, const Vec2& goal_center) {
  if (!r.contains(p)) return p;
  Vec2 d = p - goal_center;
  const double front_sign = goal_center.x() < r.center().x() ? 1.0 : -1.0;
  if (d.norm() < 1e-9 || d.x() * front_sign < 0.0)
    d.x() = front_sign * std::max(1e-3, std::abs(d.x()));
  double t = std::numeric_limits<double>::infinity();
  const double front_x = front_sign > 0.0 ? r.max.x() : r.min.x();
  if (std::abs(d.x()) > 1e-12) t = std::min(t, (front_x - goal_center.x()) / d.x());
  if (d.y() > 1e-12) t = std::min(t, (r.max.y() - goal_center.y()) / d.y());
  if (d.y() < -1e-12) t = std::min(t, (r.min.y() - goal_center.y()) / d.y());
  if (!std::isfinite(t) || t <= 0.0) return {front_x, p.y()};
  return goal_center + d * t;
}

bool their_restart_pending(const world::GameState& g) {
  using world::GamePhase;
  if (g.restart_owner != world::Side::kThem) return false;
  return g.phase == GamePhase::kKickoff || g.phase == GamePhase::kFreeKick ||
         g.phase == GamePhase::kPenalty || g.phase == GamePhase::kBallPlacement;
}

// `p` moved out to `keep_m` from the segment a-b: perpendicular to it beside its interior,
// radially from an end beyond it; `side` picks the way when `p` lies on the segment.
Vec2 away_from_segment(const Vec2& a, const Vec2& b, const Vec2& p, const Vec2& side,
                       double keep_m) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 1e-12 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  const Vec2 q = a + ab * u;
  Vec2 d = p - q;
  if (d.norm() >= keep_m) return p;
  if (d.norm() < 1e-6) {
    const Vec2 n = len2 > 1e-12 ? Vec2(-ab.y(), ab.x()).normalized() : Vec2(0.0, 1.0);
    d = n.dot(side - q) >= 0.0 ? n : Vec2(-n);
  }
  return q + d.normalized() * keep_m;
}

// The centre's distance from the ball in a STOP or before their restart: the rule's 0.5 m to the
// body, and the defense-area margin for tracking.
double stop_keep_m(const TacticsConfig& cfg) {
  return cfg.common.stop_ball_clearance_m + cfg.robot.radius_m + cfg.common.defense_area_margin_m;
}

// The goalie's centre no nearer our goal line than this x (the goal behind it is solid).
double goalie_min_x(const FieldGeometry& field, const TacticsConfig& cfg) {
  return -field.half_length_m() + cfg.robot.radius_m + cfg.common.goalie_area_margin_m;
}

// A position target out of the circle the robot's body must keep clear of in a STOP or before
// their restart (with the defense-area margin), and out of the band along their placement's
// segment.
void keep_target_clear_of_ball(const Context& ctx, const world::RobotState& robot,
                               bool their_placement, Intent& in) {
  const TacticsConfig& cfg = ctx.config;
  const world::GameState& game = ctx.world.game;
  const double keep = stop_keep_m(cfg);
  const Vec2 ball = ctx.world.ball.pos_m;
  Vec2 d = in.target.pos_m - ball;
  if (d.norm() < keep) {
    if (d.norm() < 1e-6) d = robot.pose.pos_m - ball;
    if (d.norm() < 1e-6) d = Vec2(-1.0, 0.0);
    in.target.pos_m = ball + d.normalized() * keep;
    in.target_vel_mps = Vec2::Zero();
  }
  if (their_placement && game.placement_target_m) {
    const Vec2 moved =
        away_from_segment(ball, *game.placement_target_m, in.target.pos_m, robot.pose.pos_m, keep);
    if (moved != in.target.pos_m) {
      in.target.pos_m = moved;
      in.target_vel_mps = Vec2::Zero();
    }
  }
}

// The goalie's target, once kept inside our area, may be back within the ball's circle (a ball in
// or near the area: the circle pushed the target out over the goal line, the area pulled it
// back; seen in Division B, the goalie 0.35 m from the ball through an 8 s STOP). Then the
// point of the circle inside the area nearest the target, if the area has one.
void keep_goalie_clear_of_ball(const Context& ctx, Intent& in) {
  const TacticsConfig& cfg = ctx.config;
  const double keep = stop_keep_m(cfg);
  const Vec2 ball = ctx.world.ball.pos_m;
  if ((in.target.pos_m - ball).norm() >= keep) return;
  const FieldGeometry& f = ctx.world.field;
  const double min_x = goalie_min_x(f, cfg);
  constexpr int kAround = 48;
  std::optional<Vec2> best;
  for (int k = 0; k < kAround; ++k) {
    const Vec2 p = ball + unit_vector(2.0 * kPi * k / kAround) * (keep + 1e-3);
    const Vec2 inside = inside_our_defense_area(f, p, cfg.common.goalie_area_margin_m);
    if ((inside - p).norm() > 1e-9 || p.x() < min_x) continue;
    if (!best || (p - in.target.pos_m).norm() < (*best - in.target.pos_m).norm()) best = p;
  }
  if (!best) return;
  in.target.pos_m = *best;
  in.target_vel_mps = Vec2::Zero();
}

// Where the segment from `from` (outside `r`) first enters `r`, as a fraction of its length
// (Liang-Barsky); 1 when it stays out.
double entry_fraction(const Vec2& from, const Vec2& to, const Rect& r) {
  const Vec2 d = to - from;
  double t0 = 0.0, t1 = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = r.min[axis] - from[axis], hi = r.max[axis] - from[axis];
    if (std::abs(d[axis]) < 1e-12) {
      if (lo > 0.0 || hi < 0.0) return 1.0;
      continue;
    }
    const double a = std::min(lo / d[axis], hi / d[axis]);
    const double b = std::max(lo / d[axis], hi / d[axis]);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return 1.0;
  }
  return t0;
}

// A kick run whose target through the ball lies in their defense area (a ball beside the area's
// edge, the goal seen at a sharp angle): where the robot's straight run to it first meets the
// area's keep-out, when the robot's front reaches the ball from there, so that the kicker still
// fires on contact and the body stays out. nullopt: the run starts inside or stops short of the
// ball, or the target is in our own area (a run at it would carry the body toward our area at
// kick speed), and the kick is called off.
std::optional<Vec2> kick_run_stop(const Context& ctx, const world::RobotState& robot,
                                  const Vec2& target, double grow_m) {
  if (!ctx.config.common.kick_at_area_edge) return std::nullopt;
  const FieldGeometry& f = ctx.world.field;
  const Rect theirs = f.their_defense_area().grown(grow_m);
  const Vec2 from = robot.pose.pos_m;
  if (f.our_defense_area().grown(grow_m).contains(target) || theirs.contains(from))
    return std::nullopt;
  const double enter = entry_fraction(from, target, theirs);
  const Vec2 stop = from + (target - from) * std::max(0.0, enter - 1e-3);
  const double reach = ctx.config.robot.front_distance_m + ctx.config.common.ball_radius_m;
  if ((stop - ctx.world.ball.pos_m).norm() > reach + ctx.config.common.kick_run_edge_slack_m)
    return std::nullopt;
  return stop;
}

// The goalie's target inside our defense area and off the solid goal; everybody else's outside
// both areas.
void keep_area_rule(const Context& ctx, const world::RobotState& robot, AreaRule rule, Intent& in) {
  const TacticsConfig& cfg = ctx.config;
  if (rule == AreaRule::kGoalie) {
    in.may_enter_our_defense_area = true;
    if (in.mode == Intent::Mode::kPosition) {
      const Vec2 clamped = inside_our_defense_area(ctx.world.field, in.target.pos_m,
                                                   cfg.common.goalie_area_margin_m);
      in.target.pos_m = clamped;
      // The goal behind the line is solid (navigation's goal box, grown by the body): a centre
      // nearer the goal line than a body radius is unreachable, and the planner's fallback for
      // an unreachable goal walked the goalie out of its area, as far as midfield (seeded
      // matches, STOP near our goal: targets at x = line + 0.02 m).
      const double min_x = goalie_min_x(ctx.world.field, cfg);
      if (in.target.pos_m.x() < min_x) in.target.pos_m.x() = min_x;
      // Never arrive at speed: a kick run near the area's edge would carry the goalie out.
      in.target_vel_mps = Vec2::Zero();
    }
  } else {
    in.may_enter_our_defense_area = false;
    if (in.mode == Intent::Mode::kPosition) {
      const double grow = cfg.robot.radius_m + cfg.common.defense_area_margin_m;
      const Vec2 moved = outside_defense_areas(ctx.world.field, in.target.pos_m, grow);
      if (moved != in.target.pos_m) {
        if (in.kick_speed_mps > 0.0) {
          if (const auto edge = kick_run_stop(ctx, robot, in.target.pos_m, grow)) {
            in.target.pos_m = *edge;
            in.target_vel_mps = Vec2::Zero();
            return;
          }
        }
        in.target.pos_m = moved;
        in.target_vel_mps = Vec2::Zero();
        in.kick_speed_mps = 0.0;  // it cannot reach the ball there
      }
    }
  }
}

}  // namespace

Vec2 outside_defense_areas(const FieldGeometry& field, const Vec2& p, double grow_m) {
  const Vec2 q = out_of(field.our_defense_area().grown(grow_m), p, field.our_goal_center());
  return out_of(field.their_defense_area().grown(grow_m), q, field.their_goal_center());
}

Vec2 inside_our_defense_area(const FieldGeometry& field, const Vec2& p, double margin_m) {
  const Rect r = field.our_defense_area();
  const Vec2 lo = r.min + Vec2(margin_m, margin_m);
  const Vec2 hi = r.max - Vec2(margin_m, margin_m);
  return p.cwiseMax(lo).cwiseMin(hi.cwiseMax(lo));
}

Result apply_rules(const Context& ctx, const world::RobotState& robot, Result r, AreaRule rule) {
  const world::GameState& game = ctx.world.game;
  const TacticsConfig& cfg = ctx.config;
  Intent& in = r.intent;
  if (game.phase == world::GamePhase::kHalt) {
    in = Intent{};
    return r;
  }
  const bool placement = game.phase == world::GamePhase::kBallPlacement;
  const bool our_placement = placement && game.restart_owner == world::Side::kUs;
  const bool their_placement = placement && game.restart_owner == world::Side::kThem;
  const bool placer = our_placement && rule == AreaRule::kPlacer;
  // Our placement is STOP for everyone but the placer.
  const bool stop = game.phase == world::GamePhase::kStop || (our_placement && !placer);
  if (!game.we_may_touch_ball() || (our_placement && !placer)) {
    in.kick_speed_mps = 0.0;
    in.dribbler = 0.0;
  }
  if (placer) in.kick_speed_mps = 0.0;
  if ((stop || their_restart_pending(game)) && ctx.world.ball.valid) {
    in.ball_clearance_m = std::max(in.ball_clearance_m, cfg.common.stop_ball_clearance_m);
    in.avoid_ball = true;  // kicker and dribbler are off above: we may not touch the ball
    if (in.mode == Intent::Mode::kPosition)
      keep_target_clear_of_ball(ctx, robot, their_placement, in);
  }
  // A kickoff until the ball is in play: every robot in its own half, its body too (the rules;
  // the defenders' 0.5 m from the ball above keeps them out of the centre circle). The kicker
  // kicks in ball mode, which this leaves alone.
  if (cfg.common.kickoff_keep_own_half && game.phase == world::GamePhase::kKickoff &&
      in.mode == Intent::Mode::kPosition) {
    const double max_x = -(cfg.robot.radius_m + cfg.common.defense_area_margin_m);
    if (in.target.pos_m.x() > max_x) {
      in.target.pos_m.x() = max_x;
      in.target_vel_mps = Vec2::Zero();
    }
  }
  if (stop || their_placement) {
    in.max_speed_mps = in.max_speed_mps > 0.0
                           ? std::min(in.max_speed_mps, cfg.common.stop_max_speed_mps)
                           : cfg.common.stop_max_speed_mps;
    if (in.mode == Intent::Mode::kVelocity && in.vel_mps.norm() > cfg.common.stop_max_speed_mps)
      in.vel_mps = in.vel_mps.normalized() * cfg.common.stop_max_speed_mps;
  }
  keep_area_rule(ctx, robot, rule, in);
  if (rule == AreaRule::kGoalie && cfg.common.goalie_keeps_stop_clearance &&
      (stop || their_restart_pending(game)) && ctx.world.ball.valid &&
      in.mode == Intent::Mode::kPosition)
    keep_goalie_clear_of_ball(ctx, in);
  return r;
}

const world::RobotState* teammate(const Context& ctx, int role) {
  if (role < 0 || static_cast<std::size_t>(role) >= ctx.role_robot_ids.size()) return nullptr;
  const int id = ctx.role_robot_ids[static_cast<std::size_t>(role)];
  return id < 0 ? nullptr : ctx.world.find_us(id);
}

const world::RobotState* opponent(const Context& ctx, int orole) {
  if (orole < 0 || static_cast<std::size_t>(orole) >= ctx.opponent_ids.size()) return nullptr;
  const int id = ctx.opponent_ids[static_cast<std::size_t>(orole)];
  return id < 0 ? nullptr : ctx.world.find_them(id);
}

Segment their_goal_target(const Context& ctx) {
  return their_goal_target(ctx.world.field, ctx.config.common.ball_radius_m);
}

Obstacles aim_obstacles(const Context& ctx, const world::RobotState& robot) {
  return robot_obstacles(
      ctx.world, ctx.config.robot.radius_m + ctx.config.shoot.aim_obstacle_margin_m, robot.id);
}

Aim shot_aim(const Context& ctx, const Vec2& from_m, double speed_mps, const Obstacles& obstacles) {
  const TacticsConfig& cfg = ctx.config;
  const Segment goal = their_goal_target(ctx);
  if (cfg.shoot.aim == ShootConfig::Aim::kWidest) return best_aim(from_m, goal, obstacles.view());
  return best_shot(from_m, goal, obstacles.view(), shot_options(cfg, speed_mps), ctx.world.them,
                   cfg.robot)
      .aim;
}

Aim far_end_line_aim(const Context& ctx, const world::RobotState& robot) {
  const FieldGeometry& f = ctx.world.field;
  const double margin = ctx.config.clear.end_line_margin_m;
  const Segment far{{f.half_length_m(), -f.half_width_m() + margin},
                    {f.half_length_m(), f.half_width_m() - margin}};
  const Obstacles obs = aim_obstacles(ctx, robot);
  return best_aim(ctx.world.ball.pos_m, far, obs.view());
}

}  // namespace playmaker::tactics
