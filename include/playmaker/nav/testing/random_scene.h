#pragma once
// Random planning scenes on a real field, for the planner's tests and benchmarks: robots placed
// without overlapping, moving at random speeds (their circles grow with it), the defense areas
// and goals as a field robot sees them, and a start and goal that are both clear.

#include "playmaker/core/field.h"
#include "playmaker/core/random.h"
#include "playmaker/nav/obstacles.h"
#include "playmaker/nav/path_planner.h"

namespace playmaker::nav {

struct RandomSceneSpec {
  FieldGeometry field;  // default: F180-2002, the field the CMDragons plays were written for
  int robots = 10;
  double robot_radius_m = 0.09;
  double max_obstacle_speed_mps = 1.0;
  ObstacleConfig obstacles;
};

// A scene whose start and goal are clear (point_clear, with 1 mm to spare); whether a path
// exists is not checked.
[[nodiscard]] PlanRequest random_scene(const RandomSceneSpec& spec, Rng& rng);

}  // namespace playmaker::nav
