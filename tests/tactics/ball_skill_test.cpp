// BallSkill's phase table and each phase's command on numbers alone (no world, no simulator):
// next_phase and command_for are pure functions of a Lineup and the run's Limits.

#include <gtest/gtest.h>

#include <cmath>

#include "playmaker/tactics/skills.h"
#include "playmaker/tactics/tactics_config.h"
#include "test_world.h"

namespace playmaker::tactics {
namespace {

using Phase = BallSkill::Phase;
using testing::robot_at;

// A shoot-like run: reach 0.1 m, approach 0.1 m, shoot.yaml's tolerances.
BallSkill::Limits shoot_limits() {
  return {.reach_m = 0.1,
          .approach_m = 0.1,
          .aim_tolerance_rad = 0.04,
          .lateral_tolerance_m = 0.015,
          .abort_heading_rad = 0.2,
          .abort_lateral_m = 0.05};
}

// The ball at the origin, to be kicked toward +x; the robot `along_m` along x from it (behind:
// negative), `lateral_m` beside the line and `heading_err_rad` off the kick direction.
BallSkill::Lineup lineup(double along_m, double lateral_m = 0.0, double heading_err_rad = 0.0) {
  BallSkill::Lineup l;
  l.ball_now_m = {0.0, 0.0};
  l.ball_m = {0.0, 0.0};
  l.dir = {1.0, 0.0};
  l.dir_rad = 0.0;
  l.contact_m = {-shoot_limits().reach_m, 0.0};
  l.along_m = along_m;
  l.lateral_m = lateral_m;
  l.heading_err_rad = heading_err_rad;
  return l;
}

Phase next(Phase now, const BallSkill::Lineup& l) {
  return BallSkill::next_phase(now, l, shoot_limits(), CaptureConfig{});
}

// The approach point: reach + approach behind the ball.
constexpr double kAtApproachPoint = -0.2;

TEST(BallSkillPhase, ApproachStartsTheFinalRunLinedUpAtTheApproachPoint) {
  EXPECT_EQ(next(Phase::kApproach, lineup(kAtApproachPoint)), Phase::kFinal);
  // Anywhere between the approach point and the contact point.
  EXPECT_EQ(next(Phase::kApproach, lineup(-0.12)), Phase::kFinal);
  // Within twice the kick tolerances (final_entry_tolerance_scale).
  EXPECT_EQ(next(Phase::kApproach, lineup(kAtApproachPoint, 0.029, 0.079)), Phase::kFinal);
}

TEST(BallSkillPhase, ApproachWaitsUntilLinedUp) {
  EXPECT_EQ(next(Phase::kApproach, lineup(kAtApproachPoint, 0.031)), Phase::kApproach);
  EXPECT_EQ(next(Phase::kApproach, lineup(kAtApproachPoint, 0.0, 0.081)), Phase::kApproach);
  // Too far back (approach point + final_entry_slack_m 0.05) ...
  EXPECT_EQ(next(Phase::kApproach, lineup(-0.26)), Phase::kApproach);
  // ... or already past the contact point (+ final_entry_past_contact_m 0.01), or in front.
  EXPECT_EQ(next(Phase::kApproach, lineup(-0.08)), Phase::kApproach);
  EXPECT_EQ(next(Phase::kApproach, lineup(0.2)), Phase::kApproach);
}

TEST(BallSkillPhase, FinalKeepsGoingBetweenTheEntryAndTheAbortLimits) {
  // Worse than the entry allows, better than the abort limits: the hysteresis keeps the run.
  const auto between = lineup(kAtApproachPoint, 0.04, 0.15);
  EXPECT_EQ(next(Phase::kApproach, between), Phase::kApproach);
  EXPECT_EQ(next(Phase::kFinal, between), Phase::kFinal);
  // Up to final_abort_slack_m (0.15) behind the approach point.
  EXPECT_EQ(next(Phase::kFinal, lineup(-0.34)), Phase::kFinal);
}

TEST(BallSkillPhase, FinalGivesUpPastTheAbortLimits) {
  EXPECT_EQ(next(Phase::kFinal, lineup(-0.15, 0.051)), Phase::kApproach);
  EXPECT_EQ(next(Phase::kFinal, lineup(-0.15, 0.0, 0.21)), Phase::kApproach);
  // Beside the ball: nearer than half the reach (final_abort_reach_fraction).
  EXPECT_EQ(next(Phase::kFinal, lineup(-0.04)), Phase::kApproach);
  // Pushed far back.
  EXPECT_EQ(next(Phase::kFinal, lineup(-0.36)), Phase::kApproach);
}

TEST(BallSkillPhase, TheBallOnTheFrontIsHoldingFromAnyPhase) {
  for (Phase now : {Phase::kApproach, Phase::kFinal, Phase::kHolding}) {
    auto l = lineup(0.5, 1.0, 3.0);  // however badly placed: the world says it has the ball
    l.holding = true;
    EXPECT_EQ(next(now, l), Phase::kHolding);
  }
}

TEST(BallSkillPhase, ALostBallIsTriedAgainWithTheFinalRunOrFromTheApproach) {
  EXPECT_EQ(next(Phase::kHolding, lineup(-0.1)), Phase::kFinal);
  // Lost and beside the ball: the final run's abort applies at once.
  EXPECT_EQ(next(Phase::kHolding, lineup(-0.1, 0.1)), Phase::kApproach);
}

TEST(BallSkillPhase, WaitsInTheApproachWhileTheRefereeForbidsTouchingTheBall) {
  for (Phase now : {Phase::kApproach, Phase::kFinal, Phase::kHolding}) {
    auto l = lineup(-0.1);
    l.holding = true;
    l.may_touch = false;
    EXPECT_EQ(next(now, l), Phase::kApproach);
  }
}

TEST(BallSkillPhase, TheNumbersComeFromCaptureConfig) {
  CaptureConfig loose;
  loose.final_entry_tolerance_scale = 4.0;
  const auto l = lineup(kAtApproachPoint, 0.05);
  EXPECT_EQ(BallSkill::next_phase(Phase::kApproach, l, shoot_limits(), CaptureConfig{}),
            Phase::kApproach);
  EXPECT_EQ(BallSkill::next_phase(Phase::kApproach, l, shoot_limits(), loose), Phase::kFinal);
}

TEST(BallSkillLimits, AKickOrdersOwnOrTheCapturesWithoutOne) {
  TacticsConfig cfg;
  const double reach = cfg.robot.front_distance_m + cfg.common.ball_radius_m;
  const auto capture = BallSkill::limits_for(cfg, std::nullopt);
  EXPECT_EQ(capture, (BallSkill::Limits{.reach_m = reach,
                                        .approach_m = cfg.capture.approach_distance_m,
                                        .aim_tolerance_rad = 2.0 * cfg.common.heading_tolerance_rad,
                                        .lateral_tolerance_m = cfg.capture.lateral_tolerance_m,
                                        .abort_heading_rad = cfg.capture.abort_heading_rad,
                                        .abort_lateral_m = cfg.capture.abort_lateral_m}));
  const KickOrder order{.speed_mps = 3.0,
                        .aim_tolerance_rad = 0.1,
                        .lateral_tolerance_m = 0.02,
                        .abort_heading_rad = 0.3,
                        .abort_lateral_m = 0.07,
                        .approach_distance_m = 0.2};
  EXPECT_EQ(BallSkill::limits_for(cfg, order), (BallSkill::Limits{.reach_m = reach,
                                                                  .approach_m = 0.2,
                                                                  .aim_tolerance_rad = 0.1,
                                                                  .lateral_tolerance_m = 0.02,
                                                                  .abort_heading_rad = 0.3,
                                                                  .abort_lateral_m = 0.07,
                                                                  .kick = true}));
}

const KickOrder kOrder{.speed_mps = 5.0, .run_speed_mps = 0.8};

BallSkill::Out command(Phase phase, const BallSkill::Lineup& l,
                       const std::optional<KickOrder>& kick, double robot_heading_rad = 0.0) {
  const auto robot = robot_at(0, {l.along_m, 0.0}, robot_heading_rad);
  return BallSkill::command_for(phase, l, shoot_limits(), robot, TacticsConfig{}, kick);
}

TEST(BallSkillCommand, ApproachGoesToTheApproachPointAroundTheBall) {
  const auto out = command(Phase::kApproach, lineup(0.5), kOrder);
  EXPECT_NEAR(out.intent.target.pos_m.x(), kAtApproachPoint, 1e-12);
  EXPECT_NEAR(out.intent.target.pos_m.y(), 0.0, 1e-12);
  EXPECT_TRUE(out.intent.avoid_ball);
  EXPECT_EQ(out.intent.kick_speed_mps, 0.0);
  EXPECT_FALSE(out.committed);
  EXPECT_FALSE(out.holding);
}

TEST(BallSkillCommand, FinalArmsTheKickerOnlyWithinTheTolerances) {
  const CaptureConfig cap;
  const auto armed = command(Phase::kFinal, lineup(-0.15, 0.01, 0.03), kOrder);
  EXPECT_TRUE(armed.committed);
  EXPECT_EQ(armed.intent.kick_speed_mps, 5.0);
  EXPECT_NEAR(armed.intent.target.pos_m.x(), cap.kick_through_m, 1e-12);  // through the ball
  EXPECT_EQ(armed.intent.max_speed_mps, 0.8);
  EXPECT_NEAR(armed.intent.target_vel_mps.x(), 0.8, 1e-12);
  EXPECT_FALSE(armed.intent.avoid_ball);
  EXPECT_EQ(armed.intent.dribbler, cap.dribbler);

  // Outside the lateral tolerance: onto the dribbler, gently, kicker off.
  const auto gentle = command(Phase::kFinal, lineup(-0.15, 0.02), kOrder);
  EXPECT_FALSE(gentle.committed);
  EXPECT_EQ(gentle.intent.kick_speed_mps, 0.0);
  EXPECT_NEAR(gentle.intent.target.pos_m.x(), -0.1 + cap.push_past_contact_m, 1e-12);
  EXPECT_EQ(gentle.intent.max_speed_mps, cap.final_approach_speed_mps);
  EXPECT_EQ(gentle.intent.dribbler, cap.dribbler);
}

TEST(BallSkillCommand, WithoutAKickOrderTheKickerIsNeverArmed) {
  for (Phase phase : {Phase::kApproach, Phase::kFinal, Phase::kHolding}) {
    const auto out = command(phase, lineup(-0.1), std::nullopt);
    EXPECT_FALSE(out.committed);
    EXPECT_EQ(out.intent.kick_speed_mps, 0.0);
  }
}

TEST(BallSkillCommand, HoldingTurnsAboutTheBallInSmallStepsAndKicksWhenAligned) {
  const double step = DribbleConfig{}.held_turn_step_rad;
  auto l = lineup(-0.1);
  l.dir = {0.0, 1.0};  // the target is a quarter turn away
  l.dir_rad = kPi / 2.0;
  const auto turning = command(Phase::kHolding, l, kOrder);
  EXPECT_TRUE(turning.holding);
  EXPECT_FALSE(turning.committed);
  EXPECT_NEAR(turning.intent.target.theta_rad, step, 1e-12);
  // The centre stays a reach from the ball along the new heading.
  EXPECT_NEAR((turning.intent.target.pos_m + unit_vector(step) * 0.1).norm(), 0.0, 1e-12);

  const auto aligned = command(Phase::kHolding, l, kOrder, kPi / 2.0 - 0.01);
  EXPECT_TRUE(aligned.committed);
  EXPECT_EQ(aligned.intent.kick_speed_mps, 5.0);
  EXPECT_NEAR(aligned.intent.target.pos_m.y(), CaptureConfig{}.kick_through_m, 1e-12);
}

}  // namespace
}  // namespace playmaker::tactics

namespace playmaker::tactics {
namespace {

// A still ball against the +y wall of the 2002 field, to be kicked toward +x: the wall turns the
// line into it (reachable_dir); with the yield on, an opponent whose body is on our contact point
// jams it only when it is nearer the ball than we are (capture.wall_yield_*).
TEST(BallSkillLineup, AnOpponentNearerTheBallOnOurContactPointOnAWallJamsIt) {
  testing::Ctx c;
  c.config.capture.wall_yield_s = 1.0;  // on (off in tactics/capture.yaml, which says why)
  const double wall_y = c.world.field.half_width_m();
  const Vec2 ball{0.25, wall_y - c.config.common.ball_radius_m - 0.002};
  c.world = testing::running_world(ball);
  const BallSkill::Limits lim = BallSkill::limits_for(c.config, std::nullopt);
  const world::RobotState us = robot_at(0, ball + Vec2(-0.08, -0.08), 1.0);
  const Vec2 target = ball + Vec2(1.0, 0.0);
  // Alone: turned by the wall, not jammed.
  BallSkill::Lineup l = BallSkill::line_up(c.get(), us, target, lim);
  EXPECT_TRUE(l.wall_turned);
  EXPECT_FALSE(l.jammed);
  // An opponent on the other side of the ball, its centre 0.12 m from ours, nearer the ball.
  c.world.them.push_back(robot_at(0, ball + Vec2(0.06, -0.07), 2.2));
  l = BallSkill::line_up(c.get(), us, target, lim);
  EXPECT_LT((c.world.them[0].pose.pos_m - l.contact_m).norm(), 2.0 * c.config.robot.radius_m);
  EXPECT_TRUE(l.jammed);
  // The same opponent farther from the ball than we are: we are the one to play it.
  const world::RobotState nearer = robot_at(0, ball + Vec2(-0.05, -0.06), 1.0);
  EXPECT_FALSE(BallSkill::line_up(c.get(), nearer, target, lim).jammed);
  // In open field nothing is turned or jammed.
  c.world = testing::running_world({0.0, 0.0});
  c.world.them.push_back(robot_at(0, {0.06, -0.07}));
  l = BallSkill::line_up(c.get(), robot_at(0, {-0.08, -0.08}), {1.0, 0.0}, lim);
  EXPECT_FALSE(l.wall_turned);
  EXPECT_FALSE(l.jammed);
}

// capture.meet_coming_ball_mps: without a kick, a ball rolling at the robot is met facing it;
// with a kick order, or off, the robot lines up behind it toward the target as before.
TEST(BallSkillLineup, ABallRollingAtTheRobotIsMetFacingItWithoutAKick) {
  testing::Ctx c;
  c.world = testing::running_world({0.0, 0.0}, {1.5, 0.0});  // rolling toward +x
  const world::RobotState us = robot_at(0, {0.8, 0.05}, kPi);
  const Vec2 target{2.0, 0.0};  // beyond the robot: from behind the ball means going around it
  const BallSkill::Limits steal = BallSkill::limits_for(c.config, std::nullopt);
  ASSERT_EQ(c.config.capture.meet_coming_ball_mps, 0.0);  // off as shipped
  EXPECT_GT(BallSkill::line_up(c.get(), us, target, steal).dir.x(), 0.99);
  c.config.capture.meet_coming_ball_mps = 0.5;
  const BallSkill::Lineup met = BallSkill::line_up(c.get(), us, target, steal);
  EXPECT_LT(met.dir.x(), -0.99);                 // facing the ball
  EXPECT_GT(met.contact_m.x(), met.ball_m.x());  // on its path, ahead of it
  const BallSkill::Limits kick = BallSkill::limits_for(c.config, KickOrder{.speed_mps = 3.0});
  EXPECT_GT(BallSkill::line_up(c.get(), us, target, kick).dir.x(), 0.99);
  // A ball rolling past, well beside the robot, is not coming at it.
  EXPECT_GT(BallSkill::line_up(c.get(), robot_at(0, {0.8, 0.5}, kPi), target, steal).dir.x(), 0.99);
}

}  // namespace
}  // namespace playmaker::tactics
