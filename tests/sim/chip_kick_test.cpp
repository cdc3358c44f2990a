// A chip kick: the ball flies at the chipper's angle, over robots and goals lower than it, lands
// where ballistics says, bounces lower each time and rolls; the camera sees it where its ray meets
// the floor; a robot without a chipper kicks flat.

#include <gtest/gtest.h>

#include <cmath>

#include "playmaker/sim/simulator.h"

namespace playmaker::sim {
namespace {

constexpr double kG = 9.81;

SimConfig quiet_config() {
  SimConfig c;
  c.referee.enabled = false;
  c.camera.ball_pos_sigma_m = 0.0;
  c.camera.robot_pos_sigma_m = 0.0;
  c.camera.robot_heading_sigma_rad = 0.0;
  return c;
}

FieldGeometry big_field() {
  FieldGeometry f;
  f.length_m = 12.0;
  f.width_m = 9.0;
  f.goal_width_m = 1.8;
  return f;
}

RobotModel chipper() {
  RobotModel m;
  m.max_chip_speed_mps = 5.5;
  m.chip_angle_deg = 45.0;
  return m;
}

Vec2 front_ball(const RobotModel& m, const SimConfig& c, const Pose2& pose) {
  return robot_to_field_point(pose, {m.front_distance_m + c.ball.radius_m, 0.0});
}

// Blue robot 0 at `pose` with the ball on its front.
void place_kicker(Simulator& sim, const RobotModel& m, const SimConfig& c, const Pose2& pose) {
  sim.add_robot(TeamColor::kBlue, 0, pose);
  sim.place_ball(front_ball(m, c, pose));
}

TeamCommands one_command(TeamColor team, const RobotCommand& c) {
  TeamCommands t;
  t.team = team;
  t.robots.push_back(c);
  return t;
}

RobotCommand chip(double speed_mps) {
  RobotCommand c;
  c.id = 0;
  c.kick_speed_mps = speed_mps;
  c.chip = true;
  return c;
}

// Steps until the ball has left the robot (at most a few frames).
void kick(Simulator& sim) {
  for (int i = 0; i < 6 && sim.ball().vel_mps.norm() < 0.5; ++i) sim.step();
}

TEST(ChipKick, FliesAtTheChippersAngleAndLandsWhereBallisticsSays) {
  const RobotModel model = chipper();
  const SimConfig config = quiet_config();
  for (const double speed : {3.0, 4.5}) {
    Simulator sim(config, big_field(), model, 1);
    const Pose2 pose{{-2.0, 0.0}, 0.0};
    sim.add_robot(TeamColor::kBlue, 0, pose);
    const Vec2 start = front_ball(model, config, pose);
    sim.place_ball(start);
    sim.set_commands(one_command(TeamColor::kBlue, chip(speed)));
    kick(sim);
    const BallTruth b = sim.ball();
    ASSERT_GT(b.height_m, 0.0) << speed;
    EXPECT_NEAR(b.vel_mps.norm(), speed * std::sqrt(0.5), 0.05 * speed);
    // The first landing: the flight's length along the floor is v^2 sin(2a) / g.
    double peak_m = 0.0;
    while (sim.ball().height_m > 0.0 || sim.ball().vel_z_mps > 0.0) {
      const double vz_before = sim.ball().vel_z_mps;
      sim.step();
      peak_m = std::max(peak_m, sim.ball().height_m);
      if (sim.ball().vel_z_mps > vz_before + 1.0) break;  // bounced
    }
    const double expected_m = speed * speed / kG;
    EXPECT_NEAR((sim.ball().pos_m - start).norm(), expected_m, 0.06 * expected_m) << speed;
    EXPECT_NEAR(peak_m, speed * speed / (4.0 * kG), 0.03) << speed;  // (v sin a)^2 / 2g
  }
}

TEST(ChipKick, BouncesLowerEachTimeThenRolls) {
  const RobotModel model = chipper();
  const SimConfig config = quiet_config();
  Simulator sim(config, big_field(), model, 1);
  const Pose2 pose{{-3.0, 0.0}, 0.0};
  place_kicker(sim, model, config, pose);
  sim.set_commands(one_command(TeamColor::kBlue, chip(4.0)));
  kick(sim);
  std::vector<double> peaks;
  double peak = 0.0;
  bool rising = true;
  for (int i = 0; i < 600; ++i) {
    const double z = sim.ball().height_m;
    sim.step();
    const double z2 = sim.ball().height_m;
    if (rising && z2 < z) {
      peaks.push_back(z);
      rising = false;
    }
    if (!rising && z2 > z) rising = true;
    peak = std::max(peak, z2);
  }
  ASSERT_GE(peaks.size(), 2u);
  for (std::size_t i = 1; i < peaks.size(); ++i) {
    // Each bounce keeps half the vertical speed: a quarter of the height.
    EXPECT_NEAR(peaks[i] / peaks[i - 1], 0.25, 0.08) << i;
  }
  EXPECT_EQ(sim.ball().height_m, 0.0);
  EXPECT_EQ(sim.ball().vel_z_mps, 0.0);
  EXPECT_LT(sim.ball().vel_mps.norm(), 0.05);  // and the carpet stopped it
}

TEST(ChipKick, ClearsARobotInItsFlightThatAFlatKickHits) {
  const RobotModel model = chipper();
  const SimConfig config = quiet_config();
  for (const bool chipped : {true, false}) {
    Simulator sim(config, big_field(), model, 1);
    const Pose2 pose{{-2.0, 0.0}, 0.0};
    sim.add_robot(TeamColor::kBlue, 0, pose);
    // An opponent 1 m out on the kick's line: a 4 m/s chip is 0.4 m up there.
    sim.add_robot(TeamColor::kYellow, 0, {{-1.0, 0.0}, kPi});
    sim.place_ball(front_ball(model, config, pose));
    RobotCommand c = chip(4.0);
    c.chip = chipped;
    sim.set_commands(one_command(TeamColor::kBlue, c));
    kick(sim);
    for (int i = 0; i < 90; ++i) sim.step();
    if (chipped) {
      EXPECT_GT(sim.ball().pos_m.x(), -0.6) << "flew over the opponent";
      EXPECT_NE(sim.last_touch(), TeamColor::kYellow);
    } else {
      EXPECT_LT(sim.ball().pos_m.x(), -1.0) << "bounced off the opponent";
    }
  }
}

TEST(ChipKick, ComingDownOnARobotItBouncesOffItsTop) {
  const RobotModel model = chipper();
  const SimConfig config = quiet_config();
  Simulator sim(config, big_field(), model, 1);
  const Pose2 pose{{-2.0, 0.0}, 0.0};
  sim.add_robot(TeamColor::kBlue, 0, pose);
  const Vec2 start = front_ball(model, config, pose);
  // A robot standing where a 4 m/s chip comes down through the height of its top (at 45 degrees
  // the ball is x (1 - x / D) up, D the landing).
  const double landing = 4.0 * 4.0 / kG, top = model.height_m;
  const double at = 0.5 * landing * (1.0 + std::sqrt(1.0 - 4.0 * top / landing));
  sim.add_robot(TeamColor::kYellow, 0, {start + Vec2(at, 0.0), kPi});
  sim.place_ball(start);
  sim.set_commands(one_command(TeamColor::kBlue, chip(4.0)));
  kick(sim);
  double lowest_over_m = 1.0;
  bool was_over = false;
  for (int i = 0; i < 120; ++i) {
    sim.step();
    const BallTruth b = sim.ball();
    const auto r = sim.robot(TeamColor::kYellow, 0);
    if ((b.pos_m - r->pose.pos_m).norm() < model.radius_m) {
      was_over = true;
      lowest_over_m = std::min(lowest_over_m, b.height_m);
    }
  }
  EXPECT_TRUE(was_over);
  EXPECT_GE(lowest_over_m, model.height_m - 1e-9) << "never inside the robot";
  EXPECT_GT(sim.ball().pos_m.x(), start.x() + at + model.radius_m) << "went on over its top";
}

TEST(ChipKick, NoChipperKicksFlat) {
  const RobotModel model;  // the 2002 robot: max_chip_speed_mps 0
  ASSERT_EQ(model.max_chip_speed_mps, 0.0);
  const SimConfig config = quiet_config();
  Simulator sim(config, big_field(), model, 1);
  const Pose2 pose{{0.0, 0.0}, 0.0};
  place_kicker(sim, model, config, pose);
  sim.set_commands(one_command(TeamColor::kBlue, chip(3.0)));
  kick(sim);
  EXPECT_EQ(sim.ball().height_m, 0.0);
  EXPECT_NEAR(sim.ball().vel_mps.norm(), 3.0, 0.15);
}

TEST(ChipKick, ARobotCannotKickOrHoldABallAboveIt) {
  const RobotModel model = chipper();
  const SimConfig config = quiet_config();
  Simulator sim(config, big_field(), model, 1);
  const Pose2 pose{{-2.0, 0.0}, 0.0};
  sim.add_robot(TeamColor::kBlue, 0, pose);
  // A teammate 0.6 m out facing the kicker, dribbler on and armed: the ball is 0.3 m up there.
  sim.add_robot(TeamColor::kBlue, 1, {{-1.2, 0.0}, kPi});
  sim.place_ball(front_ball(model, config, pose));
  TeamCommands t = one_command(TeamColor::kBlue, chip(4.0));
  RobotCommand catcher;
  catcher.id = 1;
  catcher.dribbler = 1.0;
  catcher.kick_speed_mps = 2.0;
  t.robots.push_back(catcher);
  sim.set_commands(t);
  kick(sim);
  for (int i = 0; i < 30; ++i) sim.step();
  EXPECT_GT(sim.ball().pos_m.x(), -1.0);
  EXPECT_GT(sim.ball().vel_mps.x(), 1.0);
}

TEST(ChipKick, OverTheGoalIsNoGoalButTheGoalLineIsOut) {
  const RobotModel model = chipper();
  SimConfig config;  // the referee on
  const FieldGeometry field = big_field();
  for (const bool chipped : {true, false}) {
    Simulator sim(config, field, model, 1);
    // The referee's first command is a kickoff: let it run the first frames, then kick from 1 m
    // in front of the goal: a 4.5 m/s chip at 45 degrees is 0.5 m up at the goal line.
    sim.add_robot(TeamColor::kBlue, 0, {{-1.0, 0.0}, 0.0});
    for (int i = 0; i < 3; ++i) sim.step();
    const Pose2 pose{{field.half_length_m() - 1.0, 0.0}, 0.0};
    ASSERT_TRUE(sim.issue_referee_command(RefereeCommand::kForceStart));
    sim.place_robot(TeamColor::kBlue, 0, pose);
    sim.place_ball(front_ball(model, config, pose));
    RobotCommand c = chip(4.5);
    c.chip = chipped;
    sim.set_commands(one_command(TeamColor::kBlue, c));
    (void)sim.take_referee_messages();  // the kickoff's and the force start's
    bool out = false;
    for (int i = 0; i < 120 && !out && sim.goals().empty(); ++i) {
      sim.step();
      for (const auto& m : sim.take_referee_messages())
        out = out || m.command == RefereeCommand::kStop;
    }
    if (chipped) {
      EXPECT_TRUE(sim.goals().empty());
      EXPECT_TRUE(out) << "over the goal line: a restart";
    } else {
      EXPECT_EQ(sim.goals().size(), 1u) << "the same kick flat is a goal";
    }
  }
}

TEST(ChipKick, ALowChipThatLandsInFrontOfTheGoalRollsIn) {
  const RobotModel model = chipper();
  SimConfig config = quiet_config();
  const FieldGeometry field = big_field();
  Simulator sim(config, field, model, 1);
  const Pose2 pose{{field.half_length_m() - 2.0, 0.0}, 0.0};
  place_kicker(sim, model, config, pose);
  sim.set_commands(one_command(TeamColor::kBlue, chip(3.5)));  // lands 1.25 m out
  for (int i = 0; i < 240 && sim.goals().empty(); ++i) sim.step();
  EXPECT_EQ(sim.goals().size(), 1u);
}

TEST(ChipKick, TheCameraSeesABallInTheAirFartherFromItself) {
  const RobotModel model = chipper();
  const SimConfig config = quiet_config();
  Simulator sim(config, big_field(), model, 1);
  const Pose2 pose{{1.0, 0.0}, 0.0};
  place_kicker(sim, model, config, pose);
  sim.set_commands(one_command(TeamColor::kBlue, chip(5.0)));
  kick(sim);
  for (int i = 0; i < 20; ++i) sim.step();  // about the top of the flight
  (void)sim.take_detections();
  sim.step();
  const BallTruth b = sim.ball();
  ASSERT_GT(b.height_m, 0.3);
  const auto frames = sim.take_detections();
  ASSERT_FALSE(frames.empty());
  ASSERT_EQ(frames.back().balls.size(), 1u);
  const Vec2 seen = frames.back().balls[0].pos_m;
  // One camera above the centre, 4 m up: the ray through the ball meets the ball's plane at
  // h_cam - r over h_cam - r - height of its ground distance.
  const double h = config.camera.height_m, r = config.ball.radius_m;
  EXPECT_NEAR(seen.x(), b.pos_m.x() * (h - r) / (h - r - b.height_m), 1e-6);
  EXPECT_GT(seen.x(), b.pos_m.x() + 0.05);
}

}  // namespace
}  // namespace playmaker::sim
