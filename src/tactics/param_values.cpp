#include "param_values.h"

#include "playmaker/play/coordinates.h"

#include <algorithm>
#include <cmath>

namespace playmaker::tactics {
namespace {

// The evaluation itself is the play language's (play/coordinates.h); these classes only add the
// freezing with a const peek for estimates.
Vec2 eval_coord(const play::Coordinate& c, const world::World& w) {
  return play::evaluate(c, w);
}

double eval_dir(const play::Direction& d, const world::World& w, const Vec2& from_m) {
  return play::evaluate(d, w, from_m);
}

play::ResolvedRegion resolved(const play::Region& r, const Vec2& a, const Vec2& b,
                              double half_width_m, double radius_m) {
  play::ResolvedRegion out;
  out.kind = r.kind;
  out.p1_m = a;
  out.p2_m = b;
  out.half_width_m = half_width_m;
  out.radius_m = radius_m;
  return out;
}

}  // namespace

Vec2 PointValue::get(const world::World& w) {
  if (frozen_) return *frozen_;
  const Vec2 v = eval_coord(c_, w);
  if (!c_.dynamic) frozen_ = v;
  return v;
}

Vec2 PointValue::peek(const world::World& w) const {
  return frozen_ ? *frozen_ : eval_coord(c_, w);
}

double DirectionValue::get(const world::World& w, const Vec2& from_m) {
  if (frozen_) return *frozen_;
  const double v = eval_dir(d_, w, from_m);
  if (!d_.dynamic) frozen_ = v;
  return v;
}

double DirectionValue::peek(const world::World& w, const Vec2& from_m) const {
  return frozen_ ? *frozen_ : eval_dir(d_, w, from_m);
}

void RegionValue::update(const world::World& w) {
  a_ = p1_.get(w);
  if (r_.kind == play::Region::Kind::kRectangle) b_ = p2_.get(w);
  half_width_m_ = play::region_length_m(r_.half_width(), w);
  radius_m_ = play::region_length_m(r_.radius(), w);
  evaluated_ = true;
}

RegionValue RegionValue::peeked(const world::World& w) const {
  RegionValue copy = *this;
  copy.a_ = p1_.peek(w);
  if (r_.kind == play::Region::Kind::kRectangle) copy.b_ = p2_.peek(w);
  copy.half_width_m_ = play::region_length_m(r_.half_width(), w);
  copy.radius_m_ = play::region_length_m(r_.radius(), w);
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
    const double rho = radius_m_ * std::sqrt(static_cast<double>(i) / (n - 1 + 1e-9));
    return a_ + unit_vector(i * kGolden) * std::min(rho, radius_m_);
  }
  // A grid of 3 across the width and n/3 (at least 1) along the length.
  const int across = n >= 3 ? 3 : 1;
  const int along = std::max(1, n / across);
  const int ia = i % along, ic = std::min(across - 1, i / along);
  const double t = along == 1 ? 0.5 : static_cast<double>(ia) / (along - 1);
  const double s = across == 1 ? 0.0 : -1.0 + 2.0 * ic / (across - 1);
  const Vec2 d = b_ - a_;
  const Vec2 side = d.norm() > 1e-9 ? Vec2(perp(d).normalized()) : Vec2(0.0, 1.0);
  return a_ + d * t + side * (s * half_width_m_);
}

bool RegionValue::contains(const Vec2& p) const {
  return resolved(r_, a_, b_, half_width_m_, radius_m_).contains(p);
}

Vec2 RegionValue::closest(const Vec2& p) const {
  if (contains(p)) return p;
  if (r_.kind == play::Region::Kind::kCircle) {
    const Vec2 d = p - a_;
    return d.norm() > 1e-9 ? Vec2(a_ + d.normalized() * radius_m_) : a_;
  }
  const Segment s{a_, b_};
  const Vec2 on = closest_point(s, p);
  const Vec2 off = p - on;
  const double w = half_width_m_ * 0.999;
  // Beyond an end the region is taken as rounded there (a small approximation).
  return off.norm() > 1e-9 ? Vec2(on + off.normalized() * std::min(off.norm(), w)) : on;
}

}  // namespace playmaker::tactics
