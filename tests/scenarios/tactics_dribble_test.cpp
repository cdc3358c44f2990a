// The capture and dribble skills in the simulator: steal takes a still ball onto the dribbler;
// dribble_to_position carries it to a point (Completed within 20 mm); dribble_to_shoot carries it
// to where the goal is open (o_dribble_shoot's first step), in the tactics' minimal loop.

#include <gtest/gtest.h>

#include <cstdio>

#include "playmaker/exec/play_executor.h"
#include "playmaker/play/ast.h"
#include "playmaker/tactics/evaluation.h"
#include "support/tactic_loop.h"

namespace playmaker::scenarios {
namespace {

sim::SimConfig quiet_sim() {
  sim::SimConfig c;
  c.referee.enabled = false;
  c.referee.start_with_kickoff = false;
  return c;
}

// Steps until blue robot `id`'s tactic reports Completed, for at most `seconds`; whether it did.
bool run_until_completed(TacticLoop& loop, int id, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 60); ++i) {
    loop.step();
    const auto* r = loop.result(TeamColor::kBlue, id);
    if (r && r->status == tactics::Status::kCompleted) return true;
  }
  return false;
}

TEST(DribbleScenario, StealThenDribbleToAPositionCompletes) {
  const FieldGeometry field;
  const RobotModel robot;
  int captured = 0, arrived = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    TacticLoop loop(quiet_sim(), field, robot, seed,
                    tactics::load_tactics_config(tactics::default_tactics_folder(), robot));
    Rng rng(seed);
    const Vec2 ball{rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
    const Vec2 start = ball + unit_vector(rng.uniform(-kPi, kPi)) * rng.uniform(0.3, 0.6);
    play::TacticCall steal;
    steal.name = "steal";
    loop.add(TeamColor::kBlue, 0, {start, rng.uniform(-kPi, kPi)}, tactics::make_tactic(steal));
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
    loop.set_tactic(TeamColor::kBlue, 0, tactics::make_tactic(drib));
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
  const FieldGeometry field;
  const RobotModel robot;
  const tactics::TacticsConfig tcfg =
      tactics::load_tactics_config(tactics::default_tactics_folder(), robot);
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
      TacticLoop loop(quiet_sim(), field, robot, seed, tcfg);
      loop.add(TeamColor::kBlue, 0, {start, 0.0}, tactics::make_tactic(patient ? dribble : shoot));
      loop.add(TeamColor::kYellow, 4, {{1.3, 0.0}, kPi}, nullptr);
      loop.add(TeamColor::kYellow, 1, {{1.0, 0.15}, kPi}, nullptr);
      loop.add(TeamColor::kYellow, 2, {{1.0, -0.15}, kPi}, nullptr);
      loop.sim().place_ball(ball);
      // How open their goal is from `p`, past every robot but ours, as the shot sees it.
      auto open_from = [&](const Vec2& p) {
        const auto obs = tactics::robot_obstacles(
            loop.world(TeamColor::kBlue), robot.radius_m + tcfg.shoot.aim_obstacle_margin_m, 0);
        return tactics::open_angle_rad(p, goal, obs.view());
      };
      loop.step();
      if (!patient && open_from(ball) < 0.02) ++closed_at_start;
      if (patient) {
        if (!run_until_completed(loop, 0, 10.0)) continue;
        if (open_from(loop.sim().ball().pos_m) >= 0.05) ++open_spot;
        loop.set_tactic(TeamColor::kBlue, 0, tactics::make_tactic(shoot));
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
