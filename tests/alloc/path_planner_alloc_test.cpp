// path_planner.h promises that plan() does not allocate once the planner has seen requests as
// large as the ones it gets: the controller plans for every robot every frame.

#include <gtest/gtest.h>

#include <vector>

#include "counting_new.h"
#include "playmaker/core/config.h"
#include "playmaker/core/random.h"
#include "playmaker/nav/path_planner.h"
#include "playmaker/nav/testing/random_scene.h"
#include "playmaker/source_tree.h"

namespace playmaker::nav {
namespace {

using playmaker::testing::CountAllocations;

TEST(CountAllocations, SeesOperatorNew) {
  // Called directly, not as a new-expression, so that the compiler may not elide the pair.
  const CountAllocations count;
  void* p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(count.count(), 1);
}

// The shipped configuration (what the controller runs) and the code's defaults (what the tests
// and benchmarks run: more retries, so more trees and gaps).
std::vector<ErrtConfig> configs() {
  auto node = config::Node::load_file(PLAYMAKER_SOURCE_DIR "/config/nav.yaml");
  auto errt = node.child("errt");
  ErrtConfig shipped;
  read(*errt, shipped);
  return {shipped, ErrtConfig{}};
}

// Each scene from its start, then twice from a little along the path found (the previous path
// reused or refreshed), as a robot's frames go.
struct Frames {
  std::vector<PlanRequest> first, next;
};

Frames frames(int scenes) {
  Rng rng(2026);
  PathPlanner probe;
  Frames f;
  for (int i = 0; i < scenes; ++i) {
    f.first.push_back(random_scene(RandomSceneSpec{}, rng));
    probe.clear_previous_path();
    const PlanResult r = probe.plan(f.first.back());
    f.next.push_back(f.first.back());
    if (r.waypoints.size() >= 2)
      f.next.back().start_m = r.waypoints[0] + 0.05 * (r.waypoints[1] - r.waypoints[0]);
  }
  return f;
}

void play(PathPlanner& planner, const Frames& f, PlanResult& result) {
  for (std::size_t i = 0; i < f.first.size(); ++i) {
    planner.clear_previous_path();
    planner.plan(f.first[i], result);
    planner.plan(f.next[i], result);
    planner.plan(f.next[i], result);
  }
}

TEST(PathPlannerAllocation, PlanDoesNotAllocateAfterWarmUp) {
  const Frames f = frames(200);
  for (const ErrtConfig& cfg : configs()) {
    PathPlanner planner(cfg, 7);
    PlanResult result;
    play(planner, f, result);  // warm-up: the largest requests are seen once
    const CountAllocations count;
    // Five more passes: other random trees, other path lengths, the same scenes.
    for (int pass = 0; pass < 5; ++pass) play(planner, f, result);
    EXPECT_EQ(count.count(), 0) << "over " << 5 * 3 * f.first.size() << " plans, quality_retries "
                                << cfg.quality_retries;
  }
}

TEST(PathPlannerAllocation, RepeatedFramesOfOneSceneDoNotAllocate) {
  const Frames f = frames(40);
  PathPlanner planner(configs().front(), 11);
  PlanResult result;
  for (std::size_t i = 0; i < f.first.size(); ++i) {
    planner.clear_previous_path();
    for (int k = 0; k < 3; ++k) planner.plan(f.first[i], result);  // warm-up on this scene
    const CountAllocations count;
    for (int k = 0; k < 100; ++k) planner.plan(k % 2 ? f.next[i] : f.first[i], result);
    ASSERT_EQ(count.count(), 0) << "scene " << i;
  }
}

}  // namespace
}  // namespace playmaker::nav
