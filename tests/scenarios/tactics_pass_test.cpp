// Issue 7 acceptance, tactics: a pass between two robots 1.5 m apart is received in >= 80 % of
// 100 seeds (pass <role> on one robot, receive_pass on the other), each tactic run through the
// match's own controller (app/harness.h: world model, ERRT, motion control) instead of the
// strategy.

#include <gtest/gtest.h>

#include "harness.h"
#include "playmaker/core/random.h"
#include "playmaker/play/ast.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

TEST(PassScenario, PassBetweenRobotsOneAndAHalfMetresApartIsReceivedInAtLeast80Of100Seeds) {
  const app::AppConfig config = default_app_config();
  int received = 0, completed = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    app::Harness loop(config, {.seed = seed, .referee = false});
    Rng rng(seed);
    // Passer and receiver 1.5 m apart on a random line through the middle of the field.
    const double a = rng.uniform(-kPi, kPi);
    const Vec2 mid{rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
    const Vec2 u = unit_vector(a);
    const Vec2 passer = mid - u * 0.75, receiver = mid + u * 0.75;
    loop.sim().add_robot(TeamColor::kBlue, 0, {passer, a + rng.uniform(-1.0, 1.0)});
    loop.sim().add_robot(TeamColor::kBlue, 1, {receiver, a + kPi + rng.uniform(-0.5, 0.5)});
    loop.add_team({.color = TeamColor::kBlue, .robot_ids = {0, 1}}, {});
    loop.run_tactic(TeamColor::kBlue, 0, make_tactic("pass", {role_param(1)}), 0);
    loop.run_tactic(TeamColor::kBlue, 1, make_tactic("receive_pass"), 1);
    // The ball near the passer, somewhere around it.
    loop.sim().place_ball(passer + unit_vector(a + rng.uniform(-1.5, 1.5)) * 0.2);
    bool got = false;
    for (int i = 0; i < 8 * 60 && !got; ++i) {
      loop.step();
      const auto r = loop.sim().robot(TeamColor::kBlue, 1);
      got = r && r->has_ball;
      if (const auto* res = loop.tactic_result(TeamColor::kBlue, 1))
        if (res->status == tactics::Status::kCompleted) ++completed, got = true;
    }
    received += got ? 1 : 0;
  }
  RecordProperty("received_of_100", received);
  std::printf("passes received: %d / 100\n", received);
  EXPECT_GE(received, 80);
}

}  // namespace
}  // namespace playmaker::scenarios
