#pragma once
// Building a PlanRequest's obstacles from what a robot must avoid: other robots (with a margin
// that grows with their speed), the ball when asked, the defense areas as the rules say, the goals
// and the field boundary. Plain functions on core types; the conversion from the World lives with
// whoever owns the World.

#include "playmaker/core/config.h"
#include "playmaker/core/field.h"
#include "playmaker/core/geometry.h"
#include "playmaker/nav/path_planner.h"

namespace playmaker::nav {

struct ObstacleConfig {
  // A robot moving at v covers v × this before we see it again and react: its circle grows by
  // that much, at most max_robot_speed_margin_m. 0.05 s: three camera frames.
  double robot_speed_margin_s = 0.05;
  double max_robot_speed_margin_m = 0.1;
  double ball_radius_m = 0.0215;
  double ball_margin_m = 0.03;  // extra clearance when the ball is an obstacle
  // Kept between the body and a defense area (the rules forbid touching it; a small margin
  // absorbs tracking noise).
  double defense_area_margin_m = 0.02;
  // Kept between the body and the wall (when staying in the walled area).
  double boundary_margin_m = 0.005;

  bool operator==(const ObstacleConfig&) const = default;
};

void read(config::Node& node, ObstacleConfig& cfg);

// The circle another robot occupies, grown by its speed.
[[nodiscard]] Circle robot_obstacle(const Vec2& pos_m, const Vec2& vel_mps, double radius_m,
                                    const ObstacleConfig& cfg);
[[nodiscard]] Circle ball_obstacle(const Vec2& ball_pos_m, const ObstacleConfig& cfg);

struct FieldRules {
  bool is_goalie = false;  // the goalie may be in its own defense area
  bool avoid_their_defense_area = true;
  // Extra distance from their defense area (the rules ask for 0.2 m during some stoppages).
  double their_defense_extra_m = 0.0;
  // true: stay inside the playing area (plus boundary_margin_m inward); false: the walled area.
  bool stay_in_playing_area = false;
};

// Our defense area grown by `ours_grow_m` and reaching back past the goal line to the wall (so
// that no path slips between the area and the goal), and theirs grown by `theirs_grow_m`,
// likewise to their wall. Navigation's obstacles and the motion layer's keep-out regions.
[[nodiscard]] Rect our_defense_keep_out(const FieldGeometry& field, double grow_m);
[[nodiscard]] Rect their_defense_keep_out(const FieldGeometry& field, double grow_m);

// Sets req.bounds and appends the defense areas and the goals to req.rects.
void add_field_obstacles(const FieldGeometry& field, const FieldRules& rules,
                         const ObstacleConfig& cfg, PlanRequest& req);

}  // namespace playmaker::nav
