// APPLICABLE (OR of ANDs) and DONE (first match) on a World.

#include "playmaker/play/conditions.h"

#include <gtest/gtest.h>

#include "playmaker/play/parser.h"

namespace playmaker::play {
namespace {

Play parse(const std::string& header) {
  const auto r = parse_play("PLAY T\n" + header + "ROLE 1\n\tstop\n", "t.ply");
  EXPECT_TRUE(r.ok());
  return r.value.value_or(Play{});
}

world::World offense_world(Vec2 ball_threshold_m) {
  world::World w;
  w.game.phase = world::GamePhase::kRunning;
  w.high_level.situation = world::Situation::kOffense;
  w.high_level.possession = world::Possession::kOurs;
  w.high_level.ball_threshold_m = ball_threshold_m;
  w.ball.pos_m = ball_threshold_m;
  return w;
}

TEST(Conditions, ApplicableLinesAreOredAndTermsAnded) {
  const Play p = parse(
      "APPLICABLE offense {ball_x_gt 500}\n"
      "APPLICABLE defense\n");
  EXPECT_TRUE(applicable(p, offense_world({0.6, 0.0})));
  EXPECT_FALSE(applicable(p, offense_world({0.4, 0.0})));
  world::World d = offense_world({0.4, 0.0});
  d.high_level.situation = world::Situation::kDefense;
  EXPECT_TRUE(applicable(p, d));
}

TEST(Conditions, NegationAndArgumentsInMetres) {
  const Play p = parse("APPLICABLE !defense {!ball_absy_gt 350}\n");
  EXPECT_TRUE(applicable(p, offense_world({0.0, 0.3})));
  EXPECT_FALSE(applicable(p, offense_world({0.0, -0.4})));
}

TEST(Conditions, APlayWithoutApplicableLinesIsAlwaysApplicable) {
  EXPECT_TRUE(applicable(parse(""), world::World{}));
}

TEST(Conditions, TheFirstMatchingDoneLineGivesTheOutcome) {
  const Play p = parse(
      "DONE completed {ball_x_gt 1000}\n"
      "DONE aborted !offense\n"
      "DONE succeeded {ball_x_gt 500}\n");
  EXPECT_EQ(done_outcome(p, offense_world({0.0, 0.0})), std::nullopt);
  EXPECT_EQ(done_outcome(p, offense_world({1.1, 0.0})), Outcome::kCompleted);
  EXPECT_EQ(done_outcome(p, offense_world({0.7, 0.0})), Outcome::kSucceeded);
  world::World d = offense_world({1.1, 0.0});
  d.high_level.situation = world::Situation::kDefense;
  EXPECT_EQ(done_outcome(p, d), Outcome::kCompleted);
  d.high_level.ball_threshold_m = {0.0, 0.0};
  EXPECT_EQ(done_outcome(p, d), Outcome::kAborted);
}

TEST(Conditions, PossessionPredicatesAreWiredToTheirOwnTests) {
  // The 2002 parser sent their_ball to pred_defense (§1.10 #1): here it tests possession.
  const Play p = parse("APPLICABLE their_ball\n");
  world::World w = offense_world({0.0, 0.0});
  w.high_level.situation = world::Situation::kDefense;
  w.high_level.possession = world::Possession::kOurs;
  EXPECT_FALSE(applicable(p, w));
  w.high_level.situation = world::Situation::kOffense;
  w.high_level.possession = world::Possession::kTheirs;
  EXPECT_TRUE(applicable(p, w));
}

}  // namespace
}  // namespace playmaker::play
