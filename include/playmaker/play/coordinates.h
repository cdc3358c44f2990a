#pragma once
// What the coordinates, directions and regions of a play mean on a World (play-language-facts.md
// §1.3–§1.4, plays/README.md). Everything is in our attack frame (+x toward their goal), metres.
//
// - Side letter (reflects y): A absolute; B the ball's side, sign of the dead-banded ball y
//   (world.high_level.ball_threshold_m: the hysteresis lives there, so a ball rolling along y = 0
//   does not flip every B coordinate each frame); S the opponents' strong side, sign of the sum of
//   their y; O ball side when |ball y| > goal half-width, else strong side; G the field side, the
//   identity in our attack frame (the world model already flipped the view). A sign of 0 is +1.
// - Origin letter: A absolute; B the vector (after reflection) is added to the ball position.
// - Field lengths (`{(their_defense - 300) (0.5 hw)}`, play/field_length.h) are evaluated on
//   world.field into the vector before the side letter and the origin apply.
// - `d`: dynamic, recomputed every frame; with the ball origin it moves with the ball and reports
//   the ball's velocity. Without `d` a coordinate is resolved once, at first use, and then frozen
//   (CoordinateValue); the free functions below never freeze.

#include <array>
#include <optional>

#include "playmaker/core/geometry.h"
#include "playmaker/core/random.h"
#include "playmaker/play/ast.h"
#include "playmaker/world/world.h"

namespace playmaker::play {

// The factor a side letter applies to y: +1 or -1.
[[nodiscard]] double side_sign(SideRef side, const world::World& world);

// A region's half-width or radius on the world's field, metres (a field-relative one that comes
// out negative on a small field is 0).
[[nodiscard]] double region_length_m(const FieldLength& l, const world::World& world);

// The coordinate's position now (no freezing). Its field-relative terms are evaluated on
// world.field first, then reflected and moved as the constant part is.
[[nodiscard]] Vec2 evaluate(const Coordinate& c, const world::World& world);
// The target velocity a coordinate reports: the ball's for a dynamic ball-relative coordinate,
// else zero.
[[nodiscard]] Vec2 velocity(const Coordinate& c, const world::World& world);
// A direction's angle now: the side letter reflects it (y -> -y is angle -> -angle); the ball
// origin measures it from the direction `from_m` -> ball (so `{AB 0}` faces the ball).
[[nodiscard]] double evaluate(const Direction& d, const world::World& world,
                              const Vec2& from_m = Vec2::Zero());

// A region with its coordinates resolved, in metres.
struct ResolvedRegion {
  Region::Kind kind = Region::Kind::kRectangle;
  Vec2 p1_m{0.0, 0.0};  // rectangle start, or the circle's centre
  Vec2 p2_m{0.0, 0.0};  // rectangle end
  double half_width_m = 0.0;
  double radius_m = 0.0;
  Vec2 center_vel_mps{0.0, 0.0};

  [[nodiscard]] Vec2 center() const;
  // Rectangle: within the segment's extent and less than half_width_m from its line (a zero-length
  // segment is a disc of radius half_width_m); circle: within radius_m.
  [[nodiscard]] bool contains(const Vec2& p_m) const;
  // Uniform over the region (CMDragons TRegion::sample).
  [[nodiscard]] Vec2 sample(Rng& rng) const;
  // The two edge points of the region as seen from `from_m`: clockwise-most first, then
  // counter-clockwise-most (corners of a rectangle, tangent points of a circle). From inside the
  // region: the ends of the rectangle's axis, or the circle's points across from_m's bearing.
  [[nodiscard]] std::array<Vec2, 2> diagonal(const Vec2& from_m) const;
  bool operator==(const ResolvedRegion&) const = default;
};

// The region now (no freezing).
[[nodiscard]] ResolvedRegion resolve(const Region& r, const world::World& world);

// A coordinate as a tactic holds it: frozen at its first evaluation unless dynamic (§1.10 #7).
// Copyable; a copy keeps the frozen value. reset() forgets it (a fresh run of the play).
class CoordinateValue {
 public:
  CoordinateValue() = default;
  explicit CoordinateValue(Coordinate c) : c_(std::move(c)) {}

  [[nodiscard]] Vec2 position(const world::World& world);
  [[nodiscard]] Vec2 velocity(const world::World& world);
  [[nodiscard]] bool frozen() const { return frozen_m_.has_value(); }
  [[nodiscard]] const Coordinate& source() const { return c_; }
  void reset() { frozen_m_.reset(); }

 private:
  Coordinate c_;
  std::optional<Vec2> frozen_m_;
};
using FrozenCoordinate = CoordinateValue;

// The same for a direction (frozen at first use unless dynamic).
class DirectionValue {
 public:
  DirectionValue() = default;
  explicit DirectionValue(Direction d) : d_(std::move(d)) {}

  [[nodiscard]] double angle(const world::World& world, const Vec2& from_m = Vec2::Zero());
  [[nodiscard]] bool frozen() const { return frozen_rad_.has_value(); }
  [[nodiscard]] const Direction& source() const { return d_; }
  void reset() { frozen_rad_.reset(); }

 private:
  Direction d_;
  std::optional<double> frozen_rad_;
};

// A region whose coordinates freeze as coordinates do (a region "follows the dynamics of its
// coordinates", §1.4).
class RegionValue {
 public:
  RegionValue() = default;
  explicit RegionValue(const Region& r) : r_(r), p1_(r.p1), p2_(r.p2) {}

  [[nodiscard]] ResolvedRegion resolve(const world::World& world);
  [[nodiscard]] Vec2 center(const world::World& world) { return resolve(world).center(); }
  [[nodiscard]] Vec2 center_velocity(const world::World& world) {
    return resolve(world).center_vel_mps;
  }
  [[nodiscard]] Vec2 sample(const world::World& world, Rng& rng) {
    return resolve(world).sample(rng);
  }
  [[nodiscard]] bool contains(const world::World& world, const Vec2& p_m) {
    return resolve(world).contains(p_m);
  }
  [[nodiscard]] std::array<Vec2, 2> diagonal(const world::World& world, const Vec2& from_m) {
    return resolve(world).diagonal(from_m);
  }
  [[nodiscard]] const Region& source() const { return r_; }
  void reset() {
    p1_.reset();
    p2_.reset();
  }

 private:
  Region r_;
  CoordinateValue p1_;
  CoordinateValue p2_;
};

}  // namespace playmaker::play
