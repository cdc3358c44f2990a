#pragma once
// Evaluations the tactics decide with (play-language-facts.md §1.7 "evaluation"): the open angle
// and best aim point on a target segment past the robots in the way, pass-lane clearance, where a
// rolling ball will be and where a robot can meet it, and how long a robot needs to reach a point.
// Pure functions on core types and the World; nothing here allocates.

#include <array>
#include <limits>
#include <optional>
#include <span>

#include "playmaker/core/geometry.h"
#include "playmaker/core/robot_model.h"
#include "playmaker/world/world.h"

namespace playmaker::tactics {

// A fixed-capacity set of disc obstacles (robots), so that per-frame code does not allocate.
struct Obstacles {
  static constexpr int kMax = 32;
  std::array<Circle, kMax> circles{};
  int count = 0;

  void add(const Circle& c) {
    if (count < kMax) circles[static_cast<std::size_t>(count++)] = c;
  }
  [[nodiscard]] std::span<const Circle> view() const {
    return {circles.data(), static_cast<std::size_t>(count)};
  }
};

// Every robot of both teams as a disc of radius `radius_m` (usually the robot radius plus the
// ball's and a margin), except our robot `exclude_our_id` and their robot `exclude_their_id`
// (-1: none excluded).
[[nodiscard]] Obstacles robot_obstacles(const world::World& world, double radius_m,
                                        int exclude_our_id = -1, int exclude_their_id = -1);

// The goal we attack (+x), narrowed by the ball's radius and 1 cm at each post, so that an aim
// inside it scores.
[[nodiscard]] Segment their_goal_target(const FieldGeometry& field, double ball_radius_m);

// Where to aim on `target` from `from_m`: the centre of the widest angular interval of the
// segment that no obstacle disc covers as seen from `from_m` (obstacles behind the target line
// do not block). open_angle_rad is that interval's width, 0 when the target is fully blocked;
// then point_m is the segment's midpoint. total_angle_rad is what the segment subtends.
struct Aim {
  Vec2 point_m{0.0, 0.0};
  double open_angle_rad = 0.0;
  double total_angle_rad = 0.0;
};
[[nodiscard]] Aim best_aim(const Vec2& from_m, const Segment& target,
                           std::span<const Circle> obstacles);
[[nodiscard]] inline double open_angle_rad(const Vec2& from_m, const Segment& target,
                                           std::span<const Circle> obstacles) {
  return best_aim(from_m, target, obstacles).open_angle_rad;
}

// The smallest gap between the straight lane from -> to and an obstacle disc's edge (negative
// when a disc overlaps the lane); +infinity without obstacles. Obstacles containing `from` or
// `to` (the passer and the receiver) should be left out by the caller.
[[nodiscard]] double pass_lane_clearance_m(const Vec2& from_m, const Vec2& to_m,
                                           std::span<const Circle> obstacles);
[[nodiscard]] inline bool pass_lane_clear(const Vec2& from_m, const Vec2& to_m,
                                          std::span<const Circle> obstacles,
                                          double min_clearance_m = 0.0) {
  return pass_lane_clearance_m(from_m, to_m, obstacles) > min_clearance_m;
}

// A rolling ball under constant deceleration `decel_mps2` (no walls): when it stops, and where it
// is after `t_s` seconds.
[[nodiscard]] double ball_stop_time_s(const Vec2& vel_mps, double decel_mps2);
[[nodiscard]] Vec2 ball_position_at(const Vec2& pos_m, const Vec2& vel_mps, double decel_mps2,
                                    double t_s);

// Time for `robot` to come to rest at `target_m` (trapezoidal profile from its current velocity,
// core/motion_profile.h), and with a heading: the larger of that and the time to turn, since a
// holonomic robot turns while it drives.
[[nodiscard]] double time_to_reach_s(const world::RobotState& robot, const Vec2& target_m,
                                     const RobotModel& model);
[[nodiscard]] double time_to_reach_s(const world::RobotState& robot, const Pose2& target,
                                     const RobotModel& model);
[[nodiscard]] double time_to_turn_s(const world::RobotState& robot, double heading_rad,
                                    const RobotModel& model);

// How long a ball kicked at `speed_mps` and slowing at `decel_mps2` takes to roll `distance_m`;
// +infinity when it stops short of it.
[[nodiscard]] double ball_travel_time_s(double distance_m, double speed_mps, double decel_mps2);
// A pass against interception: by how much the ball, kicked from `from_m` toward `to_m` at
// `speed_mps`, gets to each point of its way before the quickest of `opponents` can touch it
// there (its centre within `touch_radius_m` of the ball's, moving as `model` lets it from where it
// is at its velocity, starting `reaction_s` after the kick unless it already stands on the lane).
// The smallest such lead over the way, sampled every `step_m` up to `to_m`: negative when an
// opponent can be at the ball first; -infinity when the ball stops short of `to_m`; +infinity
// without opponents. A caller that needs no lead above `ceiling_s` gets min(lead, ceiling_s)
// sooner (opponents that cannot beat it are not sampled); one that only needs to know whether
// the lead reaches `floor_s` gets some value below it as soon as the sampling finds one.
[[nodiscard]] double pass_lead_s(const Vec2& from_m, const Vec2& to_m, double speed_mps,
                                 double decel_mps2, std::span<const world::RobotState> opponents,
                                 const RobotModel& model, double touch_radius_m,
                                 double reaction_s = 0.0, double step_m = 0.05,
                                 double ceiling_s = std::numeric_limits<double>::infinity(),
                                 double floor_s = -std::numeric_limits<double>::infinity());
// A shot against the keeper: of the aim points on `target` that no obstacle disc covers from
// `from_m`, at least `edge_margin_rad` inside their open interval's ends (the kicker's spread:
// a post or the robot beside the gap), the one the ball kicked at `speed_mps` reaches with the
// largest lead over every opponent (pass_lead_s, sampled every `step_m`). A strong SSL team's shot
// rating: the centre of the widest gap leaves a keeper on its goal line half a gap to cover, the
// point the keeper is slowest to reach is usually near the far post. `samples` points across the
// whole target's angle. Leads are capped at `lead_cap_s` (beyond it a shot is as safe as it gets):
// among equal leads the point nearest the widest gap's centre, so that an open goal is shot at
// its middle. `led` false: no gap is wider than the margins, and `aim` is best_aim's.
struct ShotOptions {
  double speed_mps = 5.5;
  double decel_mps2 = 0.4;
  double touch_radius_m = 0.11;
  double reaction_s = 0.0;
  double edge_margin_rad = 0.04;
  double step_m = 0.1;
  int samples = 16;
  double lead_cap_s = 0.5;
};
struct ShotAim {
  Aim aim;              // point_m: where to aim; open_angle_rad: the width of the gap it lies in
  double lead_s = 0.0;  // the chosen point's lead (at most lead_cap_s)
  bool led = false;
};
struct TacticsConfig;
// The shot options of the tactics configuration (shoot.lead_*, the ball, our robot's radius as
// every robot's) for a kick at `speed_mps`.
[[nodiscard]] ShotOptions shot_options(const TacticsConfig& config, double speed_mps);
[[nodiscard]] ShotAim best_shot(const Vec2& from_m, const Segment& target,
                                std::span<const Circle> obstacles, const ShotOptions& shot,
                                std::span<const world::RobotState> opponents,
                                const RobotModel& model);
// A chip over the opponents on the way from `from_m` toward `to_m`: the first landing, as short as
// it can be, at which the ball's flight (at `model`'s chip angle) is at least `clearance_m` above
// every opponent whose centre comes within `touch_radius_m` of its ground track before it lands.
// nullopt when none is on the way (a flat pass), when one stands too near the kick to be cleared,
// or when clearing them needs a landing beyond `max_landing_m` or the chipper's reach.
struct ChipPlan {
  double landing_m = 0.0;
  double speed_mps = 0.0;
};
[[nodiscard]] std::optional<ChipPlan> chip_over(const Vec2& from_m, const Vec2& to_m,
                                                std::span<const world::RobotState> opponents,
                                                const RobotModel& model, double touch_radius_m,
                                                double clearance_m, double max_landing_m);
// Where `robot` can first meet a ball rolling from `ball_pos_m` at `ball_vel_mps`: the earliest
// time t at which the robot reaches the ball's position at t, its centre standing `reach_m` back
// along the ball's path (its front distance plus the ball radius, to take the ball on the front).
// Searched up to the ball's stop or its leaving `area`. When the robot cannot catch the ball
// before then, the point where the ball stops (or leaves the area) with the robot's time to get
// there. A ball slower than `still_speed_mps` is met where it lies.
struct Interception {
  Vec2 ball_m{0.0, 0.0};       // where the ball is met
  Vec2 robot_m{0.0, 0.0};      // where the robot's centre stands for it
  double t_s = 0.0;            // when
  bool caught_moving = false;  // met before the ball stops or leaves the area
};
[[nodiscard]] Interception intercept_ball(const world::RobotState& robot, const Vec2& ball_pos_m,
                                          const Vec2& ball_vel_mps, double decel_mps2,
                                          const RobotModel& model, const Rect& area, double reach_m,
                                          double still_speed_mps = 0.1);

}  // namespace playmaker::tactics
