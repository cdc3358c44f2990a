// The capture and dribble skills in the simulator: steal takes a still ball onto the dribbler;
// dribble_to_position carries it to a point (Completed within 20 mm); dribble_to_shoot carries it
// to where the goal is open (o_dribble_shoot's first step). Each tactic runs through the match's
// own controller (app/harness.h: world model, ERRT, motion control) instead of the strategy.

#include <gtest/gtest.h>

#include <cstdio>

#include "harness.h"
#include "playmaker/core/random.h"
#include "playmaker/exec/play_executor.h"
#include "playmaker/play/ast.h"
#include "playmaker/tactics/evaluation.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

// Steps until blue robot `id`'s tactic reports Completed, for at most `seconds`; whether it did.
bool run_until_completed(app::Harness& loop, int id, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 60); ++i) {
    loop.step();
    const auto* r = loop.tactic_result(TeamColor::kBlue, id);
    if (r && r->status == tactics::Status::kCompleted) return true;
  }
  return false;
}

TEST(DribbleScenario, StealThenDribbleToAPositionCompletes) {
  const app::AppConfig config = default_app_config();
  int captured = 0, arrived = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    app::Harness loop(config, {.seed = seed, .referee = false});
    Rng rng(seed);
    const Vec2 ball{rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
    const Vec2 start = ball + unit_vector(rng.uniform(-kPi, kPi)) * rng.uniform(0.3, 0.6);
    play::TacticCall steal;
    steal.name = "steal";
    loop.sim().add_robot(TeamColor::kBlue, 0, {start, rng.uniform(-kPi, kPi)});
    loop.add_team({.color = TeamColor::kBlue, .robot_ids = {0}}, {});
    loop.run_tactic(TeamColor::kBlue, 0, tactics::make_tactic(steal));
    loop.sim().place_ball(ball);
    if (!run_until_completed(loop, 0, 6.0)) continue;
    ++captured;
    play::TacticCall drib;
    drib.name = "dribble_to_position";
    play::Param p;
    p.kind = play::Param::Kind::kCoordinate;
    const Vec2 target = ball + unit_vector(rng.uniform(-kPi, kPi)) * 0.5;
    p.coordinate.vec_m = target;
    drib.params.push_back(p);
    loop.run_tactic(TeamColor::kBlue, 0, tactics::make_tactic(drib));
    if (run_until_completed(loop, 0, 8.0) && (loop.sim().ball().pos_m - target).norm() < 0.05)
      ++arrived;
  }
  std::printf("steal captured %d / 20, dribbled to the point %d / 20\n", captured, arrived);
  EXPECT_GE(captured, 19);
  EXPECT_GE(arrived, 16);
}

// A goalie and two blockers (standing) close the goal from the middle of the field; shooting at
// once from there rarely scores. dribble_to_shoot over o_dribble_shoot's region, then shoot A,
// carries the ball to a flank spot with the goal open and scores from it.
TEST(DribbleScenario, DribbleToShootCarriesTheBallToWhereTheGoalIsOpen) {
  const app::AppConfig config = default_app_config();
  const FieldGeometry& field = config.field;
  const RobotModel& robot = config.robot;
  const tactics::TacticsConfig& tcfg = config.tactics;
  auto call = [](const std::string& text) {
    std::string error;
    auto c = exec::parse_tactic_text(text, "test", &error);
    EXPECT_TRUE(c) << error;
    return c.value_or(play::TacticCall{});
  };
  const play::TacticCall dribble = call("dribble_to_shoot {R {700 -400} {700 400} 200}");
  const play::TacticCall shoot = call("shoot A");
  const Segment goal = tactics::their_goal_target(field, tcfg.common.ball_radius_m);
  int closed_at_start = 0, open_spot = 0, patient_goals = 0, at_once_goals = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Rng rng(seed);
    const Vec2 ball{rng.uniform(0.3, 0.5), rng.uniform(-0.1, 0.1)};
    const Vec2 start = ball - Vec2(0.3, rng.uniform(-0.1, 0.1));
    for (const bool patient : {true, false}) {
      app::Harness loop(config, {.seed = seed, .referee = false});
      loop.sim().add_robot(TeamColor::kBlue, 0, {start, 0.0});
      loop.add_team({.color = TeamColor::kBlue, .robot_ids = {0}}, {});
      loop.run_tactic(TeamColor::kBlue, 0, tactics::make_tactic(patient ? dribble : shoot));
      // Theirs stand: no controller commands them.
      loop.sim().add_robot(TeamColor::kYellow, 4, {{1.3, 0.0}, kPi});
      loop.sim().add_robot(TeamColor::kYellow, 1, {{1.0, 0.15}, kPi});
      loop.sim().add_robot(TeamColor::kYellow, 2, {{1.0, -0.15}, kPi});
      loop.sim().place_ball(ball);
      // How open their goal is from `p`, past every robot but ours, as the shot sees it.
      auto open_from = [&](const Vec2& p) {
        const auto obs = tactics::robot_obstacles(
            loop.world(TeamColor::kBlue), robot.radius_m + tcfg.shoot.aim_obstacle_margin_m, 0);
        return tactics::open_angle_rad(p, goal, obs.view());
      };
      // Until our world model tracks the three of theirs (the first camera frame comes with the
      // first step).
      for (int i = 0; i < 10 && loop.world(TeamColor::kBlue).them.size() < 3; ++i) loop.step();
      if (!patient && open_from(ball) < 0.02) ++closed_at_start;
      if (patient) {
        if (!run_until_completed(loop, 0, 10.0)) continue;
        if (open_from(loop.sim().ball().pos_m) >= 0.05) ++open_spot;
        loop.run_tactic(TeamColor::kBlue, 0, tactics::make_tactic(shoot));
      }
      for (int i = 0; i < 6 * 60 && loop.sim().goals().empty(); ++i) loop.step();
      if (!loop.sim().goals().empty()) ++(patient ? patient_goals : at_once_goals);
    }
  }
  std::printf(
      "goal closed from the start %d / 10; dribbled to an open spot %d / 10; goals: dribble "
      "then shoot %d / 10, shoot at once %d / 10\n",
      closed_at_start, open_spot, patient_goals, at_once_goals);
  EXPECT_EQ(closed_at_start, 10);
  EXPECT_GE(open_spot, 8);
  EXPECT_GE(patient_goals, 8);
  EXPECT_GT(patient_goals, at_once_goals);
}

}  // namespace
}  // namespace playmaker::scenarios
