#include "playmaker/nav/path_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "playmaker/nav/obstacles.h"
#include "playmaker/nav/path_check.h"
#include "playmaker/nav/testing/random_scene.h"
#include "playmaker/source_tree.h"
#include "visibility_graph.h"

namespace playmaker::nav {
namespace {

PlanRequest empty_field() {
  PlanRequest req;
  req.bounds = FieldGeometry{}.walled_area();
  req.robot_radius_m = 0.09;
  return req;
}

// The acceptance test: on 10,000 random feasible scenes with 10 robots (plus the two
// defense areas and goals), ERRT finds a path in >= 99 %, every path is collision-free, and none
// is longer than 1.3 x the visibility-graph shortest path.
TEST(PathPlanner, RandomScenesFindShortCollisionFreePaths) {
  constexpr int kScenes = 10000;
  Rng rng(2026);
  PathPlanner planner(ErrtConfig{}, 7);
  RandomSceneSpec spec;
  int feasible = 0, found = 0, straight = 0, worse_than_1_1 = 0;
  double worst_ratio = 0.0;
  for (int i = 0; i < kScenes; ++i) {
    const PlanRequest req = random_scene(spec, rng);
    const auto best = testing::shortest_path(req);
    ASSERT_TRUE(!best || first_collision(req, best->waypoints) == -1) << "scene " << i;
    // Scenes are unrelated: the previous scene's path is not this robot's path any more (the
    // waypoint cache is kept, as the paper does between frames).
    planner.clear_previous_path();
    const PlanResult res = planner.plan(req);
    // Never through an obstacle, found or not.
    ASSERT_EQ(first_collision(req, res.waypoints), -1) << "scene " << i;
    ASSERT_FALSE(res.start_in_obstacle);
    ASSERT_FALSE(res.goal_moved);
    if (!best) continue;
    ++feasible;
    if (!res.found) continue;
    ++found;
    straight += res.status == PlanStatus::kStraight;
    ASSERT_LT((res.waypoints.back() - req.goal_m).norm(), 1e-9);
    const double ratio = res.length_m / std::max(best->length_m, 1e-9);
    worst_ratio = std::max(worst_ratio, ratio);
    worse_than_1_1 += ratio > 1.1;
    EXPECT_LE(ratio, 1.3) << "scene " << i << ": " << res.length_m << " m vs " << best->length_m;
  }
  std::printf("feasible %d/%d, found %d (%.2f %%), straight %d, worst ratio %.3f, >1.1: %d\n",
              feasible, kScenes, found, 100.0 * found / feasible, straight, worst_ratio,
              worse_than_1_1);
  EXPECT_GE(found, 0.99 * feasible);
  EXPECT_GT(feasible, 0.9 * kScenes);
}

TEST(PathPlanner, TakesTheStraightLineWhenFree) {
  PlanRequest req = empty_field();
  req.start_m = {-1.0, 0.0};
  req.goal_m = {1.0, 0.5};
  req.circles.push_back({{0.0, -0.6}, 0.09});
  PathPlanner planner;
  const PlanResult res = planner.plan(req);
  EXPECT_TRUE(res.found);
  EXPECT_EQ(res.status, PlanStatus::kStraight);
  ASSERT_EQ(res.waypoints.size(), 2u);
  EXPECT_EQ(res.waypoints[1], req.goal_m);
  EXPECT_EQ(res.nodes, 0);
}

TEST(PathPlanner, GoesAroundAnObstacle) {
  PlanRequest req = empty_field();
  req.start_m = {-1.0, 0.0};
  req.goal_m = {1.0, 0.0};
  req.circles.push_back({{0.0, 0.0}, 0.3});
  PathPlanner planner;
  const PlanResult res = planner.plan(req);
  ASSERT_TRUE(res.found);
  EXPECT_EQ(res.status, PlanStatus::kPlanned);
  EXPECT_EQ(first_collision(req, res.waypoints), -1);
  EXPECT_LE(res.length_m, 1.3 * testing::shortest_path(req)->length_m);
}

TEST(PathPlanner, LeavesAnObstacleByTheShortestWay) {
  PlanRequest req = empty_field();
  req.circles.push_back({{0.0, 0.0}, 0.09});
  req.start_m = {0.05, 0.0};  // inside: 0.05 from the centre, 0.18 needed
  req.goal_m = {1.0, 0.0};
  req.circles.push_back({{0.6, 0.0}, 0.09});  // and something to go around afterwards
  PathPlanner planner;
  const PlanResult res = planner.plan(req);
  ASSERT_TRUE(res.found);
  EXPECT_TRUE(res.start_in_obstacle);
  ASSERT_GE(res.waypoints.size(), 3u);
  // Straight out along the radius, just beyond 0.18 m from the centre.
  EXPECT_NEAR(res.waypoints[1].x(), 0.18, 2e-3);
  EXPECT_NEAR(res.waypoints[1].y(), 0.0, 1e-9);
  EXPECT_EQ(first_collision(req, res.waypoints, 1), -1);
}

TEST(PathPlanner, LeavesADefenseAreaAndTheWall) {
  const FieldGeometry field;
  PlanRequest req;
  req.robot_radius_m = 0.09;
  add_field_obstacles(field, FieldRules{}, ObstacleConfig{}, req);
  req.start_m = {-1.3, 0.05};  // deep in our defense area
  req.goal_m = {0.0, 0.0};
  PathPlanner planner;
  PlanResult res = planner.plan(req);
  ASSERT_TRUE(res.found);
  EXPECT_TRUE(res.start_in_obstacle);
  EXPECT_EQ(first_collision(req, res.waypoints, 1), -1);
  // Out through the nearest side: the area ends 0.225 m from the goal line, plus margins.
  EXPECT_GT(res.waypoints[1].x(), -1.4 + 0.225 + 0.02 + 0.09);
  EXPECT_NEAR(res.waypoints[1].y(), 0.05, 1e-9);

  req.start_m = {0.5, 1.19};  // against the wall
  res = planner.plan(req);
  EXPECT_TRUE(res.start_in_obstacle);
  EXPECT_NEAR(res.waypoints[1].x(), 0.5, 1e-9);
  EXPECT_EQ(first_collision(req, res.waypoints, 1), -1);
}

TEST(PathPlanner, MovesAGoalInsideAnObstacleToTheNearestFreePoint) {
  PlanRequest req = empty_field();
  req.start_m = {-1.0, 0.0};
  req.goal_m = {0.5, 0.1};
  req.circles.push_back({{0.5, 0.0}, 0.1});
  PathPlanner planner;
  const PlanResult res = planner.plan(req);
  ASSERT_TRUE(res.found);
  EXPECT_TRUE(res.goal_moved);
  EXPECT_NEAR((res.goal_m - Vec2(0.5, 0.0)).norm(), 0.19, 2e-3);
  EXPECT_NEAR(res.goal_m.x(), 0.5, 1e-9);
  EXPECT_GT(res.goal_m.y(), 0.0);
  EXPECT_EQ(res.waypoints.back(), res.goal_m);
  EXPECT_EQ(first_collision(req, res.waypoints), -1);
}

// A ring of robots, with gaps too narrow for a robot, around `center`.
void add_ring(PlanRequest& req, const Vec2& center, double ring_radius_m) {
  for (int k = 0; k < 16; ++k)
    req.circles.push_back({center + ring_radius_m * unit_vector(2 * kPi * k / 16), 0.09});
}

TEST(PathPlanner, UnreachableGoalGivesAPartialPathThatGetsCloser) {
  PlanRequest req = empty_field();
  req.start_m = {-1.0, 0.0};
  req.goal_m = {0.6, 0.0};
  add_ring(req, req.goal_m, 0.45);
  PathPlanner planner;
  const PlanResult res = planner.plan(req);
  EXPECT_FALSE(res.found);
  EXPECT_EQ(res.status, PlanStatus::kPartial);
  EXPECT_EQ(first_collision(req, res.waypoints), -1);
  EXPECT_LT((res.waypoints.back() - req.goal_m).norm(), 0.5 * (req.start_m - req.goal_m).norm());
  EXPECT_GT(res.nodes, 0);
}

// An unreachable goal that stays put is searched for again only every failed_goal_replan_frames
// frames; in between the planner follows the partial path it found (no tree: 0 nodes), and a
// goal that moves more than failed_goal_hold_m is searched for at once.
TEST(PathPlanner, AnUnreachableGoalIsNotSearchedForEveryFrame) {
  PlanRequest req = empty_field();
  req.start_m = {-1.0, 0.0};
  req.goal_m = {0.6, 0.0};
  add_ring(req, req.goal_m, 0.45);
  ErrtConfig cfg;
  cfg.failed_goal_replan_frames = 4;
  PathPlanner planner(cfg);
  const PlanResult first = planner.plan(req);
  ASSERT_EQ(first.status, PlanStatus::kPartial);
  EXPECT_GT(first.nodes, 0);
  for (int frame = 1; frame < 4; ++frame) {
    req.start_m.x() += 0.01;  // the robot follows the partial path
    const PlanResult held = planner.plan(req);
    EXPECT_EQ(held.status, PlanStatus::kPartial) << frame;
    EXPECT_EQ(held.nodes, 0) << frame;
    EXPECT_EQ(first_collision(req, held.waypoints), -1) << frame;
    EXPECT_EQ(held.waypoints.back(), first.waypoints.back()) << frame;
  }
  EXPECT_GT(planner.plan(req).nodes, 0);  // the 4th frame searches again
  EXPECT_EQ(planner.plan(req).nodes, 0);
  req.goal_m.y() += 0.05;  // moved: at once
  EXPECT_GT(planner.plan(req).nodes, 0);

  cfg.failed_goal_replan_frames = 1;  // every frame, as the paper's ERRT
  PathPlanner every(cfg);
  for (int frame = 0; frame < 3; ++frame) EXPECT_GT(every.plan(req).nodes, 0) << frame;
}

TEST(PathPlanner, EnclosedStartStops) {
  PlanRequest req = empty_field();
  req.start_m = {0.0, 0.0};
  req.goal_m = {1.0, 0.0};
  // The ring touches the start's free area so closely that no step leaves it.
  add_ring(req, req.start_m, 0.2);
  PathPlanner planner;
  const PlanResult res = planner.plan(req);
  EXPECT_FALSE(res.found);
  EXPECT_EQ(first_collision(req, res.waypoints), -1);
  if (res.status == PlanStatus::kStopped) {
    EXPECT_EQ(res.waypoints.size(), 1u);
  } else {
    EXPECT_EQ(res.status, PlanStatus::kPartial);
    EXPECT_LT((res.waypoints.back() - req.start_m).norm(), 0.2);
  }
}

TEST(PathPlanner, BadInputStops) {
  PlanRequest req = empty_field();
  req.start_m = {0.0, 0.0};
  req.goal_m = {std::nan(""), 0.0};
  PathPlanner planner;
  PlanResult res = planner.plan(req);
  EXPECT_FALSE(res.found);
  EXPECT_EQ(res.status, PlanStatus::kStopped);
  ASSERT_EQ(res.waypoints.size(), 1u);
  req.goal_m = {1.0, 0.0};
  req.bounds = {{0.0, 0.0}, {0.1, 0.1}};  // smaller than the robot
  res = planner.plan(req);
  EXPECT_EQ(res.status, PlanStatus::kStopped);
}

TEST(PathPlanner, SameSeedRepeatsExactly) {
  RandomSceneSpec spec;
  PathPlanner a(ErrtConfig{}, 42), b(ErrtConfig{}, 42), c(ErrtConfig{}, 43);
  Rng rng(5);
  int differs = 0;
  for (int i = 0; i < 300; ++i) {
    const PlanRequest req = random_scene(spec, rng);
    const PlanResult ra = a.plan(req), rb = b.plan(req), rc = c.plan(req);
    ASSERT_EQ(ra, rb) << "scene " << i;
    differs += !(ra == rc);
  }
  EXPECT_GT(differs, 0);
  // A copy continues the same sequence.
  PathPlanner d = a;
  const PlanRequest req = random_scene(spec, rng);
  EXPECT_EQ(a.plan(req), d.plan(req));
}

TEST(PathPlanner, KeepsThePreviousPathWhileItIsFree) {
  PlanRequest req = empty_field();
  req.start_m = {-1.0, 0.0};
  req.goal_m = {1.0, 0.0};
  req.circles.push_back({{0.0, 0.0}, 0.3});
  ErrtConfig cfg;
  cfg.refresh_period_frames = 0;
  PathPlanner planner(cfg);
  const PlanResult first = planner.plan(req);
  ASSERT_EQ(first.status, PlanStatus::kPlanned);
  // A little way along the first segment, the goal jittering by a centimetre.
  req.start_m = first.waypoints[0] + 0.1 * (first.waypoints[1] - first.waypoints[0]);
  req.goal_m = {1.0, 0.01};
  const PlanResult second = planner.plan(req);
  EXPECT_EQ(second.status, PlanStatus::kReused);
  EXPECT_EQ(second.nodes, 0);
  EXPECT_EQ(first_collision(req, second.waypoints), -1);
  ASSERT_EQ(second.waypoints.size(), first.waypoints.size());
  for (std::size_t i = 1; i + 1 < first.waypoints.size(); ++i)
    EXPECT_EQ(second.waypoints[i], first.waypoints[i]);
  EXPECT_EQ(second.waypoints.back(), req.goal_m);
  // An obstacle moving onto the path forces a new plan.
  req.circles.push_back({0.5 * (second.waypoints[1] + second.waypoints[2]), 0.1});
  const PlanResult third = planner.plan(req);
  EXPECT_NE(third.status, PlanStatus::kReused);
  EXPECT_EQ(first_collision(req, third.waypoints), -1);
}

TEST(PathPlanner, FillsTheWaypointCache) {
  ErrtConfig cfg;
  cfg.waypoint_cache_size = 20;
  PathPlanner planner(cfg, 3);
  Rng rng(9);
  for (int i = 0; i < 200; ++i) (void)planner.plan(random_scene(RandomSceneSpec{}, rng));
  EXPECT_EQ(planner.waypoint_cache().size(), 20u);
}

TEST(FieldObstacles, FieldRobotsAvoidBothDefenseAreasTheGoalieOnlyTheirs) {
  const FieldGeometry field;
  const ObstacleConfig ocfg;
  PlanRequest req;
  req.robot_radius_m = 0.09;
  add_field_obstacles(field, FieldRules{}, ocfg, req);
  // From one side of our defense area to the other: around it, never touching it.
  req.start_m = {-1.2, -0.8};
  req.goal_m = {-1.2, 0.8};
  PathPlanner planner;
  PlanResult res = planner.plan(req);
  ASSERT_TRUE(res.found);
  for (std::size_t i = 0; i + 1 < res.waypoints.size(); ++i) {
    const Segment s{res.waypoints[i], res.waypoints[i + 1]};
    EXPECT_GE(distance(field.our_defense_area(), s), 0.09);
  }
  EXPECT_EQ(first_collision(req, res.waypoints), -1);

  PlanRequest goalie;
  goalie.robot_radius_m = 0.09;
  add_field_obstacles(field, FieldRules{.is_goalie = true}, ocfg, goalie);
  goalie.start_m = {-1.2, -0.2};
  goalie.goal_m = {-1.25, 0.2};
  res = planner.plan(goalie);
  EXPECT_TRUE(res.found);
  EXPECT_EQ(res.status, PlanStatus::kStraight);
  goalie.goal_m = {1.25, 0.0};  // their defense area: moved out of it
  res = planner.plan(goalie);
  EXPECT_TRUE(res.goal_moved);
  EXPECT_GE(distance(field.their_defense_area(), res.goal_m), 0.09);
}

TEST(FieldObstacles, FasterRobotsAreBigger) {
  const ObstacleConfig cfg;
  EXPECT_DOUBLE_EQ(robot_obstacle({0, 0}, {0, 0}, 0.09, cfg).radius_m, 0.09);
  EXPECT_DOUBLE_EQ(robot_obstacle({0, 0}, {1, 0}, 0.09, cfg).radius_m, 0.09 + 0.05);
  EXPECT_DOUBLE_EQ(robot_obstacle({0, 0}, {10, 0}, 0.09, cfg).radius_m, 0.09 + 0.1);
}

TEST(ErrtConfig, ReadsTheShippedFileWithThePaperDefaults) {
  auto node = config::Node::load_file(PLAYMAKER_SOURCE_DIR "/config/nav.yaml");
  auto errt = node.child("errt");
  ASSERT_TRUE(errt);
  ErrtConfig cfg;
  read(*errt, cfg);
  // The paper's ERRT numbers are the shipped ones; only the retry budget is cut for play (the
  // file says why).
  ErrtConfig expected;
  expected.retry_extend_attempts = 400;
  expected.quality_retries = 1;
  expected.failure_retries = 1;
  expected.failed_goal_replan_frames = 6;  // ours; the paper searched every frame
  EXPECT_EQ(cfg, expected);
  EXPECT_EQ(cfg.max_nodes, 400);
  EXPECT_EQ(cfg.waypoint_cache_size, 100);
  EXPECT_DOUBLE_EQ(cfg.p_goal, 0.15);
  EXPECT_DOUBLE_EQ(cfg.p_waypoint, 0.75);
  EXPECT_DOUBLE_EQ(cfg.step_m, 0.1);
  auto obstacles = node.child("obstacles");
  ASSERT_TRUE(obstacles);
  ObstacleConfig ocfg;
  read(*obstacles, ocfg);
  EXPECT_EQ(ocfg, ObstacleConfig{});
  node.finish();
}

TEST(ErrtConfig, ReadsTheRetriesSamplerMix) {
  auto node = config::Node::load_string(
      "p_gap: 0.3\np_boundary: 0.6\nboundary_offset_steps: 1.0\nmax_gap_m: 0.2\n"
      "max_idle_attempts: 80\nmax_idle_attempts_informed: 40\n",
      "nav.yaml");
  ErrtConfig cfg;
  read(node, cfg);
  EXPECT_DOUBLE_EQ(cfg.p_gap, 0.3);
  EXPECT_DOUBLE_EQ(cfg.p_boundary, 0.6);
  EXPECT_DOUBLE_EQ(cfg.boundary_offset_steps, 1.0);
  EXPECT_DOUBLE_EQ(cfg.max_gap_m, 0.2);
  EXPECT_EQ(cfg.max_idle_attempts, 80);
  EXPECT_EQ(cfg.max_idle_attempts_informed, 40);
}

TEST(ErrtConfig, RejectsProbabilitiesAboveOne) {
  auto node = config::Node::load_string("p_goal: 0.5\np_waypoint: 0.75\n", "nav.yaml");
  ErrtConfig cfg;
  EXPECT_THROW(read(node, cfg), config::ConfigError);
}

}  // namespace
}  // namespace playmaker::nav
