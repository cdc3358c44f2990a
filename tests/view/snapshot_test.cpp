// The live view's snapshot (src/app/view/snapshot.h) from a real simulated match: every robot,
// both teams' plays and traces in the vision frame, and the JSON the page reads.

#include "view/snapshot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>

#include "app_config.h"
#include "harness.h"
#include "match.h"
#include "playmaker/core/log.h"

namespace playmaker::app::view {
namespace {

constexpr std::array<TeamColor, 2> kBoth{TeamColor::kBlue, TeamColor::kYellow};

class SnapshotOfAMatch : public ::testing::Test {
 protected:
  SnapshotOfAMatch() : config_(load_app_config(default_config_path())), h_(config_, {.seed = 3}) {
    place_match_formation(h_, 5);
    for (const TeamColor c : kBoth) {
      h_.add_team(match_team(h_, c, 5), load_playbook_or_throw(config_.playbook, Logger::null()));
    }
  }
  AppConfig config_;
  Harness h_;
};

TEST_F(SnapshotOfAMatch, HoldsEveryRobotAndBothTeamsInTheVisionFrame) {
  h_.run(8.0);  // past the kickoff: both teams run plays and plan paths
  ViewSnapshot s;
  fill_snapshot(h_, kBoth, s);
  const sim::TruthState truth = h_.sim().truth();
  EXPECT_EQ(s.t_s, truth.t_s);
  ASSERT_EQ(s.robots.size(), 10u);
  EXPECT_EQ(s.ball_m, truth.ball.pos_m);
  ASSERT_EQ(s.teams.size(), 2u);
  int paths = 0;
  for (std::size_t t = 0; t < 2; ++t) {
    const ViewTeam& team = s.teams[t];
    const Controller& c = h_.controller(kBoth[t]);
    EXPECT_EQ(team.color, kBoth[t]);
    EXPECT_EQ(team.play, c.trace().play);
    EXPECT_EQ(team.defends_positive_x, c.flipped());
    EXPECT_EQ(team.robots.size(), c.trace().robots.size());
    EXPECT_GT(team.tick_s, 0.0);
    for (const ViewPlan& plan : team.robots) {
      if (plan.path_m.empty()) continue;
      const auto robot = std::find_if(s.robots.begin(), s.robots.end(), [&](const ViewRobot& r) {
        return r.team == team.color && r.id == plan.id;
      });
      ASSERT_NE(robot, s.robots.end());
      // The path's first waypoint after the robot is in the vision frame (its attack frame
      // turned back): nearer the robot than the robot's mirror image, and no farther from it
      // than its target is (a straight path's first waypoint is the target), give or take a
      // detour round an obstacle.
      const Vec2 first = plan.path_m.front();
      const Vec2 at = robot->pose.pos_m;
      if (at.norm() > 0.3) {
        EXPECT_LT((first - at).norm(), (first + at).norm());
      }
      const double to_target = plan.target_m ? (*plan.target_m - at).norm() : 0.0;
      EXPECT_LT((first - at).norm(), to_target + 0.5) << to_string(team.color) << " " << plan.id;
      ++paths;
    }
  }
  EXPECT_GT(paths, 0);
  for (std::size_t t = 0; t < 2; ++t) {
    const ViewTeam& team = s.teams[t];
    const Controller& c = h_.controller(kBoth[t]);
    EXPECT_EQ(team.weights.size(), c.strategy().playbook().entries.size());
    EXPECT_GT(team.play_elapsed_s, 0.0);
    ASSERT_TRUE(team.vision_age_s.has_value());
    EXPECT_GE(*team.vision_age_s, 0.0);
    EXPECT_LT(*team.vision_age_s, 0.1);
    int with_params = 0;
    for (const ViewPlan& plan : team.robots) {
      EXPECT_FALSE(plan.job.empty());
      EXPECT_FALSE(plan.status.empty());
      ASSERT_TRUE(plan.command.has_value()) << plan.id;
      ASSERT_TRUE(plan.vel_mps.has_value()) << plan.id;
      // The velocity the world model tracks, turned into the vision frame.
      const world::RobotState* r = c.world().find_us(plan.id);
      ASSERT_NE(r, nullptr);
      EXPECT_EQ(*plan.vel_mps, c.flipped() ? Vec2(-r->vel_mps) : r->vel_mps);
      if (!plan.params.empty()) ++with_params;
    }
    // The plays' tactics are called with parameters (a region, a role, a keyword, ...).
    EXPECT_GT(with_params, 0) << to_string(team.color) << " " << team.play;
  }
  // One team defends each half: exactly one of them is flipped.
  EXPECT_NE(s.teams[0].defends_positive_x, s.teams[1].defends_positive_x);
  EXPECT_FALSE(s.recent_tick_s.empty());
  EXPECT_LE(s.recent_tick_s.size(), kRecentTicks);
}

TEST_F(SnapshotOfAMatch, RefillsInPlace) {
  h_.run(2.0);
  ViewSnapshot s;
  fill_snapshot(h_, kBoth, s);
  h_.run(1.0);
  fill_snapshot(h_, kBoth, s);
  ViewSnapshot fresh;
  fill_snapshot(h_, kBoth, fresh);
  // Nothing of the earlier frame is left over, except what the tick times say.
  fresh.recent_tick_s = s.recent_tick_s;
  for (std::size_t t = 0; t < fresh.teams.size(); ++t) fresh.teams[t].tick_s = s.teams[t].tick_s;
  EXPECT_EQ(s, fresh);
}

TEST_F(SnapshotOfAMatch, JsonHasWhatThePageDraws) {
  h_.run(5.0);
  ViewSnapshot s;
  fill_snapshot(h_, kBoth, s);
  s.frame = 7;
  const nlohmann::json j = nlohmann::json::parse(to_json(s));
  EXPECT_EQ(j.at("frame"), 7);
  EXPECT_EQ(j.at("field").at("length").get<double>(), std::round(1000.0 * s.field.length_m));
  EXPECT_EQ(j.at("robots").size(), 10u);
  const nlohmann::json& r0 = j.at("robots").at(0);
  EXPECT_EQ(r0.at("x").get<double>(), std::round(1000.0 * s.robots[0].pose.pos_m.x()));
  EXPECT_EQ(j.at("teams").size(), 2u);
  EXPECT_EQ(j.at("teams").at(0).at("color"), "blue");
  EXPECT_EQ(j.at("teams").at(0).at("play"), s.teams[0].play);
  EXPECT_EQ(j.at("ball_height").get<double>(), 0.0);  // the 2002 robot does not chip
  s.ball_height_m = 0.25;                             // a chip in the air
  EXPECT_EQ(nlohmann::json::parse(to_json(s)).at("ball_height").get<double>(), 250.0);
  EXPECT_EQ(j.at("teams").at(1).at("robots").size(), s.teams[1].robots.size());
  EXPECT_EQ(j.at("score").at("blue"), h_.sim().referee().score_blue);
  EXPECT_EQ(j.at("referee").at("command"), std::string(to_string(h_.sim().referee().command)));
  EXPECT_GT(j.at("timing").at("tick_p99_ms").get<double>(), 0.0);
  EXPECT_GE(j.at("timing").at("tick_p99_ms").get<double>(),
            j.at("timing").at("tick_p50_ms").get<double>());
  EXPECT_TRUE(j.at("teams").at(0).at("predicates").is_array());
  const nlohmann::json& team = j.at("teams").at(0);
  EXPECT_EQ(team.at("weights").size(), s.teams[0].weights.size());
  EXPECT_EQ(team.at("weights").at(0).at("play"), s.teams[0].weights[0].play);
  EXPECT_TRUE(team.at("vision_age_ms").is_number());
  EXPECT_TRUE(team.at("play_elapsed_s").is_number());
  const nlohmann::json& robot = team.at("robots").at(0);
  for (const char* key : {"params", "job", "status", "plan", "vel", "command"}) {
    EXPECT_TRUE(robot.contains(key)) << key;
  }
  EXPECT_TRUE(robot.at("command").at("vel").is_array());
  EXPECT_EQ(j.at("sim_control"), false);
}

// `playmaker run --view`: what one controller's world model sees, in the vision frame.
TEST_F(SnapshotOfAMatch, OfACompetitionRunIsWhatTheControllerSees) {
  h_.run(5.0);
  const Controller& c = h_.controller(TeamColor::kYellow);
  const std::vector<float> ticks = {1e-4F, 2e-4F, 3e-4F};
  ViewSnapshot s;
  fill_snapshot(c, 5.0, ticks, s);
  EXPECT_EQ(s.t_s, 5.0);
  ASSERT_EQ(s.teams.size(), 1u);
  EXPECT_EQ(s.teams[0].color, TeamColor::kYellow);
  EXPECT_EQ(s.teams[0].play, c.trace().play);
  EXPECT_EQ(s.robots.size(), c.world().us.size() + c.world().them.size());
  // The tracked robots lie where the simulator has them, within tracking error.
  const sim::TruthState truth = h_.sim().truth();
  for (const ViewRobot& r : s.robots) {
    const auto t = std::find_if(truth.robots.begin(), truth.robots.end(),
                                [&](const auto& q) { return q.team == r.team && q.id == r.id; });
    ASSERT_NE(t, truth.robots.end());
    EXPECT_LT((t->pose.pos_m - r.pose.pos_m).norm(), 0.1) << to_string(r.team) << r.id;
  }
  EXPECT_LT((s.ball_m - truth.ball.pos_m).norm(), 0.2);
  EXPECT_EQ(s.score_blue, h_.sim().referee().score_blue);
  EXPECT_EQ(s.score_yellow, h_.sim().referee().score_yellow);
  EXPECT_EQ(s.recent_tick_s.size(), 3u);
}

}  // namespace
}  // namespace playmaker::app::view
