#pragma once
// Time-optimal motion control within the robot model's limits: along the path from nav, the
// speed is the trapezoidal (bang-bang) profile that can still brake to the arrival speed at the
// end (and slow for sharp corners), with the discrete step accounted for so that a robot
// commanded every dt never overshoots; the change of velocity per frame is capped at
// max_accel × dt as a 2-D vector. Rotation has the same 1-D profile. The command is in the robot
// frame, with the frame's rotation compensated: over dt the robot turns by ω·dt, so the
// robot-frame velocity is taken at the mid-frame heading (and scaled by 1/sinc(ω·dt/2)), which
// makes the attack-frame displacement over the frame the one intended. Before that, the velocity
// is limited by the input's regions (limit_to_regions): toward a defense area, the edge of the
// goalie's area or another robot, never faster than the robot can brake to rest at it.

#include <optional>
#include <span>

#include "playmaker/core/config.h"
#include "playmaker/core/geometry.h"
#include "playmaker/core/robot_command.h"
#include "playmaker/core/robot_model.h"

namespace playmaker::motion {

struct MotionConfig {
  // Closer than this to the target (and slower than 0.05 m/s there) counts as arrived: stop.
  double position_tolerance_m = 0.003;
  double angle_tolerance_rad = 0.002;
  // Speed through a waypoint where the path turns by angle a: max_speed × max(0, cos a) ×
  // corner_speed_factor. 1: as fast as the turn allows by the cosine.
  double corner_speed_factor = 1.0;
  // An intermediate waypoint this close counts as passed (so is one the robot is already beyond).
  double waypoint_reached_m = 0.02;
  // Limits as a fraction of the robot model's (a margin for what the motors really reach).
  double speed_fraction = 1.0;
  double accel_fraction = 1.0;
  bool fill_wheel_speeds = true;
  // Near a keep-out or keep-in region (MotionInput) the speed toward its boundary is what brakes
  // to rest there at this fraction of max_accel: the rest is left for steering and for holding
  // against a push (the wheels' grip is the same max_accel either way).
  double region_brake_fraction = 0.7;
  // Near a rectangle of MotionInput::turn_limited_near_attack (within what it takes to stop the
  // spin, and then to brake what closes on it at region_brake_fraction), the turn rate is
  // at most this fraction of max_accel over the speed: a robot that turns while it drives sends
  // velocities in its own frame that sweep through the turn within each frame, and at 2.4 m/s
  // and 12 rad/s that sweep took most of the wheels' grip, so the brake toward a defense area
  // came too late (Division A: centres 0.1 m into their own area). 0: no such limit (the
  // default: on the 2002 field and in Division B no centre crosses without it; config/div_a.yaml
  // sets 1).
  double region_spin_accel_fraction = 0.0;
  // Near such a rectangle (as for the turn rate), a robot faster than its top speed just lowered
  // (STOP's 1.5 m/s, a tactic's own limit) is commanded down to it at max_accel rather than at
  // once. At once, the drive (which caps the change as a vector) shared its grip between that
  // slowing and the brake toward a defense area in proportion, and the centre went in (Division
  // A, STOP called while a blocker ran along the area's front at 2.4 m/s). false: at once (the
  // default; config/div_a.yaml sets true, and tests/scenarios/area_brake_test.cpp has the case it
  // closes).
  bool slow_to_speed_limit = false;

  bool operator==(const MotionConfig&) const = default;
};

void read(config::Node& node, MotionConfig& cfg);

struct MotionInput {
  Pose2 pose_attack;                     // now (latency-compensated)
  Vec2 vel_attack_mps{0.0, 0.0};         // now
  double angular_radps = 0.0;            // now
  Pose2 target_attack;                   // where to arrive, with the heading to arrive at
  Vec2 target_vel_attack_mps{0.0, 0.0};  // velocity on arrival (0: stop there)
  // The path from nav (waypoints[0] is where the robot was when it was planned; the last one is
  // the goal); empty: straight to target_attack.pos_m. The viewed points outlive the call.
  std::span<const Vec2> waypoints;
  double dt_s = 1.0 / 60.0;  // the control period: the command holds this long
  // A lower speed limit for this robot now (STOP's 1.5 m/s, a tactic's own), scaled by
  // speed_fraction as the model's is; 0 or less (or NaN): the robot model's max_speed_mps. An
  // input, not a second controller, so that one controller serves every robot of a team.
  double max_speed_mps = 0.0;
  // Regions for the robot's centre, attack frame (empty or nullopt: none; the viewed rectangles
  // outlive the call): keep out of every rectangle of keep_out_attack (a field robot: the defense
  // areas, grown by the body), stay inside keep_in_attack (the goalie: its own area). See
  // limit_to_regions().
  std::span<const Rect> keep_out_attack;
  std::optional<Rect> keep_in_attack;
  // The rectangles near which the turn rate is limited at speed (MotionConfig::
  // region_spin_accel_fraction; a field robot: our own defense area, where a centre across the
  // line is a foul by the defence, not theirs, where an attacker must turn to aim at the ball
  // beside it); empty: none.
  std::span<const Rect> turn_limited_near_attack;
  // Discs the centre approaches only as fast as it can brake to rest at their edge (other robots:
  // their centre, radius the two bodies' radii); unlike the rectangles, never pushed out of.
  std::span<const Circle> keep_off_attack;
};

struct MotionOutput {
  RobotCommand command;           // vel_robot_mps, angular_radps, wheel_speeds_radps
  Vec2 vel_attack_mps{0.0, 0.0};  // the commanded velocity in the attack frame
  bool arrived = false;           // within the tolerances of the target, at rest
};

// Stateless: everything it needs comes in the input; copyable.
class MotionController {
 public:
  explicit MotionController(const RobotModel& model = {}, const MotionConfig& cfg = {});

  [[nodiscard]] MotionOutput update(const MotionInput& in) const;
  // As update(), into `out` (reusing its wheel-speed storage).
  void update(const MotionInput& in, MotionOutput& out) const;

  [[nodiscard]] const RobotModel& model() const { return model_; }

 private:
  RobotModel model_;
  MotionConfig cfg_;
};

// The regions of limit_to_regions and the limits it brakes by (a MotionInput's regions, with the
// controller's limits).
struct RegionLimits {
  // {} so that a designated initialiser may leave any of them out (-Wmissing-field-initializers).
  std::span<const Rect> keep_out_attack{};  // empty: none; the rectangles outlive the call
  std::optional<Rect> keep_in_attack{};
  std::span<const Circle> keep_off_attack{};  // empty: none
  double max_speed_mps = 0.0;                 // the result is at most this fast
  double brake_accel_mps2 = 0.0;              // the deceleration that stops at a boundary
  double dt_s = 1.0 / 60.0;                   // the control period
};

// `vel_attack_mps` limited so that the centre at `pos_m` never crosses into a rectangle of
// `keep_out_attack` or out of `keep_in_attack`: the velocity component toward each such boundary
// is at most the speed that still brakes to rest on it at `brake_accel_mps2` (the discrete
// profile, one frame of `dt_s` ahead); a centre already on the wrong side is driven back across
// at once, at the speed that would stop 2 cm beyond the boundary. Whatever the path or a
// collision did, momentum never carries the robot in (seeded matches: field robots crossed into
// their own area at up to 1.5 m/s, coming round its corner or pushed off a path along it). The
// result is at most max_speed_mps. The approach to each disc of `keep_off_attack` is limited the
// same way first, so that the rectangles win.
[[nodiscard]] Vec2 limit_to_regions(const Vec2& pos_m, Vec2 vel_attack_mps,
                                    const RegionLimits& limits);

// The largest speed v now such that after moving v·dt the robot can still brake from v to
// `end_speed_mps` within `distance_m` at `accel_mps2` (capped at max_speed_mps).
[[nodiscard]] double discrete_profile_speed(double distance_m, double end_speed_mps,
                                            double max_speed_mps, double accel_mps2, double dt_s);

}  // namespace playmaker::motion
