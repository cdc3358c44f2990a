// Issue 7 acceptance, tactics: shoot at an empty goal from 1 m in front scores in >= 95 % of 100
// seeds; against a blocking goalie, aiming beats not aiming. Each tactic runs through the match's
// own controller (app/harness.h: camera -> world model -> tactic -> ERRT -> motion control)
// instead of the strategy.

#include <gtest/gtest.h>

#include <cstdio>

#include "harness.h"
#include "playmaker/core/random.h"
#include "playmaker/play/ast.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

bool blue_scored(const sim::Simulator& s) {
  for (const auto& g : s.goals())
    if (g.scored_by == TeamColor::kBlue && g.in_positive_x_goal) return true;
  return false;
}

// One shot from around `ball`, the shooter starting somewhere behind or beside it.
bool shoot_once(const app::AppConfig& config, std::uint64_t seed, const std::string& mode,
                bool goalie, Vec2 ball) {
  app::Harness loop(config, {.seed = seed, .referee = false});
  Rng rng(seed);
  const double around = rng.uniform(-2.0, 2.0);  // rad from straight behind
  const double dist = rng.uniform(0.25, 0.6);
  const Vec2 start = ball + unit_vector(kPi + around) * dist;
  loop.sim().add_robot(TeamColor::kBlue, 0, {start, rng.uniform(-kPi, kPi)});
  loop.add_team({.color = TeamColor::kBlue, .robot_ids = {0}}, {});
  loop.run_tactic(TeamColor::kBlue, 0, make_tactic("shoot", {keyword_param(mode)}));
  if (goalie) {
    // Their goalie (yellow defends +x), running our goalie tactic in its own attack frame.
    loop.sim().add_robot(TeamColor::kYellow, 0, {{config.field.half_length_m() - 0.1, 0.0}, kPi});
    loop.add_team(
        {.color = TeamColor::kYellow, .robot_ids = {0}, .goalie_id = 0, .defends_positive_x = true},
        {});
    loop.run_tactic(TeamColor::kYellow, 0, make_tactic("goalie"), /*role_index=*/-1);
  }
  loop.sim().place_ball(ball);
  for (int i = 0; i < 8 * 60 && !blue_scored(loop.sim()); ++i) loop.step();
  return blue_scored(loop.sim());
}

TEST(ShootScenario, EmptyGoalFromOneMetreScoresInAtLeast95Of100Seeds) {
  const app::AppConfig config = default_app_config();
  int goals = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    Rng rng(seed * 7919);
    const Vec2 ball{config.field.half_length_m() - 1.0, rng.uniform(-0.05, 0.05)};
    goals += shoot_once(config, seed, "A", false, ball) ? 1 : 0;
  }
  std::printf("empty goal from 1 m: %d / 100\n", goals);
  RecordProperty("goals_of_100", goals);
  EXPECT_GE(goals, 95);
}

TEST(ShootScenario, AgainstABlockingGoalieAimingBeatsNotAiming) {
  const app::AppConfig config = default_app_config();
  int aimed = 0, straight = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    Rng rng(seed * 104729);
    const Vec2 ball{config.field.half_length_m() - 1.0, rng.uniform(-0.3, 0.3)};
    aimed += shoot_once(config, seed, "A", true, ball) ? 1 : 0;
    straight += shoot_once(config, seed, "N", true, ball) ? 1 : 0;
  }
  RecordProperty("aimed_goals_of_100", aimed);
  RecordProperty("not_aimed_goals_of_100", straight);
  std::printf("against a goalie: aimed %d / 100, not aimed %d / 100\n", aimed, straight);
  EXPECT_GT(aimed, straight);
}

// Issue 17's weak spot, shots from sharp angles: the ball beside the corner of their defense
// area (0.05-0.25 m outside its side, up to its depth in front of the goal line), the goal seen
// steeply, against their goalie; 100 seeds, aimed shots. 49 of 100 go in (from 1 m in front,
// above, 100). It was 16: the kick run's target through the ball lay inside the area, the area
// rule moved it out and called the kick off, and in 60 of the 100 the shooter pushed the ball
// along the area's edge for the whole 8 s without kicking; now the run stops at the area's margin
// with the kicker armed (tactic_base: kick_run_stop). Every trial now kicks; the misses are shots
// the goalie stands in (from there the goal is narrower than its body), the goals mostly off it.
// Aimed at the keeper's slowest point instead (shoot.aim: lead, the divisions'): 46, printed
// beside it, not held: from there the gaps past the keeper are narrower than the kicker's spread
// margin and the aim falls back to the widest gap's centre, or to a point no better.
int sharp_angle_goals(const app::AppConfig& config) {
  const FieldGeometry& f = config.field;
  int goals = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    Rng rng(seed * 15485863);
    const double side = rng.uniform(-1.0, 1.0) < 0.0 ? -1.0 : 1.0;
    const Vec2 ball{f.half_length_m() - rng.uniform(0.05, 1.0) * f.defense_depth_m,
                    side * (0.5 * f.defense_width_m + rng.uniform(0.05, 0.25))};
    goals += shoot_once(config, seed, "A", true, ball) ? 1 : 0;
  }
  return goals;
}

TEST(ShootScenario, FromASharpAngleBesideTheirDefenseAreaAgainstTheGoalie) {
  app::AppConfig config = default_app_config();
  const int goals = sharp_angle_goals(config);
  std::printf("sharp angle beside their area, against a goalie: %d / 100\n", goals);
  RecordProperty("goals_of_100", goals);
  EXPECT_GE(goals, 42);
  config.tactics.shoot.aim = tactics::ShootConfig::Aim::kLead;
  const int lead = sharp_angle_goals(config);
  std::printf("... aimed at the keeper's slowest point (shoot.aim: lead): %d / 100\n", lead);
  RecordProperty("lead_goals_of_100", lead);
}

}  // namespace
}  // namespace playmaker::scenarios
