#pragma once
// The last gate before every link (DESIGN.md §6): whatever a tactic, the motion layer or a bug
// produced, what reaches the radio or grSim is one command for every configured robot id, finite,
// and within the robot model's limits. Applied by the competition loop to every frame it sends,
// halt frames and the shutdown's included; nothing reaches a link around it.
//
//   - every id of `robot_ids` gets exactly one command, in that order; an id with no command this
//     frame (a robot vision lost, a frame that failed) gets a halt, never silence;
//   - a command for an id that is not ours is dropped (it would drive another team's robot);
//   - a command with any non-finite number becomes a halt;
//   - speed is scaled down to max_speed_mps (direction kept), the turn rate clamped to
//     ±max_angular_speed_radps, the kick speed to [0, max_kick_speed_mps], the dribbler to [0, 1];
//   - a halted command carries zeros: the robot brakes with kicker and dribbler off.
// Every correction is counted; the first of each kind and then at most one line a second are
// logged. Holds its counters: copyable.

#include <cstdint>
#include <string_view>
#include <vector>

#include "playmaker/core/log.h"
#include "playmaker/core/robot_command.h"
#include "playmaker/core/robot_model.h"

namespace playmaker::io {

struct GateStats {
  std::uint64_t frames = 0;
  std::uint64_t missing = 0;     // configured robots without a command: halted
  std::uint64_t foreign = 0;     // commands for ids that are not ours: dropped
  std::uint64_t non_finite = 0;  // NaN or ±inf somewhere: halted
  std::uint64_t clamped = 0;     // a number past the robot model's limits: clamped
  std::uint64_t duplicates = 0;  // a second command for the same id: dropped

  [[nodiscard]] std::uint64_t corrections() const {
    return missing + foreign + non_finite + clamped + duplicates;
  }
  bool operator==(const GateStats&) const = default;
};

class CommandGate {
 public:
  CommandGate(const RobotModel& limits, std::vector<int> robot_ids, Logger log);

  // This frame's commands as they may go out. `halt`: every robot stops (HALT, the watchdog).
  // Returns the corrections made in this frame (0 for a clean frame).
  int apply(const TeamCommands& in, bool halt, TeamCommands* out);

  [[nodiscard]] const GateStats& stats() const { return stats_; }
  [[nodiscard]] const std::vector<int>& robot_ids() const { return robot_ids_; }

 private:
  void report(std::string_view what, int id, double t_s);

  RobotModel limits_;
  std::vector<int> robot_ids_;
  Logger log_;
  GateStats stats_;
  double next_report_s_ = -1e300;
  std::uint64_t unreported_ = 0;
};

// A halted command for `id`: zeros and the halt bit.
[[nodiscard]] RobotCommand halted_command(int id);

}  // namespace playmaker::io
