// Issue 7 acceptance, tactics: no field robot enters its own defense area; the goalie stays in
// it. A blocker that wants to stand inside the area (block 0 500 1) and the goalie, against a
// ball rolled at our goal from random places. Each robot runs its tactic through the match's own
// controller (app/harness.h: world model, ERRT, motion control and its regions), not through the
// strategy: the tactics are what is checked, with the navigation they run with in a match.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "harness.h"
#include "playmaker/core/random.h"
#include "playmaker/play/ast.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

TEST(DefenseAreaScenario, FieldRobotsStayOutAndTheGoalieStaysIn) {
  const app::AppConfig config = default_app_config();
  const FieldGeometry& field = config.field;
  const RobotModel& robot = config.robot;
  const Rect area = field.our_defense_area();
  int field_violations = 0, goalie_violations = 0;
  double worst_m = 1.0, goalie_worst_m = 0.0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    app::Harness loop(config, {.seed = seed, .referee = false});
    Rng rng(seed);
    loop.sim().add_robot(TeamColor::kBlue, 0, {{-0.6, 0.5}, 0.0});
    loop.sim().add_robot(TeamColor::kBlue, 4, {{-1.3, 0.0}, 0.0});
    loop.add_team({.color = TeamColor::kBlue, .robot_ids = {0, 4}, .goalie_id = 4}, {});
    loop.run_tactic(TeamColor::kBlue, 0,
                    make_tactic("block", {length_param(0.0), length_param(0.5), integer_param(1)}));
    loop.run_tactic(TeamColor::kBlue, 4, make_tactic("goalie"), /*role_index=*/-1);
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
