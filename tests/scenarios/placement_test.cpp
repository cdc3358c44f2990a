// Ball placement in the simulator through the match's own controller (app/harness.h): our robot
// places the ball (place_ball, run by the executor in our BALL_PLACEMENT), our robots keep 0.5 m
// from the segment of their placement, and a short match with the auto-referee's robots'
// placements (RefereeConfig::placement: robots).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "harness.h"
#include "playmaker/core/config.h"
#include "playmaker/core/random.h"
#include "playmaker/source_tree.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

constexpr double kFrame_s = 1.0 / 60.0;

app::AppConfig with_field(const std::string& file) {
  app::AppConfig c = default_app_config();
  config::Node n =
      config::Node::load_file(std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config/fields" / file);
  read(n, c.field);
  return c;
}

// The placement as the rules judge it (and the auto-referee does): the ball within 0.15 m of the
// target, nearly still, no robot of the team within 0.05 m of it, for 0.5 s. The time it took, or
// nullopt when 30 s passed.
std::optional<double> placed_by(app::Harness& loop, TeamColor team, const Vec2& target,
                                double limit_s = 30.0) {
  const double radius = loop.config().robot.radius_m;
  const double ball_r = loop.config().sim.ball.radius_m;
  const double start_s = loop.sim().time_s();
  double ok_since = -1.0;
  while (loop.sim().time_s() - start_s < limit_s) {
    loop.step();
    if (std::getenv("PLACEMENT_DEBUG") && loop.sim().frame_number() % 60 == 0) {
      const auto& w = loop.world(team);
      std::printf("t %.1f ball %.2f %.2f phase %d owner %d us %zu\n", loop.sim().time_s(),
                  loop.sim().ball().pos_m.x(), loop.sim().ball().pos_m.y(),
                  static_cast<int>(w.game.phase), static_cast<int>(w.game.restart_owner),
                  w.us.size());
    }
    const sim::TruthState t = loop.sim().truth();
    bool ok = (t.ball.pos_m - target).norm() <= 0.15 && t.ball.vel_mps.norm() < 0.1;
    for (const auto& r : t.robots)
      if (r.team == team && (r.pose.pos_m - t.ball.pos_m).norm() - radius - ball_r < 0.05)
        ok = false;
    if (!ok) {
      ok_since = -1.0;
    } else if (ok_since < 0.0) {
      ok_since = loop.sim().time_s();
    } else if (loop.sim().time_s() - ok_since >= 0.5) {
      return loop.sim().time_s() - start_s;
    }
  }
  return std::nullopt;
}

// From the corner of their half to the free-kick spot 1.5 m along the touch line.
int corner_placements(const app::AppConfig& config, const char* name, int seeds) {
  const FieldGeometry& f = config.field;
  const double hl = f.half_length_m(), hw = f.half_width_m();
  int ok = 0;
  double worst_s = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    app::Harness loop(config, {.seed = static_cast<std::uint64_t>(seed), .referee = false});
    Rng rng(static_cast<std::uint64_t>(seed));
    const Vec2 ball{hl - 0.12, (seed % 2 ? 1.0 : -1.0) * (hw - 0.12)};
    const double dy = (hw - 0.2) - std::abs(ball.y());
    const Vec2 target{ball.x() - std::sqrt(1.5 * 1.5 - dy * dy),
                      (ball.y() > 0.0 ? 1.0 : -1.0) * (hw - 0.2)};
    for (int id = 0; id < 3; ++id) {
      loop.sim().add_robot(TeamColor::kBlue, id,
                           {{rng.uniform(-0.8 * hl, 0.5 * hl), rng.uniform(-0.8 * hw, 0.8 * hw)},
                            rng.uniform(-kPi, kPi)});
    }
    loop.add_team({.color = TeamColor::kBlue, .robot_ids = {0, 1, 2}}, {});
    loop.sim().place_ball(ball);
    loop.step();
    // The harness's own FORCE_START without a referee is command 1: the referee's first is
    // taken for a repeat of it.
    EXPECT_TRUE(loop.sim().issue_referee_command(RefereeCommand::kStop));
    EXPECT_TRUE(loop.sim().issue_referee_command(RefereeCommand::kBallPlacementBlue, target));
    const auto took = placed_by(loop, TeamColor::kBlue, target);
    if (took) {
      ++ok;
      worst_s = std::max(worst_s, *took);
    }
  }
  std::printf("%s: placed from the corner %d / %d (slowest %.1f s)\n", name, ok, seeds, worst_s);
  return ok;
}

TEST(PlacementScenario, OurRobotPlacesTheBallFromACornerOnThe2002Field) {
  const int seeds = 5;
  EXPECT_GE(corner_placements(default_app_config(), "2002 field", seeds), 4);  // >= 80 %
}

TEST(PlacementScenario, OurRobotPlacesTheBallFromACornerOnDivisionB) {
  const int seeds = 5;
  EXPECT_GE(corner_placements(with_field("div_b.yaml"), "Division B", seeds), 4);  // >= 80 %
}

double distance_to_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double u = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (p - (a + ab * u)).norm();
}

TEST(PlacementScenario, DuringTheirPlacementOurRobotsKeepHalfAMetreFromTheBallTargetSegment) {
  const app::AppConfig config = with_field("div_b.yaml");
  const double radius = config.robot.radius_m;
  double closest_m = std::numeric_limits<double>::infinity();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    app::Harness loop(config, {.seed = seed, .referee = false});
    Rng rng(seed);
    const Vec2 ball{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    const Vec2 target = ball + unit_vector(rng.uniform(-kPi, kPi)) * 1.5;
    // Our robots on and beside the segment, the goalie in goal.
    for (int id = 0; id < 5; ++id) {
      const Vec2 p = ball + (target - ball) * (0.2 * id) + Vec2(0.0, rng.uniform(-0.3, 0.3));
      loop.sim().add_robot(TeamColor::kBlue, id, {p, 0.0});
    }
    loop.sim().add_robot(TeamColor::kBlue, 5, {{-config.field.half_length_m() + 0.2, 0.0}, 0.0});
    loop.add_team({.color = TeamColor::kBlue, .robot_ids = {0, 1, 2, 3, 4, 5}, .goalie_id = 5}, {});
    loop.sim().place_ball(ball);
    loop.step();
    ASSERT_TRUE(loop.sim().issue_referee_command(RefereeCommand::kStop));  // as above
    ASSERT_TRUE(loop.sim().issue_referee_command(RefereeCommand::kBallPlacementYellow, target));
    for (int i = 0; i < static_cast<int>(5.0 / kFrame_s); ++i) {
      loop.step();
      if (i * kFrame_s < 2.0) continue;
      for (const auto& r : loop.sim().truth().robots) {
        const double d = distance_to_segment(ball, target, r.pose.pos_m) - radius;
        closest_m = std::min(closest_m, d);
      }
    }
  }
  std::printf("their placement: our closest body to the ball-target segment after 2 s: %.3f m\n",
              closest_m);
  // The rules' 0.5 m, less 1 cm of tracking noise.
  EXPECT_GE(closest_m, 0.49);
}

// Two halves of 60 s with main.plb on both sides and the auto-referee's robots' placements. On
// Division B: the 2002 field has its walls on the lines (boundary_width_m 0), so the ball never
// leaves it and nothing is ever placed there.
TEST(PlacementScenario, AMatchWithRobotsPlacementsPlacesMostBalls) {
  app::AppConfig config = with_field("div_b.yaml");
  config.sim.referee.placement = sim::PlacementMode::kRobots;
  config.sim.referee.half_length_s = 60.0;
  const play::Playbook pb = playbook_from_file("plays/main.plb");
  app::Harness h(config, {.seed = 3});
  app::place_match_formation(h, 5);
  h.add_team(app::match_team(h, TeamColor::kBlue, 5), pb);
  h.add_team(app::match_team(h, TeamColor::kYellow, 5), pb);
  while (!h.sim().match_over()) h.step();
  const sim::PlacementStats& s = h.sim().placement_stats();
  const int issued = s.blue.issued + s.yellow.issued;
  const int succeeded = s.blue.succeeded + s.yellow.succeeded;
  const int failed = s.blue.failed + s.yellow.failed;
  std::printf(
      "placements: blue %d issued, %d succeeded, %d failed (%.1f s max); yellow %d issued, %d "
      "succeeded, %d failed (%.1f s max); score %d-%d\n",
      s.blue.issued, s.blue.succeeded, s.blue.failed, s.blue.succeeded_time_max_s, s.yellow.issued,
      s.yellow.succeeded, s.yellow.failed, s.yellow.succeeded_time_max_s,
      h.sim().referee().score_blue, h.sim().referee().score_yellow);
  EXPECT_GT(issued, 0);
  EXPECT_GE(succeeded, 0.7 * (succeeded + failed));
}

}  // namespace
}  // namespace playmaker::scenarios
