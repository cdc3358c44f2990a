#include "playmaker/nav/testing/random_scene.h"

#include "playmaker/nav/path_check.h"

namespace playmaker::nav {

PlanRequest random_scene(const RandomSceneSpec& spec, Rng& rng) {
  PlanRequest req;
  req.robot_radius_m = spec.robot_radius_m;
  add_field_obstacles(spec.field, FieldRules{}, spec.obstacles, req);
  const Rect area = spec.field.playing_area();
  std::vector<Vec2> placed;
  for (int i = 0; i < spec.robots; ++i) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const Vec2 p(rng.uniform(area.min.x(), area.max.x()),
                   rng.uniform(area.min.y(), area.max.y()));
      bool overlaps = false;
      for (const Vec2& q : placed) overlaps |= (p - q).norm() < 2.0 * spec.robot_radius_m;
      if (overlaps) continue;
      const Vec2 vel =
          rng.uniform(0.0, spec.max_obstacle_speed_mps) * unit_vector(rng.uniform(-kPi, kPi));
      placed.push_back(p);
      req.circles.push_back(robot_obstacle(p, vel, spec.robot_radius_m, spec.obstacles));
      break;
    }
  }
  const auto clear_point = [&] {
    for (int attempt = 0; attempt < 10000; ++attempt) {
      const Vec2 p(rng.uniform(req.bounds.min.x(), req.bounds.max.x()),
                   rng.uniform(req.bounds.min.y(), req.bounds.max.y()));
      if (point_clear(req, p, -1e-3)) return p;
    }
    return req.bounds.center();
  };
  req.start_m = clear_point();
  req.goal_m = clear_point();
  return req;
}

}  // namespace playmaker::nav
