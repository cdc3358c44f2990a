#include "playmaker/core/motion_profile.h"

#include <gtest/gtest.h>

#include <cmath>

namespace playmaker {
namespace {

// Integrates the profile the way a controller would, to check the closed form.
double simulate(double d, double v0, double vmax, double amax) {
  const double dt = 1e-4;
  double x = 0, v = v0, t = 0;
  while (t < 100) {
    const double remaining = d - x;
    if (std::abs(remaining) < 1e-4 && std::abs(v) < 1e-2) break;
    const double desired = std::copysign(profile_speed(std::abs(remaining), vmax, amax), remaining);
    const double dv = std::clamp(desired - v, -amax * dt, amax * dt);
    v += dv;
    x += v * dt;
    t += dt;
  }
  return t;
}

TEST(MotionProfile, TriangleAndTrapezoid) {
  // From rest, 1 m, a = 1, vmax large: triangle, t = 2 sqrt(d / a) = 2.
  EXPECT_NEAR(time_to_stop_at(1.0, 0.0, 10.0, 1.0), 2.0, 1e-9);
  // vmax = 0.5 caps it: accel 0.5 s (0.125 m) + brake 0.5 s (0.125 m) + cruise 0.75 m / 0.5.
  EXPECT_NEAR(time_to_stop_at(1.0, 0.0, 0.5, 1.0), 2.5, 1e-9);
  EXPECT_DOUBLE_EQ(time_to_stop_at(0.0, 0.0, 2.0, 3.0), 0.0);
}

TEST(MotionProfile, MatchesIntegratedController) {
  for (const double v0 : {-1.0, 0.0, 0.5, 1.9}) {
    for (const double d : {0.1, 0.5, 2.0}) {
      EXPECT_NEAR(time_to_stop_at(d, v0, 2.0, 3.0), simulate(d, v0, 2.0, 3.0), 0.05)
          << "d=" << d << " v0=" << v0;
    }
  }
}

}  // namespace
}  // namespace playmaker
