#include "param_values.h"

#include <algorithm>
#include <cmath>

namespace playmaker::tactics {
namespace {

// PROVISIONAL: the play language's play/coordinates.h evaluates coordinates; until it lands this
// is the minimal §1.3 rule (side letter, origin letter) so the tactics can run. Replace the two
// functions below by calls into it.
double side_sign(play::SideRef side, const world::World& w) {
  auto sgn = [](double v) { return v < 0.0 ? -1.0 : 1.0; };
  double strong = 0.0;
  for (const auto& r : w.them) strong += r.pose.pos_m.y();
  switch (side) {
    case play::SideRef::kAbsolute:
    case play::SideRef::kField:
      return 1.0;
    case play::SideRef::kBall:
      return sgn(w.high_level.ball_threshold_m.y());
    case play::SideRef::kStrong:
      return sgn(strong);
    case play::SideRef::kBallOrStrong:
      return std::abs(w.ball.pos_m.y()) > 0.5 * w.field.goal_width_m
                 ? sgn(w.high_level.ball_threshold_m.y())
                 : sgn(strong);
  }
  return 1.0;
}

Vec2 evaluate(const play::Coordinate& c, const world::World& w) {
  Vec2 v = c.vec_m;
  v.y() *= side_sign(c.side, w);
  if (c.origin == play::OriginRef::kBall) v += w.ball.pos_m;
  return v;
}

double evaluate(const play::Direction& d, const world::World& w) {
  // Reflecting y mirrors an angle.
  return side_sign(d.side, w) < 0.0 ? -d.angle_rad : d.angle_rad;
}

}  // namespace

Vec2 PointValue::get(const world::World& w) {
  if (frozen_) return *frozen_;
  const Vec2 v = evaluate(c_, w);
  if (!c_.dynamic) frozen_ = v;
  return v;
}

Vec2 PointValue::peek(const world::World& w) const {
  return frozen_ ? *frozen_ : evaluate(c_, w);
}

double DirectionValue::get(const world::World& w) {
  if (frozen_) return *frozen_;
  const double v = evaluate(d_, w);
  if (!d_.dynamic) frozen_ = v;
  return v;
}

double DirectionValue::peek(const world::World& w) const {
  return frozen_ ? *frozen_ : evaluate(d_, w);
}

void RegionValue::update(const world::World& w) {
  a_ = p1_.get(w);
  if (r_.kind == play::Region::Kind::kRectangle) b_ = p2_.get(w);
  evaluated_ = true;
}

RegionValue RegionValue::peeked(const world::World& w) const {
  RegionValue copy = *this;
  copy.a_ = p1_.peek(w);
  if (r_.kind == play::Region::Kind::kRectangle) copy.b_ = p2_.peek(w);
  copy.evaluated_ = true;
  return copy;
}

Vec2 RegionValue::center() const {
  return r_.kind == play::Region::Kind::kCircle ? a_ : Vec2(0.5 * (a_ + b_));
}

Vec2 RegionValue::sample(int i, int n) const {
  n = std::max(1, n);
  i = std::clamp(i, 0, n - 1);
  if (r_.kind == play::Region::Kind::kCircle) {
    // The centre, then rings: a sunflower spread covers the disc evenly.
    if (i == 0) return a_;
    constexpr double kGolden = 2.399963229728653;  // pi * (3 - sqrt(5))
    const double rho = r_.radius_m * std::sqrt(static_cast<double>(i) / (n - 1 + 1e-9));
    return a_ + unit_vector(i * kGolden) * std::min(rho, r_.radius_m);
  }
  // A grid of 3 across the width and n/3 (at least 1) along the length.
  const int across = n >= 3 ? 3 : 1;
  const int along = std::max(1, n / across);
  const int ia = i % along, ic = std::min(across - 1, i / along);
  const double t = along == 1 ? 0.5 : static_cast<double>(ia) / (along - 1);
  const double s = across == 1 ? 0.0 : -1.0 + 2.0 * ic / (across - 1);
  const Vec2 d = b_ - a_;
  const Vec2 side = d.norm() > 1e-9 ? Vec2(perp(d).normalized()) : Vec2(0.0, 1.0);
  return a_ + d * t + side * (s * r_.half_width_m);
}

bool RegionValue::contains(const Vec2& p) const {
  if (r_.kind == play::Region::Kind::kCircle) return (p - a_).norm() <= r_.radius_m;
  const Segment s{a_, b_};
  const double t = closest_param(s, p);
  if ((b_ - a_).norm() > 1e-9 && (t <= 0.0 || t >= 1.0)) {
    // Beyond an end: outside unless exactly on the end's cross-line.
    const Vec2 d = (b_ - a_).normalized();
    const double along = (p - a_).dot(d);
    if (along < -1e-9 || along > (b_ - a_).norm() + 1e-9) return false;
  }
  return distance(s, p) < r_.half_width_m;
}

Vec2 RegionValue::closest(const Vec2& p) const {
  if (contains(p)) return p;
  if (r_.kind == play::Region::Kind::kCircle) {
    const Vec2 d = p - a_;
    return d.norm() > 1e-9 ? Vec2(a_ + d.normalized() * r_.radius_m) : a_;
  }
  const Segment s{a_, b_};
  const Vec2 on = closest_point(s, p);
  const Vec2 off = p - on;
  const double w = r_.half_width_m * 0.999;
  // Beyond an end the region is taken as rounded there (a small approximation).
  return off.norm() > 1e-9 ? Vec2(on + off.normalized() * std::min(off.norm(), w)) : on;
}

}  // namespace playmaker::tactics
