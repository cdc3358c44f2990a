// Robots follow their commands within the robot model's limits.

#include <gtest/gtest.h>

#include "playmaker/sim/simulator.h"

namespace playmaker::sim {
namespace {

SimConfig quiet_config() {
  SimConfig c;
  c.referee.enabled = false;
  return c;
}

TeamCommands one_command(const RobotCommand& c) {
  TeamCommands t;
  t.team = TeamColor::kBlue;
  t.robots.push_back(c);
  return t;
}

TEST(RobotMotion, ReachesCommandedVelocityWithinAccelerationLimit) {
  const RobotModel model;
  FieldGeometry field;
  field.length_m = 9.0;
  field.width_m = 6.0;
  Simulator sim(quiet_config(), field, model, 1);
  sim.add_robot(TeamColor::kBlue, 0, {{-3.0, 0.0}, 0.5});
  RobotCommand c;
  c.id = 0;
  c.vel_robot_mps = Vec2(1.2, 0.8);  // 1.44 m/s, in the robot frame
  sim.set_commands(one_command(c));
  const double dt = sim.config().physics.frame_dt_s;
  Vec2 last_vel(0.0, 0.0);
  double max_accel = 0.0;
  for (int i = 0; i < 60; ++i) {
    sim.step();
    const RobotTruth r = *sim.robot(TeamColor::kBlue, 0);
    max_accel = std::max(max_accel, (r.vel_mps - last_vel).norm() / dt);
    last_vel = r.vel_mps;
  }
  const RobotTruth r = *sim.robot(TeamColor::kBlue, 0);
  const Vec2 expected = rotate(c.vel_robot_mps, 0.5);
  EXPECT_NEAR((r.vel_mps - expected).norm(), 0.0, 1e-3);
  EXPECT_LE(max_accel, model.max_accel_mps2 * 1.001);
  EXPECT_GE(max_accel, model.max_accel_mps2 * 0.95);  // it did use the limit
  EXPECT_NEAR(r.pose.theta_rad, 0.5, 1e-3);
}

TEST(RobotMotion, SpeedAndTurnAreCappedAtTheModelsLimits) {
  const RobotModel model;
  FieldGeometry field;
  field.length_m = 12.0;
  field.width_m = 9.0;
  Simulator sim(quiet_config(), field, model, 1);
  sim.add_robot(TeamColor::kBlue, 0, {{-5.0, 0.0}, 0.0});
  RobotCommand c;
  c.id = 0;
  // A separate robot for the turn: a robot-frame velocity turns with the robot, which no
  // acceleration limit follows at full speed and full turn rate.
  sim.add_robot(TeamColor::kBlue, 1, {{0.0, 2.0}, 0.0});
  c.vel_robot_mps = Vec2(10.0, 0.0);
  TeamCommands t = one_command(c);
  RobotCommand turn;
  turn.id = 1;
  turn.angular_radps = 50.0;
  t.robots.push_back(turn);
  sim.set_commands(t);
  const double dt = sim.config().physics.frame_dt_s;
  double last_w = 0.0, max_alpha = 0.0;
  for (int i = 0; i < 90; ++i) {
    sim.step();
    EXPECT_LE(sim.robot(TeamColor::kBlue, 0)->vel_mps.norm(), model.max_speed_mps * 1.001);
    const double w = sim.robot(TeamColor::kBlue, 1)->angular_radps;
    max_alpha = std::max(max_alpha, std::abs(w - last_w) / dt);
    last_w = w;
  }
  EXPECT_NEAR(sim.robot(TeamColor::kBlue, 0)->vel_mps.norm(), model.max_speed_mps, 1e-3);
  EXPECT_NEAR(sim.robot(TeamColor::kBlue, 1)->angular_radps, model.max_angular_speed_radps, 1e-3);
  EXPECT_NEAR(sim.robot(TeamColor::kBlue, 1)->vel_mps.norm(), 0.0, 1e-3);
  EXPECT_LE(max_alpha, model.max_angular_accel_radps2 * 1.001);
}

TEST(RobotMotion, RobotWithoutCommandBrakesToAStop) {
  const RobotModel model;
  Simulator sim(quiet_config(), FieldGeometry{}, model, 1);
  sim.add_robot(TeamColor::kBlue, 0, {{-0.5, 0.0}, 0.0});
  sim.place_robot(TeamColor::kBlue, 0, {{-0.5, 0.0}, 0.0}, {1.5, 0.0}, 2.0);
  sim.step();
  sim.set_commands(TeamCommands{});  // blue, nobody commanded
  for (int i = 0; i < 60; ++i) sim.step();
  const RobotTruth r = *sim.robot(TeamColor::kBlue, 0);
  EXPECT_NEAR(r.vel_mps.norm(), 0.0, 1e-6);
  EXPECT_NEAR(r.angular_radps, 0.0, 1e-6);
}

}  // namespace
}  // namespace playmaker::sim
