#pragma once
// The physical robot: size, motion limits, kicker and dribbler, wheel geometry. Shared by the
// simulator (which enforces the limits), motion control (which plans within them) and tactics
// (which estimate times from them). Defaults: a typical 2002-era F180 robot, scaled to the
// SSL rules' 180 mm × 150 mm envelope (ssl-protocols.md §4).

#include <cmath>
#include <vector>

#include "playmaker/core/config.h"
#include "playmaker/core/geometry.h"

namespace playmaker {

struct RobotModel {
  double radius_m = 0.09;          // of the round body
  double front_distance_m = 0.07;  // centre to the flat front (kicker, dribbler)
  double height_m = 0.15;
  double mass_kg = 2.4;
  double max_speed_mps = 2.0;  // translational
  double max_accel_mps2 = 3.0;
  double max_angular_speed_radps = 8.0;
  double max_angular_accel_radps2 = 30.0;
  double max_kick_speed_mps = 6.0;  // the SSL limit is 6.5 m/s
  double kick_cooldown_s = 0.3;     // kicker recharge between kicks
  // The chip kicker: the ball leaves at chip_angle_deg above the floor at up to this speed (along
  // its flight; it lands v^2 sin(2a) / g away). 0: no chipper (the 2002 robot), a chip command
  // kicks flat.
  double max_chip_speed_mps = 0.0;
  double chip_angle_deg = 45.0;
  double dribbler_hold_force_n = 0.6;    // the pull the dribbler resists before it loses the ball
  double dribbler_max_turn_radps = 4.0;  // turn rate at which a dribbled ball is still held
  // Omni wheels: angle of each wheel's axle position from the robot's +x, counter-clockwise.
  std::vector<double> wheel_angles_deg{60.0, 135.0, 225.0, 300.0};
  double wheel_radius_m = 0.025;
  double wheel_distance_m = 0.08;  // centre to each wheel's contact point

  bool operator==(const RobotModel&) const = default;
};

void read(config::Node& node, RobotModel& model);

inline constexpr double kGravity_mps2 = 9.81;

[[nodiscard]] inline double chip_angle_rad(const RobotModel& m) {
  return m.chip_angle_deg * kPi / 180.0;
}

// A chip at `speed_mps` along its flight first lands this far along the floor: v^2 sin(2a) / g.
[[nodiscard]] inline double chip_distance_m(const RobotModel& m, double speed_mps) {
  return speed_mps * speed_mps * std::sin(2.0 * chip_angle_rad(m)) / kGravity_mps2;
}
// The chip speed that first lands `distance_m` away.
[[nodiscard]] inline double chip_speed_mps(const RobotModel& m, double distance_m) {
  return std::sqrt(distance_m * kGravity_mps2 / std::sin(2.0 * chip_angle_rad(m)));
}
// The height of the gap under a chip that first lands `landing_m` away, `x_m` along the floor.
[[nodiscard]] inline double chip_height_m(const RobotModel& m, double landing_m, double x_m) {
  return x_m * std::tan(chip_angle_rad(m)) * (1.0 - x_m / landing_m);
}

}  // namespace playmaker
