// BM_ShotAim: what a shooter's aim costs a frame on the Division A field, from 4 m out with the
// keeper on its line and four defenders in front of their area (the shape naive and main defend
// in). /widest is the centre of the widest gap (best_aim); /lead the point with the most time
// over every opponent's touch (best_shot, `shoot.aim: lead`, Division A and B).

#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "playmaker/tactics/evaluation.h"

namespace playmaker::tactics {
namespace {

struct ShotScene {
  Segment goal{{6.0, -0.868}, {6.0, 0.868}};
  Vec2 from{2.0, 0.3};
  std::vector<world::RobotState> them;
  Obstacles obstacles;
  RobotModel model;

  ShotScene() {
    model.max_speed_mps = 3.5;
    model.max_accel_mps2 = 4.0;
    const std::array<Vec2, 11> at{{{5.89, 0.1},
                                   {3.9, -1.2},
                                   {3.9, -0.4},
                                   {3.9, 0.5},
                                   {3.9, 1.3},
                                   {1.0, 2.0},
                                   {0.0, -2.0},
                                   {-1.0, 0.0},
                                   {-2.5, 1.5},
                                   {-2.5, -1.5},
                                   {-4.0, 0.0}}};
    for (int i = 0; i < static_cast<int>(at.size()); ++i) {
      world::RobotState r;
      r.id = i;
      r.pose = {at[static_cast<std::size_t>(i)], 3.14};
      r.visible = true;
      them.push_back(r);
      obstacles.add({r.pose.pos_m, 0.12});
    }
  }
};

void BM_ShotAimWidest(benchmark::State& state) {
  const ShotScene s;
  for (auto _ : state) benchmark::DoNotOptimize(best_aim(s.from, s.goal, s.obstacles.view()));
}
BENCHMARK(BM_ShotAimWidest)->Name("BM_ShotAim/widest");

void BM_ShotAimLead(benchmark::State& state) {
  const ShotScene s;
  const ShotOptions opt{.speed_mps = 6.0, .touch_radius_m = 0.11, .reaction_s = 0.05};
  for (auto _ : state)
    benchmark::DoNotOptimize(best_shot(s.from, s.goal, s.obstacles.view(), opt, s.them, s.model));
}
BENCHMARK(BM_ShotAimLead)->Name("BM_ShotAim/lead");

}  // namespace
}  // namespace playmaker::tactics
