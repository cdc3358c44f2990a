// The rules monitor counts each SSL rule a hand-made state breaks, per team, as robot-frames and
// as episodes, and leaves alone what the rules allow (the goalie in its area, slowing down within
// the STOP's grace, the kickoff formation).

#include "playmaker/sim/rules_monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include "playmaker/core/config.h"
#include "playmaker/core/field.h"
#include "playmaker/sim/formation.h"
#include "playmaker/source_tree.h"

namespace playmaker::sim {
namespace {

constexpr double kRadius = 0.09;
constexpr double kDt = 1.0 / 60.0;

// The Division B field, as config/fields/div_b.yaml has it.
FieldGeometry div_b() {
  return load_field(std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config/fields/div_b.yaml");
}

RobotTruth robot(TeamColor team, int id, Vec2 pos_m, Vec2 vel_mps = {0.0, 0.0}) {
  RobotTruth r;
  r.team = team;
  r.id = id;
  r.pose.pos_m = pos_m;
  r.vel_mps = vel_mps;
  return r;
}

RefereeMessage referee(RefereeCommand command, std::uint32_t counter = 1) {
  RefereeMessage m;
  m.stage = RefereeStage::kNormalFirstHalf;
  m.command = command;
  m.command_counter = counter;
  m.blue_on_positive_half = false;  // blue defends -x
  return m;
}

// A monitor for six a side, each team's goalie robot 5; blue defends -x.
RulesMonitor six_a_side() {
  RulesMonitor m(div_b(), kRadius);
  m.set_team(TeamColor::kBlue, {.robots = 6, .goalie_id = 5, .defends_positive_x = false});
  m.set_team(TeamColor::kYellow, {.robots = 6, .goalie_id = 5, .defends_positive_x = true});
  return m;
}

TruthState with(std::vector<RobotTruth> robots, double t_s = 10.0, Vec2 ball_m = {0.0, 0.0}) {
  TruthState t;
  t.t_s = t_s;
  t.ball.pos_m = ball_m;
  t.robots = std::move(robots);
  return t;
}

TEST(RulesMonitor, FieldRobotInItsOwnAreaCountsTheGoalieDoesNot) {
  RulesMonitor m = six_a_side();
  // Blue's area is x in [-4.5, -3.5]; robot 1's body reaches 0.05 m into it.
  m.observe(
      with({robot(TeamColor::kBlue, 5, {-4.2, 0.0}), robot(TeamColor::kBlue, 1, {-3.45, 0.5}),
            robot(TeamColor::kYellow, 5, {4.2, 0.3}), robot(TeamColor::kYellow, 2, {1.0, 0.0})}),
      referee(RefereeCommand::kForceStart));
  const RulesReport& r = m.report();
  EXPECT_EQ(r.blue[Rule::kOwnDefenseArea].frames, 1u);
  EXPECT_EQ(r.blue[Rule::kOwnDefenseArea].episodes, 1u);
  EXPECT_EQ(r.yellow.violations(), 0u);
  EXPECT_EQ(r.violations(), 1u);
  ASSERT_EQ(r.first_episodes.size(), 1u);
  EXPECT_EQ(r.first_episodes[0].robot_id, 1);
  EXPECT_EQ(r.first_episodes[0].team, TeamColor::kBlue);
  EXPECT_NE(r.first_episodes[0].what.find("own defense area"), std::string::npos)
      << r.first_episodes[0].what;
}

TEST(RulesMonitor, RobotClearOfTheAreaByMoreThanTheMarginDoesNotCount) {
  RulesMonitor m = six_a_side();
  m.observe(with({robot(TeamColor::kBlue, 1, {-3.5 + kRadius + 0.011, 0.0})}),
            referee(RefereeCommand::kForceStart));
  EXPECT_EQ(m.report().violations(), 0u) << m.report().first_episodes.front().what;
}

TEST(RulesMonitor, AnyRobotInTheOpponentsAreaCountsGoalieToo) {
  RulesMonitor m = six_a_side();
  m.observe(with({robot(TeamColor::kBlue, 5, {4.0, 0.0}), robot(TeamColor::kBlue, 2, {3.6, -0.9})}),
            referee(RefereeCommand::kForceStart));
  EXPECT_EQ(m.report().blue[Rule::kOpponentDefenseArea].frames, 2u);
  EXPECT_EQ(m.report().blue[Rule::kOpponentDefenseArea].episodes, 2u);
  EXPECT_EQ(m.report().blue[Rule::kOwnDefenseArea].frames, 0u);
}

TEST(RulesMonitor, AreasFollowTheEndsTheRefereeNames) {
  RulesMonitor m = six_a_side();
  RefereeMessage second_half = referee(RefereeCommand::kForceStart);
  second_half.blue_on_positive_half = true;
  // Blue now defends +x: a field robot there is in its own area.
  m.observe(with({robot(TeamColor::kBlue, 1, {4.0, 0.0})}), second_half);
  EXPECT_EQ(m.report().blue[Rule::kOwnDefenseArea].frames, 1u);
  EXPECT_EQ(m.report().blue[Rule::kOpponentDefenseArea].frames, 0u);
}

TEST(RulesMonitor, HaltIsNotJudged) {
  RulesMonitor m = six_a_side();
  m.observe(with({robot(TeamColor::kBlue, 1, {-4.0, 0.0})}), referee(RefereeCommand::kHalt));
  EXPECT_EQ(m.report().violations(), 0u);
  EXPECT_EQ(m.report().frames, 1u);
}

TEST(RulesMonitor, AnEpisodeOfTenFramesCountsOnce) {
  RulesMonitor m = six_a_side();
  const RefereeMessage play = referee(RefereeCommand::kForceStart);
  for (int i = 0; i < 10; ++i)
    m.observe(with({robot(TeamColor::kYellow, 0, {4.0, 0.0})}, 10.0 + i * kDt), play);
  for (int i = 0; i < 5; ++i)
    m.observe(with({robot(TeamColor::kYellow, 0, {2.0, 0.0})}, 11.0 + i * kDt), play);
  m.observe(with({robot(TeamColor::kYellow, 0, {4.0, 0.0})}, 12.0), play);
  const RuleCount& c = m.report().yellow[Rule::kOwnDefenseArea];
  EXPECT_EQ(c.frames, 11u);
  EXPECT_EQ(c.episodes, 2u);
  EXPECT_EQ(m.report().episodes(), 2u);
  EXPECT_EQ(m.report().first_episodes.size(), 2u);
  EXPECT_DOUBLE_EQ(m.report().first_episodes[1].t_s, 12.0);
}

TEST(RulesMonitor, StopSpeedCountsAfterTheGracePeriodOnly) {
  RulesMonitor m = six_a_side();
  const RefereeMessage stop = referee(RefereeCommand::kStop, 2);
  const auto fast = [](double t_s, double speed_mps) {
    return with({robot(TeamColor::kBlue, 0, {2.0, 2.0}, {0.0, speed_mps})}, t_s);
  };
  m.observe(fast(20.0, 2.0), stop);  // the STOP begins: within its grace
  m.observe(fast(21.9, 2.0), stop);
  EXPECT_EQ(m.report().violations(), 0u);
  m.observe(fast(22.1, 1.4), stop);  // under the limit
  EXPECT_EQ(m.report().violations(), 0u);
  m.observe(fast(22.2, 2.0), stop);
  EXPECT_EQ(m.report().blue[Rule::kStopSpeed].frames, 1u);
  EXPECT_EQ(m.report().blue[Rule::kStopSpeed].episodes, 1u);
  // Not in play: 2 m/s is fine.
  m.observe(fast(30.0, 2.0), referee(RefereeCommand::kForceStart, 3));
  EXPECT_EQ(m.report().blue[Rule::kStopSpeed].frames, 1u);
}

TEST(RulesMonitor, StopDistanceCountsNearTheBall) {
  RulesMonitor m = six_a_side();
  const RefereeMessage stop = referee(RefereeCommand::kStop, 2);
  const auto near = [](double t_s) {
    return with({robot(TeamColor::kYellow, 3, {1.3, 0.0}), robot(TeamColor::kBlue, 3, {0.5, 0.0})},
                t_s, {1.0, 0.0});
  };
  m.observe(near(5.0), stop);
  m.observe(near(7.5), stop);
  EXPECT_EQ(m.report().yellow[Rule::kStopDistance].frames, 1u);  // 0.3 m
  EXPECT_EQ(m.report().blue[Rule::kStopDistance].frames, 0u);    // 0.5 m
}

TEST(RulesMonitor, BallPlacementStopsOnlyTheOtherTeam) {
  RulesMonitor m = six_a_side();
  const RefereeMessage placement = referee(RefereeCommand::kBallPlacementBlue, 2);
  const TruthState t = with({robot(TeamColor::kBlue, 0, {0.2, 0.0}, {2.0, 0.0}),
                             robot(TeamColor::kYellow, 0, {-0.2, 0.0}, {2.0, 0.0})},
                            0.0);
  m.observe(t, placement);
  TruthState later = t;
  later.t_s = 3.0;
  m.observe(later, placement);
  EXPECT_EQ(m.report().blue.violations(), 0u);
  EXPECT_EQ(m.report().yellow[Rule::kStopSpeed].frames, 1u);
  EXPECT_EQ(m.report().yellow[Rule::kStopDistance].frames, 1u);
}

TEST(RulesMonitor, FreeKickDistanceUntilTheBallIsInPlay) {
  RulesMonitor m = six_a_side();
  const RefereeMessage free_kick = referee(RefereeCommand::kDirectFreeYellow, 4);
  // Yellow's kicker at the ball is fine; blue's robot 0.3 m away is not.
  m.observe(with({robot(TeamColor::kYellow, 1, {1.1, 0.0}), robot(TeamColor::kBlue, 1, {0.7, 0.0})},
                 40.0, {1.0, 0.0}),
            free_kick);
  EXPECT_EQ(m.report().blue[Rule::kFreeKickDistance].frames, 1u);
  EXPECT_EQ(m.report().yellow.violations(), 0u);
  // The ball moved 0.1 m: in play.
  m.observe(with({robot(TeamColor::kBlue, 1, {0.7, 0.0})}, 40.1, {0.9, 0.0}), free_kick);
  EXPECT_EQ(m.report().blue[Rule::kFreeKickDistance].frames, 1u);
}

TEST(RulesMonitor, KickoffPositions) {
  RulesMonitor m = six_a_side();
  // Blue (at -x) kicks off: its kicker at the ball is fine, its robot over the line is not; a
  // yellow robot in the circle is not.
  const TruthState t =
      with({robot(TeamColor::kBlue, 0, {-0.12, 0.0}), robot(TeamColor::kBlue, 1, {0.05, 1.0}),
            robot(TeamColor::kYellow, 0, {0.4, 0.0}), robot(TeamColor::kYellow, 1, {0.7, 0.0})},
           0.0);
  // The preparation is the time to get there: not judged.
  m.observe(t, referee(RefereeCommand::kPrepareKickoffBlue, 1));
  EXPECT_EQ(m.report().violations(), 0u);
  // From NORMAL_START until the ball is in play.
  m.observe(t, referee(RefereeCommand::kNormalStart, 2));
  m.observe(t, referee(RefereeCommand::kNormalStart, 2));
  EXPECT_EQ(m.report().blue[Rule::kKickoffPosition].frames, 2u);
  EXPECT_EQ(m.report().blue[Rule::kKickoffPosition].episodes, 1u);
  EXPECT_EQ(m.report().yellow[Rule::kKickoffPosition].frames, 2u);
  // Ball in play: over.
  TruthState moved = t;
  moved.ball.pos_m = {0.3, 0.0};
  m.observe(moved, referee(RefereeCommand::kNormalStart, 2));
  EXPECT_EQ(m.report().blue[Rule::kKickoffPosition].frames, 2u);
}

TEST(RulesMonitor, KickoffFormationBreaksNoRule) {
  const auto dir = std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config" / "fields";
  for (const auto& [file, robots] :
       {std::pair{"f180_2002.yaml", 5}, std::pair{"div_b.yaml", 6}, std::pair{"div_a.yaml", 11}}) {
    SCOPED_TRACE(file);
    FieldGeometry field;
    config::Node node = config::Node::load_file(dir / file);
    read(node, field);
    std::vector<int> ids;
    for (int i = 0; i < robots; ++i) ids.push_back(i);
    for (const bool blue_kicks : {true, false}) {
      RulesMonitor m(field, kRadius);
      TruthState t;
      for (const TeamColor c : {TeamColor::kBlue, TeamColor::kYellow}) {
        const bool positive = c == TeamColor::kYellow;
        m.set_team(c, {.robots = robots, .goalie_id = robots - 1, .defends_positive_x = positive});
        const std::vector<Pose2> poses = kickoff_formation(field, ids, robots - 1, positive,
                                                           (c == TeamColor::kBlue) == blue_kicks);
        for (int i = 0; i < robots; ++i) {
          RobotTruth r = robot(c, i, poses[static_cast<std::size_t>(i)].pos_m);
          t.robots.push_back(r);
        }
      }
      const RefereeCommand prepare =
          blue_kicks ? RefereeCommand::kPrepareKickoffBlue : RefereeCommand::kPrepareKickoffYellow;
      m.observe(t, referee(RefereeCommand::kStop, 1));
      m.observe(t, referee(prepare, 2));
      m.observe(t, referee(RefereeCommand::kNormalStart, 3));
      EXPECT_EQ(m.report().violations(), 0u) << m.report().first_episodes.front().what;
    }
  }
}

TEST(RulesMonitor, TheRefereesMaxAllowedBotsLowersTheLimit) {
  RulesMonitor m = six_a_side();
  std::vector<RobotTruth> robots;
  for (int i = 0; i < 6; ++i) robots.push_back(robot(TeamColor::kBlue, i, {-2.0, -2.0 + 0.5 * i}));
  RefereeMessage carded = referee(RefereeCommand::kForceStart);
  carded.max_allowed_blue = 5;  // a yellow card: one robot must leave
  m.observe(with(robots), carded);
  EXPECT_EQ(m.report().blue[Rule::kTooManyRobots].episodes, 1u);
  robots.pop_back();
  m.observe(with(robots), carded);
  EXPECT_EQ(m.report().blue[Rule::kTooManyRobots].frames, 1u);
}

TEST(RulesMonitor, SevenRobotsOfASixRobotTeamCount) {
  RulesMonitor m = six_a_side();
  std::vector<RobotTruth> robots;
  for (int i = 0; i < 7; ++i) robots.push_back(robot(TeamColor::kBlue, i, {-2.0, -2.0 + 0.5 * i}));
  m.observe(with(robots), referee(RefereeCommand::kForceStart));
  EXPECT_EQ(m.report().blue[Rule::kTooManyRobots].frames, 1u);
  EXPECT_EQ(m.report().blue[Rule::kTooManyRobots].episodes, 1u);
  robots.pop_back();
  m.observe(with(robots), referee(RefereeCommand::kForceStart));
  EXPECT_EQ(m.report().blue[Rule::kTooManyRobots].frames, 1u);
  // A yellow card: five allowed from now on.
  m.set_max_allowed(TeamColor::kBlue, 5);
  m.observe(with(robots), referee(RefereeCommand::kForceStart));
  EXPECT_EQ(m.report().blue[Rule::kTooManyRobots].frames, 2u);
  EXPECT_EQ(m.report().blue[Rule::kTooManyRobots].episodes, 2u);
}

TEST(RulesMonitor, FastBallCountsForTheTeamThatTouchedItLast) {
  RulesMonitor m = six_a_side();
  TruthState t = with({});
  t.ball.vel_mps = {6.0, 3.0};  // 6.7 m/s
  m.observe(t, referee(RefereeCommand::kForceStart), TeamColor::kYellow);
  m.observe(t, referee(RefereeCommand::kForceStart), TeamColor::kYellow);
  EXPECT_EQ(m.report().yellow[Rule::kBallSpeed].frames, 2u);
  EXPECT_EQ(m.report().yellow[Rule::kBallSpeed].episodes, 1u);
  m.observe(t, referee(RefereeCommand::kForceStart));
  EXPECT_EQ(m.report().unattributed_ball_speed.episodes, 1u);
  t.ball.vel_mps = {6.5, 0.0};  // at the limit
  m.observe(t, referee(RefereeCommand::kForceStart), TeamColor::kBlue);
  EXPECT_EQ(m.report().blue.violations(), 0u);
  EXPECT_NEAR(m.report().max_ball_speed_mps, std::hypot(6.0, 3.0), 1e-12);
}

}  // namespace
}  // namespace playmaker::sim
