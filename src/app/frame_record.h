#pragma once
// Playmaker's own frame record for an SSL log (proto/playmaker_frame.proto, io/ssl_log.h type
// kPlaymakerFrame): one team's controller after one tick — the tracked world, the predicates
// that hold, the game state, the play and its step, each robot's role, tactic, target, next
// waypoint and the command sent — and the tick's time.

#include <string>

#include "controller.h"
#include "playmaker/core/robot_command.h"

namespace playmaker::app {

// The serialised playmaker.log.TeamFrame for `controller`'s last tick, which sent `commands`.
[[nodiscard]] std::string encode_frame_record(const Controller& controller,
                                              const TeamCommands& commands, double tick_s);

}  // namespace playmaker::app
