#include "frame_record.h"

#include <cmath>
#include <cstdint>

#include "playmaker/world/predicates.h"
#include "playmaker_frame.pb.h"

namespace playmaker::app {
namespace {

namespace pb = playmaker::log;

// Metres (or m/s, rad, rad/s) to the record's thousandths (or hundredths), saturated.
std::int32_t scaled(double v, double scale) {
  const double x = std::round(v * scale);
  if (!(x > -2e9)) return -2'000'000'000;  // also NaN
  if (x > 2e9) return 2'000'000'000;
  return static_cast<std::int32_t>(x);
}

std::int32_t milli(double v) {
  return scaled(v, 1000.0);
}

// A position in mm.
void set(pb::Point* p, const Vec2& v) {
  if (const std::int32_t x = milli(v.x()); x != 0) p->set_x(x);
  if (const std::int32_t y = milli(v.y()); y != 0) p->set_y(y);
}

// A velocity in cm/s (or a position in cm).
void set_cm(pb::Point* p, const Vec2& v) {
  if (const std::int32_t x = scaled(v.x(), 100.0); x != 0) p->set_x(x);
  if (const std::int32_t y = scaled(v.y(), 100.0); y != 0) p->set_y(y);
}

void record_robot(pb::RobotFrame* rf, const world::RobotState& r, const TickTrace& trace,
                  const TeamCommands& commands) {
  rf->set_id(r.id);
  set(rf->mutable_pos(), r.pose.pos_m);
  rf->set_theta_crad(scaled(r.pose.theta_rad, 100.0));
  set_cm(rf->mutable_vel_cmps(), r.vel_mps);
  if (!r.visible) rf->set_unseen(true);
  for (const RobotTrace& t : trace.robots) {
    if (t.id != r.id) continue;
    if (t.role_index >= 0) rf->set_role_index(t.role_index);
    if (!t.tactic.empty()) rf->set_tactic(t.tactic);
    set_cm(rf->mutable_target_cm(), t.intent.target.pos_m);
    // Left out when it is the target itself (a straight path).
    if (scaled(t.waypoint_m.x(), 100.0) != scaled(t.intent.target.pos_m.x(), 100.0) ||
        scaled(t.waypoint_m.y(), 100.0) != scaled(t.intent.target.pos_m.y(), 100.0))
      set_cm(rf->mutable_next_waypoint_cm(), t.waypoint_m);
  }
  for (const RobotCommand& c : commands.robots) {
    if (c.id != r.id) continue;
    if (const auto v = scaled(c.vel_robot_mps.x(), 100.0); v != 0) rf->set_cmd_vx_cmps(v);
    if (const auto v = scaled(c.vel_robot_mps.y(), 100.0); v != 0) rf->set_cmd_vy_cmps(v);
    if (const auto v = scaled(c.angular_radps, 100.0); v != 0) rf->set_cmd_w_cradps(v);
    if (const auto v = scaled(c.kick_speed_mps, 100.0); v != 0) rf->set_kick_cmps(v);
    if (const auto v = static_cast<std::int32_t>(std::lround(100.0 * c.dribbler)); v != 0)
      rf->set_dribbler_percent(v);
    if (c.halt) rf->set_halt(true);
  }
}

}  // namespace

std::string encode_frame_record(const Controller& controller, const TeamCommands& commands,
                                double tick_s) {
  const world::World& w = controller.world();
  const TickTrace& trace = controller.trace();
  pb::TeamFrame f;
  f.set_team(std::string(to_string(w.our_color)));
  f.set_t_us(static_cast<std::int64_t>(std::llround(w.t_s * 1e6)));
  f.set_tick_10us(static_cast<std::int32_t>(std::lround(std::min(tick_s, 1000.0) * 1e5)));
  f.set_game_phase(std::string(world::to_string(w.game.phase)));
  if (w.game.our_score != 0) f.set_our_score(w.game.our_score);
  if (w.game.their_score != 0) f.set_their_score(w.game.their_score);
  std::uint32_t holds = 0;
  for (std::size_t i = 0; i < world::kPredicates.size() && i < 32; ++i) {
    const world::PredicateInfo& p = world::kPredicates[i];
    if (p.arg == world::PredicateArg::kNone && world::evaluate(p.predicate, w)) holds |= 1u << i;
  }
  f.set_predicates(holds);
  if (!trace.play.empty()) f.set_play(trace.play);
  if (trace.step != 0) f.set_step(trace.step);
  if (trace.vision_stale) f.set_vision_stale(true);
  if (w.ball.valid) {
    set(f.mutable_ball(), w.ball.pos_m);
    set_cm(f.mutable_ball_vel_cmps(), w.ball.vel_mps);
  }
  for (const world::RobotState& r : w.us) record_robot(f.add_us(), r, trace, commands);
  for (const world::RobotState& r : w.them) {
    pb::OpponentFrame* of = f.add_them();
    of->set_id(r.id);
    set_cm(of->mutable_pos_cm(), r.pose.pos_m);  // hundredths: cm
  }
  return f.SerializeAsString();
}

}  // namespace playmaker::app
