// What the live view's page may do to a simulated match (src/app/view/sim_control.h): place the
// ball and robots, and nothing it should not.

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
  ASSERT_TRUE(apply_sim_message(R"({"cmd":"place_ball","x":-500,"y":250})", sim));
  EXPECT_NEAR(sim.ball().pos_m.x(), -0.5, 1e-6);
  EXPECT_NEAR(sim.ball().pos_m.y(), 0.25, 1e-6);
  const double theta = sim.robot(TeamColor::kYellow, 2)->pose.theta_rad;
  ASSERT_TRUE(
      apply_sim_message(R"({"cmd":"place_robot","team":"yellow","id":2,"x":300,"y":-400})", sim));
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
        R"({"cmd":"place_robot","id":1,"x":0,"y":0})", R"({"cmd":"halt","x":0,"y":0})"}) {
    EXPECT_FALSE(apply_sim_message(m, sim)) << m;
  }
  EXPECT_EQ(sim.ball().pos_m, ball);
  EXPECT_EQ(sim.robot(TeamColor::kBlue, 1)->pose, robot->pose);
}

}  // namespace
}  // namespace playmaker::app::view
