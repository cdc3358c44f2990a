#include "open_angle.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace playmaker::world {

OpenAngle open_angle(const Vec2& from_m, const Segment& target, std::span<const Vec2> obstacles_m,
                     double obstacle_radius_m) {
  // Angles are measured relative to the direction to the target's midpoint, so that the target
  // spans [lo, hi] without wrapping (the viewer is never on the target line in use).
  const Vec2 mid = 0.5 * (target.a + target.b);
  const double base = angle_of(mid - from_m);
  double lo = angle_diff(angle_of(target.a - from_m), base);
  double hi = angle_diff(angle_of(target.b - from_m), base);
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 0.0) return {};
  const double target_dist = (mid - from_m).norm();

  // Blocked intervals, clipped to [lo, hi]. At most a few dozen obstacles: a fixed array keeps
  // the per-frame path free of allocation.
  constexpr std::size_t kMax = 32;
  std::array<std::pair<double, double>, kMax> blocked{};
  std::size_t n = 0;
  for (const Vec2& o : obstacles_m) {
    if (n == kMax) break;
    const Vec2 d = o - from_m;
    const double dist = d.norm();
    if (dist > target_dist + obstacle_radius_m) continue;  // beyond the target
    double a0, a1;
    if (dist <= obstacle_radius_m) {
      a0 = lo;  // the viewer is inside the obstacle: everything is blocked
      a1 = hi;
    } else {
      const double c = angle_diff(angle_of(d), base);
      if (std::abs(c) > 0.5 * kPi) continue;  // behind the viewer
      const double half = std::asin(obstacle_radius_m / dist);
      a0 = c - half;
      a1 = c + half;
    }
    a0 = std::max(a0, lo);
    a1 = std::min(a1, hi);
    if (a1 > a0) blocked[n++] = {a0, a1};
  }
  std::sort(blocked.begin(), blocked.begin() + static_cast<std::ptrdiff_t>(n));

  OpenAngle best;
  double cursor = lo;
  auto consider = [&](double a, double b) {
    if (b - a > best.width_rad) best = {b - a, wrap_angle(base + 0.5 * (a + b))};
  };
  for (std::size_t i = 0; i < n; ++i) {
    consider(cursor, blocked[i].first);
    cursor = std::max(cursor, blocked[i].second);
  }
  consider(cursor, hi);
  return best;
}

}  // namespace playmaker::world
