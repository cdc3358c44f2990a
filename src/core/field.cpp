#include "playmaker/core/field.h"

namespace playmaker {

void read(config::Node& n, FieldGeometry& f) {
  n.get("name", f.name);
  n.get("length_m", f.length_m, 1.0, 30.0);
  n.get("width_m", f.width_m, 1.0, 30.0);
  n.get("goal_width_m", f.goal_width_m, 0.1, 5.0);
  n.get("goal_depth_m", f.goal_depth_m, 0.05, 1.0);
  n.get("goal_wall_thickness_m", f.goal_wall_thickness_m, 0.001, 0.2);
  n.get("defense_depth_m", f.defense_depth_m, 0.0, 5.0);
  n.get("defense_width_m", f.defense_width_m, 0.0, 10.0);
  n.get("boundary_width_m", f.boundary_width_m, 0.0, 2.0);
  n.get("center_circle_radius_m", f.center_circle_radius_m, 0.0, 5.0);
  n.get("penalty_mark_distance_m", f.penalty_mark_distance_m, 0.0, 15.0);
  n.get("line_width_m", f.line_width_m, 0.0, 0.1);
  n.get("wall_height_m", f.wall_height_m, 0.0, 1.0);
  n.finish();
  if (f.goal_width_m >= f.width_m)
    throw n.error("goal_width_m", "the goal is wider than the field");
  if (f.defense_width_m >= f.width_m)
    throw n.error("defense_width_m", "the defense area is wider than the field");
  if (2.0 * f.defense_depth_m >= f.length_m)
    throw n.error("defense_depth_m", "the two defense areas overlap");
}

}  // namespace playmaker
