#pragma once
// An exact shortest-path planner for checking ERRT: the visibility graph of the obstacles'
// configuration space. Circles (grown by the robot radius) become circumscribed regular polygons
// with kCircleSides sides, so every polygon edge stays outside its circle and a visibility-graph
// path is itself valid; it is longer than the true shortest path by at most
// 1/cos(pi/kCircleSides) - 1 = 0.5 % on the parts that wrap around circles. Rectangles grown by
// the robot radius have rounded corners: polygons around circles of the robot radius at the
// corners. Only edges tangent to their polygons at both ends are tried (a shortest path bends
// only around obstacles), then Dijkstra.

#include <optional>
#include <vector>

#include "playmaker/nav/path_planner.h"

namespace playmaker::nav::testing {

inline constexpr int kCircleSides = 32;

struct VisibilityPath {
  std::vector<Vec2> waypoints;
  double length_m = 0.0;
};

[[nodiscard]] std::optional<VisibilityPath> shortest_path(const PlanRequest& req);

}  // namespace playmaker::nav::testing
