#include "playmaker/core/geometry.h"

#include <algorithm>

namespace playmaker {

double wrap_angle(double angle_rad) {
  if (angle_rad > -kPi && angle_rad <= kPi) return angle_rad;
  double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

double closest_param(const Segment& s, const Vec2& p) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return 0.0;
  return std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0);
}

Vec2 closest_point(const Segment& s, const Vec2& p) {
  return s.a + closest_param(s, p) * (s.b - s.a);
}

double distance(const Segment& s, const Vec2& p) {
  return (closest_point(s, p) - p).norm();
}

double distance(const Segment& s1, const Segment& s2) {
  if (intersect(s1, s2)) return 0.0;
  return std::min({distance(s1, s2.a), distance(s1, s2.b), distance(s2, s1.a), distance(s2, s1.b)});
}

Vec2 closest_point(const Rect& r, const Vec2& p) {
  return r.clamp(p);
}

double distance(const Rect& r, const Vec2& p) {
  return (r.clamp(p) - p).norm();
}

double distance(const Rect& r, const Segment& s) {
  if (touches(s, r)) return 0.0;
  const Vec2 c0 = r.min, c1{r.max.x(), r.min.y()}, c2 = r.max, c3{r.min.x(), r.max.y()};
  return std::min({distance(r, s.a), distance(r, s.b), distance(s, c0), distance(s, c1),
                   distance(s, c2), distance(s, c3)});
}

std::optional<Vec2> intersect(const Segment& s1, const Segment& s2) {
  const Vec2 r = s1.b - s1.a;
  const Vec2 q = s2.b - s2.a;
  const double denom = cross(r, q);
  const Vec2 w = s2.a - s1.a;
  if (std::abs(denom) < 1e-15) {
    // Parallel: they meet only if collinear and overlapping.
    if (std::abs(cross(w, r)) > 1e-12) return std::nullopt;
    const double rr = r.squaredNorm();
    if (rr <= 0.0) return (s1.a - s2.a).norm() < 1e-12 ? std::optional<Vec2>(s1.a) : std::nullopt;
    const double t0 = w.dot(r) / rr;
    const double t1 = (s2.b - s1.a).dot(r) / rr;
    const double lo = std::max(0.0, std::min(t0, t1));
    const double hi = std::min(1.0, std::max(t0, t1));
    if (lo > hi) return std::nullopt;
    return Vec2(s1.a + lo * r);
  }
  const double t = cross(w, q) / denom;
  const double u = cross(w, r) / denom;
  constexpr double kEps = 1e-12;
  if (t < -kEps || t > 1.0 + kEps || u < -kEps || u > 1.0 + kEps) return std::nullopt;
  return Vec2(s1.a + t * r);
}

std::optional<Vec2> intersect_lines(const Vec2& p1, const Vec2& d1, const Vec2& p2,
                                    const Vec2& d2) {
  const double denom = cross(d1, d2);
  if (std::abs(denom) < 1e-15) return std::nullopt;
  const double t = cross(p2 - p1, d2) / denom;
  return Vec2(p1 + t * d1);
}

SegmentCircleHits intersect(const Segment& s, const Circle& c) {
  SegmentCircleHits hits;
  const Vec2 d = s.b - s.a;
  const Vec2 f = s.a - c.center;
  const double a = d.squaredNorm();
  const double b = 2.0 * f.dot(d);
  const double cc = f.squaredNorm() - c.radius_m * c.radius_m;
  if (a <= 0.0) return hits;
  const double disc = b * b - 4.0 * a * cc;
  if (disc < 0.0) return hits;
  const double sq = std::sqrt(disc);
  for (const double t : {(-b - sq) / (2.0 * a), (-b + sq) / (2.0 * a)}) {
    if (t >= 0.0 && t <= 1.0 && (hits.count == 0 || t != hits.t[0]))
      hits.t[static_cast<std::size_t>(hits.count++)] = t;
  }
  return hits;
}

bool touches(const Segment& s, const Circle& c) {
  return distance(s, c.center) <= c.radius_m;
}

bool touches(const Segment& s, const Rect& r) {
  if (r.contains(s.a) || r.contains(s.b)) return true;
  const Vec2 c0 = r.min, c1{r.max.x(), r.min.y()}, c2 = r.max, c3{r.min.x(), r.max.y()};
  return intersect(s, {c0, c1}) || intersect(s, {c1, c2}) || intersect(s, {c2, c3}) ||
         intersect(s, {c3, c0});
}

std::optional<std::array<Vec2, 2>> tangent_points(const Vec2& p, const Circle& c) {
  const Vec2 d = c.center - p;
  const double dist = d.norm();
  if (dist <= c.radius_m) return std::nullopt;
  const double half_angle = std::asin(c.radius_m / dist);
  const double base = angle_of(d);
  const double tangent_len = std::sqrt(dist * dist - c.radius_m * c.radius_m);
  return std::array<Vec2, 2>{p + tangent_len * unit_vector(base + half_angle),
                             p + tangent_len * unit_vector(base - half_angle)};
}

}  // namespace playmaker
