#pragma once
// Field geometry, in metres, in the attack frame (DESIGN.md §4's field frame: origin at the
// centre, +x toward the goal we attack once the world model has flipped the view). It is
// symmetric, so the same sizes hold in the vision frame (core/camera_model.h). Defaults are the
// 2002 F180 field that the CMDragons plays were written for (play-language-facts.md §1.3).

#include <filesystem>
#include <optional>
#include <string>

#include "playmaker/core/config.h"
#include "playmaker/core/geometry.h"

namespace playmaker {

struct FieldGeometry {
  std::string name = "f180-2002";
  double length_m = 2.8;       // between the goal lines
  double width_m = 2.4;        // between the touch lines
  double goal_width_m = 0.6;   // inner width of the goal mouth
  double goal_depth_m = 0.18;  // inner depth behind the goal line
  double goal_wall_thickness_m = 0.02;
  double defense_depth_m = 0.225;  // the defense area's extent along x from the goal line
  double defense_width_m = 1.0;    // the defense area's extent along y
  double boundary_width_m = 0.0;   // floor outside the lines before the wall (0: walls on lines)
  double center_circle_radius_m = 0.23;
  double penalty_mark_distance_m = 0.45;  // from the goal centre
  double line_width_m = 0.01;
  double wall_height_m = 0.16;

  [[nodiscard]] double half_length_m() const { return 0.5 * length_m; }
  [[nodiscard]] double half_width_m() const { return 0.5 * width_m; }
  [[nodiscard]] Vec2 our_goal_center() const { return {-half_length_m(), 0.0}; }
  [[nodiscard]] Vec2 their_goal_center() const { return {half_length_m(), 0.0}; }
  [[nodiscard]] Vec2 our_penalty_mark() const {
    return {-half_length_m() + penalty_mark_distance_m, 0.0};
  }
  [[nodiscard]] Vec2 their_penalty_mark() const {
    return {half_length_m() - penalty_mark_distance_m, 0.0};
  }
  // The playing area inside the lines.
  [[nodiscard]] Rect playing_area() const {
    return {{-half_length_m(), -half_width_m()}, {half_length_m(), half_width_m()}};
  }
  // Inside the walls: the playing area plus the boundary.
  [[nodiscard]] Rect walled_area() const { return playing_area().grown(boundary_width_m); }
  [[nodiscard]] Rect our_defense_area() const {
    return {{-half_length_m(), -0.5 * defense_width_m},
            {-half_length_m() + defense_depth_m, 0.5 * defense_width_m}};
  }
  [[nodiscard]] Rect their_defense_area() const {
    return {{half_length_m() - defense_depth_m, -0.5 * defense_width_m},
            {half_length_m(), 0.5 * defense_width_m}};
  }
  // Goal posts: the inner corners of the goal mouth.
  [[nodiscard]] Segment our_goal_line() const {
    return {{-half_length_m(), -0.5 * goal_width_m}, {-half_length_m(), 0.5 * goal_width_m}};
  }
  [[nodiscard]] Segment their_goal_line() const {
    return {{half_length_m(), -0.5 * goal_width_m}, {half_length_m(), 0.5 * goal_width_m}};
  }

  bool operator==(const FieldGeometry&) const = default;
};

// The one set of rules for a field, whoever supplies it (a config file through read(), an
// SSL-Vision geometry packet mid-game through io::SslVisionSource): every length finite and within
// its range, the goal and the defense areas inside the field. nullopt when the field is usable;
// otherwise the first problem found, named by its key in config/fields/*.yaml.
[[nodiscard]] std::optional<config::Problem> validate(const FieldGeometry& field);

// Reads the keys named as the members; every error is located at its key (validate()'s rules).
void read(config::Node& node, FieldGeometry& field);

// A field geometry file (config/fields/*.yaml). Throws config::ConfigError naming the file.
[[nodiscard]] FieldGeometry load_field(const std::filesystem::path& path);

}  // namespace playmaker
