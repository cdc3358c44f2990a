#include "playmaker/core/geometry.h"

#include <gtest/gtest.h>

namespace playmaker {
namespace {

TEST(Geometry, WrapAngleKeepsHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(2.0 * kPi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrap_angle(-2.0 * kPi - 0.5), -0.5, 1e-12);
  EXPECT_NEAR(angle_diff(-3.0, 3.0), 2.0 * kPi - 6.0, 1e-12);
}

TEST(Geometry, RobotFrameRoundTrip) {
  const Pose2 robot{{1.0, 2.0}, kPi / 2};
  const Vec2 p_field{1.0, 3.0};
  const Vec2 p_robot = field_to_robot_point(robot, p_field);
  EXPECT_NEAR(p_robot.x(), 1.0, 1e-12);  // straight ahead
  EXPECT_NEAR(p_robot.y(), 0.0, 1e-12);
  EXPECT_TRUE(robot_to_field_point(robot, p_robot).isApprox(p_field));
  const Vec2 v = field_to_robot_vector(robot, {0.0, -1.0});
  EXPECT_NEAR(v.x(), -1.0, 1e-12);
}

TEST(Geometry, ClosestPointClampsToSegmentEnds) {
  const Segment s{{0, 0}, {1, 0}};
  EXPECT_TRUE(closest_point(s, {0.5, 1.0}).isApprox(Vec2(0.5, 0.0)));
  EXPECT_TRUE(closest_point(s, {-1.0, 1.0}).isApprox(Vec2(0.0, 0.0)));
  EXPECT_TRUE(closest_point(s, {3.0, -1.0}).isApprox(Vec2(1.0, 0.0)));
  EXPECT_DOUBLE_EQ(distance(s, Vec2(0.5, -2.0)), 2.0);
  const Segment degenerate{{1, 1}, {1, 1}};
  EXPECT_DOUBLE_EQ(distance(degenerate, Vec2(1.0, 2.0)), 1.0);
}

TEST(Geometry, SegmentIntersection) {
  const auto hit = intersect(Segment{{0, 0}, {2, 2}}, Segment{{0, 2}, {2, 0}});
  ASSERT_TRUE(hit);
  EXPECT_TRUE(hit->isApprox(Vec2(1, 1)));
  EXPECT_FALSE(intersect(Segment{{0, 0}, {1, 0}}, Segment{{0, 1}, {1, 1}}));
  EXPECT_FALSE(intersect(Segment{{0, 0}, {1, 1}}, Segment{{2, 0}, {3, -5}}));
  // Collinear overlap.
  const auto overlap = intersect(Segment{{0, 0}, {2, 0}}, Segment{{1, 0}, {3, 0}});
  ASSERT_TRUE(overlap);
  EXPECT_TRUE(overlap->isApprox(Vec2(1, 0)));
  EXPECT_DOUBLE_EQ(distance(Segment{{0, 0}, {1, 0}}, Segment{{0, 1}, {1, 1}}), 1.0);
  EXPECT_TRUE(intersect_lines({0, 0}, {1, 0}, {5, -1}, {0, 1})->isApprox(Vec2(5, 0)));
  EXPECT_FALSE(intersect_lines({0, 0}, {1, 0}, {0, 1}, {2, 0}));
}

TEST(Geometry, SegmentCircle) {
  const Circle c{{0, 0}, 1.0};
  const auto hits = intersect(Segment{{-2, 0}, {2, 0}}, c);
  ASSERT_EQ(hits.count, 2);
  EXPECT_NEAR(hits.t[0], 0.25, 1e-12);
  EXPECT_NEAR(hits.t[1], 0.75, 1e-12);
  EXPECT_EQ(intersect(Segment{{-2, 2}, {2, 2}}, c).count, 0);
  EXPECT_TRUE(touches(Segment{{-0.1, 0}, {0.1, 0}}, c));  // wholly inside
  EXPECT_FALSE(touches(Segment{{-2, 1.01}, {2, 1.01}}, c));
}

TEST(Geometry, SegmentRect) {
  const Rect r{{0, 0}, {1, 1}};
  EXPECT_TRUE(touches(Segment{{-1, 0.5}, {2, 0.5}}, r));
  EXPECT_TRUE(touches(Segment{{0.2, 0.2}, {0.3, 0.3}}, r));
  EXPECT_FALSE(touches(Segment{{-1, 2}, {2, 2}}, r));
  EXPECT_DOUBLE_EQ(distance(r, Segment{{-1, 2}, {2, 2}}), 1.0);
  EXPECT_DOUBLE_EQ(distance(r, Vec2(2, 0.5)), 1.0);
  EXPECT_DOUBLE_EQ(distance(r, Vec2(0.5, 0.5)), 0.0);
}

TEST(Geometry, TangentPoints) {
  const auto t = tangent_points({2, 0}, Circle{{0, 0}, 1.0});
  ASSERT_TRUE(t);
  for (const Vec2& p : *t) {
    EXPECT_NEAR(p.norm(), 1.0, 1e-12);
    EXPECT_NEAR(p.dot(p - Vec2(2, 0)), 0.0, 1e-12);  // radius ⟂ tangent
  }
  EXPECT_LT((*t)[0].y(), 0.0);  // looking from p toward the centre (-x), left is -y
  EXPECT_FALSE(tangent_points({0.5, 0}, Circle{{0, 0}, 1.0}));
}

}  // namespace
}  // namespace playmaker
