// Coordinate, direction and region semantics (play-language-facts.md §1.3–§1.4).

#include "playmaker/play/coordinates.h"

#include <gtest/gtest.h>

#include <cmath>

namespace playmaker::play {
namespace {

world::World world_with_ball(Vec2 ball_m, Vec2 threshold_m, Vec2 vel_mps = Vec2::Zero()) {
  world::World w;
  w.ball.pos_m = ball_m;
  w.ball.vel_mps = vel_mps;
  w.ball.valid = true;
  w.high_level.ball_threshold_m = threshold_m;
  return w;
}

void add_opponent(world::World& w, int id, Vec2 pos_m) {
  world::RobotState r;
  r.id = id;
  r.pose.pos_m = pos_m;
  w.them.push_back(r);
}

Coordinate coord(SideRef side, OriginRef origin, bool dynamic, Vec2 v_m) {
  Coordinate c;
  c.side = side;
  c.origin = origin;
  c.dynamic = dynamic;
  c.vec_m = v_m;
  return c;
}

TEST(Coordinates, BallSideReflectsYByTheDeadBandedBall) {
  const Coordinate c = coord(SideRef::kBall, OriginRef::kAbsolute, false, {1.1, 0.8});
  // The ball has crossed to y < 0 but the dead-banded position has not: no flip yet.
  const world::World hysteresis = world_with_ball({0.0, -0.05}, {0.0, 0.02});
  EXPECT_EQ(evaluate(c, hysteresis), Vec2(1.1, 0.8));
  const world::World crossed = world_with_ball({0.0, -0.3}, {0.0, -0.2});
  EXPECT_EQ(evaluate(c, crossed), Vec2(1.1, -0.8));
  // Zero counts as positive.
  EXPECT_EQ(evaluate(c, world_with_ball({0.0, 0.0}, {0.0, 0.0})), Vec2(1.1, 0.8));
}

TEST(Coordinates, AbsoluteAndFieldSidesNeverReflect) {
  const world::World w = world_with_ball({0.5, -0.9}, {0.5, -0.9});
  EXPECT_EQ(evaluate(coord(SideRef::kAbsolute, OriginRef::kAbsolute, false, {-1.4, 1.15}), w),
            Vec2(-1.4, 1.15));
  EXPECT_EQ(evaluate(coord(SideRef::kField, OriginRef::kAbsolute, false, {0.7, 0.2}), w),
            Vec2(0.7, 0.2));
}

TEST(Coordinates, StrongSideFollowsTheOpponentsSumOfY) {
  world::World w = world_with_ball({0.0, 0.5}, {0.0, 0.5});
  add_opponent(w, 0, {0.0, -0.6});
  add_opponent(w, 1, {0.3, 0.2});
  const Coordinate c = coord(SideRef::kStrong, OriginRef::kAbsolute, false, {0.5, 0.3});
  EXPECT_EQ(evaluate(c, w), Vec2(0.5, -0.3));
  EXPECT_EQ(side_sign(SideRef::kStrong, w), -1.0);
}

TEST(Coordinates, BallOrStrongUsesTheBallWhenWideElseTheStrongSide) {
  world::World w = world_with_ball({0.0, 0.5}, {0.0, 0.5});
  add_opponent(w, 0, {0.0, -0.6});
  // |ball y| = 0.5 > goal half-width 0.3: the ball's side.
  EXPECT_EQ(side_sign(SideRef::kBallOrStrong, w), 1.0);
  // Central ball: the strong side.
  w.high_level.ball_threshold_m = {0.0, 0.1};
  EXPECT_EQ(side_sign(SideRef::kBallOrStrong, w), -1.0);
}

TEST(Coordinates, BallOriginAddsTheReflectedOffsetToTheBall) {
  const world::World w = world_with_ball({0.4, -0.5}, {0.4, -0.5}, {1.0, 0.5});
  // {BB 0 -300}: 300 mm from the ball, away from the ball's side (toward the middle here).
  const Coordinate c = coord(SideRef::kBall, OriginRef::kBall, false, {0.0, -0.3});
  EXPECT_TRUE(evaluate(c, w).isApprox(Vec2(0.4, -0.2)));
  EXPECT_EQ(velocity(c, w), Vec2::Zero());  // not dynamic: no target velocity
  const Coordinate d = coord(SideRef::kBall, OriginRef::kBall, true, {0.0, -0.3});
  EXPECT_EQ(velocity(d, w), Vec2(1.0, 0.5));
  // Absolute origin: no velocity even when dynamic.
  EXPECT_EQ(velocity(coord(SideRef::kBall, OriginRef::kAbsolute, true, {0.0, 0.3}), w),
            Vec2::Zero());
}

TEST(Coordinates, NonDynamicCoordinatesFreezeAtFirstUse) {
  world::World w = world_with_ball({0.0, 0.0}, {0.0, 0.0});
  CoordinateValue frozen(coord(SideRef::kAbsolute, OriginRef::kBall, false, {0.2, 0.0}));
  CoordinateValue dynamic(coord(SideRef::kAbsolute, OriginRef::kBall, true, {0.2, 0.0}));
  EXPECT_FALSE(frozen.frozen());
  EXPECT_EQ(frozen.position(w), Vec2(0.2, 0.0));
  EXPECT_TRUE(frozen.frozen());
  EXPECT_EQ(dynamic.position(w), Vec2(0.2, 0.0));
  w.ball.pos_m = {1.0, 0.5};
  w.ball.vel_mps = {0.3, 0.0};
  EXPECT_EQ(frozen.position(w), Vec2(0.2, 0.0));
  EXPECT_EQ(frozen.velocity(w), Vec2::Zero());
  EXPECT_EQ(dynamic.position(w), Vec2(1.2, 0.5));
  EXPECT_EQ(dynamic.velocity(w), Vec2(0.3, 0.0));
  // A copy keeps the frozen value; reset forgets it.
  CoordinateValue copy = frozen;
  EXPECT_EQ(copy.position(w), Vec2(0.2, 0.0));
  frozen.reset();
  EXPECT_EQ(frozen.position(w), Vec2(1.2, 0.5));
}

TEST(Coordinates, DirectionsReflectAndMayFaceTheBall) {
  const world::World w = world_with_ball({1.0, 1.0}, {1.0, -1.0});
  Direction d;
  d.side = SideRef::kBall;
  d.angle_rad = 0.5;
  EXPECT_DOUBLE_EQ(evaluate(d, w), -0.5);
  Direction face;
  face.origin = OriginRef::kBall;
  face.angle_rad = 0.0;
  EXPECT_DOUBLE_EQ(evaluate(face, w, Vec2(0.0, 0.0)), kPi / 4);
  DirectionValue frozen(face);
  EXPECT_DOUBLE_EQ(frozen.angle(w, Vec2(0.0, 0.0)), kPi / 4);
  EXPECT_DOUBLE_EQ(frozen.angle(w, Vec2(2.0, 1.0)), kPi / 4);  // frozen
}

Region rect_region(Vec2 p1_m, Vec2 p2_m, double half_width_m, SideRef side = SideRef::kAbsolute) {
  Region r;
  r.kind = Region::Kind::kRectangle;
  r.p1 = coord(side, OriginRef::kAbsolute, false, p1_m);
  r.p2 = coord(side, OriginRef::kAbsolute, false, p2_m);
  r.half_width_m = half_width_m;
  return r;
}

TEST(Regions, RectangleCentreContainsAndSample) {
  const world::World w = world_with_ball({0.0, -0.5}, {0.0, -0.5});
  // {R {B 1100 800} {B 700 800} 300} with the ball at y < 0: reflected to y = -0.8.
  const ResolvedRegion r = resolve(rect_region({1.1, 0.8}, {0.7, 0.8}, 0.3, SideRef::kBall), w);
  EXPECT_TRUE(r.center().isApprox(Vec2(0.9, -0.8)));
  EXPECT_TRUE(r.contains({0.9, -0.8}));
  EXPECT_TRUE(r.contains({0.75, -0.55}));
  EXPECT_FALSE(r.contains({0.9, -0.45}));  // beyond the half-width
  EXPECT_FALSE(r.contains({1.2, -0.8}));   // beyond the segment's end
  EXPECT_FALSE(r.contains({0.9, 0.8}));    // the other side
  Rng rng(5);
  double min_x = 10, max_x = -10, min_y = 10, max_y = -10;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p = r.sample(rng);
    EXPECT_TRUE(r.contains(p) || std::abs(std::abs(p.y() + 0.8) - 0.3) < 1e-9) << p.transpose();
    min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
  }
  EXPECT_LT(min_x, 0.72);
  EXPECT_GT(max_x, 1.08);
  EXPECT_LT(min_y, -1.08);
  EXPECT_GT(max_y, -0.52);
  // Seeded: the same seed gives the same samples.
  Rng a(9), b(9);
  EXPECT_EQ(r.sample(a), r.sample(b));
}

TEST(Regions, CircleCentreContainsSampleAndVelocity) {
  const world::World w = world_with_ball({0.5, 0.2}, {0.5, 0.2}, {0.4, -0.2});
  Region c;
  c.kind = Region::Kind::kCircle;
  c.p1 = coord(SideRef::kAbsolute, OriginRef::kBall, true, {0.0, 0.0});
  c.radius_m = 0.25;
  const ResolvedRegion r = resolve(c, w);
  EXPECT_EQ(r.center(), Vec2(0.5, 0.2));
  EXPECT_EQ(r.center_vel_mps, Vec2(0.4, -0.2));
  EXPECT_TRUE(r.contains({0.7, 0.2}));
  EXPECT_FALSE(r.contains({0.8, 0.2}));
  Rng rng(3);
  for (int i = 0; i < 500; ++i) EXPECT_TRUE(r.contains(r.sample(rng)));
}

TEST(Regions, RegionValueFreezesItsCoordinates) {
  world::World w = world_with_ball({0.0, 0.3}, {0.0, 0.3});
  RegionValue v(rect_region({1.0, 0.5}, {0.6, 0.5}, 0.2, SideRef::kBall));
  EXPECT_TRUE(v.center(w).isApprox(Vec2(0.8, 0.5)));
  w.high_level.ball_threshold_m = {0.0, -0.3};
  EXPECT_TRUE(v.center(w).isApprox(Vec2(0.8, 0.5)));  // frozen at first use
  EXPECT_TRUE(resolve(v.source(), w).center().isApprox(Vec2(0.8, -0.5)));
  v.reset();
  EXPECT_TRUE(v.center(w).isApprox(Vec2(0.8, -0.5)));
}

TEST(Regions, DiagonalGivesTheEdgesAsSeenFromAPoint) {
  const world::World w = world_with_ball({0.0, 0.0}, {0.0, 0.0});
  // A region across the x axis, seen from the origin: its silhouette's edges are the corners
  // (1, -0.5) (clockwise-most) and (1, 0.5).
  const ResolvedRegion r = resolve(rect_region({1.0, 0.0}, {2.0, 0.0}, 0.5), w);
  const auto edges = r.diagonal({0.0, 0.0});
  EXPECT_TRUE(edges[0].isApprox(Vec2(1.0, -0.5)));
  EXPECT_TRUE(edges[1].isApprox(Vec2(1.0, 0.5)));
  Region c;
  c.kind = Region::Kind::kCircle;
  c.p1 = coord(SideRef::kAbsolute, OriginRef::kAbsolute, false, {2.0, 0.0});
  c.radius_m = 1.0;
  const auto t = resolve(c, w).diagonal({0.0, 0.0});
  EXPECT_LT(t[0].y(), 0.0);
  EXPECT_GT(t[1].y(), 0.0);
  EXPECT_NEAR((t[0] - Vec2(2.0, 0.0)).norm(), 1.0, 1e-9);
  EXPECT_NEAR(t[0].dot(t[0] - Vec2(2.0, 0.0)), 0.0, 1e-9);  // tangent
}

}  // namespace
}  // namespace playmaker::play
