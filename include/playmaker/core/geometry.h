#pragma once
// 2-D geometry on Eigen for the field and robot frames (DESIGN.md §4): metres and radians,
// angles counter-clockwise from +x.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

namespace playmaker {

using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = std::numbers::pi;

// A position and heading in some frame (the name of the variable says which).
struct Pose2 {
  Vec2 pos_m{0.0, 0.0};
  double theta_rad = 0.0;

  bool operator==(const Pose2&) const = default;
};

// Wraps an angle into (-pi, pi].
[[nodiscard]] double wrap_angle(double angle_rad);
// The signed smallest rotation from `from_rad` to `to_rad`, in (-pi, pi].
[[nodiscard]] inline double angle_diff(double to_rad, double from_rad) {
  return wrap_angle(to_rad - from_rad);
}
[[nodiscard]] inline double angle_of(const Vec2& v) {
  return std::atan2(v.y(), v.x());
}
[[nodiscard]] inline Vec2 unit_vector(double angle_rad) {
  return {std::cos(angle_rad), std::sin(angle_rad)};
}
[[nodiscard]] inline Vec2 rotate(const Vec2& v, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}
[[nodiscard]] inline Vec2 perp(const Vec2& v) {
  return {-v.y(), v.x()};
}
[[nodiscard]] inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Frame changes between a robot's frame (+x forward, +y left) and the frame its pose is given in
// ("field" here is either the vision or the attack frame: the result is in the pose's frame).
[[nodiscard]] inline Vec2 field_to_robot_vector(const Pose2& robot_field, const Vec2& v_field) {
  return rotate(v_field, -robot_field.theta_rad);
}
[[nodiscard]] inline Vec2 robot_to_field_vector(const Pose2& robot_field, const Vec2& v_robot) {
  return rotate(v_robot, robot_field.theta_rad);
}
[[nodiscard]] inline Vec2 field_to_robot_point(const Pose2& robot_field, const Vec2& p_field) {
  return rotate(p_field - robot_field.pos_m, -robot_field.theta_rad);
}
[[nodiscard]] inline Vec2 robot_to_field_point(const Pose2& robot_field, const Vec2& p_robot) {
  return robot_field.pos_m + rotate(p_robot, robot_field.theta_rad);
}

struct Segment {
  Vec2 a{0.0, 0.0};
  Vec2 b{0.0, 0.0};

  [[nodiscard]] double length() const { return (b - a).norm(); }
  bool operator==(const Segment&) const = default;
};

struct Circle {
  Vec2 center{0.0, 0.0};
  double radius_m = 0.0;

  [[nodiscard]] bool contains(const Vec2& p) const {
    return (p - center).squaredNorm() <= radius_m * radius_m;
  }
  bool operator==(const Circle&) const = default;
};

// Axis-aligned rectangle, min corner and max corner.
struct Rect {
  Vec2 min{0.0, 0.0};
  Vec2 max{0.0, 0.0};

  [[nodiscard]] bool contains(const Vec2& p, double margin_m = 0.0) const {
    return p.x() >= min.x() - margin_m && p.x() <= max.x() + margin_m &&
           p.y() >= min.y() - margin_m && p.y() <= max.y() + margin_m;
  }
  [[nodiscard]] Vec2 center() const { return 0.5 * (min + max); }
  [[nodiscard]] Vec2 clamp(const Vec2& p) const { return p.cwiseMax(min).cwiseMin(max); }
  [[nodiscard]] Rect grown(double margin_m) const {
    return {min - Vec2(margin_m, margin_m), max + Vec2(margin_m, margin_m)};
  }
  bool operator==(const Rect&) const = default;
};

// Parameter t in [0, 1] of the point of `s` closest to `p`.
[[nodiscard]] double closest_param(const Segment& s, const Vec2& p);
[[nodiscard]] Vec2 closest_point(const Segment& s, const Vec2& p);
[[nodiscard]] double distance(const Segment& s, const Vec2& p);
[[nodiscard]] double distance(const Segment& s1, const Segment& s2);
// Closest point of `r` to `p` (p itself when inside), and the distance (0 inside).
[[nodiscard]] Vec2 closest_point(const Rect& r, const Vec2& p);
[[nodiscard]] double distance(const Rect& r, const Vec2& p);
[[nodiscard]] double distance(const Rect& r, const Segment& s);

// Intersection point of two segments, if they cross or touch.
[[nodiscard]] std::optional<Vec2> intersect(const Segment& s1, const Segment& s2);
// Intersection of two infinite lines through (p1, d1) and (p2, d2); none when parallel.
[[nodiscard]] std::optional<Vec2> intersect_lines(const Vec2& p1, const Vec2& d1, const Vec2& p2,
                                                  const Vec2& d2);
// Parameters t (ascending) along s where it meets the circle's boundary, in [0, 1].
struct SegmentCircleHits {
  int count = 0;
  std::array<double, 2> t{0.0, 0.0};
};
[[nodiscard]] SegmentCircleHits intersect(const Segment& s, const Circle& c);
// True when any point of the segment is inside the (closed) circle.
[[nodiscard]] bool touches(const Segment& s, const Circle& c);
// True when the segment meets the rectangle (including when inside it).
[[nodiscard]] bool touches(const Segment& s, const Rect& r);

// Tangent points on circle `c` seen from `p` (outside the circle), left one first as seen from p.
[[nodiscard]] std::optional<std::array<Vec2, 2>> tangent_points(const Vec2& p, const Circle& c);

}  // namespace playmaker
