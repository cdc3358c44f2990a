// The world model against ground truth (truth_sim.h): noise, missed detections and latency as in
// an SSL match, and the figures the issue asks for.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "truth_sim.h"

namespace playmaker::world {
namespace {

using testing::Harness;
using testing::kFrameS;

struct Rms {
  double sum2 = 0.0;
  int n = 0;
  void add(double e) {
    sum2 += e * e;
    ++n;
  }
  [[nodiscard]] double value() const { return n ? std::sqrt(sum2 / n) : 0.0; }
};

// Five of ours driven by smooth commands that change all the time (the hardest case for a
// constant-velocity filter), five of theirs on scripted curves, and a ball rolling and resting.
void set_up_match(Harness& h) {
  for (int i = 0; i < 5; ++i)
    h.sim.add_robot(i, TeamColor::kBlue, {{-1.0 + 0.4 * i, -0.6}, 0.3 * i});
  for (int i = 0; i < 5; ++i) {
    const int k = h.sim.add_robot(i, TeamColor::kYellow, {{-1.0 + 0.4 * i, 0.6}, -0.2 * i});
    h.sim.robots[static_cast<std::size_t>(k)].script = [i](double t) {
      return MotionTarget{{0.7 * std::sin(0.9 * t + i), 0.4 * std::cos(0.6 * t + 2 * i)},
                          1.2 * std::sin(0.4 * t + i)};
    };
  }
  h.sim.ball.pos_m = {-0.8, 0.1};
  h.sim.ball.vel_mps = {1.4, 0.2};  // rolls ~2.5 m and stops inside the field
  h.controller = [](const World&, double now) {
    TeamCommands c;
    for (int i = 0; i < 5; ++i) {
      RobotCommand rc;
      rc.id = i;
      rc.vel_robot_mps = {0.9 * std::sin(0.8 * now + i), 0.5 * std::cos(1.1 * now + 0.5 * i)};
      rc.angular_radps = 2.0 * std::sin(0.5 * now + i);
      c.robots.push_back(rc);
    }
    return c;
  };
}

struct TrackingFigures {
  Rms robot_pos, robot_vel, robot_heading, ball_pos, ball_vel;
  Rms predicted_us, raw_us;
};

void run_match(double vision_latency_s, double actuation_latency_s, std::uint64_t seed,
               TrackingFigures& f) {
  Harness h(vision_latency_s, actuation_latency_s, seed);
  set_up_match(h);
  struct Pending {
    double t_s;
    int id;
    Vec2 predicted;
    Vec2 raw;
  };
  std::vector<Pending> future;
  for (int k = 0; k < 600; ++k) {  // 10 s
    const World w = h.step();
    if (h.now_s() < 1.0) continue;  // let the filters settle
    const double tc = h.model().latest_capture_s();
    const World est = h.model().predict(tc);
    const auto& truth = h.sim.at(tc);
    for (const auto& tr : truth.robots) {
      const auto& team = tr.color == TeamColor::kBlue ? est.us : est.them;
      const RobotState* r = nullptr;
      for (const auto& x : team)
        if (x.id == tr.id) r = &x;
      ASSERT_NE(r, nullptr) << "robot " << tr.id << " lost at " << h.now_s();
      f.robot_pos.add((r->pose.pos_m - tr.pose.pos_m).norm() / std::sqrt(2.0));
      f.robot_vel.add((r->vel_mps - tr.vel_mps).norm() / std::sqrt(2.0));
      f.robot_heading.add(angle_diff(r->pose.theta_rad, tr.pose.theta_rad));
    }
    ASSERT_TRUE(est.ball.valid);
    f.ball_pos.add((est.ball.pos_m - truth.ball.pos_m).norm() / std::sqrt(2.0));
    f.ball_vel.add((est.ball.vel_mps - truth.ball.vel_mps).norm() / std::sqrt(2.0));
    // Latency: our robots at World::t_s, predicted vs. the latest raw detection.
    for (const auto& frame : h.last_delivered)
      for (const auto& d : frame.robots_blue)
        if (const RobotState* r = w.find_us(d.id))
          future.push_back({w.t_s, d.id, r->pose.pos_m, d.pos_m});
  }
  for (const auto& p : future) {
    if (p.t_s > h.sim.t_s()) continue;
    const auto& truth = h.sim.at(p.t_s);
    const auto& tr = truth.robots[static_cast<std::size_t>(h.sim.find(p.id, TeamColor::kBlue))];
    f.predicted_us.add((p.predicted - tr.pose.pos_m).norm());
    f.raw_us.add((p.raw - tr.pose.pos_m).norm());
  }
}

void report(const char* name, const TrackingFigures& f) {
  std::printf(
      "%s: robot pos %.2f mm, vel %.3f m/s, heading %.4f rad; ball pos %.2f mm, vel %.3f m/s; "
      "our robot at t_s: predicted %.2f mm, raw detection %.2f mm (per-axis RMS, latency as "
      "distance)\n",
      name, 1e3 * f.robot_pos.value(), f.robot_vel.value(), f.robot_heading.value(),
      1e3 * f.ball_pos.value(), f.ball_vel.value(), 1e3 * f.predicted_us.value(),
      1e3 * f.raw_us.value());
}

// The figures the issue asks to document (measured with these seeds; see the report line):
// per-axis position RMS below the 2 mm measurement noise, velocity RMS below 0.05 m/s for robots
// and the ball, and the latency-compensated prediction an order of magnitude closer than the raw
// detection.
void check(const TrackingFigures& f) {
  EXPECT_LT(f.robot_pos.value(), 0.002);
  EXPECT_LT(f.robot_heading.value(), 0.01);
  EXPECT_LT(f.ball_pos.value(), 0.002);
  EXPECT_LT(f.robot_vel.value(), 0.05);
  EXPECT_LT(f.ball_vel.value(), 0.05);
  EXPECT_LT(f.predicted_us.value(), 0.5 * f.raw_us.value());
}

TEST(WorldModelTracking, BelowMeasurementNoiseAt37msLatency) {
  TrackingFigures f;
  run_match(2 * kFrameS, testing::kStepS, 11, f);
  report("latency 37.5 ms", f);
  check(f);
}

TEST(WorldModelTracking, BelowMeasurementNoiseAt100msLatency) {
  TrackingFigures f;
  run_match(3 * kFrameS, 12 * testing::kStepS, 12, f);
  report("latency 100 ms", f);
  check(f);
}

}  // namespace
}  // namespace playmaker::world
