#pragma once
// Motion control: from where a robot is and where navigation wants it next, the velocity command
// of this frame, time-optimal under the robot model's speed and acceleration limits (bang-bang /
// trapezoidal profiles, in 2-D and in rotation), in the robot frame, and the wheel speeds of its
// omni wheels for the radio.
//
// Translation: the speed toward the next waypoint follows the braking curve that arrives there
// at the speed the waypoint allows (rest at the final goal, or the goal's own arrival velocity;
// at a corner the speed that the turn to the following segment allows), in its discrete-time
// form so that a 60 Hz loop neither overshoots nor creeps; the change of velocity within one frame
// is limited to max_accel × dt in any direction. Rotation: the same on the heading error.
// The command is in the robot frame at the middle of the frame's rotation, so that a robot that
// turns while it drives still moves along the field-frame velocity it was given.
//
// Pure functions of their inputs and the config: copyable, thread-safe.

#include <vector>

#include "playmaker/core/config.h"
#include "playmaker/core/geometry.h"
#include "playmaker/core/robot_model.h"

namespace playmaker::motion {

struct MotionConfig {
  double frame_dt_s = 1.0 / 60.0;  // the control period the command is held for
  // Fractions of the robot model's limits that we plan with, so that the robot can follow the
  // profile with some authority left (1.0: plan at the limits; the simulator enforces them).
  double speed_fraction = 1.0;
  double accel_fraction = 0.95;
  double angular_speed_fraction = 1.0;
  double angular_accel_fraction = 0.95;
  // At an intermediate waypoint the speed is limited to (cos of the turn angle) × max speed,
  // never below this fraction of max speed (a sharp turn still flows).
  double min_corner_speed_fraction = 0.2;
  // Inside these the robot holds still (no chatter on tracking noise).
  double position_tolerance_m = 0.003;
  double heading_tolerance_rad = 0.005;

  bool operator==(const MotionConfig&) const = default;
};

void read(config::Node& node, MotionConfig& config);

struct Goal {
  Vec2 pos_m{0.0, 0.0};        // the next waypoint, field frame
  bool final = true;           // the path's last point (else a corner to pass)
  Vec2 next_pos_m{0.0, 0.0};   // the waypoint after it (when not final)
  Vec2 vel_mps{0.0, 0.0};      // velocity wanted on arrival at a final goal
  double heading_rad = 0.0;    // wanted heading
  double max_speed_mps = 0.0;  // 0: the robot model's limit (times speed_fraction)
};

struct Command {
  Vec2 vel_robot_mps{0.0, 0.0};  // robot frame
  double angular_radps = 0.0;
  Vec2 vel_field_mps{0.0, 0.0};  // the same velocity in the field frame (for logs and tests)
};

class MotionController {
 public:
  MotionController(const MotionConfig& config, const RobotModel& robot);

  // The command for this frame toward `goal`, from the robot's pose and field-frame velocities.
  [[nodiscard]] Command drive(const Pose2& pose, const Vec2& vel_mps, double angular_radps,
                              const Goal& goal) const;
  // Brakes to rest as fast as the limits allow.
  [[nodiscard]] Command stop(const Pose2& pose, const Vec2& vel_mps, double angular_radps) const;

  // Wheel angular speeds (rad/s, positive drives the robot counter-clockwise about its centre)
  // for a robot-frame velocity, one per RobotModel::wheel_angles_deg.
  [[nodiscard]] std::vector<double> wheel_speeds(const Vec2& vel_robot_mps,
                                                 double angular_radps) const;
  // The inverse (least squares over the wheels): the body velocity the wheels produce.
  [[nodiscard]] Command body_velocity(const std::vector<double>& wheel_speeds_radps) const;

  [[nodiscard]] const MotionConfig& config() const { return config_; }

 private:
  [[nodiscard]] double angular_command(double heading_error_rad, double angular_radps) const;
  [[nodiscard]] Command finish(const Pose2& pose, const Vec2& vel_field_mps,
                               double angular_radps) const;

  MotionConfig config_;
  RobotModel robot_;
  double vmax_mps_;
  double amax_mps2_;
  double wmax_radps_;
  double alpha_max_radps2_;
};

// The speed to command now, `distance_m` before a point to reach at `arrival_speed_mps`, so that
// braking at `amax` over frames of `dt_s` arrives there exactly (the discrete-time braking curve).
[[nodiscard]] double braking_speed(double distance_m, double arrival_speed_mps, double amax_mps2,
                                   double dt_s);

}  // namespace playmaker::motion
