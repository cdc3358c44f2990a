// The auto-referee's game: kickoffs, goals, the ball out, no progress, halves.

#include <gtest/gtest.h>

#include "playmaker/sim/auto_referee.h"
#include "playmaker/sim/simulator.h"

namespace playmaker::sim {
namespace {

constexpr double kBallRadius_m = 0.0215;
constexpr double kFrame_s = 1.0 / 60.0;

FieldGeometry div_b() {
  FieldGeometry f;
  f.length_m = 9.0;
  f.width_m = 6.0;
  f.goal_width_m = 1.0;
  f.defense_depth_m = 1.0;
  f.defense_width_m = 2.0;
  f.boundary_width_m = 0.3;
  return f;
}

// Drives an AutoReferee frame by frame with the ball where the test puts it, collecting the
// messages and placements.
struct Harness {
  explicit Harness(const RefereeConfig& c, const FieldGeometry& f = div_b())
      : referee(c, f, kBallRadius_m) {
    // As the simulator does: the referee starts the game at 0 s.
    if (const auto spot = referee.update(0.0, ball)) place(*spot);
    for (const RefereeMessage& m : referee.take_messages()) messages.push_back(m);
  }

  // Runs until `until_s` with the ball at `ball` (moved to any placement).
  void run_until(double until_s) {
    while (t_s < until_s - 1e-9) {
      t_s += kFrame_s;
      (void)referee.observe_ball(t_s, ball);
      if (const auto spot = referee.update(t_s, ball)) place(*spot);
      for (const RefereeMessage& m : referee.take_messages()) messages.push_back(m);
    }
  }
  void place(const Vec2& spot) {
    ball = spot;
    placements.push_back(spot);
    placement_t_s.push_back(t_s);
  }
  std::optional<GoalEvent> ball_to(const Vec2& p) {
    ball = p;
    t_s += kFrame_s;
    auto goal = referee.observe_ball(t_s, ball);
    (void)referee.update(t_s, ball);
    for (const RefereeMessage& m : referee.take_messages()) messages.push_back(m);
    return goal;
  }
  [[nodiscard]] std::vector<RefereeCommand> commands() const {
    std::vector<RefereeCommand> out;
    for (const RefereeMessage& m : messages) out.push_back(m.command);
    return out;
  }

  AutoReferee referee;
  double t_s = 0.0;
  Vec2 ball{0.0, 0.0};
  std::vector<RefereeMessage> messages;
  std::vector<Vec2> placements;
  std::vector<double> placement_t_s;
};

using C = RefereeCommand;

// 20 s halves, a 3 s break and no no-progress restarts: a whole match in a few hundred frames.
RefereeConfig short_halves() {
  RefereeConfig c;
  c.half_length_s = 20.0;
  c.half_time_break_s = 3.0;
  c.no_progress_s = 1000.0;
  return c;
}

TEST(AutoReferee, StartsWithAKickoffForTheFirstTeam) {
  RefereeConfig config;
  Harness h(config);
  h.run_until(config.stop_s + config.prepare_kickoff_s + 0.1);
  EXPECT_EQ(h.commands(), (std::vector<C>{C::kStop, C::kPrepareKickoffBlue, C::kNormalStart}));
  EXPECT_EQ(h.messages[0].stage, RefereeStage::kNormalFirstHalfPre);
  EXPECT_EQ(h.messages[2].stage, RefereeStage::kNormalFirstHalf);
  EXPECT_EQ(h.messages[0].t_s, 0.0);
  // In the first frame at or after the due time (frame times are sums of 1/60 s).
  EXPECT_NEAR(h.messages[1].t_s, config.stop_s, 1.01 * kFrame_s);
  EXPECT_NEAR(h.messages[2].t_s, config.stop_s + config.prepare_kickoff_s, 2.01 * kFrame_s);
  ASSERT_EQ(h.placements.size(), 1u);
  EXPECT_EQ(h.placements[0], Vec2(0.0, 0.0));
  for (std::size_t i = 1; i < h.messages.size(); ++i)
    EXPECT_EQ(h.messages[i].command_counter, h.messages[i - 1].command_counter + 1);
}

TEST(AutoReferee, GoalStopsScoresAndGivesTheKickoffToTheTeamThatConceded) {
  RefereeConfig config;  // blue defends -x
  Harness h(config);
  h.run_until(6.0);
  h.messages.clear();
  h.placements.clear();
  h.ball_to({1.0, 0.0});  // kicked off
  h.run_until(7.0);
  const auto goal = h.ball_to({4.5 + kBallRadius_m + 0.01, 0.2});  // into the +x (yellow) goal
  ASSERT_TRUE(goal);
  EXPECT_EQ(goal->scored_by, TeamColor::kBlue);
  EXPECT_TRUE(goal->in_positive_x_goal);
  ASSERT_FALSE(h.messages.empty());
  EXPECT_EQ(h.messages.back().command, C::kStop);
  EXPECT_EQ(h.messages.back().score_blue, 1);
  EXPECT_EQ(h.messages.back().score_yellow, 0);
  // Still in the goal a frame later: not a second goal.
  EXPECT_FALSE(h.ball_to({4.5 + kBallRadius_m + 0.05, 0.2}));
  h.run_until(h.t_s + config.stop_s + config.prepare_kickoff_s + 0.1);
  EXPECT_EQ(h.commands(), (std::vector<C>{C::kStop, C::kPrepareKickoffYellow, C::kNormalStart}));
  ASSERT_EQ(h.placements.size(), 1u);
  EXPECT_EQ(h.placements[0], Vec2(0.0, 0.0));
  EXPECT_EQ(h.referee.state().score_blue, 1);
}

TEST(AutoReferee, BallOverTheTouchLineIsAFreeKickForTheOtherTeamAtThePlacedSpot) {
  RefereeConfig config;
  config.start_with_kickoff = false;
  Harness h(config);
  h.run_until(0.5);
  h.referee.touched(TeamColor::kBlue);
  h.ball_to({1.2, 3.0 + kBallRadius_m + 0.02});
  EXPECT_EQ(h.messages.back().command, C::kStop);
  h.run_until(h.t_s + config.stop_s + 0.1);
  EXPECT_EQ(h.messages.back().command, C::kDirectFreeYellow);
  ASSERT_EQ(h.placements.size(), 1u);
  EXPECT_NEAR(h.placements[0].x(), 1.2, 1e-9);
  EXPECT_NEAR(h.placements[0].y(), 3.0 - config.restart_line_distance_m, 1e-9);
  ASSERT_TRUE(h.messages.back().designated_position_m);
  EXPECT_EQ(*h.messages.back().designated_position_m, h.placements[0]);
}

TEST(AutoReferee, BallOverTheGoalLineIsACornerOrAGoalKick) {
  RefereeConfig config;
  config.start_with_kickoff = false;
  {
    Harness h(config);
    h.run_until(0.5);
    h.referee.touched(TeamColor::kYellow);  // yellow defends +x: a corner for blue
    h.ball_to({4.5 + kBallRadius_m + 0.02, -1.5});
    h.run_until(h.t_s + config.stop_s + 0.1);
    EXPECT_EQ(h.messages.back().command, C::kDirectFreeBlue);
    ASSERT_EQ(h.placements.size(), 1u);
    EXPECT_NEAR(h.placements[0].x(), 4.5 - 0.2, 1e-9);
    EXPECT_NEAR(h.placements[0].y(), -3.0 + 0.2, 1e-9);
  }
  {
    Harness h(config);
    h.run_until(0.5);
    h.referee.touched(TeamColor::kBlue);  // the attacker: a goal kick for yellow
    h.ball_to({4.5 + kBallRadius_m + 0.02, 1.5});
    h.run_until(h.t_s + config.stop_s + 0.1);
    EXPECT_EQ(h.messages.back().command, C::kDirectFreeYellow);
    ASSERT_EQ(h.placements.size(), 1u);
    EXPECT_GT(h.placements[0].x(), 0.0);
    EXPECT_GT(h.placements[0].y(), 0.0);
  }
}

TEST(AutoReferee, BallWithoutProgressIsRestartedAtANeutralSpot) {
  RefereeConfig config;
  config.start_with_kickoff = false;
  config.no_progress_s = 5.0;
  Harness h(config);
  h.ball = Vec2(3.9, 2.8);  // pinned in a corner
  h.run_until(5.0 + 0.1);
  EXPECT_EQ(h.messages.back().command, C::kStop);
  // Placed as the STOP begins, so that both teams take their distance from the new spot before
  // the FORCE_START (teleporting it at the restart made the restart a race from wherever the
  // robots stood around the old spot).
  ASSERT_EQ(h.placements.size(), 1u);
  EXPECT_EQ(h.placements[0], Vec2(9.0 / 4.0, 6.0 / 4.0));
  EXPECT_NEAR(h.placement_t_s[0], h.messages.back().t_s, 1e-9);
  h.run_until(h.t_s + config.stop_s + 0.1);
  EXPECT_EQ(h.messages.back().command, C::kForceStart);
  EXPECT_EQ(h.placements.size(), 1u) << "the ball lay on its spot: not placed again";
}

TEST(AutoReferee, ABallMovedOffItsSpotDuringStopIsPlacedAgainAtTheRestart) {
  RefereeConfig config;
  config.start_with_kickoff = false;
  config.no_progress_s = 5.0;
  Harness h(config);
  h.ball = Vec2(3.9, 2.8);
  h.run_until(5.0 + 0.1);
  ASSERT_EQ(h.placements.size(), 1u);
  h.ball += Vec2(0.1, 0.0);  // a robot pushed it
  h.run_until(h.t_s + config.stop_s + 0.1);
  EXPECT_EQ(h.messages.back().command, C::kForceStart);
  ASSERT_EQ(h.placements.size(), 2u);
  EXPECT_EQ(h.placements[1], Vec2(9.0 / 4.0, 6.0 / 4.0));
}

TEST(AutoReferee, PlaysTwoHalvesWithABreakAndEndsTheMatch) {
  const RefereeConfig config = short_halves();
  Harness h(config);
  const double kickoff_s = config.stop_s + config.prepare_kickoff_s;
  h.run_until(kickoff_s + 10.0);
  EXPECT_NEAR(h.referee.state().stage_time_left_s, 10.0, 4 * kFrame_s);
  h.run_until(kickoff_s + 20.0 + 0.1);
  EXPECT_EQ(h.referee.state().stage, RefereeStage::kNormalHalfTime);
  EXPECT_EQ(h.referee.state().command, C::kStop);
  h.run_until(h.t_s + 3.0 + kickoff_s + 0.1);
  EXPECT_EQ(h.referee.state().stage, RefereeStage::kNormalSecondHalf);
  EXPECT_FALSE(h.referee.match_over());
  h.run_until(h.t_s + 20.0);
  EXPECT_TRUE(h.referee.match_over());
  EXPECT_EQ(h.referee.state().stage, RefereeStage::kPostGame);
  EXPECT_EQ(h.referee.state().command, C::kHalt);
  EXPECT_EQ(h.commands(),
            (std::vector<C>{C::kStop, C::kPrepareKickoffBlue, C::kNormalStart, C::kStop, C::kStop,
                            C::kPrepareKickoffYellow, C::kNormalStart, C::kHalt}));
}

TEST(AutoReferee, TheTeamsChangeEndsAtHalfTime) {
  const RefereeConfig config = short_halves();  // blue defends -x in the first half
  Harness h(config);
  const double kickoff_s = config.stop_s + config.prepare_kickoff_s;
  h.run_until(kickoff_s + 10.0);
  EXPECT_EQ(h.referee.state().blue_on_positive_half, false);
  EXPECT_FALSE(h.referee.defends_positive_x(TeamColor::kBlue));
  h.run_until(kickoff_s + 20.0 + 0.1);  // the break
  EXPECT_EQ(h.referee.state().stage, RefereeStage::kNormalHalfTime);
  // The STOP that starts the break already says so.
  ASSERT_EQ(h.messages.back().command, C::kStop);
  EXPECT_EQ(h.messages.back().blue_on_positive_half, true);
  EXPECT_TRUE(h.referee.defends_positive_x(TeamColor::kBlue));
  EXPECT_FALSE(h.referee.defends_positive_x(TeamColor::kYellow));
  h.run_until(h.t_s + 3.0 + kickoff_s + 0.1);
  ASSERT_EQ(h.referee.state().stage, RefereeStage::kNormalSecondHalf);
  h.ball_to({1.0, 0.0});  // kicked off
  h.run_until(h.t_s + 1.0);
  // The +x goal is blue's now: a ball into it is yellow's goal.
  const auto goal = h.ball_to({4.5 + kBallRadius_m + 0.01, 0.2});
  ASSERT_TRUE(goal);
  EXPECT_EQ(goal->scored_by, TeamColor::kYellow);
  EXPECT_EQ(h.referee.state().score_yellow, 1);
}

TEST(AutoReferee, KeepsTheEndsWhenToldNotToChange) {
  RefereeConfig config = short_halves();
  config.swap_sides_at_half_time = false;
  Harness h(config);
  h.run_until(config.stop_s + config.prepare_kickoff_s + 20.0 + 0.1);
  EXPECT_EQ(h.referee.state().stage, RefereeStage::kNormalHalfTime);
  EXPECT_EQ(h.referee.state().blue_on_positive_half, false);
  EXPECT_FALSE(h.referee.defends_positive_x(TeamColor::kBlue));
}

TEST(AutoReferee, SwitchedOffItIssuesNothingButStillSeesGoals) {
  RefereeConfig config;
  config.enabled = false;
  Harness h(config);
  h.run_until(5.0);
  EXPECT_TRUE(h.messages.empty());
  EXPECT_TRUE(h.ball_to({-4.6 - kBallRadius_m, 0.0}));    // yellow scores
  EXPECT_FALSE(h.ball_to({-4.65 - kBallRadius_m, 0.0}));  // still in: once
  EXPECT_FALSE(h.ball_to({-4.0, 0.0}));
  EXPECT_TRUE(h.ball_to({-4.6 - kBallRadius_m, 0.0}));  // in again
  EXPECT_TRUE(h.messages.empty());
}

TEST(AutoReferee, SimulatorPlacesTheBallForTheKickoffAfterAGoal) {
  SimConfig config;
  config.referee.start_with_kickoff = false;
  const RobotModel model;
  Simulator sim(config, FieldGeometry{}, model, 1);
  sim.add_robot(TeamColor::kBlue, 0, {{0.8, 0.0}, 0.0});
  sim.place_ball({0.8 + model.front_distance_m + config.ball.radius_m + 0.002, 0.0});
  TeamCommands blue{TeamColor::kBlue, 0.0, {}};
  RobotCommand kick;
  kick.id = 0;
  kick.kick_speed_mps = 4.0;
  blue.robots.push_back(kick);
  sim.set_commands(blue);
  for (int i = 0; i < 60; ++i) sim.step();
  ASSERT_EQ(sim.goals().size(), 1u);
  EXPECT_EQ(sim.goals()[0].scored_by, TeamColor::kBlue);
  EXPECT_EQ(sim.referee().score_blue, 1);
  EXPECT_EQ(sim.referee().command, C::kStop);
  blue.robots.clear();
  sim.set_commands(blue);
  for (int i = 0; i < static_cast<int>(config.referee.stop_s * 60) + 2; ++i) sim.step();
  EXPECT_EQ(sim.referee().command, C::kPrepareKickoffYellow);
  EXPECT_NEAR(sim.ball().pos_m.norm(), 0.0, 1e-6);
  const std::vector<RefereeMessage> messages = sim.take_referee_messages();
  ASSERT_GE(messages.size(), 3u);
  EXPECT_EQ(messages[0].command, C::kForceStart);
  EXPECT_TRUE(sim.take_referee_messages().empty());
}

TEST(AutoReferee, APersonsStopHoldsTheGameUntilTheirNextCommand) {
  RefereeConfig config;
  Harness h(config);
  h.run_until(config.stop_s + config.prepare_kickoff_s + 0.1);  // the kickoff is on
  std::optional<Vec2> place;
  ASSERT_TRUE(h.referee.command(h.t_s, C::kStop, h.ball, std::nullopt, &place));
  EXPECT_FALSE(place.has_value());
  EXPECT_EQ(h.referee.state().command, C::kStop);
  EXPECT_FALSE(h.referee.in_play());
  // Long after the auto-referee would have restarted a STOP of its own, it is still STOP.
  const std::size_t before = h.referee.take_messages().size();
  EXPECT_EQ(before, 1u);
  h.run_until(h.t_s + 3.0 * config.stop_s);
  EXPECT_EQ(h.referee.state().command, C::kStop);
  EXPECT_TRUE(h.referee.take_messages().empty());
  ASSERT_TRUE(h.referee.command(h.t_s, C::kForceStart, h.ball, std::nullopt, &place));
  EXPECT_EQ(h.referee.state().command, C::kForceStart);
  EXPECT_TRUE(h.referee.in_play());
}

TEST(AutoReferee, APersonsKickoffAndPenaltyPlaceTheBallAndNormalStartBeginsTheHalf) {
  RefereeConfig config;  // blue defends -x
  Harness h(config);
  std::optional<Vec2> place;
  h.ball = {1.0, 1.0};
  // Before the auto-referee's own kickoff has started the half.
  ASSERT_TRUE(h.referee.command(h.t_s, C::kPrepareKickoffYellow, h.ball, std::nullopt, &place));
  ASSERT_TRUE(place.has_value());
  EXPECT_EQ(*place, Vec2(0.0, 0.0));
  EXPECT_EQ(h.referee.state().stage, RefereeStage::kNormalFirstHalfPre);
  h.run_until(h.t_s + config.stop_s + config.prepare_kickoff_s + 0.5);
  EXPECT_EQ(h.referee.state().command, C::kPrepareKickoffYellow);  // waits for the person
  ASSERT_TRUE(h.referee.command(h.t_s, C::kNormalStart, h.ball, std::nullopt, &place));
  EXPECT_EQ(h.referee.state().stage, RefereeStage::kNormalFirstHalf);
  EXPECT_TRUE(h.referee.in_play());
  // Blue's penalty is kicked at yellow's goal, at +x.
  ASSERT_TRUE(h.referee.command(h.t_s, C::kPreparePenaltyBlue, h.ball, std::nullopt, &place));
  ASSERT_TRUE(place.has_value());
  EXPECT_NEAR(place->x(), div_b().half_length_m() - div_b().penalty_mark_distance_m, 1e-9);
  EXPECT_EQ(place->y(), 0.0);
  ASSERT_TRUE(h.referee.command(h.t_s, C::kPreparePenaltyYellow, h.ball, std::nullopt, &place));
  EXPECT_LT(place->x(), 0.0);
}

TEST(AutoReferee, APersonsFreeKickAndPlacementCarryTheirSpots) {
  RefereeConfig config;
  Harness h(config);
  h.run_until(config.stop_s + config.prepare_kickoff_s + 0.1);
  std::optional<Vec2> place;
  h.ball = {0.5, -0.25};
  ASSERT_TRUE(h.referee.command(h.t_s, C::kIndirectFreeBlue, h.ball, std::nullopt, &place));
  EXPECT_EQ(h.referee.state().designated_position_m, std::optional<Vec2>(h.ball));
  EXPECT_FALSE(place.has_value());
  EXPECT_FALSE(h.referee.command(h.t_s, C::kBallPlacementYellow, h.ball, std::nullopt, &place));
  EXPECT_EQ(h.referee.state().command, C::kIndirectFreeBlue);
  ASSERT_TRUE(h.referee.command(h.t_s, C::kBallPlacementYellow, h.ball, Vec2(-1.0, 0.5), &place));
  EXPECT_EQ(h.referee.state().command, C::kBallPlacementYellow);
  EXPECT_EQ(h.referee.state().designated_position_m, std::optional<Vec2>(Vec2(-1.0, 0.5)));
  // Not a person's to give here.
  const std::uint32_t counter = h.referee.state().command_counter;
  for (const C c : {C::kTimeoutBlue, C::kGoalYellow}) {
    EXPECT_FALSE(h.referee.command(h.t_s, c, h.ball, std::nullopt, &place));
  }
  EXPECT_EQ(h.referee.state().command_counter, counter);
}

TEST(AutoReferee, SimulatorIssuesAPersonsCommandAndPlacesTheBall) {
  SimConfig config;
  Simulator sim(config, FieldGeometry{}, RobotModel{}, 1);
  sim.place_ball({0.6, 0.3});
  sim.step();
  (void)sim.take_referee_messages();
  ASSERT_TRUE(sim.issue_referee_command(C::kHalt));
  EXPECT_EQ(sim.referee().command, C::kHalt);
  ASSERT_TRUE(sim.issue_referee_command(C::kPrepareKickoffBlue));
  EXPECT_NEAR(sim.ball().pos_m.norm(), 0.0, 1e-9);
  const std::vector<RefereeMessage> messages = sim.take_referee_messages();
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(messages[0].command, C::kHalt);
  EXPECT_EQ(messages[1].command, C::kPrepareKickoffBlue);
  for (int i = 0; i < 600; ++i) sim.step();
  EXPECT_EQ(sim.referee().command, C::kPrepareKickoffBlue);
  // A placement outside the field's lines is refused.
  EXPECT_FALSE(sim.issue_referee_command(C::kBallPlacementBlue, Vec2(9.0, 0.0)));
  EXPECT_EQ(sim.referee().command, C::kPrepareKickoffBlue);
  ASSERT_TRUE(sim.issue_referee_command(C::kBallPlacementBlue, Vec2(0.5, 0.5)));
  EXPECT_EQ(sim.referee().designated_position_m, std::optional<Vec2>(Vec2(0.5, 0.5)));
}

TEST(AutoReferee, SimulatorCarriesTheRobotsToTheOtherEndAtHalfTime) {
  SimConfig config;
  config.referee.start_with_kickoff = false;
  config.referee.half_length_s = 2.0;
  const RobotModel model;
  Simulator sim(config, FieldGeometry{}, model, 1);
  // Blue defends -x: its goalie in front of the -x goal, a yellow robot at +x.
  sim.add_robot(TeamColor::kBlue, 4, {{-1.3, 0.1}, 0.0});
  sim.add_robot(TeamColor::kYellow, 1, {{0.9, -0.4}, 0.5});
  sim.place_ball({0.3, 0.2});
  int frames = 0;
  while (sim.referee().stage != RefereeStage::kNormalHalfTime && frames < 300) {
    sim.step();
    ++frames;
  }
  ASSERT_EQ(sim.referee().stage, RefereeStage::kNormalHalfTime);
  EXPECT_EQ(sim.referee().blue_on_positive_half, true);
  // Each robot where it was relative to its goal, now at the other end.
  const auto goalie = sim.robot(TeamColor::kBlue, 4);
  const auto yellow = sim.robot(TeamColor::kYellow, 1);
  ASSERT_TRUE(goalie && yellow);
  EXPECT_NEAR(goalie->pose.pos_m.x(), 1.3, 0.01);
  EXPECT_NEAR(goalie->pose.pos_m.y(), -0.1, 0.01);
  EXPECT_NEAR(std::abs(angle_diff(goalie->pose.theta_rad, kPi)), 0.0, 0.02);
  EXPECT_NEAR(yellow->pose.pos_m.x(), -0.9, 0.01);
  EXPECT_NEAR(yellow->pose.pos_m.y(), 0.4, 0.01);
  EXPECT_NEAR(sim.ball().pos_m.x(), -0.3, 0.01);
  EXPECT_NEAR(sim.ball().pos_m.y(), -0.2, 0.01);
}

// Robots' placement: the ball out is STOP, then BALL_PLACEMENT for the free kick's team at the
// restart spot, the ball left where it is; placed (within 0.15 m, still, the placer 0.05 m away
// for 0.5 s) it is that team's free kick.
TEST(AutoReferee, RobotsPlacementSucceedsWhenTheBallIsLeftAtTheTarget) {
  RefereeConfig config;
  config.start_with_kickoff = false;
  config.placement = PlacementMode::kRobots;
  Harness h(config);
  h.run_until(0.5);
  h.referee.touched(TeamColor::kBlue);
  const Vec2 out{1.2, 3.0 + kBallRadius_m + 0.02};
  h.ball_to(out);
  EXPECT_EQ(h.messages.back().command, C::kStop);
  h.run_until(h.t_s + config.stop_s + 0.1);
  EXPECT_TRUE(h.placements.empty()) << "no teleport";
  ASSERT_EQ(h.messages.back().command, C::kBallPlacementYellow);
  ASSERT_TRUE(h.messages.back().designated_position_m);
  const Vec2 target = *h.messages.back().designated_position_m;
  EXPECT_NEAR(target.y(), 3.0 - config.restart_line_distance_m, 1e-9);
  EXPECT_TRUE(h.referee.watching_placement());
  EXPECT_EQ(h.referee.placement_stats().yellow.issued, 1);
  // A yellow robot holds the ball at the target: not yet placed.
  RobotTruth placer{.team = TeamColor::kYellow, .id = 2};
  const Vec2 ball = target + Vec2(0.1, 0.0);
  placer.pose.pos_m = ball + Vec2(0.09 + kBallRadius_m + 0.01, 0.0);
  const std::vector<RobotTruth> robots{placer};
  const auto frames = [&](double seconds, const std::vector<RobotTruth>& rs) {
    for (int i = 0; i < static_cast<int>(seconds * 60); ++i) {
      h.t_s += kFrame_s;
      (void)h.referee.update(h.t_s, BallTruth{ball, {0.0, 0.0}}, rs);
      for (const RefereeMessage& m : h.referee.take_messages()) h.messages.push_back(m);
    }
  };
  frames(2.0, robots);
  EXPECT_EQ(h.messages.back().command, C::kBallPlacementYellow);
  // It backs off: 0.5 s later the free kick.
  std::vector<RobotTruth> away = robots;
  away[0].pose.pos_m.x() += 0.1;
  frames(0.4, away);
  EXPECT_EQ(h.messages.back().command, C::kBallPlacementYellow);
  frames(0.2, away);
  EXPECT_EQ(h.messages.back().command, C::kDirectFreeYellow);
  EXPECT_EQ(h.referee.placement_stats().yellow.succeeded, 1);
  EXPECT_EQ(h.referee.placement_stats().yellow.failed, 0);
  EXPECT_NEAR(h.referee.placement_stats().yellow.succeeded_time_max_s, 2.6,
              0.05);  // 0.1 s of run_until
  EXPECT_TRUE(h.placements.empty());
}

// Past the time limit the placement failed: the ball is moved to the spot, STOP, and the other
// team takes the free kick.
TEST(AutoReferee, RobotsPlacementThatTimesOutGivesTheFreeKickToTheOtherTeam) {
  RefereeConfig config;
  config.start_with_kickoff = false;
  config.placement = PlacementMode::kRobots;
  config.placement_time_s = 5.0;
  Harness h(config);
  h.run_until(0.5);
  h.referee.touched(TeamColor::kBlue);
  h.ball_to({1.2, 3.0 + kBallRadius_m + 0.02});
  h.run_until(h.t_s + config.stop_s + 0.1);
  ASSERT_EQ(h.messages.back().command, C::kBallPlacementYellow);
  const Vec2 target = *h.messages.back().designated_position_m;
  h.run_until(h.t_s + config.placement_time_s + 0.1);
  EXPECT_EQ(h.messages.back().command, C::kStop);
  ASSERT_EQ(h.placements.size(), 1u);
  EXPECT_EQ(h.placements[0], target);
  h.run_until(h.t_s + config.stop_s + 0.1);
  EXPECT_EQ(h.messages.back().command, C::kDirectFreeBlue);
  EXPECT_EQ(h.referee.placement_stats().yellow.issued, 1);
  EXPECT_EQ(h.referee.placement_stats().yellow.failed, 1);
  EXPECT_EQ(h.referee.placement_stats().blue, TeamPlacementStats{});
}

}  // namespace
}  // namespace playmaker::sim
