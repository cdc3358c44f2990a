#pragma once
// Who may move this frame (play-language-facts.md §1.8): nobody in Halt or Timeout; on our restart
// only the highest-priority role (and the goalie) until the kick; the goalie not on a neutral
// restart when configured so. Our ball placement holds nobody: the placer places the ball and
// the others keep STOP's rules (tactics' apply_rules). A pure function of the referee state; the
// executor holds the rest.

#include "playmaker/world/world.h"

namespace playmaker::exec {

struct MovePermissions {
  bool halted = false;            // Halt or Timeout: nobody moves
  bool our_restart_kick = false;  // our restart, to be kicked: only the top role (and goalie) move
  bool neutral_restart = false;   // a restart phase owned by neither team
  bool our_placement = false;     // our BALL_PLACEMENT: the executor's placer carries the ball
  bool operator==(const MovePermissions&) const = default;
};

[[nodiscard]] bool is_restart_phase(world::GamePhase phase);
[[nodiscard]] MovePermissions move_permissions(const world::GameState& game);

// Whether each kind of robot is held (stands, its tactic not run) this frame.
[[nodiscard]] bool goalie_held(const MovePermissions& may, bool goalie_stops_on_neutral_restart);
[[nodiscard]] bool extra_held(const MovePermissions& may);
[[nodiscard]] bool role_held(const MovePermissions& may, bool top_role);

}  // namespace playmaker::exec
