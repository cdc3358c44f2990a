#include "playmaker/exec/shot_watch.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace playmaker::exec {
namespace {

using testing::robot;
using testing::running_world;

// The 2002 field (their goal line at x = 1.4 m, posts at y = +-0.3 m), their goalie (id 5) on
// the goal line, the ball at (0.6, 0) rolling at `vel` and nobody at it.
world::World rolling(Vec2 vel_mps, Vec2 pos_m = {0.6, 0.0}) {
  world::World w = running_world();
  w.ball.pos_m = pos_m;
  w.ball.vel_mps = vel_mps;
  w.game.their_goalie_id = 5;
  w.them.push_back(robot(5, 1.35, 0.0));
  return w;
}

const tactics::TacticsConfig kTactics;
constexpr double kMinSpeed = 1.0;

TEST(BallHeadingIntoTheirGoal, AFastBallBetweenThePostsPastTheGoalieIsOnTarget) {
  EXPECT_TRUE(ball_heading_into_their_goal(rolling({4.0, 0.0}), kTactics, kMinSpeed));
  EXPECT_TRUE(ball_heading_into_their_goal(rolling({4.0, 1.0}), kTactics, kMinSpeed));
}

TEST(BallHeadingIntoTheirGoal, WideSlowBackwardOrBlockedBallsAreNot) {
  // Crosses the goal line at y = 0.8 * 1.0 = 0.8 m: wide.
  EXPECT_FALSE(ball_heading_into_their_goal(rolling({4.0, 4.0}), kTactics, kMinSpeed));
  // 0.9 m/s is under the minimum; 1.2 m/s rolls 1.8 m at 0.4 m/s^2, but from 3 m out it stops.
  EXPECT_FALSE(ball_heading_into_their_goal(rolling({0.9, 0.0}), kTactics, kMinSpeed));
  EXPECT_FALSE(ball_heading_into_their_goal(rolling({1.2, 0.0}, {-1.6, 0.0}), kTactics, kMinSpeed));
  EXPECT_TRUE(ball_heading_into_their_goal(rolling({1.2, 0.0}), kTactics, kMinSpeed));
  EXPECT_FALSE(ball_heading_into_their_goal(rolling({-4.0, 0.0}), kTactics, kMinSpeed));
  // A field robot of theirs in the way blocks it; so does one of ours.
  world::World blocked = rolling({4.0, 0.0});
  blocked.them.push_back(robot(1, 1.0, 0.05));
  EXPECT_FALSE(ball_heading_into_their_goal(blocked, kTactics, kMinSpeed));
  world::World own = rolling({4.0, 0.0});
  own.us[0].pose.pos_m = {1.0, -0.05};
  EXPECT_FALSE(ball_heading_into_their_goal(own, kTactics, kMinSpeed));
  world::World gone = rolling({4.0, 0.0});
  gone.ball.valid = false;
  EXPECT_FALSE(ball_heading_into_their_goal(gone, kTactics, kMinSpeed));
}

// The ball at `pos` rolling at `vel`; robot 0 of ours at `ours`.
void place(world::World& w, Vec2 pos_m, Vec2 vel_mps, Vec2 ours_m = {-0.2, 0.5}) {
  w.ball.pos_m = pos_m;
  w.ball.vel_mps = vel_mps;
  w.us[0].pose.pos_m = ours_m;
}

TEST(ShotWatch, ReportsOurShotOnceAndNotTheirs) {
  ShotWatch watch;
  world::World w = rolling({0.0, 0.0});
  place(w, {0.6, 0.0}, {0.0, 0.0}, {0.5, 0.0});  // at our robot's front...
  EXPECT_FALSE(watch.update(w, kTactics, kMinSpeed));
  EXPECT_EQ(watch.last_touch(), world::Side::kUs);
  place(w, {0.75, 0.0}, {4.0, 0.0}, {0.5, 0.0});  // ... kicked at their goal
  EXPECT_TRUE(watch.update(w, kTactics, kMinSpeed));
  EXPECT_FALSE(watch.update(w, kTactics, kMinSpeed)) << "one shot, reported once";
  // It flies past their goalie 15 cm away: not a touch (the world model's 18 cm would be).
  place(w, {1.35, 0.15}, {4.0, 0.0}, {0.5, 0.0});
  EXPECT_FALSE(watch.update(w, kTactics, kMinSpeed));
  EXPECT_EQ(watch.last_touch(), world::Side::kUs);
  // The goalie saves; the ball rolls back toward the goal: their touch, no shot of ours.
  place(w, {1.25, 0.0}, {0.0, 0.0}, {0.5, 0.0});
  EXPECT_FALSE(watch.update(w, kTactics, kMinSpeed));
  EXPECT_EQ(watch.last_touch(), world::Side::kThem);
  place(w, {1.0, 0.0}, {4.0, 0.0}, {0.5, 0.0});
  EXPECT_FALSE(watch.update(w, kTactics, kMinSpeed)) << "they touched it last";
  // We shoot the rebound.
  place(w, {0.6, 0.0}, {0.0, 0.0}, {0.5, 0.0});
  EXPECT_FALSE(watch.update(w, kTactics, kMinSpeed));
  place(w, {0.75, 0.0}, {4.0, 0.0}, {0.5, 0.0});
  EXPECT_TRUE(watch.update(w, kTactics, kMinSpeed));
}

TEST(ShotWatch, AKickCountsOnItsFirstFrameADribbleNever) {
  ShotWatch watch;
  world::World w = rolling({0.0, 0.0});
  place(w, {0.6, 0.0}, {0.0, 0.0}, {0.5, 0.0});
  EXPECT_FALSE(watch.update(w, kTactics, kMinSpeed));
  // Still at the kicker's front, but leaving it at 4 m/s: a shot already.
  place(w, {0.62, 0.0}, {4.0, 0.0}, {0.5, 0.0});
  EXPECT_TRUE(watch.update(w, kTactics, kMinSpeed));
  // Dribbled at 1.5 m/s: the ball moves with the robot, no shot however it points.
  ShotWatch dribble;
  place(w, {0.6, 0.0}, {1.5, 0.0}, {0.5, 0.0});
  w.us[0].vel_mps = {1.5, 0.0};
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(dribble.update(w, kTactics, kMinSpeed));
}

TEST(ShotWatch, AContestedBallIsTheNearerRobotsAndAStoppedGameHasNoShots) {
  ShotWatch watch;
  world::World w = rolling({0.0, 0.0});
  w.them.push_back(robot(2, 0.6, 0.12));  // 12 cm from the ball, ours 10 cm
  place(w, {0.6, 0.0}, {0.0, 0.0}, {0.5, 0.0});
  EXPECT_FALSE(watch.update(w, kTactics, kMinSpeed));
  EXPECT_EQ(watch.last_touch(), world::Side::kUs);
  w.them.back().pose.pos_m = {0.6, 0.09};
  EXPECT_FALSE(watch.update(w, kTactics, kMinSpeed));
  EXPECT_EQ(watch.last_touch(), world::Side::kThem);

  ShotWatch stopped;
  world::World s = rolling({0.0, 0.0});
  place(s, {0.6, 0.0}, {0.0, 0.0}, {0.5, 0.0});
  (void)stopped.update(s, kTactics, kMinSpeed);
  place(s, {0.75, 0.0}, {4.0, 0.0}, {0.5, 0.0});
  s.game.phase = world::GamePhase::kStop;
  EXPECT_FALSE(stopped.update(s, kTactics, kMinSpeed));
}

}  // namespace
}  // namespace playmaker::exec
