#include "playmaker/nav/path_check.h"

namespace playmaker::nav {
namespace {

[[nodiscard]] bool in_bounds(const PlanRequest& req, const Vec2& p, double tol) {
  return req.bounds.grown(tol - req.robot_radius_m).contains(p);
}

}  // namespace

bool point_clear(const PlanRequest& req, const Vec2& p, double tol) {
  if (!in_bounds(req, p, tol)) return false;
  for (const Circle& c : req.circles) {
    if ((p - c.center).norm() < c.radius_m + req.robot_radius_m - tol) return false;
  }
  for (const Rect& r : req.rects) {
    if (distance(r, p) < req.robot_radius_m - tol) return false;
  }
  return true;
}

bool segment_clear(const PlanRequest& req, const Segment& s, double tol) {
  if (!in_bounds(req, s.a, tol) || !in_bounds(req, s.b, tol)) return false;
  for (const Circle& c : req.circles) {
    if (distance(s, c.center) < c.radius_m + req.robot_radius_m - tol) return false;
  }
  for (const Rect& r : req.rects) {
    if (distance(r, s) < req.robot_radius_m - tol) return false;
  }
  return true;
}

int first_collision(const PlanRequest& req, const std::vector<Vec2>& w, int first, double tol) {
  for (int i = std::max(0, first); i + 1 < static_cast<int>(w.size()); ++i) {
    const auto k = static_cast<std::size_t>(i);  // >= 0: the loop starts at max(0, first)
    if (!segment_clear(req, {w[k], w[k + 1]}, tol)) return i;
  }
  return -1;
}

}  // namespace playmaker::nav
