// The kicker fires the ball along the heading; the dribbler holds it at the front.

#include <gtest/gtest.h>

#include "playmaker/sim/simulator.h"

namespace playmaker::sim {
namespace {

SimConfig quiet_config() {
  SimConfig c;
  c.referee.enabled = false;
  return c;
}

FieldGeometry big_field() {
  FieldGeometry f;
  f.length_m = 12.0;
  f.width_m = 9.0;
  return f;
}

// The ball's centre when it touches the front of a robot at `pose`.
Vec2 front_ball(const RobotModel& m, const SimConfig& c, const Pose2& pose, double gap_m = 0.0) {
  return robot_to_field_point(pose, {m.front_distance_m + c.ball.radius_m + gap_m, 0.0});
}

TeamCommands one_command(const RobotCommand& c) {
  TeamCommands t;
  t.team = TeamColor::kBlue;
  t.robots.push_back(c);
  return t;
}

TEST(Kicker, KickedBallLeavesAlongHeadingAtCommandedSpeed) {
  const RobotModel model;
  const SimConfig config = quiet_config();
  for (const double speed : {1.0, 3.0, 5.5}) {
    for (const double heading : {0.0, 0.7, -2.5}) {
      Simulator sim(config, big_field(), model, 1);
      const Pose2 pose{{0.0, 0.0}, heading};
      sim.add_robot(TeamColor::kBlue, 0, pose);
      sim.place_ball(front_ball(model, config, pose, 0.003));
      RobotCommand c;
      c.id = 0;
      c.kick_speed_mps = speed;
      c.vel_robot_mps = Vec2(0.3, 0.0);  // creeping onto the ball
      sim.set_commands(one_command(c));
      for (int i = 0; i < 6 && sim.ball().vel_mps.norm() < 0.5; ++i) sim.step();
      const Vec2 v = sim.ball().vel_mps;
      EXPECT_NEAR(v.norm(), speed, 0.05 * speed) << speed << " " << heading;
      EXPECT_NEAR(angle_diff(angle_of(v), heading), 0.0, 0.02) << speed << " " << heading;
    }
  }
}

TEST(Kicker, KickSpeedIsClampedToTheKickersMaximum) {
  const RobotModel model;
  const SimConfig config = quiet_config();
  Simulator sim(config, big_field(), model, 1);
  const Pose2 pose{{0.0, 0.0}, 0.0};
  sim.add_robot(TeamColor::kBlue, 0, pose);
  sim.place_ball(front_ball(model, config, pose));
  RobotCommand c;
  c.id = 0;
  c.kick_speed_mps = 20.0;
  sim.set_commands(one_command(c));
  sim.step();
  EXPECT_NEAR(sim.ball().vel_mps.norm(), model.max_kick_speed_mps, 0.05);
}

TEST(Kicker, DoesNotFireAgainBeforeItsCooldown) {
  const RobotModel model;
  const SimConfig config = quiet_config();
  Simulator sim(config, big_field(), model, 1);
  const Pose2 pose{{0.0, 0.0}, 0.0};
  sim.add_robot(TeamColor::kBlue, 0, pose);
  sim.place_ball(front_ball(model, config, pose));
  RobotCommand c;
  c.id = 0;
  c.kick_speed_mps = 2.0;
  sim.set_commands(one_command(c));
  sim.step();
  ASSERT_GT(sim.ball().vel_mps.norm(), 1.5);
  // Put the ball back at once, at rest: the kicker is still recharging.
  sim.place_ball(front_ball(model, config, pose));
  sim.step();
  EXPECT_LT(sim.ball().vel_mps.norm(), 0.1);
  for (int i = 0; i < static_cast<int>(model.kick_cooldown_s * 60.0) + 2; ++i) sim.step();
  EXPECT_GT(sim.ball().vel_mps.norm(), 1.5);
}

TEST(Kicker, BallBesideTheFrontIsNotKicked) {
  const RobotModel model;
  const SimConfig config = quiet_config();
  Simulator sim(config, big_field(), model, 1);
  const Pose2 pose{{0.0, 0.0}, 0.0};
  sim.add_robot(TeamColor::kBlue, 0, pose);
  // Touching the round side of the robot, 90 degrees off the heading.
  sim.place_ball({0.0, model.radius_m + config.ball.radius_m + 0.001});
  RobotCommand c;
  c.id = 0;
  c.kick_speed_mps = 4.0;
  sim.set_commands(one_command(c));
  for (int i = 0; i < 10; ++i) sim.step();
  EXPECT_LT(sim.ball().vel_mps.norm(), 0.1);
}

// Runs a robot holding the ball at its front through a turn at `turn_radps` for `duration_s`;
// returns the largest distance of the ball from its held point after the dribbler caught it.
double dribble_turn(double turn_radps, double duration_s, bool* held_at_end) {
  const RobotModel model;
  const SimConfig config = quiet_config();
  Simulator sim(config, big_field(), model, 1);
  const Pose2 pose{{0.0, 0.0}, 0.0};
  sim.add_robot(TeamColor::kBlue, 0, pose);
  sim.place_ball(front_ball(model, config, pose));
  RobotCommand c;
  c.id = 0;
  c.dribbler = 1.0;
  sim.set_commands(one_command(c));
  for (int i = 0; i < 10; ++i) sim.step();
  EXPECT_TRUE(sim.robot(TeamColor::kBlue, 0)->has_ball);
  c.angular_radps = turn_radps;
  sim.set_commands(one_command(c));
  double worst_m = 0.0;
  for (int i = 0; i < static_cast<int>(duration_s * 60.0); ++i) {
    sim.step();
    const RobotTruth r = *sim.robot(TeamColor::kBlue, 0);
    worst_m = std::max(worst_m, (sim.ball().pos_m - front_ball(model, config, r.pose)).norm());
  }
  *held_at_end = sim.robot(TeamColor::kBlue, 0)->has_ball;
  return worst_m;
}

TEST(Dribbler, HeldBallStaysAtTheFrontThroughATurnAtTheConfiguredRate) {
  const RobotModel model;
  bool held = false;
  const double worst_m = dribble_turn(model.dribbler_max_turn_radps, 3.0, &held);
  EXPECT_TRUE(held);
  EXPECT_LT(worst_m, 0.01);
  // And the other way round.
  EXPECT_LT(dribble_turn(-model.dribbler_max_turn_radps, 3.0, &held), 0.01);
  EXPECT_TRUE(held);
}

TEST(Dribbler, LosesTheBallInATurnFasterThanItsLimit) {
  const RobotModel model;
  bool held = true;
  const double worst_m = dribble_turn(2.0 * model.dribbler_max_turn_radps, 2.0, &held);
  EXPECT_FALSE(held);
  EXPECT_GT(worst_m, 0.05);
}

TEST(Dribbler, HeldBallFollowsTheRobotBackwards) {
  const RobotModel model;
  const SimConfig config = quiet_config();
  Simulator sim(config, big_field(), model, 1);
  const Pose2 pose{{0.0, 0.0}, 0.0};
  sim.add_robot(TeamColor::kBlue, 0, pose);
  sim.place_ball(front_ball(model, config, pose));
  RobotCommand c;
  c.id = 0;
  c.dribbler = 1.0;
  sim.set_commands(one_command(c));
  for (int i = 0; i < 10; ++i) sim.step();
  c.vel_robot_mps = Vec2(-1.0, 0.3);
  sim.set_commands(one_command(c));
  for (int i = 0; i < 120; ++i) sim.step();
  const RobotTruth r = *sim.robot(TeamColor::kBlue, 0);
  EXPECT_TRUE(r.has_ball);
  EXPECT_LT(r.pose.pos_m.x(), -1.5);
  EXPECT_LT((sim.ball().pos_m - front_ball(model, config, r.pose)).norm(), 0.01);
  // Then it kicks the held ball.
  c.kick_speed_mps = 3.0;
  sim.set_commands(one_command(c));
  sim.step();
  EXPECT_FALSE(sim.robot(TeamColor::kBlue, 0)->has_ball);
  EXPECT_NEAR(sim.ball().vel_mps.norm(), 3.0, 0.15);
}

}  // namespace
}  // namespace playmaker::sim
