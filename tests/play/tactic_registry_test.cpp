#include "playmaker/play/tactic_registry.h"

#include <gtest/gtest.h>

namespace playmaker::play {
namespace {

TEST(TacticRegistry, KnowsEveryTacticOfTheLanguage) {
  for (const char* name : {"shoot",
                           "steal",
                           "clear",
                           "active_def",
                           "pass",
                           "receive_pass",
                           "dribble_to_shoot",
                           "dribble_to_region",
                           "spin_to_region",
                           "receive_deflection",
                           "position_for_loose_ball",
                           "position_for_rebound",
                           "position_for_pass",
                           "position_for_deflection",
                           "defend_line",
                           "defend_point",
                           "defend_lane",
                           "block",
                           "mark",
                           "goalie",
                           "stop",
                           "velocity",
                           "position",
                           "dribble_to_position",
                           "position_for_start",
                           "position_for_kick",
                           "position_for_penalty",
                           "charge_ball",
                           "success",
                           "complete",
                           "latency",
                           "test_step",
                           "test_ramp",
                           "test_kick",
                           "test_dribbler",
                           "brick"})
    EXPECT_NE(find_tactic(name), nullptr) << name;
  EXPECT_EQ(find_tactic("Shoot"), nullptr);
  EXPECT_EQ(find_tactic("none"), nullptr);
  EXPECT_TRUE(is_no_tactic("none"));
  EXPECT_TRUE(is_no_tactic("NULL"));
}

TEST(TacticRegistry, PassAndStealAreActiveAsThe2002BugFixSays) {
  EXPECT_TRUE(find_tactic("pass")->active);
  EXPECT_TRUE(find_tactic("steal")->active);
  EXPECT_FALSE(find_tactic("block")->active);
  EXPECT_FALSE(find_tactic("position_for_pass")->active);
}

TEST(TacticRegistry, SignaturesReadLikeTheReference) {
  EXPECT_EQ(signature(*find_tactic("shoot")), "shoot [A|N|D <role>]");
  EXPECT_EQ(signature(*find_tactic("block")), "block <min_dist_mm> <max_dist_mm> <side_pref>");
}

TEST(TacticRegistry, MarkAcceptsBothSpellings) {
  EXPECT_EQ(mark_reference("shot"), MarkReference::kShot);
  EXPECT_EQ(mark_reference("from_shot"), MarkReference::kShot);
  EXPECT_EQ(mark_reference("from_their_goal"), MarkReference::kTheirGoal);
  EXPECT_EQ(mark_reference("goal"), std::nullopt);
}

}  // namespace
}  // namespace playmaker::play
