#include "tactic_loop.h"

#include <algorithm>
#include <cmath>

#include "playmaker/core/motion_profile.h"

namespace playmaker::scenarios {

TacticLoop::TacticLoop(const sim::SimConfig& sim_config, const FieldGeometry& field,
                       const RobotModel& robot, std::uint64_t seed, tactics::TacticsConfig tactics,
                       LoopSettings settings)
    : sim_(sim_config, field, robot, seed),
      field_(field),
      robot_(robot),
      tactics_(std::move(tactics)),
      settings_(settings),
      rng_(seed ^ 0x5eedULL) {
  tactics_.robot = robot;
}

void TacticLoop::add(TeamColor team, int id, const Pose2& pose_field,
                     std::unique_ptr<tactics::Tactic> tactic, int role_index) {
  sim_.add_robot(team, id, pose_field);
  members_.push_back(Member{team, id, role_index, std::move(tactic), {}, false});
}

void TacticLoop::set_tactic(TeamColor team, int id, std::unique_ptr<tactics::Tactic> tactic) {
  for (auto& m : members_)
    if (m.team == team && m.id == id) {
      m.tactic = std::move(tactic);
      m.has_result = false;
    }
}

const world::World& TacticLoop::world(TeamColor team) const {
  return team == TeamColor::kBlue ? blue_world_ : yellow_world_;
}

const tactics::Result* TacticLoop::result(TeamColor team, int id) const {
  for (const auto& m : members_)
    if (m.team == team && m.id == id && m.has_result) return &m.last;
  return nullptr;
}

world::World TacticLoop::make_world(TeamColor team) {
  // Blue attacks +x (the simulator's default: blue defends -x); yellow's attack frame is the
  // field turned by half a turn.
  const bool flip = team == TeamColor::kYellow;
  auto p = [&](const Vec2& v) { return flip ? Vec2(-v) : v; };
  auto th = [&](double a) { return flip ? wrap_angle(a + kPi) : a; };
  const sim::TruthState truth = sim_.truth();
  world::World w;
  w.t_s = truth.t_s;
  w.field = field_;
  w.our_color = team;
  w.game.phase = settings_.phase;
  w.ball.pos_m = p(truth.ball.pos_m) +
                 Vec2(rng_.gaussian(settings_.pos_noise_m), rng_.gaussian(settings_.pos_noise_m));
  w.ball.vel_mps = p(truth.ball.vel_mps);
  w.ball.valid = w.ball.visible = true;
  w.high_level.ball_threshold_m = w.ball.pos_m;
  for (const auto& r : truth.robots) {
    world::RobotState s;
    s.id = r.id;
    s.pose.pos_m = p(r.pose.pos_m) +
                   Vec2(rng_.gaussian(settings_.pos_noise_m), rng_.gaussian(settings_.pos_noise_m));
    s.pose.theta_rad = th(r.pose.theta_rad) + rng_.gaussian(settings_.heading_noise_rad);
    s.vel_mps = p(r.vel_mps);
    s.angular_radps = r.angular_radps;
    s.visible = true;
    s.has_ball = r.has_ball;
    (r.team == team ? w.us : w.them).push_back(s);
  }
  return w;
}

RobotCommand TacticLoop::drive(const world::World& w, const world::RobotState& r,
                               const tactics::Intent& in) const {
  RobotCommand c;
  c.id = r.id;
  c.kick_speed_mps = in.kick_speed_mps;
  c.chip = in.chip;
  c.dribbler = in.dribbler;
  const double dt = sim_.config().physics.frame_dt_s;
  Vec2 v_field{0.0, 0.0};
  double w_radps = 0.0;
  switch (in.mode) {
    case tactics::Intent::Mode::kStop:
      break;
    case tactics::Intent::Mode::kVelocity:
      v_field = in.vel_mps;
      w_radps = in.angular_radps;
      break;
    case tactics::Intent::Mode::kPosition: {
      const double vmax = in.max_speed_mps > 0.0 ? std::min(in.max_speed_mps, robot_.max_speed_mps)
                                                 : robot_.max_speed_mps;
      // Brake at 80 % of the limit: the margin absorbs the one-frame command delay.
      const double a = 0.8 * robot_.max_accel_mps2;
      Vec2 goal = in.target.pos_m;
      double arrive = in.target_vel_mps.norm();
      // One detour point beside the ball when the straight line would hit it.
      const double keep =
          robot_.radius_m + tactics_.common.ball_radius_m + std::max(0.03, in.ball_clearance_m);
      if ((in.avoid_ball || in.ball_clearance_m > 0.0) && w.ball.valid &&
          (goal - w.ball.pos_m).norm() > keep &&
          distance(Segment{r.pose.pos_m, goal}, w.ball.pos_m) < keep &&
          (r.pose.pos_m - w.ball.pos_m).norm() > 0.5 * keep) {
        const Vec2 dir = (goal - r.pose.pos_m).normalized();
        const double side = cross(dir, w.ball.pos_m - r.pose.pos_m) > 0.0 ? -1.0 : 1.0;
        goal = w.ball.pos_m + perp(dir) * side * (keep + 0.05);
        arrive = vmax;
      }
      // Nor around the defense areas: a field robot whose straight line would cross one goes
      // by the nearer front corner first.
      if (!in.may_enter_our_defense_area) {
        for (const bool ours : {true, false}) {
          const Rect real = ours ? field_.our_defense_area() : field_.their_defense_area();
          const Rect area = real.grown(robot_.radius_m + 0.01);
          if (area.contains(goal) || !touches(Segment{r.pose.pos_m, goal}, area)) continue;

          const Rect out = area.grown(0.04);
          const double fx = ours ? out.max.x() : out.min.x();
          const Vec2 c1{fx, out.min.y()}, c2{fx, out.max.y()};
          auto via = [&](const Vec2& c) { return (c - r.pose.pos_m).norm() + (goal - c).norm(); };
          goal = via(c1) < via(c2) ? c1 : c2;
          arrive = 0.5 * vmax;
        }
      }
      const Vec2 e = goal - r.pose.pos_m;
      const double d = e.norm();
      double speed = std::min(vmax, std::sqrt(arrive * arrive + 2.0 * a * d));
      if (arrive < 1e-3) speed = std::min(speed, 6.0 * d);  // a proportional last centimetres
      Vec2 v_des = d > 1e-5 ? Vec2(e / d * speed) : Vec2(0.0, 0.0);
      // And never faster toward a defense area than it can brake (at half the acceleration
      // limit, leaving the rest for steering) before touching it.
      auto limit_toward_areas = [&](Vec2& v) {
        if (in.may_enter_our_defense_area) return;
        for (const Rect& real : {field_.our_defense_area(), field_.their_defense_area()}) {
          const Vec2 q = closest_point(real, r.pose.pos_m);
          const Vec2 off = r.pose.pos_m - q;
          if (off.norm() < 1e-6) continue;
          const Vec2 n = off.normalized();
          const double gap = std::max(0.0, off.norm() - robot_.radius_m - 0.005);
          const double v_in_max = std::sqrt(robot_.max_accel_mps2 * gap);
          const double v_in = -v.dot(n);
          if (v_in > v_in_max) v += n * (v_in - v_in_max);
        }
      };
      limit_toward_areas(v_des);
      Vec2 dv = v_des - r.vel_mps;
      const double dv_max = robot_.max_accel_mps2 * dt;
      if (dv.norm() > dv_max) dv *= dv_max / dv.norm();
      v_field = r.vel_mps + dv;
      limit_toward_areas(v_field);
      // No navigation here: at least never push into another robot (drop the velocity component
      // toward any robot closer than two radii plus a few centimetres).
      for (const auto* team : {&w.us, &w.them}) {
        for (const auto& o : *team) {
          if (o.id == r.id && team == &w.us) continue;
          const Vec2 to = o.pose.pos_m - r.pose.pos_m;
          const double dist = to.norm();
          if (dist < 1e-6 || dist > 2.0 * robot_.radius_m + 0.04) continue;
          const Vec2 n = to / dist;
          const double toward = v_field.dot(n);
          if (toward > 0.0) v_field -= n * toward;
        }
      }
      const double err = angle_diff(in.target.theta_rad, r.pose.theta_rad);
      const double wmag =
          std::min({robot_.max_angular_speed_radps,
                    std::sqrt(2.0 * 0.8 * robot_.max_angular_accel_radps2 * std::abs(err)),
                    8.0 * std::abs(err)});
      w_radps = std::copysign(wmag, err);
      break;
    }
  }
  // Converted at the heading the robot will have half-way through the frame: the robot turns
  // while the command is held, and a spinning robot would otherwise drift sideways.
  const Pose2 mid{r.pose.pos_m, r.pose.theta_rad + 0.5 * w_radps * dt};
  c.vel_robot_mps = field_to_robot_vector(mid, v_field);
  c.angular_radps = w_radps;
  return c;
}

void TacticLoop::step() {
  blue_world_ = make_world(TeamColor::kBlue);
  yellow_world_ = make_world(TeamColor::kYellow);
  std::vector<int> blue_roles, yellow_roles;
  for (const auto& m : members_) {
    auto& roles = m.team == TeamColor::kBlue ? blue_roles : yellow_roles;
    if (static_cast<int>(roles.size()) <= m.role_index)
      roles.resize(static_cast<std::size_t>(m.role_index) + 1, -1);
    roles[static_cast<std::size_t>(m.role_index)] = m.id;
  }
  TeamCommands blue{TeamColor::kBlue, sim_.time_s(), {}};
  TeamCommands yellow{TeamColor::kYellow, sim_.time_s(), {}};
  const std::vector<int> no_opponents;
  for (auto& m : members_) {
    const world::World& w = m.team == TeamColor::kBlue ? blue_world_ : yellow_world_;
    const world::RobotState* self = w.find_us(m.id);
    if (!self) continue;
    tactics::Intent in;
    if (m.tactic) {
      const tactics::Context ctx{w, tactics_,
                                 m.team == TeamColor::kBlue ? blue_roles : yellow_roles,
                                 no_opponents, m.role_index};
      m.last = m.tactic->run(ctx, *self);
      m.has_result = true;
      in = m.last.intent;
    }
    (m.team == TeamColor::kBlue ? blue : yellow).robots.push_back(drive(w, *self, in));
  }
  sim_.set_commands(blue);
  sim_.set_commands(yellow);
  sim_.step();
}

void TacticLoop::run(double seconds) {
  const int frames = static_cast<int>(std::ceil(seconds / sim_.config().physics.frame_dt_s));
  for (int i = 0; i < frames; ++i) step();
}

}  // namespace playmaker::scenarios
