#include "playmaker/world/referee_state.h"

#include <gtest/gtest.h>

#include "playmaker/world/predicates.h"

namespace playmaker::world {
namespace {

using C = RefereeCommand;

class RefereeStateTest : public ::testing::Test {
 protected:
  std::vector<LogRecord> records;
  RefereeState ref{RefereeConfig{}, TeamColor::kBlue, 4, Logger::capture(&records)};
  std::uint32_t counter = 0;
  double t_s = 0.0;
  Vec2 ball{0.0, 0.0};

  void send(C c, std::optional<Vec2> target = std::nullopt) {
    RefereeMessage m;
    m.t_s = t_s;
    m.command = c;
    m.command_counter = ++counter;
    m.stage = RefereeStage::kNormalFirstHalf;
    m.goalie_blue = 4;
    m.goalie_yellow = 0;
    m.designated_position_m = target;
    ref.on_message(m);
    ref.update(t_s, ball);
  }
  void advance(double dt_s) {
    t_s += dt_s;
    ref.update(t_s, ball);
  }
  [[nodiscard]] const GameState& s() const { return ref.state(); }
  [[nodiscard]] int warnings() const {
    int n = 0;
    for (const auto& r : records) n += r.level >= LogLevel::kWarn;
    return n;
  }
  [[nodiscard]] bool holds(Predicate p) const {
    World w;
    w.game = s();
    return evaluate(p, w);
  }
};

TEST_F(RefereeStateTest, StartsHalted) {
  EXPECT_EQ(s().phase, GamePhase::kHalt);
  EXPECT_EQ(s().our_goalie_id, 4);
}

TEST_F(RefereeStateTest, OurKickoffIsReadyAtNormalStartAndRunsOnceTheBallMoves) {
  send(C::kStop);
  EXPECT_EQ(s().phase, GamePhase::kStop);
  EXPECT_TRUE(s().stopped());
  send(C::kPrepareKickoffBlue);
  EXPECT_EQ(s().phase, GamePhase::kKickoff);
  EXPECT_EQ(s().restart_owner, Side::kUs);
  EXPECT_FALSE(s().ready);
  EXPECT_TRUE(holds(Predicate::kOurKickoff));
  EXPECT_FALSE(holds(Predicate::kTheirKickoff));
  advance(1.0);
  send(C::kNormalStart);
  EXPECT_EQ(s().phase, GamePhase::kKickoff);
  EXPECT_TRUE(s().ready);
  ball = {0.04, 0.0};  // not yet 0.05 m
  advance(0.5);
  EXPECT_EQ(s().phase, GamePhase::kKickoff);
  EXPECT_TRUE(holds(Predicate::kOurKickoff));
  ball = {0.051, 0.0};
  advance(0.02);
  EXPECT_EQ(s().phase, GamePhase::kRunning);
  EXPECT_TRUE(s().running());
  EXPECT_EQ(s().restart_owner, Side::kNone);
  EXPECT_FALSE(holds(Predicate::kOurKickoff));
}

TEST_F(RefereeStateTest, KickoffNotTakenRunsAfterTheTimeout) {
  send(C::kPrepareKickoffYellow);
  EXPECT_TRUE(holds(Predicate::kTheirKickoff));
  send(C::kNormalStart);
  advance(9.9);
  EXPECT_EQ(s().phase, GamePhase::kKickoff);
  advance(0.2);
  EXPECT_EQ(s().phase, GamePhase::kRunning);
}

TEST_F(RefereeStateTest, FreeKickRunsOnceTheBallMoves) {
  send(C::kStop);
  send(C::kDirectFreeYellow);
  EXPECT_EQ(s().phase, GamePhase::kFreeKick);
  EXPECT_EQ(s().restart_owner, Side::kThem);
  EXPECT_TRUE(holds(Predicate::kTheirFreekick));
  EXPECT_FALSE(holds(Predicate::kOurFreekick));
  advance(2.0);
  EXPECT_EQ(s().phase, GamePhase::kFreeKick);
  ball = {0.0, 0.06};
  advance(0.02);
  EXPECT_EQ(s().phase, GamePhase::kRunning);
  send(C::kStop);
  send(C::kIndirectFreeBlue);
  EXPECT_TRUE(holds(Predicate::kOurFreekick));
  advance(10.1);  // not taken: in play after the timeout
  EXPECT_EQ(s().phase, GamePhase::kRunning);
}

TEST_F(RefereeStateTest, PenaltyGoalAndHalt) {
  send(C::kPreparePenaltyBlue);
  EXPECT_TRUE(holds(Predicate::kOurPenalty));
  send(C::kNormalStart);
  EXPECT_TRUE(holds(Predicate::kOurPenalty));
  ball = {0.3, 0.0};
  advance(0.1);
  EXPECT_TRUE(s().running());
  // The goal: the game controller raises our score and stops.
  RefereeMessage m;
  m.t_s = t_s;
  m.command = C::kStop;
  m.command_counter = ++counter;
  m.score_blue = 1;
  m.score_yellow = 0;
  m.goalie_yellow = 7;
  ref.on_message(m);
  EXPECT_EQ(s().our_score, 1);
  EXPECT_EQ(s().their_score, 0);
  EXPECT_EQ(s().their_goalie_id, 7);
  EXPECT_EQ(s().phase, GamePhase::kStop);
  send(C::kHalt);
  EXPECT_EQ(s().phase, GamePhase::kHalt);
}

TEST_F(RefereeStateTest, ForceStartTimeoutAndPlacement) {
  send(C::kForceStart);
  EXPECT_TRUE(s().running());
  send(C::kTimeoutYellow);
  EXPECT_EQ(s().phase, GamePhase::kTimeout);
  EXPECT_EQ(s().restart_owner, Side::kThem);
  send(C::kBallPlacementBlue, Vec2(1.0, -0.5));
  EXPECT_EQ(s().phase, GamePhase::kBallPlacement);
  EXPECT_EQ(s().restart_owner, Side::kUs);
  ASSERT_TRUE(s().placement_target_m.has_value());
  EXPECT_EQ(*s().placement_target_m, Vec2(1.0, -0.5));
  send(C::kStop);
  EXPECT_FALSE(s().placement_target_m.has_value());
}

TEST_F(RefereeStateTest, RepeatedMessageIsNotANewCommand) {
  send(C::kPrepareKickoffBlue);
  send(C::kNormalStart);
  ball = {0.2, 0.0};
  advance(0.1);
  ASSERT_TRUE(s().running());
  // The controller repeats the last message many times a second; same counter, same command.
  RefereeMessage m;
  m.t_s = t_s;
  m.command = C::kNormalStart;
  m.command_counter = counter;
  ref.on_message(m);
  EXPECT_TRUE(s().running());
  EXPECT_GT(s().since_command_s, 0.0);
}

TEST_F(RefereeStateTest, UnknownCommandOrStageIsReportedAndIgnored) {
  send(C::kStop);
  const int before = warnings();
  RefereeMessage m;
  m.command = static_cast<C>(42);
  m.command_counter = ++counter;
  ref.on_message(m);
  m.command = C::kHalt;
  m.stage = static_cast<RefereeStage>(-3);
  ref.on_message(m);
  m.stage = RefereeStage::kNormalFirstHalf;
  m.score_blue = -1;
  ref.on_message(m);
  EXPECT_EQ(warnings(), before + 3);
  EXPECT_EQ(s().phase, GamePhase::kStop);
  ref.on_legacy_char('x', t_s);
  ref.on_legacy_char('\0', t_s);
  EXPECT_EQ(warnings(), before + 5);
  EXPECT_EQ(s().phase, GamePhase::kStop);
}

TEST_F(RefereeStateTest, OurColourYellowMirrorsEverything) {
  RefereeState y{RefereeConfig{}, TeamColor::kYellow, 1, Logger::null()};
  RefereeMessage m;
  m.command = C::kPrepareKickoffYellow;
  m.command_counter = 1;
  m.score_blue = 2;
  m.score_yellow = 3;
  m.goalie_blue = 5;
  m.goalie_yellow = 1;
  y.on_message(m);
  EXPECT_EQ(y.state().restart_owner, Side::kUs);
  EXPECT_EQ(y.state().our_score, 3);
  EXPECT_EQ(y.state().their_score, 2);
  EXPECT_EQ(y.state().their_goalie_id, 5);
}

TEST(LegacyReferee, CharactersMapToCommandsAndStages) {
  using K = LegacyRefereeEvent::Kind;
  const std::vector<std::pair<char, C>> commands{
      {'H', C::kHalt},
      {'S', C::kStop},
      {' ', C::kNormalStart},
      {'s', C::kForceStart},
      {'k', C::kPrepareKickoffYellow},
      {'K', C::kPrepareKickoffBlue},
      {'p', C::kPreparePenaltyYellow},
      {'P', C::kPreparePenaltyBlue},
      {'f', C::kDirectFreeYellow},
      {'F', C::kDirectFreeBlue},
      {'i', C::kIndirectFreeYellow},
      {'I', C::kIndirectFreeBlue},
      {'t', C::kTimeoutYellow},
      {'T', C::kTimeoutBlue},
      {'g', C::kGoalYellow},
      {'G', C::kGoalBlue},
      {'z', C::kHalt},
  };
  for (const auto& [c, cmd] : commands) {
    const auto e = parse_legacy_referee_char(c);
    ASSERT_TRUE(e.has_value()) << c;
    EXPECT_EQ(e->kind, K::kCommand) << c;
    EXPECT_EQ(e->command, cmd) << c;
  }
  const std::vector<std::pair<char, RefereeStage>> stages{
      {'1', RefereeStage::kNormalFirstHalf},  {'h', RefereeStage::kNormalHalfTime},
      {'2', RefereeStage::kNormalSecondHalf}, {'o', RefereeStage::kExtraFirstHalf},
      {'O', RefereeStage::kExtraSecondHalf},  {'a', RefereeStage::kPenaltyShootout},
  };
  for (const auto& [c, st] : stages) {
    const auto e = parse_legacy_referee_char(c);
    ASSERT_TRUE(e.has_value()) << c;
    EXPECT_EQ(e->kind, K::kStage);
    EXPECT_EQ(e->stage, st);
  }
  EXPECT_EQ(parse_legacy_referee_char('d')->kind, K::kGoalRemoved);
  EXPECT_EQ(parse_legacy_referee_char('D')->team, TeamColor::kBlue);
  EXPECT_EQ(parse_legacy_referee_char('y')->kind, K::kCard);
  EXPECT_EQ(parse_legacy_referee_char('R')->team, TeamColor::kBlue);
  EXPECT_EQ(parse_legacy_referee_char('c')->kind, K::kCancel);
  for (const char bad : {'x', 'n', '\0', '\n', '3', 'Z', '\x7f'})
    EXPECT_FALSE(parse_legacy_referee_char(bad).has_value()) << int(bad);
}

TEST(LegacyReferee, SequenceOfAMatch) {
  RefereeState ref{RefereeConfig{}, TeamColor::kBlue, 4, Logger::null()};
  double t = 0.0;
  Vec2 ball{0.0, 0.0};
  auto send = [&](char c) {
    t += 0.5;
    ref.on_legacy_char(c, t);
    ref.update(t, ball);
  };
  send('1');
  EXPECT_EQ(ref.state().stage, RefereeStage::kNormalFirstHalf);
  send('S');
  EXPECT_EQ(ref.state().phase, GamePhase::kStop);
  send('K');
  EXPECT_EQ(ref.state().phase, GamePhase::kKickoff);
  EXPECT_EQ(ref.state().restart_owner, Side::kUs);
  send(' ');
  EXPECT_TRUE(ref.state().ready);
  send(' ');  // repeated: the same command
  EXPECT_TRUE(ref.state().ready);
  ball = {0.1, 0.0};
  send(' ');
  EXPECT_TRUE(ref.state().running());
  send('G');
  EXPECT_EQ(ref.state().our_score, 1);
  send('G');  // repeated character: the same goal
  EXPECT_EQ(ref.state().our_score, 1);
  send('S');
  send('k');
  EXPECT_EQ(ref.state().restart_owner, Side::kThem);
  send('s');
  EXPECT_TRUE(ref.state().running());
  send('g');
  EXPECT_EQ(ref.state().their_score, 1);
  send('d');
  EXPECT_EQ(ref.state().their_score, 0);
  send('f');
  EXPECT_EQ(ref.state().phase, GamePhase::kFreeKick);
  EXPECT_EQ(ref.state().restart_owner, Side::kThem);
  send('H');
  EXPECT_EQ(ref.state().phase, GamePhase::kHalt);
  EXPECT_GE(ref.state().command_counter, 8u);
}

TEST_F(RefereeStateTest, OurRobotLimitIsOurColoursMaxAllowedBots) {
  EXPECT_EQ(s().our_max_robots, -1);
  RefereeMessage m;
  m.command = C::kStop;
  m.command_counter = ++counter;
  m.stage = RefereeStage::kNormalFirstHalf;
  m.goalie_blue = 4;
  m.max_allowed_blue = 5;
  m.max_allowed_yellow = 6;
  ref.on_message(m);
  EXPECT_EQ(s().our_max_robots, 5);
  m.max_allowed_blue.reset();
  ref.on_message(m);
  EXPECT_EQ(s().our_max_robots, -1) << "no limit said: none";
}

}  // namespace
}  // namespace playmaker::world
