// The simulator's frame: BM_SimFrame/5v5 is one 1/60 s control frame (4 physics substeps of
// 1/240 s, the kicker and dribbler, the auto-referee and the camera model with noise) with ten
// moving robots and a moving ball on the 2002 field. Target (issue 2): median under 40 µs.
// BM_SimFrame/11v11: the same with 22 robots on the Division A field; target (issue 20) 80 µs.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "playmaker/core/field.h"
#include "playmaker/core/random.h"
#include "playmaker/sim/formation.h"
#include "playmaker/sim/simulator.h"
#include "playmaker/source_tree.h"

namespace playmaker::sim {
namespace {

// The Division A field (config/fields/div_a.yaml's sizes) for eleven a side, else 2002's.
FieldGeometry field_for(int robots_per_team) {
  FieldGeometry f;
  if (robots_per_team <= 5) return f;
  return load_field(std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config/fields/div_a.yaml");
}

void BM_SimFrame(benchmark::State& state, int robots_per_team) {
  SimConfig config;
  config.referee.start_with_kickoff = false;
  Simulator sim(config, field_for(robots_per_team), RobotModel{}, 1);
  std::vector<int> ids;
  for (int i = 0; i < robots_per_team; ++i) ids.push_back(i);
  place_kickoff_formation(sim, TeamColor::kBlue, ids, robots_per_team - 1, false, true);
  place_kickoff_formation(sim, TeamColor::kYellow, ids, robots_per_team - 1, true, false);
  sim.place_ball({0.0, 0.0}, {2.0, 1.3});

  // A second of commands, made beforehand so that the loop times the simulator alone: every
  // robot drives and turns along its own smooth curve, some kick, some dribble.
  constexpr int kFrames = 60;
  std::vector<TeamCommands> blue(kFrames), yellow(kFrames);
  for (int f = 0; f < kFrames; ++f) {
    for (const TeamColor team : {TeamColor::kBlue, TeamColor::kYellow}) {
      TeamCommands& t = (team == TeamColor::kBlue ? blue : yellow)[static_cast<std::size_t>(f)];
      t.team = team;
      for (const int id : ids) {
        const double phase = 2.0 * kPi * f / kFrames + id + (team == TeamColor::kBlue ? 0 : 0.5);
        RobotCommand c;
        c.id = id;
        c.vel_robot_mps = Vec2(1.5 * std::cos(phase), 1.0 * std::sin(phase));
        c.angular_radps = 3.0 * std::sin(phase + 1.0);
        c.kick_speed_mps = id % 2 == 0 ? 4.0 : 0.0;
        c.dribbler = id % 2 == 1 ? 1.0 : 0.0;
        t.robots.push_back(c);
      }
    }
  }
  Rng rng(7);
  int f = 0;
  std::size_t detections = 0;
  for (auto _ : state) {
    sim.set_commands(blue[static_cast<std::size_t>(f)]);
    sim.set_commands(yellow[static_cast<std::size_t>(f)]);
    f = (f + 1) % kFrames;
    sim.step();
    detections += sim.take_detections().size();
    // Keep the ball moving: a stopped ball would leave Box2D nothing to do for it.
    const BallTruth b = sim.ball();
    if (b.vel_mps.squaredNorm() < 0.25)
      sim.place_ball(b.pos_m, unit_vector(rng.uniform(-kPi, kPi)) * 3.0);
  }
  benchmark::DoNotOptimize(detections);
  state.counters["sim_x_realtime"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * config.physics.frame_dt_s,
                         benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_SimFrame, 5v5, 5);
// Eleven a side on the 12 x 9 m field. Target (issue 20): median under 80 us.
BENCHMARK_CAPTURE(BM_SimFrame, 11v11, 11);

}  // namespace
}  // namespace playmaker::sim
