#include "playmaker/nav/obstacles.h"

#include <algorithm>

namespace playmaker::nav {

void read(config::Node& n, ObstacleConfig& c) {
  n.get("robot_speed_margin_s", c.robot_speed_margin_s, 0.0, 10.0);
  n.get("max_robot_speed_margin_m", c.max_robot_speed_margin_m, 0.0, 10.0);
  n.get("ball_radius_m", c.ball_radius_m, 0.0, 1.0);
  n.get("ball_margin_m", c.ball_margin_m, 0.0, 10.0);
  n.get("defense_area_margin_m", c.defense_area_margin_m, 0.0, 10.0);
  n.get("boundary_margin_m", c.boundary_margin_m, 0.0, 10.0);
  n.finish();
}

Circle robot_obstacle(const Vec2& pos_m, const Vec2& vel_mps, double radius_m,
                      const ObstacleConfig& cfg) {
  const double margin =
      std::min(cfg.max_robot_speed_margin_m, vel_mps.norm() * cfg.robot_speed_margin_s);
  return {pos_m, radius_m + margin};
}

Circle ball_obstacle(const Vec2& ball_pos_m, const ObstacleConfig& cfg) {
  return {ball_pos_m, cfg.ball_radius_m + cfg.ball_margin_m};
}

Rect our_defense_keep_out(const FieldGeometry& field, double grow_m) {
  Rect r = field.our_defense_area().grown(grow_m);
  r.min.x() -= field.boundary_width_m + 1.0;
  return r;
}

Rect their_defense_keep_out(const FieldGeometry& field, double grow_m) {
  Rect r = field.their_defense_area().grown(grow_m);
  r.max.x() += field.boundary_width_m + 1.0;
  return r;
}

void add_field_obstacles(const FieldGeometry& field, const FieldRules& rules,
                         const ObstacleConfig& cfg, PlanRequest& req) {
  const Rect area = rules.stay_in_playing_area ? field.playing_area() : field.walled_area();
  req.bounds = area.grown(-cfg.boundary_margin_m);
  if (!rules.is_goalie) req.rects.push_back(our_defense_keep_out(field, cfg.defense_area_margin_m));
  if (rules.avoid_their_defense_area)
    req.rects.push_back(
        their_defense_keep_out(field, cfg.defense_area_margin_m + rules.their_defense_extra_m));
  // The goals are solid boxes behind the goal lines (their walls and the net), in the way only
  // when the boundary is wide enough to drive around behind the defense area.
  const double hl = field.half_length_m();
  const double hw = 0.5 * field.goal_width_m + field.goal_wall_thickness_m;
  const double depth = field.goal_depth_m + field.goal_wall_thickness_m;
  req.rects.push_back({{-hl - depth, -hw}, {-hl, hw}});
  req.rects.push_back({{hl, -hw}, {hl + depth, hw}});
}

}  // namespace playmaker::nav
