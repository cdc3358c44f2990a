// The capture and dribble skills in the simulator: steal takes a still ball onto the dribbler;
// dribble_to_position carries it to a point (Completed within 20 mm), in the tactics' minimal
// loop.

#include <gtest/gtest.h>

#include <cstdio>

#include "playmaker/play/ast.h"
#include "support/tactic_loop.h"

namespace playmaker::scenarios {
namespace {

sim::SimConfig quiet_sim() {
  sim::SimConfig c;
  c.referee.enabled = false;
  c.referee.start_with_kickoff = false;
  return c;
}

TEST(DribbleScenario, StealThenDribbleToAPositionCompletes) {
  const FieldGeometry field;
  const RobotModel robot;
  int captured = 0, arrived = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    TacticLoop loop(quiet_sim(), field, robot, seed,
                    tactics::load_tactics_config(tactics::default_tactics_folder(), robot));
    Rng rng(seed);
    const Vec2 ball{rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
    const Vec2 start = ball + unit_vector(rng.uniform(-kPi, kPi)) * rng.uniform(0.3, 0.6);
    play::TacticCall steal;
    steal.name = "steal";
    loop.add(TeamColor::kBlue, 0, {start, rng.uniform(-kPi, kPi)}, tactics::make_tactic(steal));
    loop.sim().place_ball(ball);
    bool got = false;
    for (int i = 0; i < 6 * 60 && !got; ++i) {
      loop.step();
      const auto* r = loop.result(TeamColor::kBlue, 0);
      got = r && r->status == tactics::Status::kCompleted;
    }
    if (!got) continue;
    ++captured;
    play::TacticCall drib;
    drib.name = "dribble_to_position";
    play::Param p;
    p.kind = play::Param::Kind::kCoordinate;
    const Vec2 target = ball + unit_vector(rng.uniform(-kPi, kPi)) * 0.5;
    p.coordinate.vec_m = target;
    drib.params.push_back(p);
    loop.set_tactic(TeamColor::kBlue, 0, tactics::make_tactic(drib));
    bool done = false;
    for (int i = 0; i < 8 * 60 && !done; ++i) {
      loop.step();
      const auto* r = loop.result(TeamColor::kBlue, 0);
      done = r && r->status == tactics::Status::kCompleted;
    }
    if (done && (loop.sim().ball().pos_m - target).norm() < 0.05) ++arrived;
  }
  std::printf("steal captured %d / 20, dribbled to the point %d / 20\n", captured, arrived);
  EXPECT_GE(captured, 19);
  EXPECT_GE(arrived, 16);
}

}  // namespace
}  // namespace playmaker::scenarios
