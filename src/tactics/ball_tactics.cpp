// The active tactics, which handle the ball: shoot, steal, clear, active_def, pass, receive_pass,
// dribble_to_shoot, dribble_to_region, spin_to_region, dribble_to_position, receive_deflection,
// charge_ball, place_ball. Status as CMDragons' robot layer: a kick ends shoot (Succeeded), pass
// and clear (Completed); the ball on the front ends receive_pass and steal; the ball in the region
// ends dribble_to_region / spin_to_region; the robot within 20 mm of its target ends
// dribble_to_position / dribble_to_shoot. Busy while the kicker is armed in the kick run.

#include <algorithm>
#include <cmath>
#include <limits>

#include "factories.h"
#include "param_values.h"
#include "playmaker/play/tactic_registry.h"
#include "tactic_base.h"

namespace playmaker::tactics {
namespace {

using K = play::Param::Kind;

KickOrder shoot_order(const TacticsConfig& cfg, double speed_mps) {
  const ShootConfig& s = cfg.shoot;
  return {.speed_mps = std::min(speed_mps, cfg.robot.max_kick_speed_mps),
          .aim_tolerance_rad = s.aim_tolerance_rad,
          .lateral_tolerance_m = s.lateral_tolerance_m,
          .abort_heading_rad = s.abort_heading_rad,
          .abort_lateral_m = s.abort_lateral_m,
          .approach_distance_m = s.approach_distance_m,
          .run_speed_mps = s.kick_run_speed_mps,
          .again_after_s = s.kick_again_after_s};
}

// Whether the straight ray from `from` to `to` misses every obstacle.
bool ray_open(const Vec2& from, const Vec2& to, std::span<const Circle> obs) {
  return pass_lane_clearance_m(from, to, obs) > 0.0;
}

Status kick_status(const BallSkill::Out& k, Status on_kick) {
  if (k.kicked) return on_kick;
  return k.committed ? Status::kBusy : Status::kInProgress;
}

// shoot A | N | D <role>.
struct ShootParams {
  play::ShootMode mode = play::ShootMode::kAim;
  int role = -1;
};
class Shoot final : public TacticWith<Shoot, ShootParams> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return "shoot"; }
  bool active() const override { return true; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    return time_to_ball_s(ctx, robot, ctx.world.field.their_goal_center());
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const TacticsConfig& cfg = ctx.config;
    const Vec2 ball = ctx.world.ball.pos_m;
    Vec2 aim = ctx.world.field.their_goal_center();
    double speed = cfg.shoot.kick_speed_mps;
    switch (p_.mode) {
      case play::ShootMode::kNoAim:
        break;
      case play::ShootMode::kDeflect:
        if (const world::RobotState* mate = teammate(ctx, p_.role)) {
          // At the deflector's front as it faces the ball.
          const double reach = cfg.robot.front_distance_m + cfg.common.ball_radius_m;
          aim = mate->pose.pos_m + unit_vector(facing(mate->pose.pos_m, ball)) * reach;
          speed = cfg.shoot.deflect_kick_speed_mps;
        }
        break;
      case play::ShootMode::kAim: {
        const Obstacles obs = aim_obstacles(ctx, robot);
        // Keep the aim chosen for the kick run while its ray stays open: a new aim each frame
        // would move the line the robot is lining up on.
        const bool lining_up = skill_.phase() != BallSkill::Phase::kApproach;
        if (aim_ && lining_up && ray_open(ball, *aim_, obs.view())) {
          aim = *aim_;
        } else {
          const Aim a = shot_aim(ctx, ball, speed, obs);
          if (a.open_angle_rad >= cfg.shoot.min_open_angle_rad) aim = a.point_m;
        }
        aim_ = aim;
        break;
      }
    }
    const auto k = skill_.run(ctx, robot, aim, shoot_order(cfg, speed));
    return apply_rules(ctx, robot, Result{k.intent, kick_status(k, Status::kSucceeded)},
                       AreaRule::kFieldRobot);
  }

 private:
  BallSkill skill_;
  std::optional<Vec2> aim_;
};

// charge_ball: straight through the ball at their goal with the kicker armed, loose alignment.
class ChargeBall final : public TacticWith<ChargeBall, NoParams> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return "charge_ball"; }
  bool active() const override { return true; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    return time_to_ball_s(ctx, robot, ctx.world.field.their_goal_center());
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const ShootConfig& s = ctx.config.shoot;
    KickOrder order = shoot_order(ctx.config, s.kick_speed_mps);
    order.aim_tolerance_rad = s.charge_aim_tolerance_rad;
    order.lateral_tolerance_m = s.charge_lateral_tolerance_m;
    order.abort_heading_rad = s.charge_abort_heading_rad;
    order.abort_lateral_m = s.charge_abort_lateral_m;
    order.run_speed_mps = ctx.config.robot.max_speed_mps;
    const auto k = skill_.run(ctx, robot, ctx.world.field.their_goal_center(), order);
    return apply_rules(ctx, robot, Result{k.intent, kick_status(k, Status::kSucceeded)},
                       AreaRule::kFieldRobot);
  }

 private:
  BallSkill skill_;
};

// pass <role>: kick to the receiver's front at a speed that arrives at pass.arrival_speed_mps.
// (Active, fixing the 2002 release's oversight, §1.10 #6.) In normal play, with pass.max_wait_s
// > 0, the pass waits for its lane (PassConfig): it holds the ball until the ball would be ahead
// of every opponent all the way (evaluation.h pass_lead_s), at most max_wait_s.
class Pass final : public TacticWith<Pass, int> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return "pass"; }
  bool active() const override { return true; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    const world::RobotState* mate = teammate(ctx, p_);
    return time_to_ball_s(ctx, robot,
                          mate ? mate->pose.pos_m : ctx.world.field.their_goal_center());
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const TacticsConfig& cfg = ctx.config;
    const world::RobotState* mate = teammate(ctx, p_);
    if (!mate && !skill_.kicked()) {
      Intent hold = go_to_pose(robot.pose);
      return apply_rules(ctx, robot, Result{hold, Status::kFailed}, AreaRule::kFieldRobot);
    }
    const Vec2 ball = ctx.world.ball.pos_m;
    Vec2 aim = mate ? mate->pose.pos_m : ball;
    if (mate) {
      const double reach = cfg.robot.front_distance_m + cfg.common.ball_radius_m + cfg.pass.lead_m;
      aim = mate->pose.pos_m + unit_vector(facing(mate->pose.pos_m, ball)) * reach;
    }
    const double d = (aim - ball).norm();
    const double v = std::clamp(std::sqrt(cfg.pass.arrival_speed_mps * cfg.pass.arrival_speed_mps +
                                          2.0 * cfg.common.ball_rolling_decel_mps2 * d),
                                cfg.pass.min_kick_speed_mps, cfg.pass.max_kick_speed_mps);
    std::optional<KickOrder> order = shoot_order(cfg, v);
    order->aim_tolerance_rad = cfg.pass.aim_tolerance_rad;
    order->lateral_tolerance_m = cfg.pass.lateral_tolerance_m;
    order->again_after_s = -1.0;  // the receiver has it now
    std::optional<bool> safe;     // the flat lane's safety this frame, once asked (flat_safe)
    // Until the kicker is armed, chip when that is the way (kept through the kick run).
    if (mate && !committed_ && !skill_.kicked()) chip_ = chip_plan(ctx, aim, v, safe);
    if (chip_) {
      order->speed_mps = chip_->speed_mps;
      order->chip = true;
    } else if (mate && !kick_now(ctx, aim, v, safe)) {
      order.reset();  // hold it, facing the receiver
    }
    const auto k = skill_.run(ctx, robot, aim, order);
    committed_ = k.committed;
    return apply_rules(ctx, robot, Result{k.intent, kick_status(k, Status::kCompleted)},
                       AreaRule::kFieldRobot);
  }

 private:
  // Whether to kick now: always for a pass begun at a restart (the kicker may not hold the ball
  // and touch it again) and without pass.max_wait_s; else once the lane is safe, the kicker
  // already armed, or max_wait_s after the ball was first held.
  bool kick_now(const Context& ctx, const Vec2& aim, double speed_mps, std::optional<bool>& safe) {
    const PassConfig& p = ctx.config.pass;
    if (!ctx.world.game.running()) restart_ = true;
    if (p.max_wait_s <= 0.0 || restart_ || committed_ || skill_.kicked()) return true;
    const double now = ctx.world.t_s;
    if (holding_since_t_s_ < 0.0 && skill_.phase() == BallSkill::Phase::kHolding)
      holding_since_t_s_ = now;
    if (holding_since_t_s_ >= 0.0 && now - holding_since_t_s_ >= p.max_wait_s) return true;
    return flat_safe(ctx, aim, speed_mps, safe);
  }
  // The flat pass would be pass.safe_lead_s ahead of every opponent all the way; `safe` keeps
  // the answer for the rest of the frame.
  static bool flat_safe(const Context& ctx, const Vec2& aim, double speed_mps,
                        std::optional<bool>& safe) {
    if (!safe) {
      const double touch = ctx.config.robot.radius_m + ctx.config.common.ball_radius_m;
      safe =
          pass_lead_s(ctx.world.ball.pos_m, aim, speed_mps,
                      ctx.config.common.ball_rolling_decel_mps2, ctx.world.them, ctx.config.robot,
                      touch, ctx.config.pass.opponent_reaction_s) >= ctx.config.pass.safe_lead_s;
    }
    return *safe;
  }
  // A chip over the opponent on the way, when the robot has a chipper and the flat pass is not
  // safe (PassConfig::chip_over_blockers).
  static std::optional<ChipPlan> chip_plan(const Context& ctx, const Vec2& aim, double speed_mps,
                                           std::optional<bool>& safe) {
    const TacticsConfig& cfg = ctx.config;
    if (!cfg.pass.chip_over_blockers || cfg.robot.max_chip_speed_mps <= 0.0) return std::nullopt;
    if (flat_safe(ctx, aim, speed_mps, safe)) return std::nullopt;
    const Vec2 ball = ctx.world.ball.pos_m;
    return chip_over(ball, aim, ctx.world.them, cfg.robot,
                     cfg.robot.radius_m + cfg.common.ball_radius_m, cfg.pass.chip_clearance_m,
                     (aim - ball).norm() + cfg.pass.chip_max_beyond_m);
  }

  BallSkill skill_;
  std::optional<ChipPlan> chip_;     // this pass is a chip
  double holding_since_t_s_ = -1.0;  // when the skill first held the ball (world time)
  bool committed_ = false;           // the kicker was armed last frame: keep the order
  bool restart_ = false;             // run before normal play: a restart's kick
};

// clear: kick the ball upfield, at the widest open point of the far end line.
class Clear final : public TacticWith<Clear, NoParams> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return "clear"; }
  bool active() const override { return true; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    return time_to_ball_s(ctx, robot, ctx.world.field.their_goal_center());
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const auto k = step(ctx, robot, skill_, aim_);
    return apply_rules(ctx, robot, Result{k.intent, kick_status(k, Status::kCompleted)},
                       AreaRule::kFieldRobot);
  }
  // Shared with active_def.
  static BallSkill::Out step(const Context& ctx, const world::RobotState& robot, BallSkill& skill,
                             std::optional<Vec2>& aim) {
    const TacticsConfig& cfg = ctx.config;
    if (!aim || skill.phase() == BallSkill::Phase::kApproach)
      aim = far_end_line_aim(ctx, robot).point_m;
    KickOrder order = shoot_order(cfg, cfg.clear.kick_speed_mps);
    order.aim_tolerance_rad = cfg.clear.aim_tolerance_rad;
    order.lateral_tolerance_m = cfg.clear.lateral_tolerance_m;
    const double scale = cfg.clear.abort_tolerance_scale;
    order.abort_heading_rad =
        std::max(order.abort_heading_rad, scale * cfg.clear.aim_tolerance_rad);
    order.abort_lateral_m = std::max(order.abort_lateral_m, scale * cfg.clear.lateral_tolerance_m);
    return skill.run(ctx, robot, *aim, order);
  }

 private:
  BallSkill skill_;
  std::optional<Vec2> aim_;
};

// steal [coord]: get the ball onto the dribbler, facing the coordinate (default: their goal).
class Steal final : public TacticWith<Steal, std::optional<play::Coordinate>> {
 public:
  explicit Steal(std::optional<play::Coordinate> c) : TacticWith(std::move(c)) {
    if (p_) face_ = PointValue(*p_);
  }
  std::string_view name() const override { return "steal"; }
  bool active() const override { return true; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    const Vec2 t = face_ ? face_->peek(ctx.world) : ctx.world.field.their_goal_center();
    return time_to_ball_s(ctx, robot, t);
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const auto k = step(ctx, robot, skill_, face_);
    return apply_rules(ctx, robot,
                       Result{k.intent, k.holding ? Status::kCompleted : Status::kInProgress},
                       AreaRule::kFieldRobot);
  }
  static BallSkill::Out step(const Context& ctx, const world::RobotState& robot, BallSkill& skill,
                             std::optional<PointValue>& face) {
    const Vec2 t = face ? face->get(ctx.world) : ctx.world.field.their_goal_center();
    return skill.run(ctx, robot, t, std::nullopt);
  }

 private:
  BallSkill skill_;
  std::optional<PointValue> face_;
};

// active_def [coord]: clear when the ball is on our side (behind clear.active_def_clear_x_m,
// with hysteresis), steal otherwise.
class ActiveDef final : public TacticWith<ActiveDef, std::optional<play::Coordinate>> {
 public:
  explicit ActiveDef(std::optional<play::Coordinate> c) : TacticWith(std::move(c)) {
    if (p_) face_ = PointValue(*p_);
  }
  std::string_view name() const override { return "active_def"; }
  bool active() const override { return true; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    return time_to_ball_s(ctx, robot, ctx.world.field.their_goal_center());
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const auto& c = ctx.config.clear;
    const double x = ctx.world.ball.pos_m.x();
    const bool was = clearing_;
    if (clearing_ && x > c.active_def_clear_x_m + c.active_def_hysteresis_m) clearing_ = false;
    if (!clearing_ && x < c.active_def_clear_x_m - c.active_def_hysteresis_m) clearing_ = true;
    if (was != clearing_ && !committed_) skill_.reset();
    BallSkill::Out k;
    Status s = Status::kInProgress;
    if (clearing_) {
      k = Clear::step(ctx, robot, skill_, aim_);
      s = kick_status(k, Status::kCompleted);
    } else {
      k = Steal::step(ctx, robot, skill_, face_);
      s = k.holding ? Status::kCompleted : Status::kInProgress;
    }
    committed_ = k.committed;
    return apply_rules(ctx, robot, Result{k.intent, s}, AreaRule::kFieldRobot);
  }

 private:
  BallSkill skill_;
  std::optional<Vec2> aim_;
  std::optional<PointValue> face_;
  bool clearing_ = true;
  bool committed_ = false;
};

// receive_pass: meet the ball on its line, facing it, dribbler on. Completed with the ball on
// the front. A ball too slow to be a pass is collected like a loose ball (facing their goal).
class ReceivePass final : public TacticWith<ReceivePass, NoParams> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return "receive_pass"; }
  bool active() const override { return true; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    return time_to_ball_s(ctx, robot, ctx.world.field.their_goal_center());
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const auto rec = receive_ball(ctx, robot);
    if (rec.received)
      return apply_rules(ctx, robot, Result{rec.intent, Status::kCompleted}, AreaRule::kFieldRobot);
    const world::BallState& b = ctx.world.ball;
    const bool coming = b.vel_mps.norm() > ctx.config.receive.pass_min_speed_mps &&
                        b.vel_mps.dot(robot.pose.pos_m - b.pos_m) > 0.0;
    if (!coming) {
      // Not kicked yet: while a teammate is at the ball (the passer), wait where we are, facing
      // it. A ball nobody of ours is at is collected like a loose ball.
      bool mate_at_ball = false;
      const double near = ctx.config.robot.radius_m + ctx.config.receive.passer_near_ball_m;
      for (const auto& m : ctx.world.us)
        if (m.id != robot.id && (m.pose.pos_m - b.pos_m).norm() < near) mate_at_ball = true;
      if (!wait_at_) wait_at_ = robot.pose.pos_m;
      if (mate_at_ball) {
        collect_.reset();
        Intent in = go_to_pose({*wait_at_, facing(*wait_at_, b.pos_m)});
        in.dribbler = ctx.config.receive.dribbler;
        return apply_rules(ctx, robot, Result{in, Status::kInProgress}, AreaRule::kFieldRobot);
      }
      const auto k = collect_.run(ctx, robot, ctx.world.field.their_goal_center(), std::nullopt);
      return apply_rules(ctx, robot,
                         Result{k.intent, k.holding ? Status::kCompleted : Status::kInProgress},
                         AreaRule::kFieldRobot);
    }
    collect_.reset();
    return apply_rules(ctx, robot, Result{rec.intent, Status::kInProgress}, AreaRule::kFieldRobot);
  }

 private:
  BallSkill collect_;
  // Where it waits for the kick: where it stood when it first waited. (It used to follow the
  // interception point of any ball seen coming, and a one-frame velocity spike of a ball just
  // placed or touched, as the ball filter's first estimates give, moved it toward the ball for
  // good: in the pass-under-pressure scenario it walked into the marker.)
  std::optional<Vec2> wait_at_;
};

// receive_deflection: meet the ball facing (mostly) the best aim at their goal with the kicker
// armed: a one-touch shot. Completed once the ball has been touched and leaves toward the goal.
class ReceiveDeflection final : public TacticWith<ReceiveDeflection, NoParams> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return "receive_deflection"; }
  bool active() const override { return true; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    return time_to_ball_s(ctx, robot, ctx.world.field.their_goal_center());
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const TacticsConfig& cfg = ctx.config;
    const world::BallState& b = ctx.world.ball;
    const Obstacles obs = aim_obstacles(ctx, robot);
    const Aim aim = best_aim(b.pos_m, their_goal_target(ctx), obs.view());
    const Vec2 goal = ctx.world.field.their_goal_center();
    if (touched_ && b.vel_mps.dot(goal - b.pos_m) > 0.0 &&
        b.vel_mps.norm() > cfg.common.kick_detect_speed_mps)
      return apply_rules(ctx, robot, Result{go_to_pose(robot.pose), Status::kCompleted},
                         AreaRule::kFieldRobot);
    const auto rec = receive_ball(ctx, robot, aim.point_m, cfg.receive.deflect_kick_speed_mps);
    const double reach = cfg.robot.front_distance_m + cfg.common.ball_radius_m;
    if ((b.pos_m - robot.pose.pos_m).norm() < reach + cfg.receive.deflect_touch_m) touched_ = true;
    return apply_rules(ctx, robot, Result{rec.intent, Status::kInProgress}, AreaRule::kFieldRobot);
  }

 private:
  bool touched_ = false;
};

// The dribbling tactics: capture the ball facing the target, then carry it there.
enum class DribbleKind { kShoot, kRegion, kSpin, kPosition };
struct DribbleParams {
  DribbleKind kind = DribbleKind::kRegion;
  play::Region region;
  play::Coordinate point;
  std::optional<play::Direction> dir;
};
class Dribble final : public TacticWith<Dribble, DribbleParams> {
 public:
  explicit Dribble(DribbleParams p)
      : TacticWith(std::move(p)), region_(p_.region), point_(p_.point) {
    if (p_.dir) dir_ = DirectionValue(*p_.dir);
  }
  std::string_view name() const override {
    switch (p_.kind) {
      case DribbleKind::kShoot:
        return "dribble_to_shoot";
      case DribbleKind::kRegion:
        return "dribble_to_region";
      case DribbleKind::kSpin:
        return "spin_to_region";
      case DribbleKind::kPosition:
        return "dribble_to_position";
    }
    return "?";
  }
  bool active() const override { return true; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    Vec2 t;
    if (p_.kind == DribbleKind::kPosition) {
      t = point_.peek(ctx.world);
    } else {
      t = region_.peeked(ctx.world).center();
    }
    const double carry = (t - ctx.world.ball.pos_m).norm() / ctx.config.dribble.max_speed_mps;
    return time_to_ball_s(ctx, robot, t) + carry;
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const TacticsConfig& cfg = ctx.config;
    const world::World& w = ctx.world;
    Pose2 goal;
    if (p_.kind == DribbleKind::kPosition) {
      goal.pos_m = point_.get(w);
      goal.theta_rad =
          dir_ ? dir_->get(w, goal.pos_m) : facing(goal.pos_m, w.field.their_goal_center());
    } else {
      region_.update(w);
      goal.pos_m = p_.kind == DribbleKind::kShoot ? shoot_spot(ctx, robot) : region_.center();
      goal.theta_rad = facing(goal.pos_m, w.field.their_goal_center());
    }
    // Where the robot's centre must be for the BALL to be at the goal point.
    const double reach = cfg.robot.front_distance_m + cfg.common.ball_radius_m;
    const auto k = skill_.run(ctx, robot, goal.pos_m, std::nullopt);
    if (!k.holding)
      return apply_rules(ctx, robot, Result{k.intent, Status::kInProgress}, AreaRule::kFieldRobot);
    const bool in_region = p_.kind != DribbleKind::kPosition && region_.contains(w.ball.pos_m);
    if ((p_.kind == DribbleKind::kRegion || p_.kind == DribbleKind::kSpin) && in_region)
      return apply_rules(ctx, robot, Result{dribble_to(ctx, robot, robot.pose), Status::kCompleted},
                         AreaRule::kFieldRobot);
    // Facing the way it carries the ball until close, then the goal heading.
    const Vec2 to = goal.pos_m - w.ball.pos_m;
    const DribbleConfig& dc = cfg.dribble;
    double heading = to.norm() > dc.face_goal_within_m ? angle_of(to) : goal.theta_rad;
    if (p_.kind == DribbleKind::kSpin && to.norm() < dc.spin_within_m) {
      // Spin the ball off into the region: turn at the dribbler's safe rate.
      heading =
          robot.pose.theta_rad +
          std::copysign(dc.held_turn_step_rad, angle_diff(goal.theta_rad, robot.pose.theta_rad));
    }
    const Pose2 centre{goal.pos_m - unit_vector(heading) * reach, heading};
    Intent in = dribble_to(ctx, robot, centre);
    Status s = Status::kInProgress;
    if (p_.kind == DribbleKind::kPosition || p_.kind == DribbleKind::kShoot) {
      if ((w.ball.pos_m - goal.pos_m).norm() <= cfg.common.position_tolerance_m &&
          (p_.kind == DribbleKind::kShoot || !dir_ ||
           std::abs(angle_diff(goal.theta_rad, robot.pose.theta_rad)) <
               cfg.common.heading_tolerance_rad))
        s = Status::kCompleted;
    }
    return apply_rules(ctx, robot, Result{in, s}, AreaRule::kFieldRobot);
  }

 private:
  // dribble_to_shoot: the region point with the widest open angle at their goal (with
  // hysteresis on the current spot).
  Vec2 shoot_spot(const Context& ctx, const world::RobotState& robot) {
    const Obstacles obs = aim_obstacles(ctx, robot);
    const Segment goal = their_goal_target(ctx);
    const int n = ctx.config.dribble.shoot_region_samples;
    Vec2 best = region_.center();
    double best_a = best_aim(best, goal, obs.view()).open_angle_rad;
    for (int i = 0; i < n; ++i) {
      const Vec2 p = region_.sample(i, n);
      const double a = best_aim(p, goal, obs.view()).open_angle_rad;
      if (a > best_a) {
        best_a = a;
        best = p;
      }
    }
    if (spot_ && region_.contains(*spot_)) {
      const double cur = best_aim(*spot_, goal, obs.view()).open_angle_rad;
      if (best_a < cur * (1.0 + ctx.config.position.switch_gain)) best = *spot_;
    }
    spot_ = best;
    return best;
  }

  BallSkill skill_;
  RegionValue region_;
  PointValue point_;
  std::optional<DirectionValue> dir_;
  std::optional<Vec2> spot_;
};

// place_ball [coord]: our BALL_PLACEMENT (the executor runs it for the placer; default target:
// the referee's). A phase table, as the ball skill's:
//   fetch:   the ball skill, lined up toward the target, until the ball is on the front;
//   carry:   dribble it (dribble.yaml's speed and turn limits) until the ball is within
//            kPlacedWithin_m of the target and the robot nearly still; the ball lost -> fetch;
//   release: dribbler off, standing, for kReleaseS (the ball settles on the floor);
//   back:    straight back, slowly, to kBackOffGap_m between the body and the ball (the rules ask
//            for 0.05 m; the next command then asks for 0.5 m) -> Completed, standing there.
// The ball rolled off the target (farther than kLostFrom_m) at any point after fetch -> fetch.
class PlaceBall final : public TacticWith<PlaceBall, std::optional<play::Coordinate>> {
 public:
  enum class Phase { kFetch, kCarry, kRelease, kBack, kDone };

  explicit PlaceBall(std::optional<play::Coordinate> c) : TacticWith(std::move(c)) {
    if (p_) point_ = PointValue(*p_);
  }
  std::string_view name() const override { return "place_ball"; }
  bool active() const override { return true; }
  double estimated_time_s(const Context& ctx, const world::RobotState& robot) const override {
    const Vec2 t = target(ctx.world);
    const double carry = (t - ctx.world.ball.pos_m).norm() / ctx.config.dribble.max_speed_mps;
    return time_to_ball_s(ctx, robot, t) + carry;
  }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    const TacticsConfig& cfg = ctx.config;
    const world::World& w = ctx.world;
    const Vec2 goal = point_ ? point_->get(w) : target(w);
    const double reach = cfg.robot.front_distance_m + cfg.common.ball_radius_m;
    const double ball_off_m = (w.ball.pos_m - goal).norm();
    if (phase_ != Phase::kFetch && phase_ != Phase::kCarry && ball_off_m > kLostFrom_m) {
      phase_ = Phase::kFetch;
      skill_.reset();
    }
    const bool holding = ball_on_front(robot, w.ball, cfg, cfg.capture.on_front_tolerance_m);
    if (phase_ == Phase::kCarry && !holding) phase_ = Phase::kFetch;
    if (phase_ == Phase::kFetch) {
      const auto k = skill_.run(ctx, robot, goal, std::nullopt);
      if (!k.holding)
        return apply_rules(ctx, robot, Result{k.intent, Status::kInProgress}, AreaRule::kPlacer);
      phase_ = Phase::kCarry;
      heading_rad_ = robot.pose.theta_rad;
    }
    Intent in;
    Status status = Status::kInProgress;
    switch (phase_) {
      case Phase::kFetch:
        break;
      case Phase::kCarry: {
        // Facing the way it carries the ball until close, then that heading kept (the carry
        // direction of a ball already at the target means nothing).
        const Vec2 to = goal - w.ball.pos_m;
        if (to.norm() > cfg.dribble.face_goal_within_m) heading_rad_ = angle_of(to);
        in = dribble_to(ctx, robot, {goal - unit_vector(heading_rad_) * reach, heading_rad_});
        if (ball_off_m < kPlacedWithin_m && robot.vel_mps.norm() < kStillSpeed_mps) {
          phase_ = Phase::kRelease;
          since_t_s_ = w.t_s;
        }
        break;
      }
      case Phase::kRelease:
        in = go_to_pose(robot.pose);
        in.avoid_ball = false;
        in.dribbler = 0.0;
        if (w.t_s - since_t_s_ >= kReleaseS) {
          phase_ = Phase::kBack;
          back_from_m_ = w.ball.pos_m;
        }
        break;
      case Phase::kBack:
      case Phase::kDone: {
        Vec2 away = robot.pose.pos_m - back_from_m_;
        if (away.norm() < 1e-6) away = -unit_vector(robot.pose.theta_rad);
        const double gap_m = cfg.robot.radius_m + cfg.common.ball_radius_m + kBackOffGap_m;
        const Pose2 back{back_from_m_ + away.normalized() * gap_m, robot.pose.theta_rad};
        in = go_to_pose(back);
        in.avoid_ball = false;  // straight back, not around it
        in.max_speed_mps = kBackSpeed_mps;
        if (phase_ == Phase::kBack && at_pose(robot, back, cfg.common.position_tolerance_m))
          phase_ = Phase::kDone;
        if (phase_ == Phase::kDone) status = Status::kCompleted;
        break;
      }
    }
    return apply_rules(ctx, robot, Result{in, status}, AreaRule::kPlacer);
  }
  [[nodiscard]] Phase phase() const { return phase_; }

 private:
  // The referee's target, or (none given) where the ball is: nothing to carry.
  static Vec2 target(const world::World& w) {
    return w.game.placement_target_m.value_or(w.ball.pos_m);
  }

  // The rules' tolerance is 0.15 m: released well within it, the ball's roll-off and the
  // tracking noise stay inside.
  static constexpr double kPlacedWithin_m = 0.05;
  static constexpr double kLostFrom_m = 0.12;
  static constexpr double kStillSpeed_mps = 0.1;
  static constexpr double kReleaseS = 0.3;
  // Twice the rules' 0.05 m, for tracking noise on both the robot and the ball.
  static constexpr double kBackOffGap_m = 0.1;
  static constexpr double kBackSpeed_mps = 0.5;

  BallSkill skill_;
  std::optional<PointValue> point_;
  Phase phase_ = Phase::kFetch;
  double heading_rad_ = 0.0;
  double since_t_s_ = 0.0;
  Vec2 back_from_m_{0.0, 0.0};
};

}  // namespace

std::unique_ptr<Tactic> make_ball_tactic(const play::TacticCall& call) {
  const std::string& n = call.name;
  if (n == "shoot") {
    ShootParams p;
    if (const auto* m = param(call, 0, K::kKeyword))
      p.mode = play::shoot_mode(m->keyword).value_or(play::ShootMode::kAim);
    if (const auto* r = param(call, 1, K::kRole)) p.role = r->integer;
    return std::make_unique<Shoot>(p);
  }
  if (n == "charge_ball") return std::make_unique<ChargeBall>(NoParams{});
  if (n == "pass") {
    const auto* r = param(call, 0, K::kRole);
    return std::make_unique<Pass>(r ? r->integer : -1);
  }
  if (n == "clear") return std::make_unique<Clear>(NoParams{});
  auto opt_coord = [&]() -> std::optional<play::Coordinate> {
    if (const auto* c = param(call, 0, K::kCoordinate)) return c->coordinate;
    return std::nullopt;
  };
  if (n == "steal") return std::make_unique<Steal>(opt_coord());
  if (n == "active_def") return std::make_unique<ActiveDef>(opt_coord());
  if (n == "receive_pass") return std::make_unique<ReceivePass>(NoParams{});
  if (n == "receive_deflection") return std::make_unique<ReceiveDeflection>(NoParams{});
  auto dribble = [&](DribbleKind kind) {
    DribbleParams p;
    p.kind = kind;
    if (const auto* r = param(call, 0, K::kRegion)) p.region = r->region;
    if (const auto* c = param(call, 0, K::kCoordinate)) p.point = c->coordinate;
    if (const auto* d = param(call, 1, K::kDirection)) p.dir = d->direction;
    return std::make_unique<Dribble>(p);
  };
  if (n == "dribble_to_shoot") return dribble(DribbleKind::kShoot);
  if (n == "dribble_to_region") return dribble(DribbleKind::kRegion);
  if (n == "spin_to_region") return dribble(DribbleKind::kSpin);
  if (n == "dribble_to_position") return dribble(DribbleKind::kPosition);
  if (n == "place_ball") return std::make_unique<PlaceBall>(opt_coord());
  return nullptr;
}

}  // namespace playmaker::tactics
