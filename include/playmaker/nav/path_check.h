#pragma once
// The exact collision test of a disc robot against a PlanRequest's obstacles (rectangles with
// the rounded corners of the true configuration space), written plainly on core geometry and
// independent of the planner's own SoA code: tests check the planner with it, and integration
// code may assert with it.

#include <vector>

#include "playmaker/core/geometry.h"
#include "playmaker/nav/path_planner.h"

namespace playmaker::nav {

// True when the robot's body at `p` stays inside req.bounds and clear of every obstacle, within
// `tolerance_m` (for rounding).
[[nodiscard]] bool point_clear(const PlanRequest& req, const Vec2& p, double tolerance_m = 1e-9);
// The same for every point of the segment.
[[nodiscard]] bool segment_clear(const PlanRequest& req, const Segment& s,
                                 double tolerance_m = 1e-9);
// Index i of the first segment waypoints[i] -> waypoints[i + 1] (i >= first) that is not clear,
// or -1.
[[nodiscard]] int first_collision(const PlanRequest& req, const std::vector<Vec2>& waypoints,
                                  int first = 0, double tolerance_m = 1e-9);

}  // namespace playmaker::nav
