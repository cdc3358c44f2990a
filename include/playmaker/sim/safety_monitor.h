#pragma once
// The safety invariants a simulated match is checked against (issue 13): every command that goes
// out to a robot is finite and within the robot model's limits (speed, angular rate, kick speed,
// dribbler 0..1), and every robot of the simulator moves within them. The match runner
// (`playmaker sim`, its JSON report), the acceptance matches and tools/soak all use this one
// check. It judges the commands as sent, whoever produced them, and it does not require a command
// for every robot: a robot without one brakes in the simulator.
//
//   SafetyMonitor monitor(robot_model);
//   monitor.observe(blue.tick(input));  // before sim.set_commands
//   sim.step();
//   monitor.observe(sim.truth());
//   if (monitor.report().violations() > 0) ... monitor.report().first_violation

#include <cstdint>
#include <string>

#include "playmaker/core/robot_command.h"
#include "playmaker/core/robot_model.h"
#include "playmaker/sim/truth.h"

namespace playmaker::sim {

struct SafetyReport {
  // Commands.
  std::uint64_t commands = 0;
  std::uint64_t non_finite_commands = 0;    // a velocity, rate, kick, dribbler or wheel NaN or inf
  std::uint64_t over_speed_commands = 0;    // |vel_robot_mps| above max_speed_mps (see below)
  std::uint64_t over_angular_commands = 0;  // |angular_radps| above max_angular_speed_radps
  std::uint64_t over_kick_commands = 0;     // kick_speed_mps above max_kick_speed_mps or below 0
  std::uint64_t bad_dribbler_commands = 0;  // dribbler outside 0..1
  // The largest finite values commanded (magnitudes), beside the model's limits in the report.
  double max_command_speed_mps = 0.0;
  double max_command_angular_radps = 0.0;
  double max_command_kick_speed_mps = 0.0;
  double min_command_dribbler = 0.0;
  double max_command_dribbler = 0.0;
  // Motion (the simulator's truth after each frame).
  std::uint64_t robot_frames = 0;       // robots times frames observed
  std::uint64_t non_finite_robots = 0;  // a robot's pose or velocity NaN or inf
  std::uint64_t over_speed_robots = 0;  // a robot faster than max_speed_mps * kMotionTolerance
  double max_robot_speed_mps = 0.0;
  std::string first_violation;  // when and what, for a test's message

  [[nodiscard]] std::uint64_t violations() const {
    return non_finite_commands + over_speed_commands + over_angular_commands + over_kick_commands +
           bad_dribbler_commands + non_finite_robots + over_speed_robots;
  }
  bool operator==(const SafetyReport&) const = default;
};

// Copyable value.
class SafetyMonitor {
 public:
  // A command exactly at a limit is within it; this much above is rounding, not a violation.
  static constexpr double kCommandTolerance = 1e-6;
  // A commanded speed may exceed max_speed_mps by this fraction: motion control divides the
  // robot-frame velocity by sinc(w·dt/2) to restore the chord a turning robot cuts
  // (src/motion/motion_controller.cpp), 0.074 % at 8 rad/s and 60 Hz. Measured under the realistic
  // preset: 2.0000104 m/s for 2 m/s at 0.67 rad/s.
  static constexpr double kCommandSpeedTolerance = 1e-3;
  // The control period that correction is made over (60 Hz, config/playmaker.yaml loop).
  static constexpr double kControlPeriodS = 1.0 / 60.0;
  // The allowance for a model: kCommandSpeedTolerance, or the correction at the model's top
  // turn rate when that is larger (0.17 % at Division A's 12 rad/s).
  [[nodiscard]] static double command_speed_tolerance(const RobotModel& model);
  // A robot's true speed may exceed its drive's limit by this factor (1.1: 10 %) when it is
  // pushed or bumped; beyond that something drives it past its limits.
  static constexpr double kMotionTolerance = 1.1;

  explicit SafetyMonitor(const RobotModel& model) : model_(model) {}

  // The commands one team sends in one frame.
  void observe(const TeamCommands& commands);
  // The simulator's state after a frame.
  void observe(const TruthState& truth);

  [[nodiscard]] const SafetyReport& report() const { return report_; }
  [[nodiscard]] const RobotModel& model() const { return model_; }

 private:
  void note(std::string what);

  RobotModel model_;
  SafetyReport report_;
  bool seen_finite_ = false;  // a finite command has set the dribbler's min and max
};

}  // namespace playmaker::sim
