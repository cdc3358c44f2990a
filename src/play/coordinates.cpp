#include "playmaker/play/coordinates.h"

#include <algorithm>
#include <cmath>

namespace playmaker::play {
namespace {

double sign_of(double v) {
  return v < 0.0 ? -1.0 : 1.0;
}

double strong_sign(const world::World& world) {
  double sum_y_m = 0.0;
  for (const auto& r : world.them) sum_y_m += r.pose.pos_m.y();
  return sign_of(sum_y_m);
}

}  // namespace

double region_length_m(const FieldLength& l, const world::World& world) {
  // A plain length was checked >= 0 by the parser; a field-relative one can only be checked here.
  return l.relative() ? std::max(0.0, l.on(world.field)) : l.m;
}

double side_sign(SideRef side, const world::World& world) {
  switch (side) {
    case SideRef::kAbsolute:
      return 1.0;
    case SideRef::kBall:
      return sign_of(world.high_level.ball_threshold_m.y());
    case SideRef::kStrong:
      return strong_sign(world);
    case SideRef::kBallOrStrong:
      return std::abs(world.high_level.ball_threshold_m.y()) > 0.5 * world.field.goal_width_m
                 ? sign_of(world.high_level.ball_threshold_m.y())
                 : strong_sign(world);
    // The attack frame already has our side flipped (world.h): CMDragons' world.side is +1 here.
    case SideRef::kField:
      return 1.0;
  }
  return 1.0;
}

Vec2 evaluate(const Coordinate& c, const world::World& world) {
  // The field terms are part of the vector: reflected and moved to the ball with it.
  Vec2 v = c.vec_m;
  if (c.relative()) v += Vec2(on(c.x_per_size, world.field), on(c.y_per_size, world.field));
  v.y() *= side_sign(c.side, world);
  if (c.origin == OriginRef::kBall) v += world.ball.pos_m;
  return v;
}

Vec2 velocity(const Coordinate& c, const world::World& world) {
  if (c.dynamic && c.origin == OriginRef::kBall) return world.ball.vel_mps;
  return Vec2::Zero();
}

double evaluate(const Direction& d, const world::World& world, const Vec2& from_m) {
  double a = d.angle_rad * side_sign(d.side, world);
  if (d.origin == OriginRef::kBall) a += angle_of(world.ball.pos_m - from_m);
  return wrap_angle(a);
}

Vec2 ResolvedRegion::center() const {
  return kind == Region::Kind::kCircle ? p1_m : Vec2(0.5 * (p1_m + p2_m));
}

bool ResolvedRegion::contains(const Vec2& p_m) const {
  if (kind == Region::Kind::kCircle) return (p_m - p1_m).norm() <= radius_m;
  const Vec2 axis = p2_m - p1_m;
  const double length_m = axis.norm();
  if (length_m < 1e-9) return (p_m - p1_m).norm() < half_width_m;
  const Vec2 u = axis / length_m;
  const Vec2 rel = p_m - p1_m;
  const double along_m = rel.dot(u);
  return along_m >= 0.0 && along_m <= length_m && std::abs(cross(u, rel)) < half_width_m;
}

Vec2 ResolvedRegion::sample(Rng& rng) const {
  if (kind == Region::Kind::kCircle) {
    // Uniform over the disc: the radius goes as the square root of a uniform.
    const double r_m = radius_m * std::sqrt(rng.uniform());
    const double a_rad = rng.uniform(-kPi, kPi);
    return p1_m + r_m * unit_vector(a_rad);
  }
  const Vec2 axis = p2_m - p1_m;
  const double length_m = axis.norm();
  const Vec2 n = length_m < 1e-9 ? Vec2(0.0, 1.0) : Vec2(perp(axis) / length_m);
  const double t = rng.uniform();
  const double off_m = rng.uniform(-half_width_m, half_width_m);
  return p1_m + t * axis + off_m * n;
}

std::array<Vec2, 2> ResolvedRegion::diagonal(const Vec2& from_m) const {
  const Vec2 c = center();
  if (kind == Region::Kind::kCircle) {
    if (auto t = tangent_points(from_m, Circle{p1_m, radius_m})) {
      // tangent_points gives the left one (counter-clockwise) first as seen from from_m.
      return {(*t)[1], (*t)[0]};
    }
    const Vec2 bearing =
        (c - from_m).norm() < 1e-9 ? Vec2(1.0, 0.0) : Vec2((c - from_m).normalized());
    return {c - radius_m * perp(bearing), c + radius_m * perp(bearing)};
  }
  if (contains(from_m)) return {p1_m, p2_m};
  const Vec2 axis = p2_m - p1_m;
  const double length_m = axis.norm();
  const Vec2 n = length_m < 1e-9 ? Vec2(0.0, 1.0) : Vec2(perp(axis) / length_m);
  const std::array<Vec2, 4> corners{p1_m + half_width_m * n, p1_m - half_width_m * n,
                                    p2_m + half_width_m * n, p2_m - half_width_m * n};
  // Angles relative to the bearing of the centre: the extremes are the silhouette's edges.
  const double ref_rad = angle_of(c - from_m);
  std::array<Vec2, 2> out{corners[0], corners[0]};
  double lo = 0.0, hi = 0.0;
  bool first = true;
  for (const Vec2& k : corners) {
    const double a = angle_diff(angle_of(k - from_m), ref_rad);
    if (first || a < lo) lo = a, out[0] = k;
    if (first || a > hi) hi = a, out[1] = k;
    first = false;
  }
  return out;
}

ResolvedRegion resolve(const Region& r, const world::World& world) {
  ResolvedRegion out;
  out.kind = r.kind;
  out.p1_m = evaluate(r.p1, world);
  out.half_width_m = region_length_m(r.half_width(), world);
  out.radius_m = region_length_m(r.radius(), world);
  if (r.kind == Region::Kind::kCircle) {
    out.p2_m = out.p1_m;
    out.center_vel_mps = velocity(r.p1, world);
  } else {
    out.p2_m = evaluate(r.p2, world);
    out.center_vel_mps = 0.5 * (velocity(r.p1, world) + velocity(r.p2, world));
  }
  return out;
}

Vec2 CoordinateValue::position(const world::World& world) {
  if (c_.dynamic) return evaluate(c_, world);
  if (!frozen_m_) frozen_m_ = evaluate(c_, world);
  return *frozen_m_;
}

Vec2 CoordinateValue::velocity(const world::World& world) {
  // A frozen coordinate stands still.
  return c_.dynamic ? play::velocity(c_, world) : Vec2::Zero();
}

double DirectionValue::angle(const world::World& world, const Vec2& from_m) {
  if (d_.dynamic) return evaluate(d_, world, from_m);
  if (!frozen_rad_) frozen_rad_ = evaluate(d_, world, from_m);
  return *frozen_rad_;
}

ResolvedRegion RegionValue::resolve(const world::World& world) {
  ResolvedRegion out;
  out.kind = r_.kind;
  out.p1_m = p1_.position(world);
  out.half_width_m = region_length_m(r_.half_width(), world);
  out.radius_m = region_length_m(r_.radius(), world);
  if (r_.kind == Region::Kind::kCircle) {
    out.p2_m = out.p1_m;
    out.center_vel_mps = p1_.velocity(world);
  } else {
    out.p2_m = p2_.position(world);
    out.center_vel_mps = 0.5 * (p1_.velocity(world) + p2_.velocity(world));
  }
  return out;
}

}  // namespace playmaker::play
