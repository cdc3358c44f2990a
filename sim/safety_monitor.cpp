#include "playmaker/sim/safety_monitor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace playmaker::sim {
namespace {

bool finite(const Vec2& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

bool finite(const RobotCommand& c) {
  if (!finite(c.vel_robot_mps) || !std::isfinite(c.angular_radps) ||
      !std::isfinite(c.kick_speed_mps) || !std::isfinite(c.dribbler))
    return false;
  return std::all_of(c.wheel_speeds_radps.begin(), c.wheel_speeds_radps.end(),
                     [](double w) { return std::isfinite(w); });
}

std::string describe(const TeamCommands& team, const RobotCommand& c) {
  return fmt::format(
      "{} robot {} at {:.3f} s: vel ({:.6f}, {:.6f}) m/s (|v| {:.9f}), {:.6f} rad/s, kick {:.3f} "
      "m/s, dribbler {:.3f}",
      to_string(team.team), c.id, team.t_s, c.vel_robot_mps.x(), c.vel_robot_mps.y(),
      c.vel_robot_mps.norm(), c.angular_radps, c.kick_speed_mps, c.dribbler);
}

}  // namespace

void SafetyMonitor::note(std::string what) {
  if (report_.first_violation.empty()) report_.first_violation = std::move(what);
}

void SafetyMonitor::observe(const TeamCommands& commands) {
  SafetyReport& r = report_;
  const double tol = kCommandTolerance;
  for (const RobotCommand& c : commands.robots) {
    ++r.commands;
    if (!finite(c)) {
      ++r.non_finite_commands;
      note("non-finite command: " + describe(commands, c));
      continue;
    }
    const double speed = c.vel_robot_mps.norm();
    const double w = std::abs(c.angular_radps);
    r.max_command_speed_mps = std::max(r.max_command_speed_mps, speed);
    r.max_command_angular_radps = std::max(r.max_command_angular_radps, w);
    r.max_command_kick_speed_mps = std::max(r.max_command_kick_speed_mps, c.kick_speed_mps);
    r.min_command_dribbler =
        seen_finite_ ? std::min(r.min_command_dribbler, c.dribbler) : c.dribbler;
    r.max_command_dribbler =
        seen_finite_ ? std::max(r.max_command_dribbler, c.dribbler) : c.dribbler;
    seen_finite_ = true;
    if (speed > model_.max_speed_mps * (1.0 + command_speed_tolerance(model_))) {
      ++r.over_speed_commands;
      note(fmt::format("speed over {} m/s: {}", model_.max_speed_mps, describe(commands, c)));
    }
    if (w > model_.max_angular_speed_radps + tol) {
      ++r.over_angular_commands;
      note(fmt::format("angular rate over {} rad/s: {}", model_.max_angular_speed_radps,
                       describe(commands, c)));
    }
    if (c.kick_speed_mps > model_.max_kick_speed_mps + tol || c.kick_speed_mps < 0.0) {
      ++r.over_kick_commands;
      note(fmt::format("kick speed outside 0..{} m/s: {}", model_.max_kick_speed_mps,
                       describe(commands, c)));
    }
    if (c.dribbler < 0.0 || c.dribbler > 1.0 + tol) {
      ++r.bad_dribbler_commands;
      note("dribbler outside 0..1: " + describe(commands, c));
    }
  }
}

void SafetyMonitor::observe(const TruthState& truth) {
  SafetyReport& r = report_;
  const double limit_mps = model_.max_speed_mps * kMotionTolerance;
  for (const RobotTruth& robot : truth.robots) {
    ++r.robot_frames;
    if (!finite(robot.pose.pos_m) || !std::isfinite(robot.pose.theta_rad) ||
        !finite(robot.vel_mps) || !std::isfinite(robot.angular_radps)) {
      ++r.non_finite_robots;
      note(fmt::format("non-finite state of {} robot {} at {:.3f} s", to_string(robot.team),
                       robot.id, truth.t_s));
      continue;
    }
    const double speed = robot.vel_mps.norm();
    r.max_robot_speed_mps = std::max(r.max_robot_speed_mps, speed);
    if (speed > limit_mps) {
      ++r.over_speed_robots;
      note(fmt::format("{} robot {} at {:.3f} s moves at {:.6f} m/s, over {:.6f}",
                       to_string(robot.team), robot.id, truth.t_s, speed, limit_mps));
    }
  }
}

double SafetyMonitor::command_speed_tolerance(const RobotModel& model) {
  const double half_turn = 0.5 * model.max_angular_speed_radps * kControlPeriodS;
  const double correction = half_turn > 1e-9 ? half_turn / std::sin(half_turn) - 1.0 : 0.0;
  return std::max(kCommandSpeedTolerance, correction + 1e-5);
}

}  // namespace playmaker::sim
