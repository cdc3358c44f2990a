#pragma once
// Test support: a small ground-truth generator and camera model for the world model's tests, so
// that they do not wait for the Box2D simulator. Robots are holonomic points that follow a
// robot-frame velocity target at their acceleration limits (ours: the commands the test's
// controller sends, effective after the actuation latency; theirs: a script); the ball rolls with
// friction, bounces off the walls with a restitution, can be kicked, and can sit on a dribbler.
// Everything in the vision frame, fixed 1/240 s step, seeded noise.

#include <cmath>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "playmaker/core/detection.h"
#include "playmaker/core/geometry.h"
#include "playmaker/core/random.h"
#include "playmaker/core/robot_command.h"
#include "playmaker/core/team.h"
#include "playmaker/world/robot_filter.h"
#include "playmaker/world/world_model.h"

namespace playmaker::world::testing {

inline constexpr double kStepS = 1.0 / 240.0;
inline constexpr double kFrameS = 1.0 / 60.0;
inline constexpr double kFrontM = 0.07 + 0.0215;  // robot centre to a held ball's centre

struct TruthRobot {
  int id = 0;
  TeamColor color = TeamColor::kBlue;
  Pose2 pose;
  Vec2 vel_mps{0.0, 0.0};
  double angular_radps = 0.0;
  MotionTarget target;
  // Scripted robots (opponents): the target as a function of time.
  std::function<MotionTarget(double)> script;
  std::deque<std::pair<double, MotionTarget>> pending;  // commands not yet in effect
  bool hidden = false;
  bool present = true;
};

struct TruthBall {
  Vec2 pos_m{0.0, 0.0};
  Vec2 vel_mps{0.0, 0.0};
  int held_by = -1;  // index into robots
  bool hidden = false;
};

struct Snapshot {
  double t_s = 0.0;
  std::vector<TruthRobot> robots;  // without scripts
  TruthBall ball;
};

class TruthSim {
 public:
  double max_accel_mps2 = 3.0;
  double max_angular_accel_radps2 = 30.0;
  double rolling_decel_mps2 = 0.4;
  double restitution = 0.6;
  double half_length_m = 1.4;  // walls (ball only)
  double half_width_m = 1.2;
  std::vector<TruthRobot> robots;
  TruthBall ball;

  [[nodiscard]] double t_s() const { return t_s_; }

  int add_robot(int id, TeamColor color, Pose2 pose) {
    TruthRobot r;
    r.id = id;
    r.color = color;
    r.pose = pose;
    robots.push_back(r);
    return static_cast<int>(robots.size()) - 1;
  }
  int find(int id, TeamColor color) const {
    for (std::size_t i = 0; i < robots.size(); ++i)
      if (robots[i].id == id && robots[i].color == color) return static_cast<int>(i);
    return -1;
  }
  void command(int index, double effect_s, MotionTarget target) {
    robots[static_cast<std::size_t>(index)].pending.emplace_back(effect_s, target);
  }

  void step_to(double t_end_s) {
    if (history_.empty()) record();
    while (t_s_ + 0.5 * kStepS < t_end_s) step();
  }

  // The truth at t_s (on the 1/240 s grid; the nearest step otherwise).
  [[nodiscard]] const Snapshot& at(double t_s) const {
    const auto k = static_cast<std::size_t>(std::llround(t_s / kStepS));
    return history_.at(std::min(k, history_.size() - 1));
  }

 private:
  void step() {
    const double h = kStepS;
    for (auto& r : robots) {
      while (!r.pending.empty() && r.pending.front().first <= t_s_ + 1e-9) {
        r.target = r.pending.front().second;
        r.pending.pop_front();
      }
      if (r.script) r.target = r.script(t_s_);
      const Vec2 v_target = rotate(r.target.vel_robot_mps, r.pose.theta_rad);
      Vec2 dv = v_target - r.vel_mps;
      const double dv_max = max_accel_mps2 * h;
      if (dv.norm() > dv_max) dv *= dv_max / dv.norm();
      const Vec2 v_next = r.vel_mps + dv;
      const double dw_max = max_angular_accel_radps2 * h;
      const double w_next =
          r.angular_radps + std::clamp(r.target.angular_radps - r.angular_radps, -dw_max, dw_max);
      r.pose.pos_m += 0.5 * (r.vel_mps + v_next) * h;
      r.pose.theta_rad = wrap_angle(r.pose.theta_rad + 0.5 * (r.angular_radps + w_next) * h);
      r.vel_mps = v_next;
      r.angular_radps = w_next;
    }
    if (ball.held_by >= 0) {
      const auto& r = robots[static_cast<std::size_t>(ball.held_by)];
      const Vec2 off = kFrontM * unit_vector(r.pose.theta_rad);
      ball.pos_m = r.pose.pos_m + off;
      ball.vel_mps = r.vel_mps + r.angular_radps * perp(off);
    } else {
      const double speed = ball.vel_mps.norm();
      if (speed > 0.0) {
        const double t = std::min(h, speed / rolling_decel_mps2);
        const Vec2 dir = ball.vel_mps / speed;
        ball.pos_m += dir * (speed * t - 0.5 * rolling_decel_mps2 * t * t);
        ball.vel_mps = dir * (speed - rolling_decel_mps2 * t);
      }
      const double r = 0.0215;
      if (std::abs(ball.pos_m.x()) > half_length_m - r && ball.pos_m.x() * ball.vel_mps.x() > 0) {
        ball.vel_mps.x() *= -restitution;
        ball.vel_mps.y() *= restitution;
      }
      if (std::abs(ball.pos_m.y()) > half_width_m - r && ball.pos_m.y() * ball.vel_mps.y() > 0) {
        ball.vel_mps.y() *= -restitution;
        ball.vel_mps.x() *= restitution;
      }
    }
    t_s_ += h;
    record();
  }
  void record() {
    Snapshot s;
    s.t_s = t_s_;
    s.robots = robots;
    for (auto& r : s.robots) {
      r.script = nullptr;
      r.pending.clear();
    }
    s.ball = ball;
    history_.push_back(std::move(s));
  }

  double t_s_ = 0.0;
  std::vector<Snapshot> history_;
};

struct CameraNoise {
  double pos_sigma_m = 0.002;
  double heading_sigma_rad = 0.01;
  double miss_probability = 0.05;
};

// One camera frame of the truth at its current time.
inline DetectionFrame capture(const TruthSim& sim, Rng& rng, const CameraNoise& noise,
                              int camera_id, std::uint64_t frame_number) {
  DetectionFrame f;
  f.camera_id = camera_id;
  f.frame_number = frame_number;
  f.t_capture_s = sim.t_s();
  f.t_sent_s = sim.t_s();
  for (const auto& r : sim.robots) {
    if (r.hidden || !r.present || rng.bernoulli(noise.miss_probability)) continue;
    RobotDetection d;
    d.id = r.id;
    d.pos_m = r.pose.pos_m + Vec2(rng.gaussian(noise.pos_sigma_m), rng.gaussian(noise.pos_sigma_m));
    d.orientation_rad = wrap_angle(r.pose.theta_rad + rng.gaussian(noise.heading_sigma_rad));
    (r.color == TeamColor::kBlue ? f.robots_blue : f.robots_yellow).push_back(d);
  }
  if (!sim.ball.hidden && !rng.bernoulli(noise.miss_probability)) {
    BallDetection b;
    b.pos_m =
        sim.ball.pos_m + Vec2(rng.gaussian(noise.pos_sigma_m), rng.gaussian(noise.pos_sigma_m));
    f.balls.push_back(b);
  }
  return f;
}

// The loop of a match at 60 Hz: the truth advances, a frame is captured and delivered after the
// vision latency, the world model updates, the test's controller answers, and the truth applies
// those commands after the actuation latency (which is when World::t_s says they take effect).
class Harness {
 public:
  using Controller = std::function<TeamCommands(const World&, double now_s)>;

  Harness(double vision_latency_s, double actuation_latency_s, std::uint64_t seed,
          WorldConfig config = {}, TeamConfig team = {}, FieldGeometry field = {},
          Logger logger = Logger::null())
      : vision_latency_s_(vision_latency_s),
        actuation_latency_s_(actuation_latency_s),
        rng_(seed),
        team_(team),
        config_(with_latency(config, vision_latency_s + actuation_latency_s)),
        model_(config_, field, team, RobotModel{}, logger) {}

  TruthSim sim;
  CameraNoise noise;
  Controller controller;
  bool camera_on = true;
  // Cameras that all see the whole field (an overlap everywhere), each with its own noise; the
  // capture of camera k is k * camera_skew_s after camera 0's.
  int cameras = 1;
  double camera_skew_s = 0.0;
  // Called on each captured frame before it is sent (to inject bad or spurious detections).
  std::function<void(DetectionFrame&)> tamper;
  std::vector<DetectionFrame> last_delivered;
  std::vector<RefereeMessage> referee;  // sent with the next step, then cleared

  WorldModel& model() { return model_; }
  [[nodiscard]] double now_s() const { return now_s_; }

  World step() {
    now_s_ += kFrameS;
    sim.step_to(now_s_);
    if (camera_on) {
      for (int cam = 0; cam < cameras; ++cam) {
        DetectionFrame f = capture(sim, rng_, noise, cam, frame_number_++);
        f.t_capture_s += cam * camera_skew_s;
        if (tamper) tamper(f);
        pending_.push_back(std::move(f));
      }
    }
    last_delivered.clear();
    while (!pending_.empty() && pending_.front().t_capture_s + vision_latency_s_ <= now_s_ + 1e-9) {
      last_delivered.push_back(std::move(pending_.front()));
      pending_.pop_front();
    }
    WorldInput in;
    in.now_s = now_s_;
    in.frames = last_delivered;
    in.referee = referee;
    in.last_commands = have_commands_ ? &commands_ : nullptr;
    World w = model_.update(in);
    referee.clear();
    if (controller) {
      commands_ = controller(w, now_s_);
      commands_.team = team_.color;
      have_commands_ = true;
      for (const auto& c : commands_.robots) {
        const int i = sim.find(c.id, team_.color);
        if (i >= 0)
          sim.command(i, now_s_ + actuation_latency_s_, {c.vel_robot_mps, c.angular_radps});
      }
    }
    return w;
  }

 private:
  static WorldConfig with_latency(WorldConfig c, double latency_s) {
    c.latency_s = latency_s;
    return c;
  }

  double vision_latency_s_;
  double actuation_latency_s_;
  Rng rng_;
  TeamConfig team_;
  WorldConfig config_;
  WorldModel model_;
  double now_s_ = 0.0;
  std::uint64_t frame_number_ = 0;
  std::deque<DetectionFrame> pending_;
  TeamCommands commands_;
  bool have_commands_ = false;
};

}  // namespace playmaker::world::testing
