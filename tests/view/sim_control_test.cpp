// What the live view's page may do to a simulated match (src/app/view/sim_control.h): act as the
// referee, place the ball and robots, and nothing it should not.

#include "view/sim_control.h"

#include <gtest/gtest.h>

#include "app_config.h"
#include "harness.h"
#include "match.h"

namespace playmaker::app::view {
namespace {

class SimControl : public ::testing::Test {
 protected:
  SimControl() : config_(load_app_config(default_config_path())), h_(config_, {.seed = 1}) {
    place_match_formation(h_, 5);
  }
  AppConfig config_;
  Harness h_;
};

TEST_F(SimControl, PlacesTheBallAndARobot) {
  sim::Simulator& sim = h_.sim();
  ASSERT_TRUE(apply_sim_message(R"({"cmd":"place_ball","x":-500,"y":250})", sim).ok);
  EXPECT_NEAR(sim.ball().pos_m.x(), -0.5, 1e-6);
  EXPECT_NEAR(sim.ball().pos_m.y(), 0.25, 1e-6);
  const double theta = sim.robot(TeamColor::kYellow, 2)->pose.theta_rad;
  ASSERT_TRUE(
      apply_sim_message(R"({"cmd":"place_robot","team":"yellow","id":2,"x":300,"y":-400})", sim)
          .ok);
  const auto r = sim.robot(TeamColor::kYellow, 2);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->pose.pos_m.x(), 0.3, 1e-6);
  EXPECT_NEAR(r->pose.pos_m.y(), -0.4, 1e-6);
  EXPECT_NEAR(r->pose.theta_rad, theta, 1e-9);  // its heading kept
}

TEST_F(SimControl, RefusesWhatItShouldNot) {
  sim::Simulator& sim = h_.sim();
  const Vec2 ball = sim.ball().pos_m;
  const auto robot = sim.robot(TeamColor::kBlue, 1);
  for (const char* m :
       {"", "nonsense", "[1,2]", R"({"cmd":"place_ball"})", R"({"cmd":"place_ball","x":"1","y":0})",
        R"({"cmd":"place_ball","x":99999,"y":0})",                    // outside the walls
        R"({"cmd":"place_robot","team":"blue","id":9,"x":0,"y":0})",  // none
        R"({"cmd":"place_robot","team":"green","id":1,"x":0,"y":0})",
        R"({"cmd":"place_robot","id":1,"x":0,"y":0})", R"({"cmd":"halt","x":0,"y":0})",
        R"({"cmd":"referee"})", R"({"cmd":"referee","command":"HALF_TIME"})",
        R"({"cmd":"referee","command":"TIMEOUT_BLUE"})", R"({"cmd":"referee","command":7})",
        R"({"cmd":"referee","command":"BALL_PLACEMENT_BLUE"})",
        R"({"cmd":"referee","command":"BALL_PLACEMENT_BLUE","x":5000,"y":0})"}) {
    const SimControlResult r = apply_sim_message(m, sim);
    EXPECT_FALSE(r.ok) << m;
    EXPECT_FALSE(r.error.empty()) << m;
  }
  EXPECT_EQ(sim.ball().pos_m, ball);
  EXPECT_EQ(sim.robot(TeamColor::kBlue, 1)->pose, robot->pose);
  EXPECT_TRUE(sim.take_referee_messages().empty());
  EXPECT_EQ(apply_sim_message(R"({"cmd":"referee","command":"HALF_TIME"})", sim).error,
            "no referee command is called 'HALF_TIME'");
}

// The page's referee buttons reach the simulator's referee, and through it both controllers'
// game state.
TEST_F(SimControl, RefereeCommandsChangeTheGameState) {
  for (const TeamColor color : {TeamColor::kBlue, TeamColor::kYellow}) {
    h_.add_team(match_team(h_, color, 5), load_playbook_or_throw(config_.playbook, Logger::null()));
  }
  h_.run(1.0);
  ASSERT_TRUE(apply_sim_message(R"({"cmd":"referee","command":"HALT"})", h_.sim()).ok);
  EXPECT_EQ(h_.sim().referee().command, RefereeCommand::kHalt);
  h_.step();
  EXPECT_EQ(h_.world(TeamColor::kBlue).game.phase, world::GamePhase::kHalt);
  ASSERT_TRUE(
      apply_sim_message(R"({"cmd":"referee","command":"PREPARE_PENALTY_YELLOW"})", h_.sim()).ok);
  EXPECT_EQ(h_.sim().referee().command, RefereeCommand::kPreparePenaltyYellow);
  h_.step();
  EXPECT_EQ(h_.world(TeamColor::kYellow).game.phase, world::GamePhase::kPenalty);
  EXPECT_EQ(h_.world(TeamColor::kBlue).game.phase, world::GamePhase::kPenalty);
  ASSERT_TRUE(apply_sim_message(
                  R"({"cmd":"referee","command":"BALL_PLACEMENT_BLUE","x":-600,"y":300})", h_.sim())
                  .ok);
  ASSERT_TRUE(h_.sim().referee().designated_position_m.has_value());
  EXPECT_NEAR(h_.sim().referee().designated_position_m->x(), -0.6, 1e-9);
  h_.step();
  EXPECT_EQ(h_.world(TeamColor::kBlue).game.phase, world::GamePhase::kBallPlacement);
  ASSERT_TRUE(apply_sim_message(R"({"cmd":"referee","command":"FORCE_START"})", h_.sim()).ok);
  h_.step();
  EXPECT_EQ(h_.world(TeamColor::kBlue).game.phase, world::GamePhase::kRunning);
}

}  // namespace
}  // namespace playmaker::app::view
