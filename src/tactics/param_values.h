#pragma once
// A tactic's coordinate, direction and region parameters as values it evaluates against the World
// (play/coordinates.h evaluates them). A coordinate without `d` is resolved at its first use
// and then frozen (play-language-facts.md §1.3, §1.10 #7): get() freezes, peek() does not (for
// the const estimated_time_s, which the executor calls before the first run). A length parameter
// is a play::FieldLength that a tactic resolves with on(ctx.world.field) each time it runs.

#include <optional>

#include "playmaker/core/geometry.h"
#include "playmaker/play/ast.h"
#include "playmaker/world/world.h"

namespace playmaker::tactics {

class PointValue {
 public:
  PointValue() = default;
  explicit PointValue(const play::Coordinate& c) : c_(c) {}
  [[nodiscard]] Vec2 get(const world::World& w);
  [[nodiscard]] Vec2 peek(const world::World& w) const;

 private:
  play::Coordinate c_;
  std::optional<Vec2> frozen_;
};

class DirectionValue {
 public:
  DirectionValue() = default;
  explicit DirectionValue(const play::Direction& d) : d_(d) {}
  // `from_m`: where the direction is taken from (a ball-origin direction faces the ball from
  // there, play/coordinates.h).
  [[nodiscard]] double get(const world::World& w, const Vec2& from_m);
  [[nodiscard]] double peek(const world::World& w, const Vec2& from_m) const;

 private:
  play::Direction d_;
  std::optional<double> frozen_;
};

class RegionValue {
 public:
  RegionValue() = default;
  explicit RegionValue(const play::Region& r) : r_(r) {}
  // Freezes the region's non-`d` coordinates (its corners or centre) at first use, and resolves
  // its half-width or radius on w.field (a field length, `(0.3 dd)`, follows the field).
  void update(const world::World& w);
  [[nodiscard]] Vec2 center() const;
  // The `i`-th of `n` spread points covering the region (deterministic, i in [0, n)).
  [[nodiscard]] Vec2 sample(int i, int n) const;
  [[nodiscard]] bool contains(const Vec2& p) const;
  // The region's point nearest `p` (p itself when inside).
  [[nodiscard]] Vec2 closest(const Vec2& p) const;
  // A copy evaluated on `w` without freezing anything (for estimates).
  [[nodiscard]] RegionValue peeked(const world::World& w) const;

 private:
  play::Region r_;
  PointValue p1_{r_.p1}, p2_{r_.p2};
  Vec2 a_{0.0, 0.0}, b_{0.0, 0.0};         // evaluated: rectangle ends, or the centre in a_
  double half_width_m_ = r_.half_width_m;  // evaluated on the field
  double radius_m_ = r_.radius_m;
  bool evaluated_ = false;
};

}  // namespace playmaker::tactics
