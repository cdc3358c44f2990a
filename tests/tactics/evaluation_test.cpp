#include "playmaker/tactics/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "playmaker/core/motion_profile.h"
#include "test_world.h"

namespace playmaker::tactics {
namespace {

using testing::robot_at;

const Segment kTheirGoal{{1.4, -0.3}, {1.4, 0.3}};

TEST(BestAim, OpenGoalAimsAtItsMiddleWithTheWholeAngle) {
  const Aim a = best_aim({0.4, 0.0}, kTheirGoal, {});
  EXPECT_NEAR(a.point_m.y(), 0.0, 1e-9);
  EXPECT_NEAR(a.point_m.x(), 1.4, 1e-9);
  EXPECT_NEAR(a.open_angle_rad, 2.0 * std::atan(0.3 / 1.0), 1e-9);
  EXPECT_NEAR(a.open_angle_rad, a.total_angle_rad, 1e-12);
}

TEST(BestAim, PicksTheOpenSidePastAGoalie) {
  // A goalie a little to the +y side of the centre: the open side is -y.
  const std::array<Circle, 1> goalie{{{{1.3, 0.08}, 0.12}}};
  const Aim a = best_aim({0.4, 0.0}, kTheirGoal, goalie);
  EXPECT_LT(a.point_m.y(), -0.1);
  EXPECT_GT(a.point_m.y(), -0.3);
  EXPECT_GT(a.open_angle_rad, 0.05);
  EXPECT_LT(a.open_angle_rad, a.total_angle_rad);
  // The ray to the aim point misses the goalie.
  EXPECT_GT(pass_lane_clearance_m({0.4, 0.0}, a.point_m, goalie), 0.0);
}

TEST(BestAim, OpenAngleIsZeroWhenBlocked) {
  // A robot right in front of the ball covers the whole goal.
  const std::array<Circle, 1> wall{{{{0.6, 0.0}, 0.12}}};
  const Aim a = best_aim({0.4, 0.0}, kTheirGoal, wall);
  EXPECT_EQ(a.open_angle_rad, 0.0);
  EXPECT_NEAR(a.point_m.y(), 0.0, 1e-9);
}

TEST(BestAim, IgnoresRobotsBehindTheTarget) {
  const std::array<Circle, 1> behind{{{{1.6, 0.0}, 0.12}}};
  const Aim a = best_aim({0.4, 0.0}, kTheirGoal, behind);
  EXPECT_NEAR(a.open_angle_rad, a.total_angle_rad, 1e-12);
}

TEST(BestAim, TwoRobotsLeaveTheWidestGapBetweenOrBeside) {
  const std::array<Circle, 2> two{{{{1.2, 0.2}, 0.1}, {{1.2, -0.2}, 0.1}}};
  const Aim a = best_aim({0.0, 0.0}, kTheirGoal, two);
  EXPECT_GT(a.open_angle_rad, 0.0);
  EXPECT_NEAR(a.point_m.y(), 0.0, 0.05);  // the gap in the middle is the widest
}

// A Division A goal (1.8 m) and its keeper on the goal line, the shooter 4 m out.
const Segment kWideGoal{{6.0, -0.868}, {6.0, 0.868}};

std::array<Circle, 1> as_obstacle(const world::RobotState& r) {
  return {{{r.pose.pos_m, 0.12}}};
}

TEST(BestShot, AimsNearerThePostThanTheGapsCentrePastAKeeperOnItsLine) {
  RobotModel m;
  m.max_speed_mps = 3.5;
  m.max_accel_mps2 = 4.0;
  const std::array<world::RobotState, 1> keeper{robot_at(0, {5.89, 0.05})};
  const Vec2 from{2.0, 0.0};
  const ShotOptions opt{.speed_mps = 6.0, .touch_radius_m = 0.11};
  const ShotAim s = best_shot(from, kWideGoal, as_obstacle(keeper[0]), opt, keeper, m);
  const Aim widest = best_aim(from, kWideGoal, as_obstacle(keeper[0]));
  ASSERT_TRUE(s.led);
  // The keeper stands a little to +y: the far side, nearer its post than the gap's centre, yet
  // the margin's angle inside it.
  EXPECT_LT(widest.point_m.y(), 0.0);
  EXPECT_LT(s.aim.point_m.y(), widest.point_m.y() - 0.1);
  EXPECT_GT(s.aim.point_m.y(), kWideGoal.a.y() + 4.0 * opt.edge_margin_rad * 0.9);
  // ... and the keeper is slower there than at the centre of the gap.
  EXPECT_GT(s.lead_s, pass_lead_s(from, widest.point_m, 6.0, 0.4, keeper, m, 0.11));
}

TEST(BestShot, AKeeperRunningOneWayIsBeatenTheOther) {
  RobotModel m;
  m.max_speed_mps = 3.5;
  m.max_accel_mps2 = 4.0;
  std::array<world::RobotState, 1> keeper{robot_at(0, {5.89, -0.1})};
  keeper[0].vel_mps = {0.0, 1.2};  // running to +y, though it stands on the -y side
  const ShotOptions opt{.speed_mps = 6.0, .touch_radius_m = 0.11};
  const ShotAim s = best_shot({2.0, 0.0}, kWideGoal, as_obstacle(keeper[0]), opt, keeper, m);
  ASSERT_TRUE(s.led);
  EXPECT_LT(s.aim.point_m.y(), -0.3);
}

TEST(BestShot, AnOpenGoalIsShotAtItsMiddle) {
  const ShotAim s = best_shot({2.0, 0.3}, kWideGoal, {}, ShotOptions{}, {}, RobotModel{});
  ASSERT_TRUE(s.led);
  EXPECT_NEAR(s.aim.point_m.y(), 0.0, 0.12);  // the sample nearest it
  EXPECT_DOUBLE_EQ(s.lead_s, ShotOptions{}.lead_cap_s);
}

TEST(BestShot, NoGapWiderThanTheMarginsFallsBackToTheWidestGap) {
  // Two robots leave only slits.
  const std::array<Circle, 3> wall{{{{5.5, -0.5}, 0.3}, {{5.5, 0.25}, 0.35}, {{5.5, 0.8}, 0.1}}};
  const ShotOptions opt{.edge_margin_rad = 0.3};
  const ShotAim s = best_shot({2.0, 0.0}, kWideGoal, wall, opt, {}, RobotModel{});
  EXPECT_FALSE(s.led);
  const Aim widest = best_aim({2.0, 0.0}, kWideGoal, wall);
  EXPECT_EQ(s.aim.point_m, widest.point_m);
}

TEST(PassLane, BlockedByARobotOnTheLine) {
  const std::array<Circle, 1> r{{{{0.75, 0.02}, 0.11}}};
  EXPECT_FALSE(pass_lane_clear({0.0, 0.0}, {1.5, 0.0}, r));
  EXPECT_LT(pass_lane_clearance_m({0.0, 0.0}, {1.5, 0.0}, r), 0.0);
}

TEST(PassLane, ClearWhenRobotsAreAside) {
  const std::array<Circle, 2> r{{{{0.75, 0.4}, 0.11}, {{0.3, -0.3}, 0.11}}};
  EXPECT_TRUE(pass_lane_clear({0.0, 0.0}, {1.5, 0.0}, r));
  EXPECT_NEAR(pass_lane_clearance_m({0.0, 0.0}, {1.5, 0.0}, r), 0.3 - 0.11, 1e-9);
  EXPECT_FALSE(pass_lane_clear({0.0, 0.0}, {1.5, 0.0}, r, 0.25));
}

TEST(BallTravel, TimeToRollADistanceOrInfinityShortOfIt) {
  // 2 m/s slowing at 0.4 m/s^2: 1.8 m after 1 s, stops after 5 m.
  EXPECT_NEAR(ball_travel_time_s(1.8, 2.0, 0.4), 1.0, 1e-9);
  EXPECT_EQ(ball_travel_time_s(0.0, 2.0, 0.4), 0.0);
  EXPECT_TRUE(std::isinf(ball_travel_time_s(5.1, 2.0, 0.4)));
}

RobotModel chipper() {
  RobotModel m;
  m.max_chip_speed_mps = 5.0;
  m.chip_angle_deg = 45.0;
  return m;
}

TEST(ChipOver, ClearsAnOpponentOnTheWayWithTheShortestLanding) {
  const RobotModel m = chipper();
  const double touch = m.radius_m + 0.0215, clearance = 0.03;
  const std::array<world::RobotState, 1> on_lane{robot_at(0, {1.0, 0.03})};
  const auto plan = chip_over({0.0, 0.0}, {1.5, 0.0}, on_lane, m, touch, clearance, 2.0);
  ASSERT_TRUE(plan.has_value());
  // Over the opponent's touch circle from end to end, just: at its far end the ball is exactly
  // the clearance above its top.
  const double w = std::sqrt(touch * touch - 0.03 * 0.03);
  EXPECT_GE(chip_height_m(m, plan->landing_m, 1.0 - w), m.height_m + clearance - 1e-9);
  EXPECT_NEAR(chip_height_m(m, plan->landing_m, 1.0 + w), m.height_m + clearance, 1e-9);
  EXPECT_NEAR(chip_distance_m(m, plan->speed_mps), plan->landing_m, 1e-9);
  EXPECT_GT(plan->landing_m, 1.0 + w);
}

TEST(ChipOver, NoChipWhereNoneIsNeededOrNoneCanClear) {
  const RobotModel m = chipper();
  const double touch = m.radius_m + 0.0215;
  // Nobody on the way (one beside it, one behind the kicker, one past the target).
  const std::array<world::RobotState, 3> clear{robot_at(0, {0.7, 0.5}), robot_at(1, {-0.4, 0.0}),
                                               robot_at(2, {2.0, 0.0})};
  EXPECT_FALSE(chip_over({0.0, 0.0}, {1.5, 0.0}, clear, m, touch, 0.03, 2.0).has_value());
  // One right at the kick: the ball cannot rise over it.
  const std::array<world::RobotState, 1> at_kick{robot_at(0, {0.15, 0.0})};
  EXPECT_FALSE(chip_over({0.0, 0.0}, {1.5, 0.0}, at_kick, m, touch, 0.03, 2.0).has_value());
  // One on the way that only a landing beyond the limit clears.
  const std::array<world::RobotState, 1> far{robot_at(0, {1.4, 0.0})};
  EXPECT_FALSE(chip_over({0.0, 0.0}, {1.5, 0.0}, far, m, touch, 0.03, 1.6).has_value());
  EXPECT_TRUE(chip_over({0.0, 0.0}, {1.5, 0.0}, far, m, touch, 0.03, 2.5).has_value());
  // The 2002 robot has no chipper.
  const std::array<world::RobotState, 1> on_lane{robot_at(0, {1.0, 0.0})};
  EXPECT_FALSE(chip_over({0.0, 0.0}, {1.5, 0.0}, on_lane, RobotModel{}, touch, 0.03, 2.0));
}

TEST(PassLead, AnOpponentOnTheLaneGetsThereFirst) {
  const RobotModel m;
  const double touch = m.radius_m + 0.0215;
  const std::array<world::RobotState, 1> on_lane{robot_at(0, {0.75, 0.02})};
  EXPECT_LT(pass_lead_s({0.0, 0.0}, {1.5, 0.0}, 2.0, 0.4, on_lane, m, touch), 0.0);
  EXPECT_TRUE(std::isinf(pass_lead_s({0.0, 0.0}, {1.5, 0.0}, 2.0, 0.4, {}, m, touch)));
  // A ball too slow to get there is no pass.
  EXPECT_EQ(pass_lead_s({0.0, 0.0}, {1.5, 0.0}, 1.0, 0.4, {}, m, touch),
            -std::numeric_limits<double>::infinity());
}

TEST(PassLead, EveryOpponentCountsHoweverManyAndAZeroLaneIsNoNaN) {
  const RobotModel m;
  const double touch = m.radius_m + 0.0215;
  // Forty opponents far off the lane and the last one on it: past the sorted ones it still counts.
  std::vector<world::RobotState> many;
  for (int i = 0; i < 39; ++i) many.push_back(robot_at(i, {0.1 * i, 3.0}));
  many.push_back(robot_at(39, {0.75, 0.02}));
  EXPECT_LT(pass_lead_s({0.0, 0.0}, {1.5, 0.0}, 2.0, 0.4, many, m, touch), 0.0);
  // A lane of no length: the ball is there at once, the opponent 1 m off is not.
  const std::array<world::RobotState, 1> off{robot_at(0, {1.0, 0.0})};
  const double zero = pass_lead_s({0.0, 0.0}, {0.0, 0.0}, 2.0, 0.4, off, m, touch);
  EXPECT_FALSE(std::isnan(zero));
  EXPECT_GT(zero, 0.0);
}

TEST(PassLead, AFasterBallLeavesAnOpponentBesideTheLaneLessTime) {
  const RobotModel m;
  const double touch = m.radius_m + 0.0215;
  // 0.4 m beside the lane's middle, standing.
  const std::array<world::RobotState, 1> beside{robot_at(0, {0.75, 0.4})};
  const double slow = pass_lead_s({0.0, 0.0}, {1.5, 0.0}, 1.6, 0.4, beside, m, touch);
  const double fast = pass_lead_s({0.0, 0.0}, {1.5, 0.0}, 4.0, 0.4, beside, m, touch);
  EXPECT_GT(fast, slow);
  EXPECT_GT(fast, 0.0);
  // Where it can touch first is where the lane passes nearest it: the lead there is its time to
  // cover the gap less the ball's time to get there.
  const double gap_s = time_to_reach_s(beside[0], Vec2{0.75, touch}, m);
  EXPECT_NEAR(fast, gap_s - ball_travel_time_s(0.75, 4.0, 0.4), 0.02);
  // Running toward the lane it gets there sooner.
  auto running = beside;
  running[0].vel_mps = {0.0, -1.5};
  EXPECT_LT(pass_lead_s({0.0, 0.0}, {1.5, 0.0}, 4.0, 0.4, running, m, touch), fast);
}

TEST(BallMotion, StopsAfterVSquaredOverTwoA) {
  const Vec2 end = ball_position_at({0.0, 0.0}, {2.0, 0.0}, 0.4, 100.0);
  EXPECT_NEAR(end.x(), 2.0 * 2.0 / (2.0 * 0.4), 1e-9);
  EXPECT_NEAR(ball_stop_time_s({2.0, 0.0}, 0.4), 5.0, 1e-9);
  EXPECT_NEAR(ball_position_at({0.0, 0.0}, {2.0, 0.0}, 0.4, 1.0).x(), 2.0 - 0.2, 1e-9);
}

TEST(TimeToReach, MatchesTheTrapezoidFromRest) {
  const RobotModel m;
  const auto r = robot_at(0, {0.0, 0.0});
  EXPECT_NEAR(time_to_reach_s(r, Vec2{1.0, 0.0}, m),
              time_to_stop_at(1.0, 0.0, m.max_speed_mps, m.max_accel_mps2), 1e-12);
  // Turning half a circle takes longer than driving 1 cm.
  EXPECT_GT(time_to_reach_s(r, Pose2{{0.01, 0.0}, kPi}, m), time_to_reach_s(r, Vec2{0.01, 0.0}, m));
}

TEST(TimeToReach, MovingTowardTheTargetIsFaster) {
  const RobotModel m;
  auto r = robot_at(0, {0.0, 0.0});
  const double rest = time_to_reach_s(r, Vec2{1.0, 0.0}, m);
  r.vel_mps = {1.0, 0.0};
  EXPECT_LT(time_to_reach_s(r, Vec2{1.0, 0.0}, m), rest);
  r.vel_mps = {-1.0, 0.0};
  EXPECT_GT(time_to_reach_s(r, Vec2{1.0, 0.0}, m), rest);
}

TEST(Intercept, MeetsARollingBallOnItsLine) {
  const RobotModel m;
  const FieldGeometry f;
  const auto r = robot_at(0, {0.8, 0.5});
  const Vec2 p0{-0.8, 0.0}, v0{2.0, 0.0};
  const double reach = m.front_distance_m + 0.0215;
  const Interception i = intercept_ball(r, p0, v0, 0.4, m, f.walled_area(), reach);
  ASSERT_TRUE(i.caught_moving);
  EXPECT_NEAR(i.ball_m.y(), 0.0, 1e-9);
  EXPECT_GT(i.ball_m.x(), p0.x());
  EXPECT_LT(i.ball_m.x(), 1.4);
  // The robot stands in front of the ball on its path, and gets there in time, but not much
  // earlier than needed (the earliest meeting).
  EXPECT_NEAR((i.robot_m - i.ball_m).norm(), reach, 1e-9);
  EXPECT_GT(i.robot_m.x(), i.ball_m.x());
  EXPECT_LE(time_to_reach_s(r, i.robot_m, m), i.t_s + 1e-3);
  EXPECT_NEAR((ball_position_at(p0, v0, 0.4, i.t_s) - i.ball_m).norm(), 0.0, 1e-9);
  const double earlier = i.t_s - 0.05;
  EXPECT_GT(time_to_reach_s(r, Vec2(ball_position_at(p0, v0, 0.4, earlier) + Vec2(reach, 0.0)), m),
            earlier);
}

TEST(Intercept, AStillBallIsMetWhereItLies) {
  const RobotModel m;
  const FieldGeometry f;
  const auto r = robot_at(0, {-0.5, 0.0});
  const Interception i = intercept_ball(r, {0.3, 0.2}, {0.0, 0.0}, 0.4, m, f.walled_area(), 0.09);
  EXPECT_FALSE(i.caught_moving);
  EXPECT_NEAR((i.ball_m - Vec2(0.3, 0.2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((i.robot_m - i.ball_m).norm(), 0.09, 1e-9);
}

TEST(Intercept, AnUncatchableBallIsMetWhereItStops) {
  const RobotModel m;
  const FieldGeometry f;
  const auto r = robot_at(0, {-1.2, 1.0});
  // Slow ball rolling away; it stops after 0.5^2 / 0.8 = 0.3125 m.
  const Interception i = intercept_ball(r, {1.0, -1.0}, {0.5, 0.0}, 0.4, m, f.walled_area(), 0.09);
  EXPECT_NEAR(i.ball_m.x(), 1.3125, 1e-6);
}

TEST(RobotObstacles, LeavesOutTheExcludedRobots) {
  world::World w = testing::running_world();
  w.us = {robot_at(0, {0.0, 0.0}), robot_at(1, {1.0, 0.0})};
  w.them = {robot_at(0, {0.5, 0.5})};
  EXPECT_EQ(robot_obstacles(w, 0.1).count, 3);
  EXPECT_EQ(robot_obstacles(w, 0.1, 0).count, 2);
  EXPECT_EQ(robot_obstacles(w, 0.1, 0, 0).count, 1);
}

}  // namespace
}  // namespace playmaker::tactics
