#include "playmaker/core/field.h"

#include <fmt/format.h>

#include <cmath>
#include <string_view>

namespace playmaker {
namespace {

struct FieldRange {
  std::string_view key;
  double FieldGeometry::*member;
  double lo_m;
  double hi_m;
};

// Inclusive ranges in metres: from a table-top field to twice Division A's 12 x 9 m, with room
// for goals, areas and lines of any field the SSL has used. The same table checks a config file
// and a geometry packet from SSL-Vision.
constexpr FieldRange kRanges[] = {
    {"length_m", &FieldGeometry::length_m, 1.0, 30.0},
    {"width_m", &FieldGeometry::width_m, 1.0, 30.0},
    {"goal_width_m", &FieldGeometry::goal_width_m, 0.1, 5.0},
    {"goal_depth_m", &FieldGeometry::goal_depth_m, 0.05, 1.0},
    {"goal_wall_thickness_m", &FieldGeometry::goal_wall_thickness_m, 0.001, 0.2},
    {"defense_depth_m", &FieldGeometry::defense_depth_m, 0.0, 5.0},
    {"defense_width_m", &FieldGeometry::defense_width_m, 0.0, 10.0},
    {"boundary_width_m", &FieldGeometry::boundary_width_m, 0.0, 2.0},
    {"center_circle_radius_m", &FieldGeometry::center_circle_radius_m, 0.0, 5.0},
    {"penalty_mark_distance_m", &FieldGeometry::penalty_mark_distance_m, 0.0, 15.0},
    {"line_width_m", &FieldGeometry::line_width_m, 0.0, 0.1},
    {"wall_height_m", &FieldGeometry::wall_height_m, 0.0, 1.0},
};

// The rules between lengths, after every length is in its range.
std::optional<config::Problem> relations(const FieldGeometry& f) {
  if (f.goal_width_m >= f.width_m)
    return config::Problem{"goal_width_m", "the goal is wider than the field"};
  if (f.defense_width_m >= f.width_m)
    return config::Problem{"defense_width_m", "the defense area is wider than the field"};
  if (2.0 * f.defense_depth_m >= f.length_m)
    return config::Problem{"defense_depth_m", "the two defense areas overlap"};
  return std::nullopt;
}

}  // namespace

std::optional<config::Problem> validate(const FieldGeometry& f) {
  for (const FieldRange& r : kRanges) {
    const double v = f.*r.member;
    if (!std::isfinite(v))
      return config::Problem{std::string(r.key),
                             fmt::format("expected a finite number, saw {}", v)};
    if (!(v >= r.lo_m && v <= r.hi_m))
      return config::Problem{std::string(r.key),
                             fmt::format("{} is out of range [{}, {}]", v, r.lo_m, r.hi_m)};
  }
  return relations(f);
}

void read(config::Node& n, FieldGeometry& f) {
  n.get("name", f.name);
  for (const FieldRange& r : kRanges) n.get(r.key, f.*r.member, r.lo_m, r.hi_m);
  n.finish();
  // Every range held (get throws at the value otherwise), and defaults are in range: what is
  // left are the relations, located at the key they name.
  if (const auto problem = validate(f)) throw n.error(problem->key, problem->message);
}

FieldGeometry load_field(const std::filesystem::path& path) {
  config::Node node = config::Node::load_file(path);
  FieldGeometry field;
  read(node, field);
  return field;
}

}  // namespace playmaker
