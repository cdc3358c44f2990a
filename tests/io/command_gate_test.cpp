#include "playmaker/io/command_gate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace playmaker::io {
namespace {

RobotCommand moving(int id) {
  RobotCommand c;
  c.id = id;
  c.vel_robot_mps = {0.5, -0.2};
  c.angular_radps = 1.0;
  c.kick_speed_mps = 3.0;
  c.dribbler = 0.5;
  return c;
}

TeamCommands team(std::vector<RobotCommand> robots) {
  TeamCommands t;
  t.t_s = 1.0;
  t.robots = std::move(robots);
  return t;
}

class CommandGateTest : public ::testing::Test {
 protected:
  RobotModel model_;
  std::vector<LogRecord> logs_;
  CommandGate gate_{model_, {0, 1, 2}, Logger::capture(&logs_)};
  TeamCommands out_;
};

TEST_F(CommandGateTest, PassesACleanFrameUnchanged) {
  const TeamCommands in = team({moving(0), moving(1), moving(2)});
  EXPECT_EQ(gate_.apply(in, false, &out_), 0);
  EXPECT_EQ(out_.robots, in.robots);
  EXPECT_TRUE(logs_.empty());
}

TEST_F(CommandGateTest, EveryConfiguredRobotGetsACommandAndAMissingOneIsHalted) {
  EXPECT_EQ(gate_.apply(team({moving(2)}), false, &out_), 2);
  ASSERT_EQ(out_.robots.size(), 3u);
  EXPECT_EQ(out_.robots[0], halted_command(0));
  EXPECT_EQ(out_.robots[1], halted_command(1));
  EXPECT_EQ(out_.robots[2], moving(2));
  EXPECT_EQ(gate_.stats().missing, 2u);
}

TEST_F(CommandGateTest, NonFiniteBecomesAHalt) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  RobotCommand a = moving(0), b = moving(1), c = moving(2);
  a.vel_robot_mps.x() = nan;
  b.angular_radps = -inf;
  c.wheel_speeds_radps = {1.0, nan, 0.0, 0.0};
  EXPECT_EQ(gate_.apply(team({a, b, c}), false, &out_), 3);
  for (int id = 0; id < 3; ++id)
    EXPECT_EQ(out_.robots[static_cast<std::size_t>(id)], halted_command(id));
  EXPECT_EQ(gate_.stats().non_finite, 3u);
  ASSERT_FALSE(logs_.empty());
  EXPECT_NE(logs_.front().message.find("non-finite"), std::string::npos);
}

TEST_F(CommandGateTest, ClampsToTheRobotModel) {
  RobotCommand a = moving(0);
  a.vel_robot_mps = {30.0, 40.0};  // 50 m/s
  a.angular_radps = -100.0;
  a.kick_speed_mps = 25.0;
  a.dribbler = 7.0;
  a.wheel_speeds_radps = {1, 2, 3, 4};
  RobotCommand b = moving(1);
  b.kick_speed_mps = -1.0;
  b.dribbler = -0.5;
  EXPECT_EQ(gate_.apply(team({a, b, moving(2)}), false, &out_), 2);
  const RobotCommand& o = out_.robots[0];
  EXPECT_NEAR(o.vel_robot_mps.norm(), model_.max_speed_mps, 1e-12);
  EXPECT_NEAR(o.vel_robot_mps.x() / o.vel_robot_mps.y(), 0.75, 1e-12) << "direction kept";
  EXPECT_EQ(o.angular_radps, -model_.max_angular_speed_radps);
  EXPECT_EQ(o.kick_speed_mps, model_.max_kick_speed_mps);
  EXPECT_EQ(o.dribbler, 1.0);
  EXPECT_TRUE(o.wheel_speeds_radps.empty());
  EXPECT_EQ(out_.robots[1].kick_speed_mps, 0.0);
  EXPECT_EQ(out_.robots[1].dribbler, 0.0);
  EXPECT_EQ(gate_.stats().clamped, 2u);
}

TEST_F(CommandGateTest, DropsCommandsForOtherRobotsAndSecondCommands) {
  EXPECT_EQ(
      gate_.apply(team({moving(0), moving(9), moving(1), moving(1), moving(2)}), false, &out_), 2);
  ASSERT_EQ(out_.robots.size(), 3u);
  EXPECT_EQ(gate_.stats().foreign, 1u);
  EXPECT_EQ(gate_.stats().duplicates, 1u);
}

TEST_F(CommandGateTest, HaltStopsEveryoneWithoutCountingCorrections) {
  EXPECT_EQ(gate_.apply(team({moving(0)}), true, &out_), 0);
  for (int id = 0; id < 3; ++id)
    EXPECT_EQ(out_.robots[static_cast<std::size_t>(id)], halted_command(id));
  RobotCommand own = moving(1);
  own.halt = true;
  EXPECT_EQ(gate_.apply(team({moving(0), own, moving(2)}), false, &out_), 0);
  EXPECT_EQ(out_.robots[1], halted_command(1)) << "a robot's own halt zeroes the rest";
}

TEST_F(CommandGateTest, LogsTheFirstCorrectionAndThenAtMostOnceASecond) {
  RobotCommand bad = moving(0);
  bad.dribbler = 3.0;
  TeamCommands in = team({bad, moving(1), moving(2)});
  for (int i = 0; i < 60; ++i) {
    in.t_s = 1.0 + i / 60.0;
    (void)gate_.apply(in, false, &out_);
  }
  EXPECT_EQ(logs_.size(), 1u);
  in.t_s = 2.1;
  (void)gate_.apply(in, false, &out_);
  ASSERT_EQ(logs_.size(), 2u);
  EXPECT_NE(logs_.back().message.find("59 more"), std::string::npos) << logs_.back().message;
  EXPECT_EQ(gate_.stats().clamped, 61u);
}

}  // namespace
}  // namespace playmaker::io
