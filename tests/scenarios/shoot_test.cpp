// Issue 7 acceptance, through the real stack (app/harness.h: a Controller per team, world
// model, strategy, tactics, ERRT and motion control, as `playmaker sim` plays): shoot at an empty
// goal from 1 m in front scores in >= 95 % of 100 seeds; against a blocking goalie, aiming beats
// not aiming.

#include <gtest/gtest.h>

#include <cstdio>

#include "app_config.h"
#include "harness.h"
#include "playmaker/core/random.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

std::string shoot_play(const std::string& mode) {
  return "PLAY Test Shoot " + mode + "\nROLE 1\n\tshoot " + mode + "\n\tnone\n";
}

// The goalie's team has only its goalie: the one-role play's role stays empty and the executor
// runs the goalie tactic for robot 0.
const char* kGoalieOnly = "PLAY Test Goalie Only\nROLE 1\n\tstop\n\tnone\n";

// One shot from around `ball` (blue attacks +x), the shooter starting behind or beside it: a goal
// within 8 s, or with `first_shot_only` the first kick's own (it ends once the kicked ball turns
// back from the goal, a save, or stops).
bool shoot_once(const app::AppConfig& config, std::uint64_t seed, const std::string& mode,
                bool goalie, Vec2 ball, bool first_shot_only = false) {
  app::Harness loop(config, {.seed = seed, .referee = false});
  Rng rng(seed);
  const double around = rng.uniform(-2.0, 2.0);  // rad from straight behind
  const double dist = rng.uniform(0.25, 0.6);
  const Vec2 start = ball + unit_vector(kPi + around) * dist;
  loop.sim().add_robot(TeamColor::kBlue, 0, {start, rng.uniform(-kPi, kPi)});
  loop.add_team({.color = TeamColor::kBlue, .robot_ids = {0}, .defends_positive_x = false},
                playbook_from_text({shoot_play(mode)}));
  if (goalie) {
    loop.sim().add_robot(TeamColor::kYellow, 0, {{config.field.half_length_m() - 0.1, 0.0}, kPi});
    loop.add_team(
        {.color = TeamColor::kYellow, .robot_ids = {0}, .goalie_id = 0, .defends_positive_x = true},
        playbook_from_text({kGoalieOnly}));
  }
  loop.sim().place_ball(ball);
  bool kicked = false;
  for (int i = 0; i < 8 * 60 && goals(loop.sim(), TeamColor::kBlue, true) == 0; ++i) {
    loop.step();
    if (!first_shot_only) continue;
    const Vec2 v = loop.sim().truth().ball.vel_mps;
    if (!kicked) {
      kicked = v.x() > 2.0;
    } else if (v.x() <= 0.0 || v.norm() < 0.5) {
      break;
    }
  }
  return goals(loop.sim(), TeamColor::kBlue, true) > 0;
}

TEST(StackShoot, EmptyGoalFromOneMetreScoresInAtLeast95Of100Seeds) {
  const app::AppConfig config = default_app_config();
  int scored = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    Rng rng(seed * 7919);
    const Vec2 ball{config.field.half_length_m() - 1.0, rng.uniform(-0.05, 0.05)};
    scored += shoot_once(config, seed, "A", false, ball) ? 1 : 0;
  }
  RecordProperty("goals_of_100", scored);
  std::printf("empty goal from 1 m: %d / 100\n", scored);
  EXPECT_GE(scored, 95);
}

TEST(StackShoot, AgainstABlockingGoalieAimingBeatsNotAiming) {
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

// Division A (12 x 9 m, a 1.8 m goal, today's robots) against its keeper on the goal line, the
// first kick only (no rebound): the centre of the widest gap leaves the keeper half a gap to cover
// and it saves almost every shot from beyond 2-3 m; the point it is slowest to reach (`shoot.aim:
// lead`) scores from farther.
TEST(StackShoot, DivisionAAimingAtTheKeepersSlowestPointScoresFromFarther) {
  app::AppConfig config = app::load_app_config(*app::division_config_path("a"));
  const auto tally = [&](tactics::ShootConfig::Aim aim, double from_goal_m) {
    config.tactics.shoot.aim = aim;
    int scored = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      Rng rng(seed * 15485863);
      const Vec2 ball{config.field.half_length_m() - from_goal_m, rng.uniform(-1.0, 1.0)};
      scored += shoot_once(config, seed, "A", true, ball, true) ? 1 : 0;
    }
    return scored;
  };
  int widest_total = 0, lead_total = 0;
  for (const double d : {2.5, 3.0, 3.5, 4.0, 5.0}) {
    const int widest = tally(tactics::ShootConfig::Aim::kWidest, d);
    const int lead = tally(tactics::ShootConfig::Aim::kLead, d);
    std::printf("division a, %.1f m out: widest gap %d / 40, most lead %d / 40\n", d, widest, lead);
    widest_total += widest;
    lead_total += lead;
  }
  RecordProperty("widest_goals_of_200", widest_total);
  RecordProperty("lead_goals_of_200", lead_total);
  EXPECT_GT(lead_total, widest_total);
}

}  // namespace
}  // namespace playmaker::scenarios
