// stop, brick, velocity, success, complete and the calibration tactics.

#include <cmath>
#include <string>

#include "factories.h"
#include "tactic_base.h"

namespace playmaker::tactics {
namespace {

// stop: brake to rest where it is. brick: the paper's defender that does not move (the same
// Intent; a separate name so the experiment's plays read as the paper does).
class Stop final : public TacticWith<Stop, std::string> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return p_; }
  bool active() const override { return false; }
  double estimated_time_s(const Context&, const world::RobotState&) const override { return 0.0; }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    return apply_rules(ctx, robot, Result{Intent{}, Status::kInProgress}, AreaRule::kFieldRobot);
  }
};

// velocity vx vy va: a fixed attack-frame velocity (m/s, rad/s).
struct VelocityParams {
  play::FieldLength vx, vy;  // per second; a field length per second is resolved every run
  double angular_radps = 0.0;
};
class Velocity final : public TacticWith<Velocity, VelocityParams> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return "velocity"; }
  bool active() const override { return false; }
  double estimated_time_s(const Context&, const world::RobotState&) const override { return 0.0; }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    Intent in;
    in.mode = Intent::Mode::kVelocity;
    in.vel_mps = Vec2(p_.vx.on(ctx.world.field), p_.vy.on(ctx.world.field));
    in.angular_radps = p_.angular_radps;
    return apply_rules(ctx, robot, Result{in, Status::kInProgress}, AreaRule::kFieldRobot);
  }
};

// success / complete: report at once (the play's sequence advances), standing still.
struct ReportParams {
  std::string name;
  Status status = Status::kSucceeded;
};
class Report final : public TacticWith<Report, ReportParams> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return p_.name; }
  bool active() const override { return true; }
  double estimated_time_s(const Context&, const world::RobotState&) const override { return 0.0; }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    return apply_rules(ctx, robot, Result{Intent{}, p_.status}, AreaRule::kFieldRobot);
  }
};

// The calibration tactics of the 2002 release, as simple open-loop patterns on one robot:
// latency and test_step: a 0.5 m/s step forward for 1 s then stop (the latency is read off the
// log); test_ramp: forward speed ramping at 0.5 m/s^2 up to the robot's limit; test_kick: kick
// at the ball from where it stands; test_dribbler: the dribbler on, standing still.
class Calibration final : public TacticWith<Calibration, std::string> {
 public:
  using TacticWith::TacticWith;
  std::string_view name() const override { return p_; }
  bool active() const override { return false; }
  double estimated_time_s(const Context&, const world::RobotState&) const override { return 0.0; }
  Result run(const Context& ctx, const world::RobotState& robot) override {
    if (start_t_s_ < 0.0) start_t_s_ = ctx.world.t_s;
    const double t = ctx.world.t_s - start_t_s_;
    Intent in;
    const Vec2 fwd = unit_vector(robot.pose.theta_rad);
    if (p_ == "latency" || p_ == "test_step") {
      if (t < 1.0) {
        in.mode = Intent::Mode::kVelocity;
        in.vel_mps = fwd * 0.5;
      }
    } else if (p_ == "test_ramp") {
      in.mode = Intent::Mode::kVelocity;
      in.vel_mps = fwd * std::min(ctx.config.robot.max_speed_mps, 0.5 * t);
    } else if (p_ == "test_kick") {
      KickOrder order;
      order.speed_mps = ctx.config.shoot.kick_speed_mps;
      const auto out = kick_.run(ctx, robot, robot.pose.pos_m + fwd * 10.0, order);
      in = out.intent;
    } else {  // test_dribbler
      in.dribbler = 1.0;
    }
    return apply_rules(ctx, robot, Result{in, Status::kInProgress}, AreaRule::kFieldRobot);
  }

 private:
  double start_t_s_ = -1.0;
  BallSkill kick_;
};

}  // namespace

std::unique_ptr<Tactic> make_simple_tactic(const play::TacticCall& call) {
  using K = play::Param::Kind;
  const std::string& n = call.name;
  if (n == "stop" || n == "brick") return std::make_unique<Stop>(n);
  if (n == "velocity") {
    VelocityParams p;
    if (const auto* a = param(call, 0, K::kLength)) p.vx = a->length();
    if (const auto* a = param(call, 1, K::kLength)) p.vy = a->length();
    if (const auto* a = param(call, 2, K::kNumber)) p.angular_radps = a->number;
    return std::make_unique<Velocity>(p);
  }
  if (n == "success") return std::make_unique<Report>(ReportParams{n, Status::kSucceeded});
  if (n == "complete") return std::make_unique<Report>(ReportParams{n, Status::kCompleted});
  if (n == "latency" || n == "test_step" || n == "test_ramp" || n == "test_kick" ||
      n == "test_dribbler")
    return std::make_unique<Calibration>(n);
  return nullptr;
}

}  // namespace playmaker::tactics
