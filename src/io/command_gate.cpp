#include "playmaker/io/command_gate.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

namespace playmaker::io {
namespace {

bool finite(const RobotCommand& c) {
  if (!std::isfinite(c.vel_robot_mps.x()) || !std::isfinite(c.vel_robot_mps.y()) ||
      !std::isfinite(c.angular_radps) || !std::isfinite(c.kick_speed_mps) ||
      !std::isfinite(c.dribbler))
    return false;
  return std::all_of(c.wheel_speeds_radps.begin(), c.wheel_speeds_radps.end(),
                     [](double w) { return std::isfinite(w); });
}

// Clamps `c` to the model in place; says what was past its limit ("" when nothing was).
std::string clamp_to(const RobotModel& m, RobotCommand& c) {
  std::string what;
  // Motion control plans right up to the limits and lands a hair past them: its 1/sinc restores
  // the chord a turning robot loses (0.07 % at 8 rad/s and 60 Hz). That is clamped without
  // counting as a correction; anything further past is a fault worth a line.
  constexpr double kRounding = 1e-3;
  const double speed = c.vel_robot_mps.norm();
  if (speed > m.max_speed_mps) {
    if (speed > m.max_speed_mps * (1.0 + kRounding))
      what += fmt::format(" speed {:.6f} m/s > {:.3f};", speed, m.max_speed_mps);
    c.vel_robot_mps *= m.max_speed_mps / speed;
  }
  const double w =
      std::clamp(c.angular_radps, -m.max_angular_speed_radps, m.max_angular_speed_radps);
  if (std::abs(c.angular_radps) > m.max_angular_speed_radps * (1.0 + kRounding))
    what +=
        fmt::format(" turn {:.3f} rad/s past ±{:.3f};", c.angular_radps, m.max_angular_speed_radps);
  const double kick = std::clamp(c.kick_speed_mps, 0.0, m.max_kick_speed_mps);
  if (kick != c.kick_speed_mps)
    what += fmt::format(" kick {:.3f} m/s outside [0, {:.3f}];", c.kick_speed_mps,
                        m.max_kick_speed_mps);
  const double dribbler = std::clamp(c.dribbler, 0.0, 1.0);
  if (dribbler != c.dribbler) what += fmt::format(" dribbler {:.3f} outside [0, 1];", c.dribbler);
  c.angular_radps = w;
  c.kick_speed_mps = kick;
  c.dribbler = dribbler;
  // The wheel speeds were made for the velocity asked for; after a clamp they no longer match
  // it, and nothing on the wire needs them.
  if (!what.empty()) {
    c.wheel_speeds_radps.clear();
    what.pop_back();
  }
  return what;
}

}  // namespace

RobotCommand halted_command(int id) {
  RobotCommand c;
  c.id = id;
  c.halt = true;
  return c;
}

CommandGate::CommandGate(const RobotModel& limits, std::vector<int> robot_ids, Logger log)
    : limits_(limits), robot_ids_(std::move(robot_ids)), log_(std::move(log)) {}

void CommandGate::report(std::string_view what, int id, double t_s) {
  // The first correction at once, then at most one line a second with the count since.
  if (t_s < next_report_s_) {
    ++unreported_;
    return;
  }
  if (unreported_ > 0)
    log_.warn("gate", "robot {}: {} (and {} more corrections in the last second)", id, what,
              unreported_);
  else
    log_.warn("gate", "robot {}: {}", id, what);
  unreported_ = 0;
  next_report_s_ = t_s + 1.0;
}

int CommandGate::apply(const TeamCommands& in, bool halt, TeamCommands* out) {
  ++stats_.frames;
  const GateStats before = stats_;
  out->team = in.team;
  out->t_s = std::isfinite(in.t_s) ? in.t_s : 0.0;
  out->robots.resize(robot_ids_.size());
  for (const RobotCommand& c : in.robots) {
    if (std::find(robot_ids_.begin(), robot_ids_.end(), c.id) == robot_ids_.end()) {
      ++stats_.foreign;
      report("a command for a robot that is not ours, dropped", c.id, out->t_s);
    }
  }
  for (std::size_t i = 0; i < robot_ids_.size(); ++i) {
    const int id = robot_ids_[i];
    RobotCommand& o = out->robots[i];
    const RobotCommand* found = nullptr;
    for (const RobotCommand& c : in.robots) {
      if (c.id != id) continue;
      if (found) {
        ++stats_.duplicates;
        report("a second command in one frame, dropped", id, out->t_s);
        continue;
      }
      found = &c;
    }
    if (found == nullptr) {
      // In HALT every robot stops anyway: a frame without commands (the shutdown's, a failed
      // frame's) is not a correction.
      if (!halt) {
        ++stats_.missing;
        report("no command this frame: halted", id, out->t_s);
      }
      o = halted_command(id);
      continue;
    }
    if (!finite(*found)) {
      ++stats_.non_finite;
      report("a non-finite command: halted", id, out->t_s);
      o = halted_command(id);
      continue;
    }
    if (halt || found->halt) {
      o = halted_command(id);
      continue;
    }
    o = *found;
    if (const std::string what = clamp_to(limits_, o); !what.empty()) {
      ++stats_.clamped;
      report(fmt::format("a command past the robot's limits, clamped:{}", what), id, out->t_s);
    }
  }
  return static_cast<int>(stats_.corrections() - before.corrections());
}

}  // namespace playmaker::io
