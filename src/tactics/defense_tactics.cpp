// defend_line, defend_point, defend_lane, block, mark and goalie: non-active tactics that stand
// between the ball (or an opponent) and what they protect. Their targets are functions of the
// World, computed the same way for run() and for the role-assignment estimate.

#include <algorithm>
#include <cmath>
#include <optional>

#include "factories.h"
#include "param_values.h"
#include "playmaker/play/tactic_registry.h"
#include "tactic_base.h"

namespace playmaker::tactics {
namespace {

using K = play::Param::Kind;

// On the ray from `c` toward the ball, `min_d`..`max_d` from `c`, as far out as the ball allows
// (keep_off_ball_m short of it).
Vec2 on_ray_to_ball(const Vec2& c, const Vec2& ball, double min_d, double max_d, double keep_m) {
  const Vec2 delta = ball - c;
  const double dist = delta.norm();
  const Vec2 dir = dist > 1e-6 ? Vec2(delta / dist) : Vec2(1.0, 0.0);
  const double d = std::clamp(dist - keep_m, min_d, std::max(min_d, max_d));
  return c + dir * d;
}

// The point of segment s that the ball "looks at": where the bisector of the angle s subtends
// at the ball meets it (the point a shot at the segment's open middle would pass).
Vec2 defended_point(const Segment& s, const Vec2& ball) {
  const Vec2 da = s.a - ball, db = s.b - ball;
  if (da.norm() < 1e-6 || db.norm() < 1e-6) return closest_point(s, ball);
  const Vec2 bis = da.normalized() + db.normalized();
  if (bis.norm() < 1e-6) return closest_point(s, ball);  // the ball is on the segment
  if (const auto p = intersect_lines(ball, bis, s.a, s.b - s.a)) return closest_point(s, *p);
  return closest_point(s, ball);
}

Pose2 facing_ball(const Vec2& p, const world::World& w) {
  return {p, facing(p, w.ball.pos_m)};
}

// defend_point <c> <min_d> <max_d> and block <min_d> <max_d> <side_pref>.
struct PointParams {
  bool block = false;  // block: the point is our goal's centre, shifted toward side_pref
  play::Coordinate point;
  play::FieldLength min, max;  // resolved on the world's field every run
  int side_pref = 0;
};
class DefendPoint final : public TacticWith<DefendPoint, PointParams> {
 public:
  explicit DefendPoint(PointParams p) : TacticWith(std::move(p)), point_(p_.point) {}
  std::string_view name() const override { return p_.block ? "block" : "defend_point"; }
  bool active() const override { return false; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    const Vec2 c = p_.block ? ctx.world.field.our_goal_center() : point_.peek(ctx.world);
    return time_to_reach_s(robot, target(ctx, c).pos_m, ctx.config.robot);
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const Vec2 c = p_.block ? ctx.world.field.our_goal_center() : point_.get(ctx.world);
    const Pose2 t = target(ctx, c);
    Result r{go_to_pose(t), Status::kInProgress};
    return apply_rules(ctx, robot, r, AreaRule::kFieldRobot);
  }

 private:
  Pose2 target(const Context& ctx, const Vec2& c) const {
    const Vec2 ball = ctx.world.ball.pos_m;
    const FieldGeometry& f = ctx.world.field;
    Vec2 p = on_ray_to_ball(c, ball, p_.min.on(f), p_.max.on(f), ctx.config.defend.keep_off_ball_m);
    if (p_.block && p_.side_pref != 0) {
      // Shifted sideways so that the goalie covers the other half of the goal.
      const Vec2 dir = (p - c).norm() > 1e-6 ? Vec2((p - c).normalized()) : Vec2(1.0, 0.0);
      p += perp(dir) *
           (p_.side_pref * ctx.config.defend.block_side_offset_radii * ctx.config.robot.radius_m);
    }
    return facing_ball(p, ctx.world);
  }
  PointValue point_;
};

// defend_line <c1> <c2> <min_d> <max_d>: between the ball and the segment, min..max from the
// segment. defend_lane <c1> <c2>: on the segment, where the ball's line to our goal crosses it.
// (The 2002 plays' numbers read as distances from the segment: `defend_line {-1400 1150}
// {-1400 -1150} 1100 1400` keeps a defender 1.1-1.4 m out from our goal line.)
struct LineParams {
  bool lane = false;
  play::Coordinate c1, c2;
  play::FieldLength min, max;  // resolved on the world's field every run
};
class DefendLine final : public TacticWith<DefendLine, LineParams> {
 public:
  explicit DefendLine(LineParams p) : TacticWith(std::move(p)), c1_(p_.c1), c2_(p_.c2) {}
  std::string_view name() const override { return p_.lane ? "defend_lane" : "defend_line"; }
  bool active() const override { return false; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    const Segment s{c1_.peek(ctx.world), c2_.peek(ctx.world)};
    return time_to_reach_s(robot, target(ctx, s).pos_m, ctx.config.robot);
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const Segment s{c1_.get(ctx.world), c2_.get(ctx.world)};
    Result r{go_to_pose(target(ctx, s)), Status::kInProgress};
    return apply_rules(ctx, robot, r, AreaRule::kFieldRobot);
  }

 private:
  Pose2 target(const Context& ctx, const Segment& s) const {
    const Vec2 ball = ctx.world.ball.pos_m;
    if (!p_.lane) {
      const Vec2 q = defended_point(s, ball);
      return facing_ball(
          on_ray_to_ball(q, ball, p_.min.on(ctx.world.field), p_.max.on(ctx.world.field),
                         ctx.config.defend.keep_off_ball_m),
          ctx.world);
    }
    const Segment shot{ball, ctx.world.field.our_goal_center()};
    if (const auto x = intersect(s, shot)) return facing_ball(*x, ctx.world);
    // No crossing: the lane's point nearest the shot line.
    Vec2 best = s.a;
    double best_d = distance(shot, s.a);
    for (const Vec2& cand : {s.b, closest_point(s, shot.a), closest_point(s, shot.b)}) {
      const double d = distance(shot, cand);
      if (d < best_d) {
        best_d = d;
        best = cand;
      }
    }
    return facing_ball(best, ctx.world);
  }
  PointValue c1_, c2_;
};

// mark <orole> [ball|our_goal|their_goal|shot]: between the opponent and the reference point,
// mark.distance_m from the opponent. `shot` is the nearest point of our shot line (ball -> their
// goal) to the opponent: the marker screens it from our shot.
struct MarkParams {
  int orole = 0;
  play::MarkReference ref = play::MarkReference::kBall;
};
class Mark final : public TacticWith<Mark, MarkParams> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return "mark"; }
  bool active() const override { return false; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    return time_to_reach_s(robot, target(ctx, robot).pos_m, ctx.config.robot);
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    Result r{go_to_pose(target(ctx, robot)), Status::kInProgress};
    return apply_rules(ctx, robot, r, AreaRule::kFieldRobot);
  }

 private:
  Pose2 target(const Context& ctx, const world::RobotState& robot) const {
    const world::RobotState* opp = opponent(ctx, p_.orole);
    if (!opp) return robot.pose;  // nobody to mark: stay
    const world::World& w = ctx.world;
    const Vec2 o = opp->pose.pos_m;
    Vec2 ref = w.ball.pos_m;
    switch (p_.ref) {
      case play::MarkReference::kBall:
        break;
      case play::MarkReference::kOurGoal:
        ref = w.field.our_goal_center();
        break;
      case play::MarkReference::kTheirGoal:
        ref = w.field.their_goal_center();
        break;
      case play::MarkReference::kShot:
        ref = closest_point(Segment{w.ball.pos_m, w.field.their_goal_center()}, o);
        break;
    }
    const Vec2 delta = ref - o;
    const double dist = delta.norm();
    if (dist < 1e-6) return facing_ball(o + Vec2(-ctx.config.mark.distance_m, 0.0), w);
    const double d = std::min(ctx.config.mark.distance_m, 0.5 * dist);
    return facing_ball(o + delta / dist * std::max(d, ctx.config.robot.radius_m * 2.0), w);
  }
};

// goalie: on the goalie line (goalie.depth_m in front of our goal line). A ball coming at the
// goal is met where it will cross that line; otherwise the goalie stands on the line from the
// goal's centre to the ball. A ball lying still in our defense area is cleared upfield, through
// the widest gap between the robots (goalie.clear_aim).
class Goalie final : public TacticWith<Goalie, NoParams> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return "goalie"; }
  bool active() const override { return false; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    return time_to_reach_s(robot, target(ctx).pos_m, ctx.config.robot);
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const world::World& w = ctx.world;
    const auto& cfg = ctx.config;
    const bool ball_still = w.ball.vel_mps.norm() < cfg.receive.pass_min_speed_mps;
    const bool in_area = w.field.our_defense_area().contains(w.ball.pos_m);
    const bool may_touch = w.game.running();
    if (may_touch && in_area && ball_still && w.ball.valid) {
      const KickOrder order{.speed_mps = cfg.goalie.clear_kick_speed_mps,
                            .aim_tolerance_rad = cfg.clear.aim_tolerance_rad,
                            .lateral_tolerance_m = cfg.clear.lateral_tolerance_m,
                            .abort_heading_rad = 2.0 * cfg.clear.aim_tolerance_rad,
                            .abort_lateral_m = 3.0 * cfg.clear.lateral_tolerance_m,
                            .approach_distance_m = cfg.shoot.approach_distance_m,
                            .run_speed_mps = cfg.shoot.kick_run_speed_mps};
      auto k = clear_.run(ctx, robot, clear_aim(ctx, robot), order);
      return apply_rules(ctx, robot, Result{k.intent, Status::kInProgress}, AreaRule::kGoalie);
    }
    clear_.reset();
    clear_aim_.reset();
    Intent in = go_to_pose(target(ctx));
    in.avoid_ball = false;  // the goalie blocks the ball with its body
    return apply_rules(ctx, robot, Result{in, Status::kInProgress}, AreaRule::kGoalie);
  }

 private:
  Pose2 target(const Context& ctx) const {
    const world::World& w = ctx.world;
    const auto& g = ctx.config.goalie;
    const double goal_x = -w.field.half_length_m();
    const double line_x = goal_x + g.depth_m;
    const double half = 0.5 * w.field.goal_width_m + g.post_margin_m;
    const Vec2 ball = w.ball.pos_m;
    const Vec2 v = w.ball.vel_mps;
    double y = 0.0;
    if (v.x() < -g.shot_speed_mps && ball.x() > line_x) {
      const double t = (line_x - ball.x()) / v.x();
      const double cross_y = ball.y() + v.y() * t;
      if (std::abs(cross_y) < half + 0.2) {
        y = std::clamp(cross_y, -half, half);
        return {{line_x, y}, facing({line_x, y}, ball)};
      }
    }
    // On the ball's line to the goal centre, never outside the posts (less a body half-width
    // so the body still covers the post).
    const double lim = std::max(0.0, half - 0.5 * ctx.config.robot.radius_m);
    if (ball.x() > goal_x + 1e-3)
      y = ball.y() * (line_x - goal_x) / (ball.x() - goal_x);
    else
      y = ball.y() > 0.0 ? lim : -lim;
    y = std::clamp(y, -lim, lim);
    return {{line_x, y}, facing({line_x, y}, ball)};
  }
  // The clear's aim, chosen while the goalie approaches the ball and then kept, so that the line
  // it lines up on does not move under it.
  Vec2 clear_aim(const Context& ctx, const world::RobotState& robot) {
    const world::World& w = ctx.world;
    const Vec2 ball = w.ball.pos_m;
    // Straight out along the ball's line from the goal centre.
    const Vec2 straight = ball + (ball - w.field.our_goal_center()).normalized();
    const auto& g = ctx.config.goalie;
    if (g.clear_aim == GoalieConfig::ClearAim::kStraight) return straight;
    if (clear_aim_ && clear_.phase() != BallSkill::Phase::kApproach) return *clear_aim_;
    const Aim a = far_end_line_aim(ctx, robot);
    clear_aim_ = a.open_angle_rad >= g.clear_min_open_angle_rad ? a.point_m : straight;
    return *clear_aim_;
  }

  BallSkill clear_;
  std::optional<Vec2> clear_aim_;
};

}  // namespace

std::unique_ptr<Tactic> make_defense_tactic(const play::TacticCall& call) {
  const std::string& n = call.name;
  auto length = [&](std::size_t i) {
    const auto* p = param(call, i, K::kLength);
    return p ? p->length() : play::FieldLength{};
  };
  auto coord = [&](std::size_t i) {
    const auto* p = param(call, i, K::kCoordinate);
    return p ? p->coordinate : play::Coordinate{};
  };
  if (n == "defend_point") {
    return std::make_unique<DefendPoint>(
        PointParams{.block = false, .point = coord(0), .min = length(1), .max = length(2)});
  }
  if (n == "block") {
    const auto* side = param(call, 2, K::kInteger);
    PointParams p;
    p.block = true;
    p.min = length(0);
    p.max = length(1);
    p.side_pref = side ? side->integer : 0;
    return std::make_unique<DefendPoint>(p);
  }
  if (n == "defend_line") {
    return std::make_unique<DefendLine>(LineParams{
        .lane = false, .c1 = coord(0), .c2 = coord(1), .min = length(2), .max = length(3)});
  }
  if (n == "defend_lane")
    return std::make_unique<DefendLine>(
        LineParams{.lane = true, .c1 = coord(0), .c2 = coord(1), .min = {}, .max = {}});
  if (n == "mark") {
    MarkParams p;
    if (const auto* o = param(call, 0, K::kOpponentRole)) p.orole = o->integer;
    if (const auto* k = param(call, 1, K::kKeyword))
      p.ref = play::mark_reference(k->keyword).value_or(play::MarkReference::kBall);
    return std::make_unique<Mark>(p);
  }
  if (n == "goalie") return std::make_unique<Goalie>(NoParams{});
  return nullptr;
}

}  // namespace playmaker::tactics
