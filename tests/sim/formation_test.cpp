// Kickoff formations: each team in its own half, apart, outside the centre circle but the kicker.

#include <gtest/gtest.h>

#include "playmaker/sim/formation.h"

namespace playmaker::sim {
namespace {

TEST(Formation, KickoffPosesAreInTheOwnHalfApartAndOutsideTheCentreCircle) {
  FieldGeometry div_b;
  div_b.length_m = 9.0;
  div_b.width_m = 6.0;
  div_b.center_circle_radius_m = 0.5;
  for (const FieldGeometry& field : {FieldGeometry{}, div_b}) {
    for (const bool positive : {false, true}) {
      for (const bool kicking : {false, true}) {
        const std::vector<int> ids{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
        const std::vector<Pose2> poses = kickoff_formation(field, ids, 10, positive, kicking);
        ASSERT_EQ(poses.size(), ids.size());
        for (std::size_t i = 0; i < poses.size(); ++i) {
          const Vec2 p = poses[i].pos_m;
          EXPECT_TRUE(field.playing_area().contains(p, -0.09)) << i;
          EXPECT_LT(positive ? -p.x() : p.x(), 0.0) << i;  // own half
          const bool kicker = kicking && i == 0;
          if (!kicker) {
            EXPECT_GT(p.norm(), field.center_circle_radius_m + 0.09) << i;
          }
          EXPECT_NEAR(std::abs(poses[i].theta_rad), positive ? kPi : 0.0, 1e-12);
          for (std::size_t k = 0; k < i; ++k)
            EXPECT_GT((poses[k].pos_m - p).norm(), 0.2) << i << " " << k;
        }
        EXPECT_NEAR(std::abs(poses[10].pos_m.x()), field.half_length_m() - 0.1, 1e-12);
      }
    }
  }
}

TEST(Formation, PlacesMissingRobotsAndMovesPresentOnes) {
  SimConfig config;
  config.referee.enabled = false;
  Simulator sim(config, FieldGeometry{}, RobotModel{}, 1);
  sim.add_robot(TeamColor::kBlue, 2, {{1.0, 1.0}, 0.0});
  place_kickoff_formation(sim, TeamColor::kBlue, {0, 1, 2}, 0, false, true);
  EXPECT_EQ(sim.truth().robots.size(), 3u);
  EXPECT_LT(sim.robot(TeamColor::kBlue, 2)->pose.pos_m.x(), 0.0);
}

}  // namespace
}  // namespace playmaker::sim
