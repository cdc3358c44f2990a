// Issue 7 acceptance, through the real stack (app/harness.h, as `playmaker sim` plays): a pass
// between two robots 1.5 m apart is received in >= 80 % of 100 seeds.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "harness.h"
#include "playmaker/core/random.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

const char* kPassPlay =
    "PLAY Test Pass\n"
    "ROLE 1\n\tpass 1\n\tstop\n\tnone\n"
    "ROLE 2\n\tposition_for_pass {C {0 0} 0}\n\treceive_pass\n\tnone\n";

// Passer at `a` behind the ball, receiver 1.5 m away; received when the receiver holds the ball
// on its dribbler, or it lies still at the receiver's front.
bool pass_once(const app::AppConfig& config, std::uint64_t seed) {
  app::Harness loop(config, {.seed = seed, .referee = false});
  Rng rng(seed * 15485863);
  const double dir = rng.uniform(-kPi, kPi);
  const Vec2 mid{rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2)};
  const Vec2 a = mid - unit_vector(dir) * 0.75;
  const Vec2 b = mid + unit_vector(dir) * 0.75;
  const Vec2 ball = a + unit_vector(dir) * 0.13;
  loop.sim().add_robot(TeamColor::kBlue, 0, {a, dir + rng.uniform(-0.3, 0.3)});
  loop.sim().add_robot(TeamColor::kBlue, 1, {b, dir + kPi + rng.uniform(-0.3, 0.3)});
  // The receiver's region is its own spot: it waits where it stands.
  std::string play = kPassPlay;
  const std::string spot = "{C {" + std::to_string(static_cast<int>(b.x() * 1000.0)) + " " +
                           std::to_string(static_cast<int>(b.y() * 1000.0)) + "} 50}";
  play.replace(play.find("{C {0 0} 0}"), 11, spot);
  loop.add_team({.color = TeamColor::kBlue, .robot_ids = {0, 1}, .defends_positive_x = false},
                playbook_from_text({play}));
  loop.sim().place_ball(ball);
  const bool verbose = std::getenv("PLAYMAKER_SCENARIO_VERBOSE") != nullptr;
  for (int i = 0; i < 6 * 60; ++i) {
    loop.step();
    const auto receiver = loop.sim().robot(TeamColor::kBlue, 1);
    const auto passer = loop.sim().robot(TeamColor::kBlue, 0);
    const auto b_now = loop.sim().ball();
    if (verbose && i % 6 == 0) {
      std::printf("seed %llu f%3d ball (%.2f %.2f) v %.2f | P (%.2f %.2f %.2f) R (%.2f %.2f %.2f)",
                  static_cast<unsigned long long>(seed), i, b_now.pos_m.x(), b_now.pos_m.y(),
                  b_now.vel_mps.norm(), passer->pose.pos_m.x(), passer->pose.pos_m.y(),
                  passer->pose.theta_rad, receiver->pose.pos_m.x(), receiver->pose.pos_m.y(),
                  receiver->pose.theta_rad);
      for (const auto& r : loop.controller(TeamColor::kBlue).trace().robots)
        std::printf(" | %d %s plan%d tgt(%.2f %.2f %.2f) k%.1f d%.1f", r.id, r.tactic.c_str(),
                    static_cast<int>(r.plan), r.intent.target.pos_m.x(), r.intent.target.pos_m.y(),
                    r.intent.target.theta_rad, r.intent.kick_speed_mps, r.intent.dribbler);
      std::printf(" play=%s\n", loop.controller(TeamColor::kBlue).trace().play.c_str());
    }
    if (receiver->has_ball) return true;
    if ((b_now.pos_m - receiver->pose.pos_m).norm() < 0.15 && b_now.vel_mps.norm() < 0.3)
      return true;
  }
  if (verbose) std::printf("seed %llu FAILED\n", static_cast<unsigned long long>(seed));
  return false;
}

// Run one seed with PLAYMAKER_PASS_SEED=N (and PLAYMAKER_SCENARIO_VERBOSE=1 to see every tenth
// of a second of it).
TEST(StackPass, PassOverOneAndAHalfMetresReceivedInAtLeast80Of100Seeds) {
  app::AppConfig config = default_app_config();
  // The far goal is empty and 1.5-2.5 m away, so the executor's opportunism (a shot the passer
  // can take within 0.5 s replaces its tactic, as in a game) would shoot instead of passing in
  // most seeds: with it on, 56 of 100 passes. This test is about the pass.
  config.strategy.executor.opportunism = false;
  const char* only = std::getenv("PLAYMAKER_PASS_SEED");
  if (only != nullptr) {
    EXPECT_TRUE(pass_once(config, std::strtoull(only, nullptr, 10)));
    return;
  }
  int received = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) received += pass_once(config, seed) ? 1 : 0;
  RecordProperty("received_of_100", received);
  std::printf("pass over 1.5 m: received %d / 100\n", received);
  EXPECT_GE(received, 80);
}

}  // namespace
}  // namespace playmaker::scenarios
