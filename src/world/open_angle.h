#pragma once
// The widest unblocked angle from a point to a target segment (CMDragons evaluation.aim's
// target_tolerance), used by the best_shot and best_pass opponent selectors. Internal to world.

#include <span>

#include "playmaker/core/geometry.h"

namespace playmaker::world {

struct OpenAngle {
  double width_rad = 0.0;   // the widest gap; 0 when the target is hidden
  double center_rad = 0.0;  // its direction from the point
};

// Obstacles are discs of `obstacle_radius_m` at `obstacles_m`; those behind the point (farther
// along the view direction than the target, or behind the viewer) do not block.
[[nodiscard]] OpenAngle open_angle(const Vec2& from_m, const Segment& target,
                                   std::span<const Vec2> obstacles_m, double obstacle_radius_m);

}  // namespace playmaker::world
