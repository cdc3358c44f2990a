// A seeded run repeats exactly; another seed differs where there is noise.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "playmaker/sim/formation.h"
#include "playmaker/sim/simulator.h"

namespace playmaker::sim {
namespace {

// FNV-1a over the bytes of the doubles: any difference in any bit changes the hash.
class Hash {
 public:
  void add(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    for (int i = 0; i < 8; ++i) {
      h_ ^= (bits >> (8 * i)) & 0xff;
      h_ *= 0x100000001b3ULL;
    }
  }
  void add(const Vec2& v) {
    add(v.x());
    add(v.y());
  }
  [[nodiscard]] std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

struct RunHashes {
  std::uint64_t truth = 0;
  std::uint64_t detections = 0;
};

// Five robots a side driving in circles and kicking, for 10 s, with the given noise.
RunHashes run(std::uint64_t seed, const SimConfig& config) {
  const FieldGeometry field;
  Simulator sim(config, field, RobotModel{}, seed);
  const std::vector<int> ids{0, 1, 2, 3, 4};
  place_kickoff_formation(sim, TeamColor::kBlue, ids, 4, false, true);
  place_kickoff_formation(sim, TeamColor::kYellow, ids, 4, true, false);
  sim.place_ball({0.0, 0.0}, {0.3, 0.8});
  Hash truth, detections;
  for (int frame = 0; frame < 600; ++frame) {
    for (const TeamColor team : {TeamColor::kBlue, TeamColor::kYellow}) {
      TeamCommands cmds{team, sim.time_s(), {}};
      for (const int id : ids) {
        RobotCommand c;
        c.id = id;
        const double phase = 0.01 * frame + id + (team == TeamColor::kBlue ? 0.0 : 0.5);
        const RobotTruth me = *sim.robot(team, id);
        if (id % 2 == 0) {
          // Chases the ball and kicks it: many contacts and kicks.
          const Vec2 to_ball = sim.ball().pos_m - me.pose.pos_m;
          c.vel_robot_mps = field_to_robot_vector(me.pose, to_ball.normalized() * 1.5);
          c.angular_radps = 4.0 * angle_diff(angle_of(to_ball), me.pose.theta_rad);
          c.kick_speed_mps = 4.0;
        } else {
          c.vel_robot_mps = Vec2(1.2 * std::cos(phase), 0.8 * std::sin(2.0 * phase));
          c.angular_radps = 2.0 * std::sin(phase);
          c.dribbler = 1.0;
        }
        cmds.robots.push_back(c);
      }
      sim.set_commands(cmds);
    }
    sim.step();
    const TruthState t = sim.truth();
    truth.add(t.ball.pos_m);
    truth.add(t.ball.vel_mps);
    for (const RobotTruth& r : t.robots) {
      truth.add(r.pose.pos_m);
      truth.add(r.pose.theta_rad);
    }
    for (const DetectionFrame& f : sim.take_detections()) {
      for (const BallDetection& b : f.balls) detections.add(b.pos_m);
      for (const RobotDetection& r : f.robots_blue) detections.add(r.pos_m);
      for (const RobotDetection& r : f.robots_yellow) detections.add(r.orientation_rad);
    }
  }
  return {truth.value(), detections.value()};
}

TEST(Determinism, SameSeedGivesTheSameTrajectoryAndDetections) {
  SimConfig config;
  config.referee.start_with_kickoff = false;
  config.camera.ball_miss_probability = 0.1;
  config.robot.kick_speed_sigma_mps = 0.2;
  const RunHashes a = run(42, config), b = run(42, config);
  EXPECT_EQ(a.truth, b.truth);
  EXPECT_EQ(a.detections, b.detections);
}

TEST(Determinism, DifferentSeedsDifferWhereNoiseIsOn) {
  SimConfig config;  // camera noise on, physics without noise
  config.referee.start_with_kickoff = false;
  const RunHashes a = run(1, config), b = run(2, config);
  EXPECT_EQ(a.truth, b.truth);            // the physics has no randomness here
  EXPECT_NE(a.detections, b.detections);  // the camera has
  config.robot.kick_speed_sigma_mps = 0.2;
  EXPECT_NE(run(1, config).truth, run(2, config).truth);
}

TEST(Determinism, MovedSimulatorContinuesTheSameRun) {
  const SimConfig config;
  Simulator a(config, FieldGeometry{}, RobotModel{}, 7);
  a.add_robot(TeamColor::kBlue, 1, {{0.3, 0.2}, 1.0});
  a.place_ball({0.0, 0.0}, {1.0, 0.5});
  for (int i = 0; i < 30; ++i) a.step();
  Simulator b = std::move(a);
  for (int i = 0; i < 30; ++i) b.step();
  Simulator c(config, FieldGeometry{}, RobotModel{}, 7);
  c.add_robot(TeamColor::kBlue, 1, {{0.3, 0.2}, 1.0});
  c.place_ball({0.0, 0.0}, {1.0, 0.5});
  for (int i = 0; i < 60; ++i) c.step();
  EXPECT_EQ(b.truth(), c.truth());
}

}  // namespace
}  // namespace playmaker::sim
