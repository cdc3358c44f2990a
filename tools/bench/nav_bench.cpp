#include <benchmark/benchmark.h>

#include <filesystem>
#include <vector>

#include "playmaker/core/field.h"
#include "playmaker/core/random.h"
#include "playmaker/nav/path_planner.h"
#include "playmaker/nav/testing/random_scene.h"
#include "playmaker/source_tree.h"

namespace playmaker {
namespace {

// Random scenes on the F180 field, each with 10 robots (moving at up to 1 m/s, their circles
// grown by their speed), the two defense areas and the goals: the test's scenes.
std::vector<nav::PlanRequest> scenes(bool blocked_only,
                                     const nav::RandomSceneSpec& spec = nav::RandomSceneSpec{}) {
  Rng rng(2026);
  nav::PathPlanner probe;
  std::vector<nav::PlanRequest> out;
  while (out.size() < 1024) {
    nav::PlanRequest req = nav::random_scene(spec, rng);
    probe.clear_previous_path();
    if (blocked_only && probe.plan(req).status == nav::PlanStatus::kStraight) continue;
    out.push_back(std::move(req));
  }
  return out;
}

// One fresh plan (the previous path forgotten, the waypoint cache warm as between frames). The
// `10obstacles` case keeps only scenes whose straight line is blocked, so that ERRT really runs;
// `10obstacles_any` is every scene (56 % straight lines), the cost of a typical call.
void BM_ErrtPlan(benchmark::State& state, bool blocked_only) {
  const std::vector<nav::PlanRequest> reqs = scenes(blocked_only);
  nav::PathPlanner planner(nav::ErrtConfig{}, 7);
  nav::PlanResult result;
  std::size_t i = 0;
  for (auto _ : state) {
    planner.clear_previous_path();
    planner.plan(reqs[i++ & 1023], result);
    benchmark::DoNotOptimize(result.waypoints.data());
  }
}
BENCHMARK_CAPTURE(BM_ErrtPlan, 10obstacles, true);
BENCHMARK_CAPTURE(BM_ErrtPlan, 10obstacles_any, false);

// Division A: 22 robots on the 12 x 9 m field (config/fields/div_a.yaml's sizes), moving at up to
// 3 m/s, the scenes whose straight line is blocked.
void BM_ErrtPlan22(benchmark::State& state) {
  nav::RandomSceneSpec spec;
  spec.field = load_field(std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config/fields/div_a.yaml");
  spec.robots = 22;
  spec.max_obstacle_speed_mps = 3.0;
  const std::vector<nav::PlanRequest> reqs = scenes(true, spec);
  nav::PathPlanner planner(nav::ErrtConfig{}, 7);
  nav::PlanResult result;
  std::size_t i = 0;
  for (auto _ : state) {
    planner.clear_previous_path();
    planner.plan(reqs[i++ & 1023], result);
    benchmark::DoNotOptimize(result.waypoints.data());
  }
}
BENCHMARK(BM_ErrtPlan22)->Name("BM_ErrtPlan/22obstacles");

// The frame-to-frame case: the same scene again from a little further along the path, so the
// previous path is checked and kept.
void BM_ErrtReplan(benchmark::State& state) {
  const std::vector<nav::PlanRequest> reqs = scenes(true);
  nav::PathPlanner planner(nav::ErrtConfig{}, 7);
  nav::PlanResult result;
  std::vector<nav::PlanRequest> next(reqs.size());
  std::vector<nav::PathPlanner> planners;
  for (std::size_t k = 0; k < 64; ++k) {
    planners.push_back(planner);
    const nav::PlanResult first = planners.back().plan(reqs[k]);
    next[k] = reqs[k];
    if (first.waypoints.size() >= 2)
      next[k].start_m = first.waypoints[0] + 0.02 * (first.waypoints[1] - first.waypoints[0]);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 63;
    planners[k].plan(next[k], result);
    benchmark::DoNotOptimize(result.waypoints.data());
  }
}
BENCHMARK(BM_ErrtReplan);

}  // namespace
}  // namespace playmaker
