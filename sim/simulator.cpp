#include "playmaker/sim/simulator.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "playmaker/core/random.h"
#include "playmaker/sim/auto_referee.h"
#include "playmaker/sim/camera_model.h"

namespace playmaker::sim {
namespace {

// Box2D 2.4 is tuned for objects of 0.1-10 units: its contact skin (b2_polygonRadius, 0.01) and
// its restitution threshold (1 unit/s) would be a centimetre and 1 m/s on an SSL field. The world
// is therefore built in decimetres: 1 m = 10 Box2D units, so the skin is 1 mm and the largest
// move per step (b2_maxTranslation, 2 units) is 0.2 m, 48 m/s at 240 Hz.
constexpr double kUnitsPerMetre = 10.0;
constexpr double kWallThickness_m = 0.1;
// Robots against robots and walls: plastic on plastic (no bounce).
constexpr float kRobotFriction = 0.3f;

// What a Box2D body is, in its user data.
enum BodyTag : std::uintptr_t { kTagWall = 0, kTagBall = 1, kTagBlue = 2, kTagYellow = 3 };

b2Vec2 to_b2(const Vec2& v_m) {
  return {static_cast<float>(v_m.x() * kUnitsPerMetre),
          static_cast<float>(v_m.y() * kUnitsPerMetre)};
}
Vec2 from_b2(const b2Vec2& v) {
  return {v.x / kUnitsPerMetre, v.y / kUnitsPerMetre};
}
BodyTag tag_of(const b2Fixture* f) {
  // b2Body::GetUserData has no const overload in Box2D 2.4.1.
  return static_cast<BodyTag>(const_cast<b2Fixture*>(f)->GetBody()->GetUserData().pointer);
}
BodyTag team_tag(TeamColor t) {
  return t == TeamColor::kBlue ? kTagBlue : kTagYellow;
}

struct SimRobot {
  TeamColor team = TeamColor::kBlue;
  int id = -1;
  b2Body* body = nullptr;
  RobotCommand command;
  bool has_command = false;
  double kick_ready_s = 0.0;  // the kicker is recharged from then on
  bool holding = false;       // the dribbler holds the ball
};

bool robot_less(const SimRobot& a, TeamColor team, int id) {
  return std::make_pair(static_cast<int>(a.team), a.id) <
         std::make_pair(static_cast<int>(team), id);
}

}  // namespace

// Contact callbacks: sets each pair's restitution and friction (Box2D's max/sqrt mixing cannot
// express "the ball bounces off walls, robots do not") and records who touched the ball last.
// A chipped ball higher than a robot or a wall passes over it: no contact, no touch.
class SimContactListener final : public b2ContactListener {
 public:
  SimContactListener(const BallConfig& ball, AutoReferee* referee, double robot_height_m,
                     double wall_height_m)
      : ball_(ball),
        referee_(referee),
        robot_height_m_(robot_height_m),
        wall_height_m_(wall_height_m) {}

  void BeginContact(b2Contact* contact) override {
    const BodyTag a = tag_of(contact->GetFixtureA()), b = tag_of(contact->GetFixtureB());
    const bool has_ball = a == kTagBall || b == kTagBall;
    if (!has_ball) {
      contact->SetRestitution(0.0f);
      contact->SetFriction(kRobotFriction);
      return;
    }
    const BodyTag other = a == kTagBall ? b : a;
    contact->SetFriction(static_cast<float>(ball_.friction));
    if (other == kTagWall) {
      contact->SetRestitution(static_cast<float>(ball_.wall_restitution));
    } else {
      contact->SetRestitution(static_cast<float>(ball_.robot_restitution));
      if (!over(other))
        referee_->touched(other == kTagBlue ? TeamColor::kBlue : TeamColor::kYellow);
    }
  }

  void PreSolve(b2Contact* contact, const b2Manifold*) override {
    if (ball_height_m_ > 0.0) {
      const BodyTag a = tag_of(contact->GetFixtureA()), b = tag_of(contact->GetFixtureB());
      if ((a == kTagBall && over(b)) || (b == kTagBall && over(a))) {
        contact->SetEnabled(false);  // for this step only: asked again in the next
        return;
      }
    }
    // A held ball does not bounce off its dribbler: the spinning bar soaks the bounce up.
    if (holder_ == nullptr) return;
    const b2Body* a = contact->GetFixtureA()->GetBody();
    const b2Body* b = contact->GetFixtureB()->GetBody();
    if (a == holder_ || b == holder_) {
      const BodyTag other = tag_of(a == holder_ ? contact->GetFixtureB() : contact->GetFixtureA());
      if (other == kTagBall) contact->SetRestitution(0.0f);
    }
  }
  // The robot whose dribbler holds the ball, or null.
  void set_holder(const b2Body* holder) { holder_ = holder; }
  // The gap under the ball (0 on the floor).
  void set_ball_height(double height_m) { ball_height_m_ = height_m; }

 private:
  // The ball is above this body.
  [[nodiscard]] bool over(BodyTag body) const {
    if (ball_height_m_ <= 0.0) return false;
    return ball_height_m_ > (body == kTagWall ? wall_height_m_ : robot_height_m_);
  }

  BallConfig ball_;
  AutoReferee* referee_;
  double robot_height_m_;
  double wall_height_m_;
  double ball_height_m_ = 0.0;
  const b2Body* holder_ = nullptr;
};

struct Simulator::Impl {
  Impl(const SimConfig& c, const FieldGeometry& f, const RobotModel& m, std::uint64_t seed)
      : config(c),
        field(f),
        model(m),
        rng(Rng(seed).fork(1)),
        radio_rng(Rng(seed).fork(3)),
        camera(c.camera, f, m, c.ball.radius_m, Rng(seed).fork(2)),
        referee(c.referee, f, c.ball.radius_m, m.radius_m),
        listener(c.ball, &referee, m.height_m, f.wall_height_m),
        world(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
    world->SetContactListener(&listener);
    world->SetAllowSleeping(false);
    world->SetContinuousPhysics(true);
    build_walls();
    build_ball();
  }

  void build_walls();
  void build_ball();
  void add_box(b2Body* body, const Vec2& min_m, const Vec2& max_m);
  [[nodiscard]] Pose2 pose_of(const b2Body* b) const {
    return {from_b2(b->GetPosition()), static_cast<double>(b->GetAngle())};
  }
  [[nodiscard]] Vec2 ball_pos() const { return from_b2(ball->GetPosition()); }
  [[nodiscard]] Vec2 ball_vel() const { return from_b2(ball->GetLinearVelocity()); }
  [[nodiscard]] BallTruth ball_truth() const {
    return {ball_pos(), ball_vel(), ball_z, ball_vz, over_goal};
  }
  [[nodiscard]] bool ball_at_front(const SimRobot& r) const;
  [[nodiscard]] Vec2 held_ball_point(const Pose2& robot) const {
    return robot_to_field_point(robot, {model.front_distance_m + config.ball.radius_m, 0.0});
  }
  SimRobot* find(TeamColor team, int id);
  void release_ball() {
    for (SimRobot& r : robots) r.holding = false;
  }
  void set_ball(const Vec2& pos_m, const Vec2& vel_mps) {
    ball->SetTransform(to_b2(pos_m), 0.0f);
    ball->SetLinearVelocity(to_b2(vel_mps));
    ball->SetAwake(true);
    sliding = false;
    ball_z = 0.0;
    ball_vz = 0.0;
    over_goal = false;
    release_ball();
  }
  [[nodiscard]] bool airborne() const { return ball_z > 0.0 || ball_vz > 0.0; }
  // The ball in reach of a kicker or dribbler: on the floor or low enough.
  [[nodiscard]] bool ball_reachable() const { return ball_z <= config.robot.reach_height_m; }
  void clear_spot(const Vec2& spot_m);
  void change_ends();
  void drive(SimRobot& r, double dt_s);
  void dribble(SimRobot& r, double dt_s);
  void roll_ball(double dt_s);
  void fly_ball(double dt_s);
  void kick_and_capture();
  void substep(const Simulator& owner);
  [[nodiscard]] TruthState truth() const;

  SimConfig config;
  FieldGeometry field;
  RobotModel model;
  Rng rng;        // physics randomness (kick speed spread)
  Rng radio_rng;  // lost commands, its own stream: losses do not shift the kicks' spread
  CameraModel camera;
  AutoReferee referee;
  // Declared before the world so that it outlives the world's last callback.
  SimContactListener listener;
  std::unique_ptr<b2World> world;
  b2Body* ball = nullptr;
  b2Body* walls = nullptr;
  std::vector<SimRobot> robots;  // sorted by (team, id): a fixed order keeps runs repeatable
  double t_s = 0.0;
  std::uint64_t frame = 0;
  bool sliding = false;           // the ball slides after a kick until it rolls
  double rolling_from_mps = 0.0;  // the speed at which it starts rolling
  double ball_z = 0.0;            // a chipped ball: the gap under it ...
  double ball_vz = 0.0;           // ... and its vertical speed
  bool over_goal = false;         // it crossed a goal line above the goal
  std::vector<GoalEvent> goals;
  std::uint64_t lost_commands = 0;  // packets the simulated radio lost
  std::vector<RefereeMessage> referee_messages;
  std::function<void(const Simulator&)> observer;
};

void Simulator::Impl::add_box(b2Body* body, const Vec2& min_m, const Vec2& max_m) {
  b2PolygonShape box;
  const Vec2 half = 0.5 * (max_m - min_m), centre = 0.5 * (max_m + min_m);
  box.SetAsBox(static_cast<float>(half.x() * kUnitsPerMetre),
               static_cast<float>(half.y() * kUnitsPerMetre), to_b2(centre), 0.0f);
  b2FixtureDef fd;
  fd.shape = &box;
  fd.friction = kRobotFriction;
  fd.restitution = 0.0f;
  body->CreateFixture(&fd);
}

void Simulator::Impl::build_walls() {
  b2BodyDef bd;
  bd.type = b2_staticBody;
  bd.userData.pointer = kTagWall;
  walls = world->CreateBody(&bd);
  const double hl = field.half_length_m(), hw = field.half_width_m();
  const double b = field.boundary_width_m, t = kWallThickness_m;
  const double gw = 0.5 * field.goal_width_m, gd = field.goal_depth_m;
  const double gt = field.goal_wall_thickness_m;
  const double xo = hl + b, yo = hw + b;  // inner faces of the field walls
  // Touch-line walls, long enough to close the corners.
  add_box(walls, {-xo - t, yo}, {xo + t, yo + t});
  add_box(walls, {-xo - t, -yo - t}, {xo + t, -yo});
  for (const double s : {-1.0, 1.0}) {
    const auto box = [&](double x0, double y0, double x1, double y1) {
      add_box(walls, {std::min(s * x0, s * x1), y0}, {std::max(s * x0, s * x1), y1});
    };
    // End wall; open behind the goal when the goal reaches through it.
    if (b < gd + gt) {
      box(xo, gw + gt, xo + t, yo);
      box(xo, -yo, xo + t, -gw - gt);
    } else {
      box(xo, -yo, xo + t, yo);
    }
    // The goal: two side walls from the goal line to the back, and the back wall.
    box(hl, gw, hl + gd + gt, gw + gt);
    box(hl, -gw - gt, hl + gd + gt, -gw);
    box(hl + gd, -gw - gt, hl + gd + gt, gw + gt);
  }
}

void Simulator::Impl::build_ball() {
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.bullet = true;         // continuous collision against robots, not only walls
  bd.fixedRotation = true;  // a top-down disc's spin means nothing; friction acts on its speed
  bd.userData.pointer = kTagBall;
  ball = world->CreateBody(&bd);
  b2CircleShape c;
  c.m_radius = static_cast<float>(config.ball.radius_m * kUnitsPerMetre);
  b2FixtureDef fd;
  fd.shape = &c;
  const double r_u = config.ball.radius_m * kUnitsPerMetre;
  fd.density = static_cast<float>(config.ball.mass_kg / (kPi * r_u * r_u));
  fd.friction = static_cast<float>(config.ball.friction);
  fd.restitution = 0.0f;  // per contact in SimContactListener
  // Bounces below 5 cm/s are inelastic (Box2D's threshold would be 10 cm/s in decimetres).
  fd.restitutionThreshold = static_cast<float>(0.05 * kUnitsPerMetre);
  ball->CreateFixture(&fd);
}

SimRobot* Simulator::Impl::find(TeamColor team, int id) {
  for (SimRobot& r : robots)
    if (r.team == team && r.id == id) return &r;
  return nullptr;
}

bool Simulator::Impl::ball_at_front(const SimRobot& r) const {
  const Vec2 b = field_to_robot_point(pose_of(r.body), ball_pos());
  const double contact_x = model.front_distance_m + config.ball.radius_m;
  const double half_front_m = std::sqrt(std::max(
      0.0, model.radius_m * model.radius_m - model.front_distance_m * model.front_distance_m));
  // A little behind the contact point too: the solver lets bodies overlap by up to half a mm.
  return b.x() >= contact_x - 0.005 && b.x() <= contact_x + config.robot.kicker_zone_depth_m &&
         std::abs(b.y()) <= half_front_m;
}

void Simulator::Impl::clear_spot(const Vec2& spot_m) {
  // A placed ball must not appear inside a robot: robots on the spot are moved straight away from
  // it until they clear it (the game controller would make them keep away; this is the fallback).
  const double clear_m = model.radius_m + config.ball.radius_m + 0.005;
  for (SimRobot& r : robots) {
    const Pose2 p = pose_of(r.body);
    Vec2 d = p.pos_m - spot_m;
    if (d.norm() >= clear_m) continue;
    if (d.norm() < 1e-6) d = Vec2(0.0, 1.0);
    r.body->SetTransform(to_b2(spot_m + d.normalized() * clear_m), static_cast<float>(p.theta_rad));
  }
}

void Simulator::Impl::change_ends() {
  // At half time the robots are carried to the other end, as people do in the break: each to
  // the same place relative to its new goal (a half turn about the centre), at rest, and the ball
  // with them. The referee places the ball for the second half's kickoff.
  for (SimRobot& r : robots) {
    const Pose2 p = pose_of(r.body);
    r.body->SetTransform(to_b2(-p.pos_m), static_cast<float>(wrap_angle(p.theta_rad + kPi)));
    r.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    r.body->SetAngularVelocity(0.0f);
  }
  set_ball(-ball_pos(), {0.0, 0.0});
}

void Simulator::Impl::drive(SimRobot& r, double dt_s) {
  // Holonomic drive within the robot model's limits: the wheels' grip on the carpet gives at most
  // max_accel, which is also what holds a robot against a push. The force is the one that reaches
  // the commanded velocity in this step, capped at that acceleration; Box2D then adds contacts.
  b2Body* b = r.body;
  const double theta = b->GetAngle();
  Vec2 target = r.has_command ? rotate(r.command.vel_robot_mps, theta) : Vec2(0.0, 0.0);
  if (target.norm() > model.max_speed_mps) target *= model.max_speed_mps / target.norm();
  Vec2 dv = target - from_b2(b->GetLinearVelocity());
  const double max_dv = model.max_accel_mps2 * dt_s;
  if (dv.norm() > max_dv) dv *= max_dv / dv.norm();
  b->ApplyForceToCenter(to_b2(dv * (b->GetMass() / dt_s)), true);

  const double w_target = std::clamp(r.has_command ? r.command.angular_radps : 0.0,
                                     -model.max_angular_speed_radps, model.max_angular_speed_radps);
  const double max_dw = model.max_angular_accel_radps2 * dt_s;
  const double dw = std::clamp(w_target - b->GetAngularVelocity(), -max_dw, max_dw);
  b->ApplyTorque(static_cast<float>(dw * b->GetInertia() / dt_s), true);
}

void Simulator::Impl::dribble(SimRobot& r, double dt_s) {
  if (!r.holding) return;
  const RobotCommand& c = r.command;
  const Pose2 p = pose_of(r.body);
  const double w = r.body->GetAngularVelocity();
  const Vec2 target = held_ball_point(p);
  const Vec2 ball_m = ball_pos();
  // Small tolerance: a turn commanded at exactly the limit is held.
  const bool too_fast = std::abs(w) > model.dribbler_max_turn_radps * 1.02 + 0.01;
  if (!r.has_command || c.dribbler <= 0.0 || too_fast ||
      (ball_m - target).norm() > config.robot.dribbler_release_distance_m) {
    r.holding = false;
    return;
  }
  // A stiff spring-damper pulls the ball to the front, moving with it (the front point's
  // velocity and centripetal acceleration fed forward), capped at the dribbler's hold force:
  // a harder pull (a collision, another robot) takes the ball away. 60 rad/s natural frequency,
  // critically damped: stable at 240 Hz (kd·dt = 0.5) and quicker than any robot motion.
  constexpr double kOmega = 60.0;
  const Vec2 lever = target - p.pos_m;
  const Vec2 v_target = from_b2(r.body->GetLinearVelocity()) + w * perp(lever);
  const Vec2 accel =
      kOmega * kOmega * (target - ball_m) + 2.0 * kOmega * (v_target - ball_vel()) - w * w * lever;
  Vec2 force_n = config.ball.mass_kg * accel;
  const double max_n = model.dribbler_hold_force_n * std::min(1.0, c.dribbler);
  if (force_n.norm() > max_n) force_n *= max_n / force_n.norm();
  ball->ApplyForceToCenter(to_b2(force_n), true);  // N to kg·units/s²: the same factor
  r.body->ApplyForce(to_b2(-force_n), to_b2(target), true);
  (void)dt_s;
}

void Simulator::Impl::roll_ball(double dt_s) {
  if (airborne()) return;  // no floor under it
  // Floor friction as a constant deceleration (Coulomb rolling resistance), which stops the ball
  // at v^2 / (2 a) as on a carpet; Box2D's linear damping would be proportional to speed instead.
  const Vec2 v = ball_vel();
  const double speed = v.norm();
  if (speed <= 0.0) return;
  if (sliding && speed <= rolling_from_mps) sliding = false;
  const double decel = sliding ? config.ball.sliding_decel_mps2 : config.ball.rolling_decel_mps2;
  const double new_speed = std::max(0.0, speed - decel * dt_s);
  ball->SetLinearVelocity(to_b2(v * (new_speed / speed)));
}

void Simulator::Impl::fly_ball(double dt_s) {
  if (!airborne()) return;
  // Exact for constant gravity within the step; the landing is at the step's end.
  const double was_m = ball_z;
  ball_z += ball_vz * dt_s - 0.5 * kGravity_mps2 * dt_s * dt_s;
  ball_vz -= kGravity_mps2 * dt_s;
  // Coming down onto a robot's top (its centre over the robot's disc) it bounces off the top.
  double floor_m = 0.0;
  const double top_m = model.height_m;
  if (was_m >= top_m && ball_z < top_m) {
    const Vec2 b = ball_pos();
    for (const SimRobot& r : robots)
      if ((from_b2(r.body->GetPosition()) - b).squaredNorm() < model.radius_m * model.radius_m)
        floor_m = top_m;
  }
  if (ball_z > floor_m) return;
  ball_z = floor_m;
  const double up_mps = -ball_vz * config.ball.bounce_restitution;
  if (floor_m > 0.0) {
    ball_vz = up_mps;  // off a robot's top it keeps its speed along: it rolls off
    return;
  }
  ball_vz = up_mps >= config.ball.min_bounce_mps ? up_mps : 0.0;
  ball->SetLinearVelocity(to_b2(ball_vel() * config.ball.bounce_speed_keep));
}

void Simulator::Impl::kick_and_capture() {
  if (!ball_reachable()) return;  // over every kicker and dribbler
  bool held = false;
  for (const SimRobot& r : robots) held = held || r.holding;
  for (SimRobot& r : robots) {
    if (!r.has_command) continue;
    const RobotCommand& c = r.command;
    const bool kick = c.kick_speed_mps > 0.0 && t_s >= r.kick_ready_s;
    const bool capture = !held && c.dribbler > 0.0 &&
                         std::abs(r.body->GetAngularVelocity()) <= model.dribbler_max_turn_radps;
    if (r.holding) {
      if (!kick) continue;  // a held ball is at the front: the kicker fires when armed
    } else {
      if (!kick && !capture) continue;
      if (!ball_at_front(r)) continue;
    }
    referee.touched(r.team);
    if (kick) {
      // The ball leaves along the heading at the commanded speed, from just in front of the
      // robot: flat, or chipped (when the robot has a chipper) at its angle, the speed split
      // between along the floor and up. A chip without a chipper is a flat kick.
      const bool chip = c.chip && model.max_chip_speed_mps > 0.0;
      double speed =
          std::min(c.kick_speed_mps, chip ? model.max_chip_speed_mps : model.max_kick_speed_mps);
      if (config.robot.kick_speed_sigma_mps > 0.0)
        speed = std::max(0.0, speed + rng.gaussian(config.robot.kick_speed_sigma_mps));
      const Pose2 p = pose_of(r.body);
      const Vec2 heading = unit_vector(p.theta_rad);
      const Vec2 b = field_to_robot_point(p, ball_pos());
      const double min_x = model.front_distance_m + config.ball.radius_m + 0.001;
      if (b.x() < min_x) ball->SetTransform(to_b2(robot_to_field_point(p, {min_x, b.y()})), 0.0f);
      release_ball();
      if (chip) {
        const double angle = chip_angle_rad(model);
        ball->SetLinearVelocity(to_b2(heading * (speed * std::cos(angle))));
        ball_vz = speed * std::sin(angle);
        sliding = false;
      } else {
        ball->SetLinearVelocity(to_b2(heading * speed));
        sliding = config.ball.sliding_decel_mps2 > 0.0;
        rolling_from_mps = speed * config.ball.rolling_speed_ratio;
      }
      r.kick_ready_s = t_s + model.kick_cooldown_s;
      return;  // one kick per step
    }
    r.holding = true;
    held = true;
  }
}

void Simulator::Impl::substep(const Simulator& owner) {
  const double dt_s = config.physics_dt_s();
  for (SimRobot& r : robots) drive(r, dt_s);
  for (SimRobot& r : robots) dribble(r, dt_s);
  roll_ball(dt_s);
  fly_ball(dt_s);
  const b2Body* holder = nullptr;
  for (const SimRobot& r : robots)
    if (r.holding) holder = r.body;
  listener.set_holder(holder);
  listener.set_ball_height(ball_z);
  // A held ball moves with its robot: continuous collision between the two would rewind the robot
  // to the time of impact in every step (Box2D's TOI sub-stepping) and shake its turn.
  ball->SetBullet(holder == nullptr);
  world->Step(static_cast<float>(dt_s), config.physics.velocity_iterations,
              config.physics.position_iterations);
  t_s += dt_s;
  kick_and_capture();
  const Vec2 b = ball_pos();
  if (std::abs(b.x()) < field.half_length_m()) {
    over_goal = false;
  } else if (ball_z > field.wall_height_m &&
             std::abs(b.y()) < 0.5 * field.goal_width_m + field.goal_wall_thickness_m) {
    over_goal = true;
  }
  if (auto goal = referee.observe_ball(t_s, b, over_goal)) goals.push_back(*goal);
  if (observer) observer(owner);
}

TruthState Simulator::Impl::truth() const {
  TruthState s;
  s.t_s = t_s;
  s.ball = ball_truth();
  s.robots.reserve(robots.size());
  for (const SimRobot& r : robots) {
    s.robots.push_back({r.team, r.id, pose_of(r.body), from_b2(r.body->GetLinearVelocity()),
                        static_cast<double>(r.body->GetAngularVelocity()), r.holding});
  }
  return s;
}

Simulator::Simulator(const SimConfig& config, const FieldGeometry& field, const RobotModel& robot,
                     std::uint64_t seed) {
  if (config.physics.substeps < 1 || config.physics.frame_dt_s <= 0.0)
    throw std::invalid_argument("Simulator: frame_dt_s must be > 0 and substeps >= 1");
  if (robot.front_distance_m > robot.radius_m)
    throw std::invalid_argument("Simulator: the robot's front lies outside its radius");
  impl_ = std::make_unique<Impl>(config, field, robot, seed);
}

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

void Simulator::add_robot(TeamColor team, int id, const Pose2& pose) {
  if (id < 0 || id > 15)
    throw std::invalid_argument("Simulator::add_robot: id " + std::to_string(id) +
                                " is not a pattern id 0..15");
  Impl& s = *impl_;
  if (s.find(team, id))
    throw std::invalid_argument("Simulator::add_robot: " + std::string(to_string(team)) +
                                " robot " + std::to_string(id) + " is already on the field");
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position = to_b2(pose.pos_m);
  bd.angle = static_cast<float>(pose.theta_rad);
  bd.userData.pointer = team_tag(team);
  b2Body* body = s.world->CreateBody(&bd);
  // The SSL robot's outline: a circle cut by the flat front at front_distance_m. Box2D polygons
  // have at most 8 vertices, so it is three convex pieces with every vertex on the circle: a front
  // piece (the flat front, two chords on each side, and the back point) and two back pieces of
  // seven chords each, 9 chords of 15.7 degrees a side (at most 0.85 mm inside the circle). Three
  // pieces, not more: each piece is a broad-phase proxy, and those dominate the step's cost.
  // Shrunk by Box2D's 1 mm contact skin so that contacts happen at the true outline.
  const double skin_m = b2_polygonRadius / kUnitsPerMetre;
  const double r = s.model.radius_m - skin_m;
  const double a0 = std::acos(std::clamp((s.model.front_distance_m - skin_m) / r, -1.0, 1.0));
  constexpr int kFrontChords = 2, kBackChords = 7;
  const double da = (kPi - a0) / (kFrontChords + kBackChords);
  const auto on_circle = [&](double a) { return to_b2({r * std::cos(a), r * std::sin(a)}); };
  const auto add_piece = [&](const b2Vec2* v, int n) {
    b2PolygonShape piece;
    piece.Set(v, n);
    b2FixtureDef fd;
    fd.shape = &piece;
    fd.density = 1.0f;
    fd.friction = kRobotFriction;
    body->CreateFixture(&fd);
  };
  b2Vec2 front[2 * kFrontChords + 3];
  int n = 0;
  for (int i = -kFrontChords; i <= kFrontChords; ++i) {
    if (i == 0) continue;
    front[n++] = on_circle((i > 0 ? 1.0 : -1.0) * (a0 + da * (std::abs(i) - 1)));
  }
  front[n++] = on_circle(a0 + da * kFrontChords);
  front[n++] = on_circle(-(a0 + da * kFrontChords));
  front[n++] = on_circle(kPi);
  add_piece(front, n);
  for (const double side : {1.0, -1.0}) {
    b2Vec2 v[kBackChords + 1];
    for (int i = 0; i <= kBackChords; ++i) v[i] = on_circle(side * (a0 + da * (kFrontChords + i)));
    add_piece(v, kBackChords + 1);
  }
  // Mass at the centre with a uniform disc's inertia, so that a robot turns about its centre.
  b2MassData mass;
  mass.mass = static_cast<float>(s.model.mass_kg);
  mass.center = b2Vec2(0.0f, 0.0f);
  const double r_u = s.model.radius_m * kUnitsPerMetre;
  mass.I = static_cast<float>(0.5 * s.model.mass_kg * r_u * r_u);
  body->SetMassData(&mass);

  SimRobot robot;
  robot.team = team;
  robot.id = id;
  robot.body = body;
  const auto it = std::lower_bound(s.robots.begin(), s.robots.end(), std::make_pair(team, id),
                                   [](const SimRobot& a, const std::pair<TeamColor, int>& k) {
                                     return robot_less(a, k.first, k.second);
                                   });
  s.robots.insert(it, robot);
}

void Simulator::remove_robot(TeamColor team, int id) {
  Impl& s = *impl_;
  for (auto it = s.robots.begin(); it != s.robots.end(); ++it) {
    if (it->team == team && it->id == id) {
      s.world->DestroyBody(it->body);
      s.robots.erase(it);
      return;
    }
  }
}

bool Simulator::has_robot(TeamColor team, int id) const {
  return impl_->find(team, id) != nullptr;
}

void Simulator::place_robot(TeamColor team, int id, const Pose2& pose, const Vec2& vel_mps,
                            double angular_radps) {
  SimRobot* r = impl_->find(team, id);
  if (!r)
    throw std::invalid_argument("Simulator::place_robot: no " + std::string(to_string(team)) +
                                " robot " + std::to_string(id));
  r->body->SetTransform(to_b2(pose.pos_m), static_cast<float>(pose.theta_rad));
  r->body->SetLinearVelocity(to_b2(vel_mps));
  r->body->SetAngularVelocity(static_cast<float>(angular_radps));
  r->holding = false;
}

void Simulator::place_ball(const Vec2& pos_m, const Vec2& vel_mps) {
  impl_->set_ball(pos_m, vel_mps);
}

void Simulator::set_commands(const TeamCommands& commands) {
  Impl& s = *impl_;
  const double loss_p = s.config.radio.command_loss_probability;
  for (SimRobot& r : s.robots) {
    if (r.team != commands.team) continue;
    const RobotCommand* sent = nullptr;
    for (const RobotCommand& c : commands.robots)
      if (c.id == r.id) sent = &c;
    // A robot the team sends nothing brakes (it is not in the team); a sent packet that the radio
    // loses leaves the robot on its last command. One draw per robot per call whatever is sent,
    // so that one robot's packet does not shift another's losses.
    const bool lost = loss_p > 0.0 && s.radio_rng.bernoulli(loss_p);
    if (sent == nullptr) {
      r.has_command = false;
    } else if (lost) {
      ++s.lost_commands;
    } else {
      r.command = *sent;
      r.has_command = true;
    }
  }
}

std::uint64_t Simulator::lost_commands() const {
  return impl_->lost_commands;
}

void Simulator::step() {
  Impl& s = *impl_;
  // The referee starts the game (its first command) before the first physics step, so that a
  // goal in the very first frame of a running start counts.
  if (s.frame == 0) (void)s.referee.update(s.t_s, s.ball_pos());
  for (int i = 0; i < s.config.physics.substeps; ++i) s.substep(*this);
  ++s.frame;
  const bool blue_positive = s.referee.defends_positive_x(TeamColor::kBlue);
  // The robots only while a placement is watched (truth() allocates).
  const TruthState truth = s.referee.watching_placement() ? s.truth() : TruthState{};
  const std::optional<Vec2> spot = s.referee.update(s.t_s, s.ball_truth(), truth.robots);
  if (s.referee.defends_positive_x(TeamColor::kBlue) != blue_positive) s.change_ends();
  if (spot) {
    s.clear_spot(*spot);
    s.set_ball(*spot, {0.0, 0.0});
  }
  for (RefereeMessage& m : s.referee.take_messages()) s.referee_messages.push_back(std::move(m));
  s.camera.observe(s.truth());
}

double Simulator::time_s() const {
  return impl_->t_s;
}
std::uint64_t Simulator::frame_number() const {
  return impl_->frame;
}
TruthState Simulator::truth() const {
  return impl_->truth();
}
BallTruth Simulator::ball() const {
  return impl_->ball_truth();
}

std::optional<RobotTruth> Simulator::robot(TeamColor team, int id) const {
  for (const RobotTruth& r : impl_->truth().robots)
    if (r.team == team && r.id == id) return r;
  return std::nullopt;
}

std::vector<DetectionFrame> Simulator::take_detections() {
  return impl_->camera.take(impl_->t_s);
}

std::vector<RefereeMessage> Simulator::take_referee_messages() {
  std::vector<RefereeMessage> out;
  out.swap(impl_->referee_messages);
  return out;
}

bool Simulator::issue_referee_command(RefereeCommand command, std::optional<Vec2> target_m) {
  Impl& s = *impl_;
  if (target_m && !s.field.playing_area().contains(*target_m)) return false;
  std::optional<Vec2> place;
  if (!s.referee.command(s.t_s, command, s.ball_pos(), target_m, &place)) return false;
  if (place) {
    s.clear_spot(*place);
    s.set_ball(*place, {0.0, 0.0});
  }
  for (RefereeMessage& m : s.referee.take_messages()) s.referee_messages.push_back(std::move(m));
  return true;
}

const RefereeMessage& Simulator::referee() const {
  return impl_->referee.state();
}
std::optional<TeamColor> Simulator::last_touch() const {
  return impl_->referee.last_touch();
}

const PlacementStats& Simulator::placement_stats() const {
  return impl_->referee.placement_stats();
}
bool Simulator::match_over() const {
  return impl_->referee.match_over();
}
const std::vector<GoalEvent>& Simulator::goals() const {
  return impl_->goals;
}

void Simulator::set_substep_observer(std::function<void(const Simulator&)> observer) {
  impl_->observer = std::move(observer);
}

const SimConfig& Simulator::config() const {
  return impl_->config;
}
const FieldGeometry& Simulator::field() const {
  return impl_->field;
}
const RobotModel& Simulator::robot_model() const {
  return impl_->model;
}

}  // namespace playmaker::sim

// Box2D 2.4 times every phase of b2World::Step for its b2Profile (about a dozen clock reads per
// step) and has no switch to turn that off. We never read the profile, and on this virtual
// machine a clock read costs a quarter of a microsecond: a quarter of BM_SimFrame. These
// definitions replace the shared library's (the executable's symbols interpose on those of
// libbox2d.so); with them the profile reads zero. Measured: BM_SimFrame/5v5 median CPU time
// 53 µs with Box2D's timers, 32 µs without (both on the loaded 2-core machine).
b2Timer::b2Timer() = default;
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const {
  return 0.0f;
}
