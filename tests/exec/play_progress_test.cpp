#include "playmaker/exec/play_progress.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace playmaker::exec {
namespace {

using tactics::Status;
using testing::parse;
using testing::running_world;

TEST(StepVerdict, InactiveTacticsNeitherAdvanceNorAbort) {
  StepVerdict v;
  for (const Status s : {Status::kSucceeded, Status::kCompleted, Status::kFailed, Status::kAborted})
    record_step_result(v, 0, "position", false, s);
  EXPECT_EQ(v, StepVerdict{});
}

TEST(StepVerdict, RunningOrBusyTacticsChangeNothing) {
  StepVerdict v;
  record_step_result(v, 0, "shoot", true, Status::kInProgress);
  record_step_result(v, 1, "shoot", true, Status::kBusy);
  EXPECT_EQ(v, StepVerdict{});
}

TEST(StepVerdict, TheFirstActiveFailureAbortsWithItsRoleAndStatus) {
  StepVerdict v;
  record_step_result(v, 1, "pass", true, Status::kFailed);
  record_step_result(v, 2, "shoot", true, Status::kAborted);
  ASSERT_TRUE(v.abort);
  EXPECT_EQ(v.abort->outcome, play::Outcome::kAborted);
  EXPECT_EQ(v.abort->reason, "role 2 pass failed");
}

TEST(StepVerdict, TheLastActiveSuccessGivesTheReasonToAdvance) {
  StepVerdict v;
  record_step_result(v, 0, "pass", true, Status::kSucceeded);
  record_step_result(v, 2, "receive", true, Status::kCompleted);
  EXPECT_FALSE(v.abort);
  EXPECT_EQ(v.advance_why, "role 3 receive completed");
}

TEST(PlayTimeout, APlayWithoutTimeoutTakesTheDefault) {
  EXPECT_DOUBLE_EQ(play_timeout_s(parse("PLAY t\nROLE 1\nstop\n"), 25.0), 25.0);
  EXPECT_DOUBLE_EQ(play_timeout_s(parse("PLAY t\nTIMEOUT 3\nROLE 1\nstop\n"), 25.0), 3.0);
  EXPECT_DOUBLE_EQ(play_timeout_s(parse("PLAY t\nTIMEOUT 0\nROLE 1\nstop\n"), 25.0), 0.0);
}

TEST(EndByRules, TheFirstDoneLineThatHoldsEndsThePlayIn2002Credit) {
  const play::Play p = parse(
      "PLAY d\nDONE failed defense\nDONE succeeded offense\nDONE aborted offense\nROLE 1\nstop\n");
  world::World w = running_world();
  w.high_level.situation = world::Situation::kOffense;
  const auto mapped = end_by_rules(p, w, 0.0, 25.0, false, true);
  ASSERT_TRUE(mapped);
  EXPECT_EQ(mapped->outcome, play::Outcome::kCompleted);
  EXPECT_EQ(mapped->reason, "DONE succeeded (line 3) holds, credited as completed");
  const auto as_written = end_by_rules(p, w, 0.0, 25.0, false, false);
  ASSERT_TRUE(as_written);
  EXPECT_EQ(as_written->outcome, play::Outcome::kSucceeded);
  EXPECT_EQ(as_written->reason, "DONE succeeded (line 3) holds");
  w.high_level.situation = world::Situation::kDefense;
  EXPECT_EQ(end_by_rules(p, w, 0.0, 25.0, false, true)->outcome, play::Outcome::kAborted);
}

TEST(EndByRules, TimeoutEndsOnlyWhileTheGameRuns) {
  const play::Play p = parse("PLAY t\nROLE 1\nstop\n");
  world::World w = running_world();
  EXPECT_FALSE(end_by_rules(p, w, 1.9, 2.0, false, true));
  const auto end = end_by_rules(p, w, 2.0, 2.0, false, true);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->outcome, play::Outcome::kAborted);
  EXPECT_EQ(end->reason, "TIMEOUT 2 s, sequence not completed");
  w.game.phase = world::GamePhase::kStop;
  EXPECT_FALSE(end_by_rules(p, w, 5.0, 2.0, false, true));
}

TEST(EndByRules, ATimeoutAfterACompletedSequenceIsCompleted) {
  const auto end =
      end_by_rules(parse("PLAY t\nROLE 1\nstop\n"), running_world(), 2.0, 2.0, true, true);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->outcome, play::Outcome::kCompleted);
}

TEST(EndByRules, AClockAHairShortOfTheTimeoutReachesIt) {
  // A clock summed from frame periods lands a hair either side of the whole number.
  EXPECT_TRUE(end_by_rules(parse("PLAY t\nROLE 1\nstop\n"), running_world(), 2.0 - 1e-12, 2.0,
                           false, true));
  EXPECT_FALSE(
      end_by_rules(parse("PLAY t\nROLE 1\nstop\n"), running_world(), 2.0 - 1e-6, 2.0, false, true));
}

TEST(EndByRules, DoneWinsOverTimeout) {
  const play::Play p = parse("PLAY d\nDONE failed offense\nROLE 1\nstop\n");
  const auto end = end_by_rules(p, running_world(), 30.0, 2.0, false, false);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->outcome, play::Outcome::kFailed);
}

TEST(CreditedOutcome, AShotOnTargetTurnsAnAbortIntoACompletionAndNothingElse) {
  using play::Outcome;
  for (const Outcome o :
       {Outcome::kSucceeded, Outcome::kCompleted, Outcome::kAborted, Outcome::kFailed}) {
    EXPECT_EQ(credited_outcome(o, false, true), o);
    EXPECT_EQ(credited_outcome(o, true, false), o) << "switched off: as 2002";
  }
  EXPECT_EQ(credited_outcome(Outcome::kAborted, true, true), Outcome::kCompleted);
  EXPECT_EQ(credited_outcome(Outcome::kFailed, true, true), Outcome::kFailed);
  EXPECT_EQ(credited_outcome(Outcome::kSucceeded, true, true), Outcome::kSucceeded);
  EXPECT_EQ(credited_outcome(Outcome::kCompleted, true, true), Outcome::kCompleted);
}

}  // namespace
}  // namespace playmaker::exec
