#include "playmaker/core/robot_model.h"

namespace playmaker {

void read(config::Node& n, RobotModel& m) {
  n.get("radius_m", m.radius_m, 0.03, 0.2);
  n.get("front_distance_m", m.front_distance_m, 0.02, 0.2);
  n.get("height_m", m.height_m, 0.02, 0.3);
  n.get("mass_kg", m.mass_kg, 0.1, 20.0);
  n.get("max_speed_mps", m.max_speed_mps, 0.05, 10.0);
  n.get("max_accel_mps2", m.max_accel_mps2, 0.05, 50.0);
  n.get("max_angular_speed_radps", m.max_angular_speed_radps, 0.1, 100.0);
  n.get("max_angular_accel_radps2", m.max_angular_accel_radps2, 0.1, 1000.0);
  n.get("max_kick_speed_mps", m.max_kick_speed_mps, 0.0, 15.0);
  n.get("kick_cooldown_s", m.kick_cooldown_s, 0.0, 10.0);
  n.get("max_chip_speed_mps", m.max_chip_speed_mps, 0.0, 15.0);
  n.get("chip_angle_deg", m.chip_angle_deg, 5.0, 85.0);
  n.get("dribbler_hold_force_n", m.dribbler_hold_force_n, 0.0, 20.0);
  n.get("dribbler_max_turn_radps", m.dribbler_max_turn_radps, 0.0, 100.0);
  n.get("wheel_angles_deg", m.wheel_angles_deg);
  n.get("wheel_radius_m", m.wheel_radius_m, 0.005, 0.2);
  n.get("wheel_distance_m", m.wheel_distance_m, 0.01, 0.3);
  n.finish();
  if (m.front_distance_m > m.radius_m)
    throw n.error("front_distance_m", "the flat front lies outside the robot's radius");
  if (m.wheel_angles_deg.size() < 3)
    throw n.error("wheel_angles_deg", "a holonomic robot needs at least three wheels");
}

}  // namespace playmaker
