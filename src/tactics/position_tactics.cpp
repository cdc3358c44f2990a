// position, position_for_start, position_for_kick, position_for_penalty and the region
// positioning tactics (position_for_loose_ball / rebound / pass / deflection). All non-active;
// the fixed-target ones are Completed within common.position_tolerance_m of their target (20 mm,
// as CMDragons' robot layer), the region ones never complete (they keep re-evaluating).

#include <algorithm>
#include <cmath>
#include <limits>

#include "factories.h"
#include "param_values.h"
#include "tactic_base.h"

namespace playmaker::tactics {
namespace {

using K = play::Param::Kind;

Status arrival(const Context& ctx, const world::RobotState& robot, const Pose2& t,
               bool check_heading) {
  const auto& c = ctx.config.common;
  return at_pose(robot, t, c.position_tolerance_m, check_heading ? c.heading_tolerance_rad : -1.0)
             ? Status::kCompleted
             : Status::kInProgress;
}

// position / position_for_start <coord> [dir]: there, facing the direction or else the ball.
struct PoseParams {
  std::string name;
  play::Coordinate point;
  std::optional<play::Direction> dir;
};
class Position final : public TacticWith<Position, PoseParams> {
 public:
  explicit Position(PoseParams p) : TacticWith(std::move(p)), point_(p_.point) {
    if (p_.dir) dir_ = DirectionValue(*p_.dir);
  }
  std::string_view name() const override { return p_.name; }
  bool active() const override { return false; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    const Vec2 p = point_.peek(ctx.world);
    const double h = dir_ ? dir_->peek(ctx.world, p) : facing(p, ctx.world.ball.pos_m);
    return time_to_reach_s(robot, Pose2{p, h}, ctx.config.robot);
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const Vec2 p = point_.get(ctx.world);
    const double h = dir_ ? dir_->get(ctx.world, p) : facing(p, ctx.world.ball.pos_m);
    Result r{go_to_pose({p, h}), Status::kInProgress};
    r = apply_rules(ctx, robot, r, AreaRule::kFieldRobot);
    // Completion against the target the rules left (a target moved out of a defense area is
    // reached at its new place).
    r.status = arrival(ctx, robot, r.intent.target, dir_.has_value());
    return r;
  }

 private:
  PointValue point_;
  std::optional<DirectionValue> dir_;
};

// position_for_kick: behind the ball for our restart, facing the best aim at their goal.
class PositionForKick final : public TacticWith<PositionForKick, NoParams> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return "position_for_kick"; }
  bool active() const override { return false; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    return time_to_reach_s(robot, target(ctx, robot), ctx.config.robot);
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    Result r{go_to_pose(target(ctx, robot)), Status::kInProgress};
    r = apply_rules(ctx, robot, r, AreaRule::kFieldRobot);
    r.status = arrival(ctx, robot, r.intent.target, true);
    return r;
  }

 private:
  Pose2 target(const Context& ctx, const world::RobotState& robot) const {
    const Vec2 ball = ctx.world.ball.pos_m;
    const Obstacles obs = robot_obstacles(
        ctx.world, ctx.config.robot.radius_m + ctx.config.shoot.aim_obstacle_margin_m, robot.id);
    const Aim aim = best_aim(ball, their_goal_target(ctx), obs.view());
    const Vec2 dir = (aim.point_m - ball).normalized();
    return {ball - dir * (ctx.config.robot.front_distance_m + ctx.config.common.ball_radius_m +
                          ctx.config.position.kick_behind_m),
            angle_of(dir)};
  }
};

// position_for_penalty: for our penalty the first role lines up behind the ball as the kicker;
// every other robot stands penalty_behind_m behind the ball (away from the goal being shot at),
// spread across the field by its role index, facing the ball.
class PositionForPenalty final : public TacticWith<PositionForPenalty, NoParams> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return "position_for_penalty"; }
  bool active() const override { return false; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    return time_to_reach_s(robot, target(ctx), ctx.config.robot);
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    Result r{go_to_pose(target(ctx)), Status::kInProgress};
    r = apply_rules(ctx, robot, r, AreaRule::kFieldRobot);
    r.status = arrival(ctx, robot, r.intent.target, false);
    return r;
  }

 private:
  Pose2 target(const Context& ctx) const {
    const world::World& w = ctx.world;
    const auto& pc = ctx.config.position;
    const bool ours = w.game.restart_owner == world::Side::kUs;
    const Vec2 ball = w.ball.valid
                          ? w.ball.pos_m
                          : (ours ? w.field.their_penalty_mark() : w.field.our_penalty_mark());
    // The kick goes toward +x on our penalty and toward -x on theirs.
    const double toward = ours ? 1.0 : -1.0;
    if (ours && ctx.role_index == 0) {
      const Vec2 p =
          ball - Vec2(toward, 0.0) * (ctx.config.robot.front_distance_m +
                                      ctx.config.common.ball_radius_m + pc.kick_behind_m);
      return {p, facing(p, ball)};
    }
    const int slot = std::max(0, ctx.role_index);
    // Slots 0, 1, 2, 3 ... at y = 0, +s, -s, +2s ...
    const int k = (slot + 1) / 2;
    const double y = (slot % 2 == 1 ? 1.0 : -1.0) * k * pc.penalty_spacing_m;
    const double x = ball.x() - toward * (pc.penalty_behind_m + ctx.config.robot.radius_m);
    const double side = pc.penalty_side_margin_m;
    const Vec2 p{x, std::clamp(y, -w.field.half_width_m() + side, w.field.half_width_m() - side)};
    return {p, facing(p, ball)};
  }
};

// The region tactics: the best of a fixed spread of points of the region, by a score, with
// hysteresis (the current spot is kept unless another is better by position.switch_gain).
enum class RegionKind { kLooseBall, kRebound, kPass, kDeflection };
struct RegionParams {
  RegionKind kind = RegionKind::kLooseBall;
  play::Region region;
};
class PositionInRegion final : public TacticWith<PositionInRegion, RegionParams> {
 public:
  explicit PositionInRegion(RegionParams p) : TacticWith(std::move(p)), region_(p_.region) {}
  std::string_view name() const override {
    switch (p_.kind) {
      case RegionKind::kLooseBall:
        return "position_for_loose_ball";
      case RegionKind::kRebound:
        return "position_for_rebound";
      case RegionKind::kPass:
        return "position_for_pass";
      case RegionKind::kDeflection:
        return "position_for_deflection";
    }
    return "?";
  }
  bool active() const override { return false; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    // The region's centre (nearest point to the ball for a loose ball): choosing the best spot
    // for every robot and role each frame would cost ~15 us apiece, and the assignment only
    // needs to know who is near the region.
    const RegionValue r = region_.peeked(ctx.world);
    const Vec2 p = p_.kind == RegionKind::kLooseBall ? r.closest(ctx.world.ball.pos_m) : r.center();
    return time_to_reach_s(robot, p, ctx.config.robot);
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    region_.update(ctx.world);
    spot_ = best(ctx, robot, region_, spot_);
    Pose2 t{*spot_, facing(*spot_, ctx.world.ball.pos_m)};
    if (p_.kind == RegionKind::kDeflection) {
      // Half-way between the ball and their goal, so a pass deflects toward the goal.
      const Vec2 a = (ctx.world.ball.pos_m - *spot_).normalized();
      const Vec2 b = (ctx.world.field.their_goal_center() - *spot_).normalized();
      if ((a + b).norm() > 1e-6) t.theta_rad = angle_of(a + b);
    }
    Result r{go_to_pose(t), Status::kInProgress};
    return apply_rules(ctx, robot, r, AreaRule::kFieldRobot);
  }

 private:
  double score(const Context& ctx, const world::RobotState& robot, const Vec2& p) const {
    const world::World& w = ctx.world;
    const PositionConfig& pc = ctx.config.position;
    const Vec2 ball = w.ball.pos_m;
    switch (p_.kind) {
      case RegionKind::kLooseBall:
        // Near where the ball is and closest for us.
        return -(p - ball).norm() - pc.loose_ball_robot_weight * (p - robot.pose.pos_m).norm();
      case RegionKind::kRebound:
      case RegionKind::kPass:
      case RegionKind::kDeflection: {
        const double r = ctx.config.robot.radius_m + ctx.config.shoot.aim_obstacle_margin_m;
        const Obstacles obs = robot_obstacles(w, r, robot.id);
        const double open = best_aim(p, their_goal_target(ctx), obs.view()).open_angle_rad;
        if (p_.kind == RegionKind::kRebound)
          return open - pc.rebound_ball_weight_rad_per_m * (p - ball).norm();
        // A pass needs a free lane from the ball; a deflection a small turn at the spot.
        const double lane =
            std::min(pc.pass_lane_cap_m, pass_lane_clearance_m(ball, p, obs.view()));
        double s = open + (lane > 0.0 ? pc.pass_lane_weight_rad_per_m * lane
                                      : -pc.blocked_lane_penalty_rad);
        if (p_.kind == RegionKind::kDeflection) {
          const Vec2 a = (ball - p).normalized(),
                     b = (w.field.their_goal_center() - p).normalized();
          s -= pc.deflection_turn_weight * std::acos(std::clamp(a.dot(b), -1.0, 1.0));
        }
        return s;
      }
    }
    return 0.0;
  }
  Vec2 best(const Context& ctx, const world::RobotState& robot, const RegionValue& r,
            const std::optional<Vec2>& current) const {
    const int n = ctx.config.position.region_samples;
    Vec2 best_p = r.center();
    double best_s = -std::numeric_limits<double>::infinity();
    if (p_.kind == RegionKind::kLooseBall) {
      best_p = r.closest(ctx.world.ball.pos_m);
      best_s = score(ctx, robot, best_p);
    }
    for (int i = 0; i < n; ++i) {
      const Vec2 p = r.sample(i, n);
      const double s = score(ctx, robot, p);
      if (s > best_s) {
        best_s = s;
        best_p = p;
      }
    }
    if (current && r.contains(*current)) {
      const double cs = score(ctx, robot, *current);
      const PositionConfig& pc = ctx.config.position;
      if (best_s - cs < pc.switch_gain * std::max(pc.switch_score_floor, std::abs(cs)))
        return *current;
    }
    return best_p;
  }
  RegionValue region_;
  std::optional<Vec2> spot_;
};

}  // namespace

std::unique_ptr<Tactic> make_position_tactic(const play::TacticCall& call) {
  const std::string& n = call.name;
  if (n == "position" || n == "position_for_start") {
    PoseParams p;
    p.name = n;
    if (const auto* c = param(call, 0, K::kCoordinate)) p.point = c->coordinate;
    if (const auto* d = param(call, 1, K::kDirection)) p.dir = d->direction;
    return std::make_unique<Position>(p);
  }
  if (n == "position_for_kick") return std::make_unique<PositionForKick>(NoParams{});
  if (n == "position_for_penalty") return std::make_unique<PositionForPenalty>(NoParams{});
  const RegionKind* kind = nullptr;
  static constexpr RegionKind kLoose = RegionKind::kLooseBall, kReb = RegionKind::kRebound,
                              kPass = RegionKind::kPass, kDefl = RegionKind::kDeflection;
  if (n == "position_for_loose_ball") kind = &kLoose;
  if (n == "position_for_rebound") kind = &kReb;
  if (n == "position_for_pass") kind = &kPass;
  if (n == "position_for_deflection") kind = &kDefl;
  if (kind) {
    RegionParams p;
    p.kind = *kind;
    if (const auto* r = param(call, 0, K::kRegion)) p.region = r->region;
    return std::make_unique<PositionInRegion>(p);
  }
  return nullptr;
}

}  // namespace playmaker::tactics
