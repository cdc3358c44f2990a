// The ball on the carpet and against the walls.

#include <gtest/gtest.h>

#include "playmaker/sim/simulator.h"

namespace playmaker::sim {
namespace {

SimConfig quiet_config() {
  SimConfig c;
  c.referee.enabled = false;
  return c;
}

TEST(BallPhysics, RollingBallStopsWhereConstantDecelerationSays) {
  const SimConfig config = quiet_config();
  FieldGeometry field;
  field.length_m = 12.0;  // room to roll
  field.width_m = 9.0;
  for (const double v0 : {0.5, 1.0, 2.0, 3.0}) {
    Simulator sim(config, field, RobotModel{}, 1);
    const Vec2 start(-5.0, 0.0);
    sim.place_ball(start, {v0, 0.0});
    for (int i = 0; i < 60 * 10 && sim.ball().vel_mps.norm() > 0.0; ++i) sim.step();
    EXPECT_EQ(sim.ball().vel_mps.norm(), 0.0);
    const double expected_m = v0 * v0 / (2.0 * config.ball.rolling_decel_mps2);
    const double travelled_m = (sim.ball().pos_m - start).norm();
    EXPECT_NEAR(travelled_m, expected_m, 0.05 * expected_m) << "v0 " << v0;
  }
}

}  // namespace
}  // namespace playmaker::sim
