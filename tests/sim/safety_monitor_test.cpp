// The safety monitor counts every command outside the robot model's limits and every robot that
// moves beyond them; values at a limit are within it.

#include "playmaker/sim/safety_monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace playmaker::sim {
namespace {

TeamCommands one(const RobotCommand& c) {
  TeamCommands t;
  t.team = TeamColor::kYellow;
  t.t_s = 12.5;
  t.robots.push_back(c);
  return t;
}

RobotCommand at_limits(const RobotModel& m) {
  RobotCommand c;
  c.id = 3;
  c.vel_robot_mps = Vec2(0.6, 0.8) * m.max_speed_mps;  // |v| exactly the limit
  c.angular_radps = -m.max_angular_speed_radps;
  c.kick_speed_mps = m.max_kick_speed_mps;
  c.dribbler = 1.0;
  c.wheel_speeds_radps = {1.0, -2.0, 3.0, -4.0};
  return c;
}

TEST(SafetyMonitor, CommandsAtTheLimitsAreWithinThem) {
  const RobotModel m;
  SafetyMonitor monitor(m);
  monitor.observe(one(at_limits(m)));
  RobotCommand idle;
  idle.id = 0;
  monitor.observe(one(idle));
  // Motion control's turn compensation: 1 / sinc(w dt / 2) at the full turn rate.
  RobotCommand turning = at_limits(m);
  const double half_turn = 0.5 * m.max_angular_speed_radps / 60.0;
  turning.vel_robot_mps *= half_turn / std::sin(half_turn);
  monitor.observe(one(turning));
  const SafetyReport& r = monitor.report();
  EXPECT_EQ(r.commands, 3u);
  EXPECT_EQ(r.violations(), 0u) << r.first_violation;
  EXPECT_NEAR(r.max_command_speed_mps, m.max_speed_mps, 0.002);
  EXPECT_EQ(r.max_command_angular_radps, m.max_angular_speed_radps);
  EXPECT_EQ(r.max_command_kick_speed_mps, m.max_kick_speed_mps);
  EXPECT_EQ(r.min_command_dribbler, 0.0);
  EXPECT_EQ(r.max_command_dribbler, 1.0);
  EXPECT_TRUE(r.first_violation.empty());
}

struct BadCommand {
  const char* what;
  void (*spoil)(RobotCommand&, const RobotModel&);
  std::uint64_t SafetyReport::*counter;
};

TEST(SafetyMonitor, EachKindOfBadCommandIsCountedWhereItBelongs) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const BadCommand cases[] = {
      {"NaN velocity", [](RobotCommand& c, const RobotModel&) { c.vel_robot_mps.x() = kNan; },
       &SafetyReport::non_finite_commands},
      {"infinite rate", [](RobotCommand& c, const RobotModel&) { c.angular_radps = -kInf; },
       &SafetyReport::non_finite_commands},
      {"NaN kick", [](RobotCommand& c, const RobotModel&) { c.kick_speed_mps = kNan; },
       &SafetyReport::non_finite_commands},
      {"NaN dribbler", [](RobotCommand& c, const RobotModel&) { c.dribbler = kNan; },
       &SafetyReport::non_finite_commands},
      {"NaN wheel", [](RobotCommand& c, const RobotModel&) { c.wheel_speeds_radps[2] = kNan; },
       &SafetyReport::non_finite_commands},
      {"too fast",
       [](RobotCommand& c, const RobotModel& m) {
         c.vel_robot_mps = Vec2(0.0, -m.max_speed_mps - 0.01);
       },
       &SafetyReport::over_speed_commands},
      {"full reverse (the saturated NaN of issue 13)",
       [](RobotCommand& c, const RobotModel&) { c.vel_robot_mps = Vec2(-32.767, 0.0); },
       &SafetyReport::over_speed_commands},
      {"turns too fast",
       [](RobotCommand& c, const RobotModel& m) {
         c.angular_radps = m.max_angular_speed_radps + 0.01;
       },
       &SafetyReport::over_angular_commands},
      {"kicks too hard",
       [](RobotCommand& c, const RobotModel& m) { c.kick_speed_mps = m.max_kick_speed_mps + 0.1; },
       &SafetyReport::over_kick_commands},
      {"negative kick", [](RobotCommand& c, const RobotModel&) { c.kick_speed_mps = -1.0; },
       &SafetyReport::over_kick_commands},
      {"dribbler above 1", [](RobotCommand& c, const RobotModel&) { c.dribbler = 1.5; },
       &SafetyReport::bad_dribbler_commands},
      {"dribbler below 0", [](RobotCommand& c, const RobotModel&) { c.dribbler = -0.1; },
       &SafetyReport::bad_dribbler_commands},
  };
  const RobotModel m;
  for (const BadCommand& bad : cases) {
    SafetyMonitor monitor(m);
    monitor.observe(one(at_limits(m)));
    RobotCommand c = at_limits(m);
    bad.spoil(c, m);
    monitor.observe(one(c));
    const SafetyReport& r = monitor.report();
    EXPECT_EQ(r.*bad.counter, 1u) << bad.what;
    EXPECT_EQ(r.violations(), 1u) << bad.what;
    EXPECT_NE(r.first_violation.find("yellow robot 3 at 12.500 s"), std::string::npos)
        << bad.what << ": " << r.first_violation;
  }
}

TEST(SafetyMonitor, RobotMovingPastItsDriveIsCountedAndPushesWithinTheToleranceAreNot) {
  const RobotModel m;
  SafetyMonitor monitor(m);
  TruthState s;
  s.t_s = 3.0;
  RobotTruth r;
  r.team = TeamColor::kBlue;
  r.id = 1;
  r.vel_mps = Vec2(m.max_speed_mps * 1.05, 0.0);  // bumped: within the tolerance
  s.robots.push_back(r);
  monitor.observe(s);
  EXPECT_EQ(monitor.report().violations(), 0u);
  s.robots[0].vel_mps = Vec2(0.0, m.max_speed_mps * SafetyMonitor::kMotionTolerance + 0.01);
  monitor.observe(s);
  EXPECT_EQ(monitor.report().over_speed_robots, 1u);
  s.robots[0].pose.pos_m.x() = std::numeric_limits<double>::quiet_NaN();
  monitor.observe(s);
  EXPECT_EQ(monitor.report().non_finite_robots, 1u);
  EXPECT_EQ(monitor.report().robot_frames, 3u);
  EXPECT_EQ(monitor.report().violations(), 2u);
  EXPECT_NE(monitor.report().first_violation.find("blue robot 1 at 3.000 s"), std::string::npos)
      << monitor.report().first_violation;
}

}  // namespace
}  // namespace playmaker::sim
