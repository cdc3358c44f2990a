#include "playmaker/exec/move_permissions.h"

#include <gtest/gtest.h>

namespace playmaker::exec {
namespace {

using world::GamePhase;
using world::Side;

world::GameState game(GamePhase phase, Side owner = Side::kNone, bool ready = false) {
  world::GameState g;
  g.phase = phase;
  g.restart_owner = owner;
  g.ready = ready;
  return g;
}

TEST(MovePermissions, NobodyMovesInHaltOrTimeout) {
  for (const GamePhase phase : {GamePhase::kHalt, GamePhase::kTimeout}) {
    const MovePermissions may = move_permissions(game(phase));
    EXPECT_TRUE(goalie_held(may, false));
    EXPECT_TRUE(extra_held(may));
    EXPECT_TRUE(role_held(may, true)) << "not even the top role";
  }
}

TEST(MovePermissions, EveryoneMovesInARunningGameAndInStop) {
  for (const GamePhase phase : {GamePhase::kRunning, GamePhase::kStop}) {
    const MovePermissions may = move_permissions(game(phase));
    EXPECT_EQ(may, MovePermissions{});
    EXPECT_FALSE(goalie_held(may, true));
    EXPECT_FALSE(extra_held(may));
    EXPECT_FALSE(role_held(may, false));
  }
}

TEST(MovePermissions, OnOurFreeKickOnlyTheTopRoleAndTheGoalieMove) {
  const MovePermissions may = move_permissions(game(GamePhase::kFreeKick, Side::kUs));
  EXPECT_TRUE(may.our_restart_kick);
  EXPECT_FALSE(may.our_placement);
  EXPECT_FALSE(role_held(may, true));
  EXPECT_TRUE(role_held(may, false));
  EXPECT_TRUE(extra_held(may));
  EXPECT_FALSE(goalie_held(may, true));
}

TEST(MovePermissions, OurPlacementHoldsNobody) {
  const MovePermissions may = move_permissions(game(GamePhase::kBallPlacement, Side::kUs));
  EXPECT_TRUE(may.our_placement);
  EXPECT_FALSE(may.our_restart_kick);
  EXPECT_FALSE(role_held(may, false));
  EXPECT_FALSE(extra_held(may));
  EXPECT_FALSE(goalie_held(may, true));
}

TEST(MovePermissions, OurKickoffOrPenaltyHoldsTheOthersOnlyOnceReady) {
  for (const GamePhase phase : {GamePhase::kKickoff, GamePhase::kPenalty}) {
    EXPECT_FALSE(role_held(move_permissions(game(phase, Side::kUs, false)), false))
        << "preparing: everyone takes position";
    EXPECT_TRUE(role_held(move_permissions(game(phase, Side::kUs, true)), false));
  }
}

TEST(MovePermissions, TheirRestartHoldsNobody) {
  for (const GamePhase phase : {GamePhase::kKickoff, GamePhase::kFreeKick, GamePhase::kPenalty,
                                GamePhase::kBallPlacement}) {
    const MovePermissions may = move_permissions(game(phase, Side::kThem, true));
    EXPECT_EQ(may, MovePermissions{});
  }
}

TEST(MovePermissions, ANeutralRestartHoldsOnlyTheGoalieAndOnlyWhenConfigured) {
  const MovePermissions may = move_permissions(game(GamePhase::kFreeKick, Side::kNone));
  EXPECT_TRUE(may.neutral_restart);
  EXPECT_TRUE(goalie_held(may, true));
  EXPECT_FALSE(goalie_held(may, false));
  EXPECT_FALSE(extra_held(may));
  EXPECT_FALSE(role_held(may, false));
}

TEST(MovePermissions, RestartPhasesAreKickoffFreeKickPenaltyAndPlacement) {
  EXPECT_TRUE(is_restart_phase(GamePhase::kKickoff));
  EXPECT_TRUE(is_restart_phase(GamePhase::kFreeKick));
  EXPECT_TRUE(is_restart_phase(GamePhase::kPenalty));
  EXPECT_TRUE(is_restart_phase(GamePhase::kBallPlacement));
  EXPECT_FALSE(is_restart_phase(GamePhase::kRunning));
  EXPECT_FALSE(is_restart_phase(GamePhase::kStop));
  EXPECT_FALSE(is_restart_phase(GamePhase::kHalt));
  EXPECT_FALSE(is_restart_phase(GamePhase::kTimeout));
}

}  // namespace
}  // namespace playmaker::exec
