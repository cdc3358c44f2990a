// Issue 17, a known weak spot: the goalie's clear of a ball lying still in our defense area went
// straight out along the line from the goal centre to the ball, so that an attacker waiting just
// outside the area on that line got the ball back at once (the matches' scrambles at the area).
// On the Division B field (config/div_b.yaml: a 1 x 2 m area), over 100 seeds: the ball still at
// a random point of our area, one attacker 0.3 m outside the area on the straight-out line and a
// second in front of the area at random, standing (the clear must go past them, not through
// them). The goalie runs its own tactic through the match's controller (world model, ERRT,
// motion control). A clear is good when the ball gets 2.5 m from our goal centre without an
// attacker touching it first; goalie.clear_aim open (the widest gap on the far end line) against
// straight (the old aim).

#include <gtest/gtest.h>

#include <cstdio>

#include "harness.h"
#include "playmaker/core/random.h"
#include "playmaker/play/ast.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

struct Clears {
  int good = 0, intercepted = 0, not_kicked = 0;
};

Clears clear_trials(tactics::GoalieConfig::ClearAim aim) {
  app::AppConfig config = app::load_app_config(*app::division_config_path("b"));
  config.tactics.goalie.clear_aim = aim;
  const FieldGeometry& field = config.field;
  const Rect area = field.our_defense_area();
  const double touch_m = config.robot.radius_m + 0.0215 + 0.01;  // body + ball radius + slop
  Clears c;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    app::Harness loop(config, {.seed = seed, .referee = false});
    Rng rng(seed);
    const Vec2 goal = field.our_goal_center();
    // The ball still inside the area, clear of the goal line and the area's edges.
    const Vec2 ball{rng.uniform(area.min.x() + 0.2, area.max.x() - 0.2),
                    rng.uniform(area.min.y() + 0.2, area.max.y() - 0.2)};
    const Vec2 out = (ball - goal).normalized();
    // Where the straight-out line leaves the area, then 0.3 m further: the first attacker.
    double s = 0.0;
    while (area.contains(ball + out * s)) s += 0.01;
    const Vec2 first = ball + out * (s + 0.3);
    const Vec2 second{area.max.x() + rng.uniform(0.4, 1.2), rng.uniform(-1.5, 1.5)};
    loop.sim().add_robot(TeamColor::kBlue, 5, {{goal.x() + 0.12, 0.0}, 0.0});
    loop.sim().add_robot(TeamColor::kYellow, 0, {first, kPi});
    loop.sim().add_robot(TeamColor::kYellow, 1, {second, kPi});
    loop.add_team({.color = TeamColor::kBlue, .robot_ids = {5}, .goalie_id = 5}, {});
    loop.run_tactic(TeamColor::kBlue, 5, make_tactic("goalie"), /*role_index=*/-1);
    loop.sim().place_ball(ball);
    bool done = false;
    for (int i = 0; i < 8 * 60 && !done; ++i) {
      loop.step();
      const Vec2 b = loop.sim().ball().pos_m;
      for (int id : {0, 1}) {
        const auto r = loop.sim().robot(TeamColor::kYellow, id);
        if (r && (r->pose.pos_m - b).norm() < touch_m) {
          ++c.intercepted;
          done = true;
          break;
        }
      }
      if (!done && (b - goal).norm() > 2.5) {
        ++c.good;
        done = true;
      }
    }
    if (!done) ++c.not_kicked;
  }
  return c;
}

TEST(GoalieClearScenario, TheClearGoesThroughAGapNotIntoTheAttackerOutsideTheArea) {
  const Clears open = clear_trials(tactics::GoalieConfig::ClearAim::kOpen);
  const Clears straight = clear_trials(tactics::GoalieConfig::ClearAim::kStraight);
  std::printf(
      "goalie clears of 100: open aim %d good, %d intercepted, %d not out in 8 s; "
      "straight out %d good, %d intercepted, %d not out\n",
      open.good, open.intercepted, open.not_kicked, straight.good, straight.intercepted,
      straight.not_kicked);
  RecordProperty("open_good_of_100", open.good);
  RecordProperty("straight_good_of_100", straight.good);
  EXPECT_GE(open.good, 80);
  EXPECT_GT(open.good, straight.good + 30);
}

}  // namespace
}  // namespace playmaker::scenarios
