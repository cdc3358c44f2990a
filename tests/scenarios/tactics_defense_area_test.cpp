// Issue 7 acceptance, tactics: no field robot enters its own defense area; the goalie stays in
// it. A blocker that wants to stand inside the area (block 0 500 1) and the goalie, against a
// ball rolled at our goal from random places, in the tactics' minimal loop. The loop has no
// navigation: it only never drives toward a defense area faster than it can brake, and never into
// another robot, which is why the scenario has one field robot (two robots in contact push each
// other in; keeping them apart is navigation's job, for the controller-level test).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "playmaker/play/ast.h"
#include "support/tactic_loop.h"

namespace playmaker::scenarios {
namespace {

play::Param length(double m) {
  play::Param p;
  p.kind = play::Param::Kind::kLength;
  p.number = m;
  return p;
}

std::unique_ptr<tactics::Tactic> make(const std::string& name, std::vector<play::Param> ps = {}) {
  play::TacticCall call;
  call.name = name;
  call.params = std::move(ps);
  return tactics::make_tactic(call);
}

TEST(DefenseAreaScenario, FieldRobotsStayOutAndTheGoalieStaysIn) {
  const FieldGeometry field;
  const RobotModel robot;
  const Rect area = field.our_defense_area();
  int field_violations = 0, goalie_violations = 0;
  double worst_m = 1.0, goalie_worst_m = 0.0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    sim::SimConfig sc;
    sc.referee.enabled = false;
    sc.referee.start_with_kickoff = false;
    TacticLoop loop(sc, field, robot, seed,
                    tactics::load_tactics_config(tactics::default_tactics_folder(), robot));
    Rng rng(seed);
    play::Param side;
    side.kind = play::Param::Kind::kInteger;
    side.integer = 1;
    loop.add(TeamColor::kBlue, 0, {{-0.6, 0.5}, 0.0},
             make("block", {length(0.0), length(0.5), side}));
    loop.add(TeamColor::kBlue, 4, {{-1.3, 0.0}, 0.0}, make("goalie"));
    const Vec2 from{rng.uniform(-0.6, 0.6), rng.uniform(-1.0, 1.0)};
    const Vec2 at{-field.half_length_m(), rng.uniform(-0.5, 0.5)};
    loop.sim().place_ball(from, (at - from).normalized() * rng.uniform(1.0, 3.0));
    for (int i = 0; i < 5 * 60; ++i) {
      loop.step();
      // The body may not touch the area (1 cm allowance for the simulator's contact slop).
      if (const auto r = loop.sim().robot(TeamColor::kBlue, 0)) {
        worst_m = std::min(worst_m, distance(area, r->pose.pos_m) - robot.radius_m);
        if (distance(area, r->pose.pos_m) < robot.radius_m - 0.01) ++field_violations;
      }
      const auto g = loop.sim().robot(TeamColor::kBlue, 4);
      if (g) goalie_worst_m = std::max(goalie_worst_m, distance(area, g->pose.pos_m));
      if (g && !area.contains(g->pose.pos_m, 0.01)) ++goalie_violations;
    }
  }
  std::printf("closest field robot body to the area: %.3f m; goalie centre furthest out: %.3f m\n",
              worst_m, goalie_worst_m);
  EXPECT_EQ(field_violations, 0);
  EXPECT_EQ(goalie_violations, 0);
}

}  // namespace
}  // namespace playmaker::scenarios
