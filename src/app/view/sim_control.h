#pragma once
// What the live view's page may do to a simulated match (`playmaker sim --view`): drag the ball
// or a robot to a new place, as a referee or a tester would by hand. Messages are the page's
// JSON, lengths in millimetres of the vision frame:
//   {"cmd":"place_ball","x":X,"y":Y}                     the ball, at rest
//   {"cmd":"place_robot","team":"blue","id":N,"x":X,"y":Y}  a robot, at rest, its heading kept
// Places outside the walls are refused.

#include <string_view>

#include "playmaker/sim/simulator.h"

namespace playmaker::app::view {

// Applies one message to the simulator; false (nothing changed) when it is none of the above,
// names a robot that is not there, or a place outside the walls.
bool apply_sim_message(std::string_view message, sim::Simulator& sim);

}  // namespace playmaker::app::view
