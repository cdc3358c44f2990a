#pragma once
// The seam where commands leave the controller (DESIGN.md §3): the serial radio, the simulator,
// or grSim. Implementations never throw from send(): a failing link reports and recovers.

#include "playmaker/core/robot_command.h"

namespace playmaker::io {

class RobotLink {
 public:
  virtual ~RobotLink() = default;
  // Sends this frame's commands. `halt`: every robot must stop now (HALT, watchdog).
  virtual void send(const TeamCommands& commands, bool halt) = 0;
};

}  // namespace playmaker::io
