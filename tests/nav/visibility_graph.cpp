#include "visibility_graph.h"

#include <cmath>
#include <limits>
#include <queue>

#include "playmaker/nav/path_check.h"

namespace playmaker::nav::testing {
namespace {

struct Vertex {
  Vec2 p;
  Vec2 prev, next;  // neighbours on its polygon (for the tangency test); p itself for start/goal
  bool polygon = false;
};

// Both polygon neighbours of v lie on one side of the line v -> w (or on it).
bool tangent_at(const Vertex& v, const Vec2& w) {
  if (!v.polygon) return true;
  const Vec2 d = w - v.p;
  const double a = cross(d, v.prev - v.p), b = cross(d, v.next - v.p);
  constexpr double kEps = 1e-12;
  return !(a > kEps && b < -kEps) && !(a < -kEps && b > kEps);
}

}  // namespace

std::optional<VisibilityPath> shortest_path(const PlanRequest& req) {
  std::vector<Vertex> verts;
  verts.push_back({req.start_m, req.start_m, req.start_m, false});
  verts.push_back({req.goal_m, req.goal_m, req.goal_m, false});
  // Slightly outside the obstacle so that the edges between neighbouring vertices are clear.
  constexpr double kOut = 1e-7;
  // A rectangle grown by the robot radius has rounded corners: circles of the robot radius at
  // its corners, whose polygon vertices outside the rectangle's growth are the ones kept.
  const auto add_polygon = [&](const Vec2& center, double radius_m) {
    const double r = (radius_m + kOut) / std::cos(kPi / kCircleSides);
    std::vector<Vec2> poly;
    for (int k = 0; k < kCircleSides; ++k)
      poly.push_back(center + r * unit_vector(2.0 * kPi * k / kCircleSides));
    const auto sides = static_cast<std::size_t>(kCircleSides);
    for (std::size_t k = 0; k < sides; ++k)
      verts.push_back({poly[k], poly[(k + sides - 1) % sides], poly[(k + 1) % sides], true});
  };
  for (const Rect& rect : req.rects) {
    for (const Vec2& corner :
         {rect.min, Vec2(rect.max.x(), rect.min.y()), rect.max, Vec2(rect.min.x(), rect.max.y())})
      add_polygon(corner, req.robot_radius_m);
  }
  for (const Circle& c : req.circles) add_polygon(c.center, c.radius_m + req.robot_radius_m);
  // Vertices inside another obstacle or out of bounds are no use.
  std::vector<Vertex> usable;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    if (i < 2 || point_clear(req, verts[i].p)) usable.push_back(verts[i]);
  }
  const std::size_t n = usable.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> from(n, -1);
  std::vector<bool> done(n, false);
  dist[0] = 0.0;
  // Dijkstra with lazily evaluated edges (the graph is dense; most edges are never needed).
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  open.push({0.0, std::size_t{0}});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (done[u]) continue;
    done[u] = true;
    if (u == 1) break;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double len = (usable[v].p - usable[u].p).norm();
      if (d + len >= dist[v]) continue;
      if (!tangent_at(usable[u], usable[v].p) || !tangent_at(usable[v], usable[u].p)) continue;
      if (!segment_clear(req, {usable[u].p, usable[v].p})) continue;
      dist[v] = d + len;
      from[v] = static_cast<int>(u);
      open.push({dist[v], v});
    }
  }
  if (!done[1]) return std::nullopt;
  VisibilityPath path;
  for (int i = 1; i >= 0; i = from[static_cast<std::size_t>(i)])
    path.waypoints.insert(path.waypoints.begin(), usable[static_cast<std::size_t>(i)].p);
  path.length_m = dist[1];
  return path;
}

}  // namespace playmaker::nav::testing
