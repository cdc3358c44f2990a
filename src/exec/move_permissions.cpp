#include "playmaker/exec/move_permissions.h"

namespace playmaker::exec {

bool is_restart_phase(world::GamePhase p) {
  return p == world::GamePhase::kKickoff || p == world::GamePhase::kFreeKick ||
         p == world::GamePhase::kPenalty || p == world::GamePhase::kBallPlacement;
}

MovePermissions move_permissions(const world::GameState& game) {
  const world::GamePhase phase = game.phase;
  const bool restart = is_restart_phase(phase);
  MovePermissions may;
  may.halted = phase == world::GamePhase::kHalt || phase == world::GamePhase::kTimeout;
  // A kickoff or penalty is prepared until NORMAL_START (`ready`); a free kick is ours to take at
  // once. A placement is not a kick: one robot places, nobody is held.
  const bool ours = restart && game.restart_owner == world::Side::kUs;
  may.our_placement = ours && phase == world::GamePhase::kBallPlacement;
  may.our_restart_kick =
      ours && !may.our_placement && (phase == world::GamePhase::kFreeKick || game.ready);
  may.neutral_restart = restart && game.restart_owner == world::Side::kNone;
  return may;
}

bool goalie_held(const MovePermissions& may, bool goalie_stops_on_neutral_restart) {
  return may.halted || (may.neutral_restart && goalie_stops_on_neutral_restart);
}

bool extra_held(const MovePermissions& may) {
  return may.halted || may.our_restart_kick;
}

bool role_held(const MovePermissions& may, bool top_role) {
  return may.halted || (may.our_restart_kick && !top_role);
}

}  // namespace playmaker::exec
