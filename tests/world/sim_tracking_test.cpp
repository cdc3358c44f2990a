// The world model on the Box2D simulator's camera: its detections (noise, misses, occlusion,
// latency, two overlapping cameras) tracked against its ground truth. The simulator's robots are
// Box2D bodies driven by its own motion model, not the filter's: this is the test where the
// filter's model is not the truth's.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "playmaker/sim/simulator.h"
#include "playmaker/world/world_model.h"

namespace playmaker::world {
namespace {

struct Rms {
  double sum2 = 0.0;
  int n = 0;
  void add(double e) {
    sum2 += e * e;
    ++n;
  }
  [[nodiscard]] double value() const { return n ? std::sqrt(sum2 / n) : 0.0; }
};

TEST(SimTracking, TracksTheSimulatorsCameraAgainstItsTruth) {
  for (const int cameras : {1, 2}) {
    sim::SimConfig sc;
    sc.referee.enabled = false;
    sc.camera.count = cameras;
    sc.camera.latency_s = 0.05;
    sc.camera.robot_miss_probability = 0.05;
    sc.camera.ball_miss_probability = 0.05;
    const FieldGeometry field;
    const RobotModel robot;
    sim::Simulator s(sc, field, robot, 61);
    for (int i = 0; i < 5; ++i) {
      s.add_robot(TeamColor::kBlue, i, {{-1.0 + 0.45 * i, -0.6}, 0.3 * i});
      s.add_robot(TeamColor::kYellow, i, {{-1.0 + 0.45 * i, 0.6}, -0.3 * i});
    }
    s.place_ball({-0.5, 0.05}, {1.2, 0.1});

    // The simulator applies a command from its next step: the world model's latency is the
    // camera's.
    WorldConfig wc;
    wc.latency_s = sc.camera.latency_s;
    WorldModel model(wc, field, TeamConfig{}, robot, Logger::null());

    std::map<long long, sim::TruthState> history;  // by frame
    auto key = [](double t) { return std::llround(t * 240.0); };
    Rms pos, vel, ball_pos, predicted, raw;
    TeamCommands ours, theirs;
    theirs.team = TeamColor::kYellow;
    bool have_commands = false;
    for (int k = 0; k < 600; ++k) {
      const double now = s.time_s();
      ours.robots.clear();
      theirs.robots.clear();
      auto command = [](int id, Vec2 vel_robot_mps, double angular_radps) {
        RobotCommand c;
        c.id = id;
        c.vel_robot_mps = vel_robot_mps;
        c.angular_radps = angular_radps;
        return c;
      };
      for (int i = 0; i < 5; ++i) {
        ours.robots.push_back(
            command(i, {0.8 * std::sin(0.8 * now + i), 0.4 * std::cos(1.1 * now + i)},
                    1.5 * std::sin(0.5 * now + i)));
        theirs.robots.push_back(
            command(i, {0.6 * std::sin(0.6 * now + 2 * i), 0.3 * std::cos(now + i)},
                    -1.0 * std::sin(0.4 * now + i)));
      }
      s.set_commands(ours);
      s.set_commands(theirs);
      s.step();
      history[key(s.time_s())] = s.truth();
      const auto frames = s.take_detections();
      WorldInput in;
      in.now_s = s.time_s();
      in.frames = frames;
      in.last_commands = have_commands ? &ours : nullptr;
      const World w = model.update(in);
      have_commands = true;
      if (s.time_s() < 1.0) continue;

      const double tc = model.latest_capture_s();
      const auto it = history.find(key(tc));
      ASSERT_NE(it, history.end());
      const World est = model.predict(tc);
      for (const sim::RobotTruth& tr : it->second.robots) {
        const RobotState* r =
            tr.team == TeamColor::kBlue ? est.find_us(tr.id) : est.find_them(tr.id);
        ASSERT_NE(r, nullptr);
        pos.add((r->pose.pos_m - tr.pose.pos_m).norm() / std::sqrt(2.0));
        vel.add((r->vel_mps - tr.vel_mps).norm() / std::sqrt(2.0));
      }
      if (est.ball.valid && it->second.ball.vel_mps.norm() < 1e-3)
        ball_pos.add((est.ball.pos_m - it->second.ball.pos_m).norm() / std::sqrt(2.0));
      // Our robots at World::t_s (now): the prediction against the raw detections.
      const sim::TruthState truth_now = s.truth();
      for (const auto& f : frames)
        for (const auto& d : f.robots_blue) {
          const RobotState* r = w.find_us(d.id);
          if (!r) continue;
          for (const auto& tr : truth_now.robots)
            if (tr.team == TeamColor::kBlue && tr.id == d.id) {
              predicted.add((r->pose.pos_m - tr.pose.pos_m).norm());
              raw.add((d.pos_m - tr.pose.pos_m).norm());
            }
        }
    }
    std::printf(
        "simulator, %d camera(s): robot pos %.2f mm, vel %.3f m/s; resting ball %.2f mm; our "
        "robot at t_s predicted %.2f mm vs raw %.2f mm\n",
        cameras, 1e3 * pos.value(), vel.value(), 1e3 * ball_pos.value(), 1e3 * predicted.value(),
        1e3 * raw.value());
    EXPECT_LT(pos.value(), 0.002);
    EXPECT_LT(vel.value(), 0.1);
    EXPECT_LT(ball_pos.value(), 0.002);
    EXPECT_LT(predicted.value(), 0.5 * raw.value());
  }
}

}  // namespace
}  // namespace playmaker::world
