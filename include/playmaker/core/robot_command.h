#pragma once
// What the controller tells one robot each frame, in the robot frame (+x forward, +y left). The
// radio link, grSim and the simulator all take this; the radio encodes it for the wire.

#include <utility>
#include <vector>

#include "playmaker/core/geometry.h"
#include "playmaker/core/team.h"

namespace playmaker {

struct RobotCommand {
  int id = -1;                   // pattern id
  Vec2 vel_robot_mps{0.0, 0.0};  // translational velocity in the robot frame
  double angular_radps = 0.0;    // counter-clockwise
  // > 0: the kicker is armed and fires at this ball speed when the ball touches the front.
  double kick_speed_mps = 0.0;
  bool chip = false;      // a chip kick instead of a flat one (where the robot has one)
  double dribbler = 0.0;  // dribbler effort 0..1
  // Stop now: the robot brakes and its kicker and dribbler are off, whatever the rest says (the
  // radio's halt bit). Set for a robot that is not tracked or not seen, and in HALT.
  bool halt = false;
  std::vector<double> wheel_speeds_radps;  // filled by motion control for the radio; may be empty

  bool operator==(const RobotCommand&) const = default;
};

struct TeamCommands {
  TeamColor team = TeamColor::kBlue;
  double t_s = 0.0;  // the loop time the commands were made for
  std::vector<RobotCommand> robots;

  bool operator==(const TeamCommands&) const = default;
};

// Every one of `ids` commanded to stand still (zero velocity, kicker and dribbler off, the halt
// bit set): what HALT, a stale vision watchdog or a shutdown sends.
[[nodiscard]] inline TeamCommands stopped_team(TeamColor team, const std::vector<int>& ids,
                                               double t_s) {
  TeamCommands c;
  c.team = team;
  c.t_s = t_s;
  c.robots.reserve(ids.size());
  for (const int id : ids) {
    RobotCommand r;
    r.id = id;
    r.halt = true;
    c.robots.push_back(std::move(r));
  }
  return c;
}

}  // namespace playmaker
