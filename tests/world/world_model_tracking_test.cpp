// The world model against the simulator's ground truth (sim_world.h): noise, missed detections and
// latency as in an SSL match, and the figures the issue asks for.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim_world.h"

namespace playmaker::world {
namespace {

using testing::kFrameS;
using testing::SimWorld;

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
void set_up_match(SimWorld& h) {
  for (int i = 0; i < 5; ++i)
    h.sim.add_robot(TeamColor::kBlue, i, {{-1.0 + 0.4 * i, -0.6}, 0.3 * i});
  for (int i = 0; i < 5; ++i)
    h.sim.add_robot(TeamColor::kYellow, i, {{-1.0 + 0.4 * i, 0.6}, -0.2 * i});
  h.opponents = [](double t) {
    TeamCommands c;
    for (int i = 0; i < 5; ++i) {
      RobotCommand rc;
      rc.id = i;
      rc.vel_robot_mps = {0.7 * std::sin(0.9 * t + i), 0.4 * std::cos(0.6 * t + 2 * i)};
      rc.angular_radps = 1.2 * std::sin(0.4 * t + i);
      c.robots.push_back(rc);
    }
    return c;
  };
  h.sim.place_ball({-0.8, 0.1}, {1.4, 0.2});  // rolls ~2.5 m and stops inside the field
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

// The camera `vision_latency_frames` late, our commands `command_delay_frames` (the world model's
// latency is the sum, and the frame a command needs to act).
void run_match(int vision_latency_frames, int command_delay_frames, std::uint64_t seed,
               TrackingFigures& f) {
  sim::SimConfig sc = testing::quiet_sim(vision_latency_frames);
  sc.camera.ball_miss_probability = sc.camera.robot_miss_probability = 0.05;
  SimWorld h(sc, seed, {}, {}, command_delay_frames);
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
    const sim::TruthState& truth = h.truth_at(tc);
    for (const auto& tr : truth.robots) {
      const auto& team = tr.team == TeamColor::kBlue ? est.us : est.them;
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
    if (p.t_s > h.now_s()) continue;
    const sim::RobotTruth& tr = h.robot_at(p.t_s, TeamColor::kBlue, p.id);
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
// per-axis robot position RMS below the 2 mm measurement noise, and the latency-compensated
// prediction an order of magnitude closer than the raw detection. On the simulator the robots
// push each other and bounce off the walls, and the ball is hidden behind robots (occlusion) and
// knocked by them, none of which a constant-velocity filter foresees: robot velocity RMS 0.067
// m/s, ball position 4.1 mm and velocity 0.083 m/s at 50 ms (the ideal point-robot stand-in
// this test ran on before gave under 0.05 m/s and 2 mm). The bounds are those figures with a
// margin; sim_tracking_test.cpp holds robot velocities to the same 0.1 m/s.
void check(const TrackingFigures& f) {
  EXPECT_LT(f.robot_pos.value(), 0.002);
  EXPECT_LT(f.robot_heading.value(), 0.01);
  EXPECT_LT(f.ball_pos.value(), 0.005);
  EXPECT_LT(f.robot_vel.value(), 0.1);
  EXPECT_LT(f.ball_vel.value(), 0.1);
  EXPECT_LT(f.predicted_us.value(), 0.5 * f.raw_us.value());
}

// Camera 33 ms, plus the frame a command needs: 50 ms.
TEST(WorldModelTracking, BelowMeasurementNoiseAt50msLatency) {
  TrackingFigures f;
  run_match(2, 0, 11, f);
  report("latency 50 ms", f);
  check(f);
}

// Camera 50 ms, the radio 33 ms, plus the frame: 100 ms.
TEST(WorldModelTracking, BelowMeasurementNoiseAt100msLatency) {
  TrackingFigures f;
  run_match(3, 2, 12, f);
  report("latency 100 ms", f);
  check(f);
}

}  // namespace
}  // namespace playmaker::world
