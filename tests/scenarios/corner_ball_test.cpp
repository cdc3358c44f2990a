// Issue 17, a known weak spot: a ball deep in a corner of the field, where no robot can get
// behind it to kick it out. Over 100 seeds on the 2002 field: the ball still 0.02-0.08 m from both
// walls of a random corner, one robot 0.5-1.0 m away running `shoot A` through the match's
// controller (world model, ERRT, motion control). It is out when the ball is 0.4 m from the corner
// within 8 s. No line to a kick can be reached there (a body cannot get behind the ball), and the
// reachable ones kicked it into the corner, from where it came straight back: 8 of 100 got out.
// Now the robot takes it on the dribbler facing into the corner and backs out with it
// (BallSkill, Lineup::cornered; capture.corner_back_out_*), then kicks as usual.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "harness.h"
#include "playmaker/core/random.h"
#include "playmaker/play/ast.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

TEST(CornerBallScenario, ABallDeepInACornerIsGotOut) {
  const app::AppConfig config = default_app_config();
  const FieldGeometry& field = config.field;
  int out = 0;
  double slowest_s = 0.0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    app::Harness loop(config, {.seed = seed, .referee = false});
    Rng rng(seed);
    const double sx = rng.uniform(-1.0, 1.0) < 0.0 ? -1.0 : 1.0;
    const double sy = rng.uniform(-1.0, 1.0) < 0.0 ? -1.0 : 1.0;
    const Vec2 corner{sx * field.half_length_m(), sy * field.half_width_m()};
    const Vec2 ball = corner - Vec2(sx * rng.uniform(0.02, 0.08), sy * rng.uniform(0.02, 0.08));
    const Vec2 robot = corner - Vec2(sx, sy).normalized() * rng.uniform(0.5, 1.0);
    loop.sim().add_robot(TeamColor::kBlue, 0, {robot, rng.uniform(-kPi, kPi)});
    loop.add_team({.color = TeamColor::kBlue, .robot_ids = {0}}, {});
    loop.run_tactic(TeamColor::kBlue, 0, make_tactic("shoot", {keyword_param("A")}), 0);
    loop.sim().place_ball(ball);
    for (int i = 0; i < 8 * 60; ++i) {
      loop.step();
      if ((loop.sim().ball().pos_m - corner).norm() > 0.4) {
        ++out;
        slowest_s = std::max(slowest_s, i / 60.0);
        break;
      }
    }
  }
  std::printf("balls got out of the corner: %d / 100 (slowest %.1f s)\n", out, slowest_s);
  RecordProperty("out_of_100", out);
  EXPECT_GE(out, 90);
}

}  // namespace
}  // namespace playmaker::scenarios
