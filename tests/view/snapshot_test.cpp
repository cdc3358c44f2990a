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
      // The path starts next to the robot in the vision frame (its attack frame turned back):
      // nearer the robot than the robot's mirror image, and within a frame or two of travel.
      const Vec2 first = plan.path_m.front();
      const Vec2 at = robot->pose.pos_m;
      if (at.norm() > 0.3) {
        EXPECT_LT((first - at).norm(), (first + at).norm());
      }
      EXPECT_LT((first - at).norm(), 0.5) << to_string(team.color) << " " << plan.id;
      ++paths;
    }
  }
  EXPECT_GT(paths, 0);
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
  EXPECT_EQ(j.at("teams").at(1).at("robots").size(), s.teams[1].robots.size());
  EXPECT_EQ(j.at("score").at("blue"), h_.sim().referee().score_blue);
  EXPECT_EQ(j.at("referee").at("command"), std::string(to_string(h_.sim().referee().command)));
  EXPECT_GT(j.at("timing").at("tick_p99_ms").get<double>(), 0.0);
  EXPECT_GE(j.at("timing").at("tick_p99_ms").get<double>(),
            j.at("timing").at("tick_p50_ms").get<double>());
  EXPECT_TRUE(j.at("teams").at(0).at("predicates").is_array());
}

}  // namespace
}  // namespace playmaker::app::view
