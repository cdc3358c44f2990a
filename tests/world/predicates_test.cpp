#include "playmaker/world/predicates.h"

#include <gtest/gtest.h>

#include "playmaker/world/high_level.h"

namespace playmaker::world {
namespace {

RobotState robot_at(int id, Vec2 p) {
  RobotState r;
  r.id = id;
  r.pose.pos_m = p;
  return r;
}

World world_with_ball(Vec2 ball) {
  World w;
  w.ball.valid = true;
  w.ball.pos_m = ball;
  w.high_level.ball_threshold_m = ball;
  w.game.phase = GamePhase::kRunning;
  return w;
}

TEST(Predicates, LookupByNameAndBack) {
  EXPECT_EQ(kPredicates.size(), 21u);
  for (const auto& info : kPredicates) {
    const auto found = find_predicate(info.name);
    ASSERT_TRUE(found.has_value()) << info.name;
    EXPECT_EQ(found->predicate, info.predicate);
    EXPECT_EQ(to_string(info.predicate), info.name);
  }
  EXPECT_FALSE(find_predicate("offence").has_value());
  EXPECT_FALSE(find_predicate("").has_value());
  EXPECT_EQ(find_predicate("ball_x_gt")->arg, PredicateArg::kLengthMm);
  EXPECT_EQ(find_predicate("n_opponents_our_side")->arg, PredicateArg::kCount);
}

// §1.10 #1: in 2002 these six all evaluated `defense`. Each has its own rule here.
TEST(Predicates, EachIsWiredToItsOwnRule) {
  World w = world_with_ball({0.0, 0.0});
  w.high_level.situation = Situation::kOffense;
  w.high_level.possession = Possession::kOurs;
  w.high_level.field_position = FieldPosition::kTheirSide;
  EXPECT_TRUE(evaluate(Predicate::kOffense, w));
  EXPECT_FALSE(evaluate(Predicate::kDefense, w));
  EXPECT_TRUE(evaluate(Predicate::kOurBall, w));
  EXPECT_FALSE(evaluate(Predicate::kTheirBall, w));
  EXPECT_FALSE(evaluate(Predicate::kLooseBall, w));
  EXPECT_TRUE(evaluate(Predicate::kTheirSide, w));
  EXPECT_FALSE(evaluate(Predicate::kOurSide, w));
  EXPECT_FALSE(evaluate(Predicate::kMidfield, w));
  w.high_level.possession = Possession::kTheirs;
  w.high_level.field_position = FieldPosition::kOurSide;
  EXPECT_TRUE(evaluate(Predicate::kTheirBall, w));
  EXPECT_TRUE(evaluate(Predicate::kOurSide, w));
  w.high_level.possession = Possession::kLoose;
  w.high_level.field_position = FieldPosition::kMidfield;
  EXPECT_TRUE(evaluate(Predicate::kLooseBall, w));
  EXPECT_TRUE(evaluate(Predicate::kMidfield, w));
  w.high_level.situation = Situation::kDefense;
  EXPECT_TRUE(evaluate(Predicate::kDefense, w));
  EXPECT_FALSE(evaluate(Predicate::kOffense, w));
}

TEST(Predicates, RestartsFromTheGameState) {
  World w;
  const std::vector<std::tuple<GamePhase, Side, Predicate>> cases{
      {GamePhase::kKickoff, Side::kUs, Predicate::kOurKickoff},
      {GamePhase::kKickoff, Side::kThem, Predicate::kTheirKickoff},
      {GamePhase::kFreeKick, Side::kUs, Predicate::kOurFreekick},
      {GamePhase::kFreeKick, Side::kThem, Predicate::kTheirFreekick},
      {GamePhase::kPenalty, Side::kUs, Predicate::kOurPenalty},
      {GamePhase::kPenalty, Side::kThem, Predicate::kTheirPenalty},
  };
  for (const auto& [phase, owner, pred] : cases) {
    w.game.phase = phase;
    w.game.restart_owner = owner;
    for (const auto& [p2, o2, other] : cases)
      EXPECT_EQ(evaluate(other, w), other == pred) << to_string(other) << " in " << to_string(pred);
  }
  w.game.phase = GamePhase::kRunning;
  w.game.restart_owner = Side::kNone;
  for (const auto& [p, o, pred] : cases) EXPECT_FALSE(evaluate(pred, w));
}

TEST(Predicates, CornersUseTheFieldsDefenseArea) {
  // 2.8 m field: x beyond 1.4 - 0.225 - 0.09 = 1.085, |y| beyond 0.5.
  World w = world_with_ball({1.1, 0.6});
  EXPECT_TRUE(evaluate(Predicate::kInTheirCorner, w));
  EXPECT_FALSE(evaluate(Predicate::kInOurCorner, w));
  w.high_level.ball_threshold_m = {1.07, 0.6};
  EXPECT_FALSE(evaluate(Predicate::kInTheirCorner, w));
  w.high_level.ball_threshold_m = {1.1, 0.45};
  EXPECT_FALSE(evaluate(Predicate::kInTheirCorner, w));
  w.high_level.ball_threshold_m = {-1.1, -0.6};
  EXPECT_TRUE(evaluate(Predicate::kInOurCorner, w));
  // A Div B field moves the corners.
  w.field.length_m = 9.0;
  w.field.defense_depth_m = 1.0;
  w.field.defense_width_m = 2.0;
  w.high_level.ball_threshold_m = {-3.5, -1.1};
  EXPECT_TRUE(evaluate(Predicate::kInOurCorner, w));
  w.high_level.ball_threshold_m = {-3.3, -1.1};
  EXPECT_FALSE(evaluate(Predicate::kInOurCorner, w));
}

TEST(Predicates, BallThresholdsAndOpponentCount) {
  World w = world_with_ball({0.5, -0.3});
  EXPECT_TRUE(evaluate(Predicate::kBallXGt, w, 0.4));
  EXPECT_FALSE(evaluate(Predicate::kBallXGt, w, 0.6));
  EXPECT_TRUE(evaluate(Predicate::kBallXLt, w, 0.6));
  EXPECT_TRUE(evaluate(Predicate::kBallAbsYGt, w, 0.2));
  EXPECT_FALSE(evaluate(Predicate::kBallAbsYLt, w, 0.2));
  // The predicates read the dead-banded position, not the raw ball (CMDragons ballXThreshold).
  w.ball.pos_m = {0.0, 0.0};
  EXPECT_TRUE(evaluate(Predicate::kBallXGt, w, 0.4));
  w.them = {robot_at(0, {-0.5, 0.0}), robot_at(1, {-1.0, 0.3}), robot_at(2, {-0.3, 0.0})};
  EXPECT_TRUE(evaluate(Predicate::kNOpponentsOurSide, w, 2));
  EXPECT_FALSE(evaluate(Predicate::kNOpponentsOurSide, w, 3));
  EXPECT_TRUE(evaluate(Predicate::kNOpponentsOurSide, w, 0));
}

// --- The high level (§1.5) ---

struct Stepper {
  World w = world_with_ball({0.0, 0.0});
  PredicateConfig c;
  void step(double dt_s, int n = 1) {
    for (int i = 0; i < n; ++i) w.high_level = update_high_level(w.high_level, w, dt_s, c);
  }
};

TEST(HighLevel, BallThresholdFollowsWithADeadBand) {
  Stepper s;
  s.w.high_level.ball_threshold_m = {0.0, 0.0};
  s.w.ball.pos_m = {0.09, -0.05};
  s.step(0.016);
  EXPECT_EQ(s.w.high_level.ball_threshold_m, Vec2(0.0, 0.0));
  s.w.ball.pos_m = {0.6, -0.35};
  s.step(0.016);
  EXPECT_NEAR(s.w.high_level.ball_threshold_m.x(), 0.5, 1e-12);
  EXPECT_NEAR(s.w.high_level.ball_threshold_m.y(), -0.25, 1e-12);
  EXPECT_EQ(s.w.high_level.field_position, FieldPosition::kTheirSide);
  s.w.ball.pos_m = {0.45, -0.3};  // back within the band: unchanged
  s.step(0.016);
  EXPECT_NEAR(s.w.high_level.ball_threshold_m.x(), 0.5, 1e-12);
  s.w.ball.pos_m = {-0.6, 0.0};
  s.step(0.016);
  EXPECT_EQ(s.w.high_level.field_position, FieldPosition::kOurSide);
}

TEST(HighLevel, PossessionNeedsUsAloneForPointTwoSecondsAndThemForPointThree) {
  Stepper s;
  s.w.us = {robot_at(0, {0.15, 0.0})};
  s.w.them = {robot_at(0, {1.0, 0.0})};
  s.step(0.05, 4);  // 0.2 s: not yet more than 0.2
  EXPECT_EQ(s.w.high_level.possession, Possession::kLoose);
  s.step(0.05);
  EXPECT_EQ(s.w.high_level.possession, Possession::kOurs);
  // They arrive too: both at the ball, the times are held and possession stays.
  s.w.them = {robot_at(0, {-0.15, 0.0})};
  s.step(0.05, 10);
  EXPECT_EQ(s.w.high_level.possession, Possession::kOurs);
  // We leave: they are alone; 0.3 s later it is theirs.
  s.w.us = {robot_at(0, {1.0, 0.0})};
  s.step(0.05, 6);
  EXPECT_EQ(s.w.high_level.possession, Possession::kOurs);
  s.step(0.05);
  EXPECT_EQ(s.w.high_level.possession, Possession::kTheirs);
  // Nobody near: loose at once.
  s.w.them = {robot_at(0, {-1.0, 0.0})};
  s.step(0.05);
  EXPECT_EQ(s.w.high_level.possession, Possession::kLoose);
}

TEST(HighLevel, SituationUpdatesOnlyWhileRunning) {
  Stepper s;
  s.w.game.phase = GamePhase::kStop;
  s.w.high_level.situation = Situation::kDefense;
  s.step(0.016);
  EXPECT_EQ(s.w.high_level.situation, Situation::kDefense);  // unchanged in STOP
  s.w.game.phase = GamePhase::kFreeKick;
  s.w.game.restart_owner = Side::kUs;
  s.step(0.016);
  EXPECT_EQ(s.w.high_level.situation, Situation::kSpecial);
  EXPECT_EQ(s.w.high_level.possession, Possession::kOurs);  // from the restart's owner
  s.w.game.phase = GamePhase::kRunning;
  s.step(0.016);
  EXPECT_EQ(s.w.high_level.situation, Situation::kOffense);  // from Special
  s.w.ball.pos_m = {-0.7, 0.0};
  s.step(0.016);
  EXPECT_EQ(s.w.high_level.situation, Situation::kDefense);  // ball on our side
  s.w.ball.pos_m = {0.0, 0.0};
  s.step(0.016);
  EXPECT_EQ(s.w.high_level.situation, Situation::kDefense);  // midfield, loose: unchanged
  s.w.ball.pos_m = {0.7, 0.0};
  s.step(0.016);
  EXPECT_EQ(s.w.high_level.situation, Situation::kOffense);
  s.w.game.phase = GamePhase::kHalt;
  s.step(0.016);
  EXPECT_EQ(s.w.high_level.situation, Situation::kSpecial);
}

TEST(HighLevel, ConfiguredThresholdsScaleToABiggerField) {
  Stepper s;
  s.c.side_x_m = 1.5;
  s.c.possession_radius_m = 0.25;
  s.w.ball.pos_m = {1.55, 0.0};
  s.w.us = {robot_at(0, {1.78, 0.0})};
  s.step(0.1, 3);
  EXPECT_EQ(s.w.high_level.field_position, FieldPosition::kMidfield);  // threshold at 1.45
  EXPECT_EQ(s.w.high_level.possession, Possession::kOurs);
  s.w.ball.pos_m = {1.65, 0.0};
  s.step(0.1);
  EXPECT_EQ(s.w.high_level.field_position, FieldPosition::kTheirSide);
}

}  // namespace
}  // namespace playmaker::world
