// The simulated radio loses commands (radio.command_loss_probability): a robot whose new command
// is lost keeps the one it had, as a real robot does until the next packet gets through.

#include <gtest/gtest.h>

#include "playmaker/sim/simulator.h"

namespace playmaker::sim {
namespace {

SimConfig lossy_config(double loss_probability) {
  SimConfig c;
  c.referee.enabled = false;
  c.radio.command_loss_probability = loss_probability;
  return c;
}

// Room to drive for seconds (the default field is the 2.8 m F180 one).
FieldGeometry big_field() {
  FieldGeometry f;
  f.length_m = 12.0;
  f.width_m = 9.0;
  return f;
}

TeamCommands drive_forward(double speed_mps) {
  TeamCommands t;
  t.team = TeamColor::kBlue;
  RobotCommand c;
  c.id = 0;
  c.vel_robot_mps = Vec2(speed_mps, 0.0);
  t.robots.push_back(c);
  return t;
}

double speed_of_robot(const Simulator& sim) {
  return sim.robot(TeamColor::kBlue, 0)->vel_mps.norm();
}

TEST(LostCommands, RobotWhoseStopIsLostKeepsDrivingOnItsLastCommand) {
  // Half the packets lost: over ten seeds the first stop after a drive is lost in some.
  int seeds_with_a_lost_stop = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Simulator sim(lossy_config(0.5), big_field(), RobotModel{}, seed);
    sim.add_robot(TeamColor::kBlue, 0, {{-2.0, 0.0}, 0.0});
    for (int i = 0; i < 90; ++i) {  // 1.5 s: at 1 m/s long since (3 m/s^2)
      sim.set_commands(drive_forward(1.0));
      sim.step();
    }
    ASSERT_NEAR(speed_of_robot(sim), 1.0, 0.01) << "seed " << seed;
    for (int i = 0; i < 30; ++i) {
      const std::uint64_t lost_before = sim.lost_commands();
      sim.set_commands(drive_forward(0.0));
      const bool lost = sim.lost_commands() > lost_before;
      sim.step();
      if (!lost) {
        // It arrived: the robot brakes at 3 m/s^2, 0.05 m/s in a frame.
        EXPECT_LT(speed_of_robot(sim), 0.97) << "seed " << seed << " frame " << i;
        break;
      }
      EXPECT_NEAR(speed_of_robot(sim), 1.0, 0.01) << "seed " << seed << " frame " << i;
      if (i == 0) ++seeds_with_a_lost_stop;
    }
  }
  EXPECT_GT(seeds_with_a_lost_stop, 0);
}

TEST(LostCommands, LossRateMatchesTheConfiguredProbabilityAndRepeatsBySeed) {
  const auto lost_in = [](std::uint64_t seed) {
    Simulator sim(lossy_config(0.03), FieldGeometry{}, RobotModel{}, seed);
    sim.add_robot(TeamColor::kBlue, 0, {{0.0, 0.0}, 0.0});
    for (int i = 0; i < 10000; ++i) sim.set_commands(drive_forward(0.0));
    return sim.lost_commands();
  };
  const std::uint64_t lost = lost_in(7);
  EXPECT_GT(lost, 200u);  // 300 expected, sigma 17
  EXPECT_LT(lost, 400u);
  EXPECT_EQ(lost_in(7), lost);
}

TEST(LostCommands, NothingIsLostByDefault) {
  Simulator sim(lossy_config(0.0), FieldGeometry{}, RobotModel{}, 3);
  sim.add_robot(TeamColor::kBlue, 0, {{0.0, 0.0}, 0.0});
  for (int i = 0; i < 1000; ++i) sim.set_commands(drive_forward(0.5));
  EXPECT_EQ(sim.lost_commands(), 0u);
}

TEST(LostCommands, RobotLeftOutOfTheTeamsCommandsBrakesWhateverTheRadio) {
  // Every packet lost, but a robot the team no longer commands is not driven by a stale command.
  Simulator sim(lossy_config(1.0), FieldGeometry{}, RobotModel{}, 3);
  sim.add_robot(TeamColor::kBlue, 0, {{0.0, 0.0}, 0.0});
  sim.place_robot(TeamColor::kBlue, 0, {{0.0, 0.0}, 0.0}, {1.0, 0.0});
  TeamCommands none;
  none.team = TeamColor::kBlue;
  for (int i = 0; i < 30; ++i) {
    sim.set_commands(none);
    sim.step();
  }
  EXPECT_LT(speed_of_robot(sim), 0.2);
}

}  // namespace
}  // namespace playmaker::sim
