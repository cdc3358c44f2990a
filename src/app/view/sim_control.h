#pragma once
// What the live view's page may do to a simulated match (`playmaker sim --view`): act as the
// referee, and drag the ball or a robot to a new place, as a referee or a tester would by hand.
// Messages are the page's JSON, lengths in millimetres of the vision frame:
//   {"cmd":"place_ball","x":X,"y":Y}                        the ball, at rest
//   {"cmd":"place_robot","team":"blue","id":N,"x":X,"y":Y}  a robot, at rest, its heading kept
//   {"cmd":"referee","command":"HALT"}                      a referee command by its wire name
//   {"cmd":"referee","command":"BALL_PLACEMENT_BLUE","x":X,"y":Y}   placement: where to
// Places outside the walls (a placement's target: outside the field's lines) are refused.
// Referee commands are those sim::Simulator::issue_referee_command takes (HALT, STOP,
// FORCE_START, NORMAL_START, PREPARE_KICKOFF_*, PREPARE_PENALTY_*, DIRECT_FREE_*,
// INDIRECT_FREE_*, BALL_PLACEMENT_*).

#include <string>
#include <string_view>

#include "playmaker/sim/simulator.h"

namespace playmaker::app::view {

struct SimControlResult {
  bool ok = false;
  std::string error;  // when not ok: what was wrong, for the page to show
};

// Applies one message to the simulator; on a message that is none of the above, names a robot
// that is not there, a place outside the walls or a command the referee refuses, nothing changes
// and the result says why.
[[nodiscard]] SimControlResult apply_sim_message(std::string_view message, sim::Simulator& sim);

}  // namespace playmaker::app::view
