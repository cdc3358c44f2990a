// Issue 17, a known weak spot: two robots pinning a ball against the wall. The ball lies still
// against a side wall of the 2002 field, a blue robot running `shoot A` (it attacks +x) and a
// yellow one going for the same ball through its own controller and a one-play playbook
// (active_def), each 0.3-0.6 m from the ball on its own side of it along the wall, so that they
// meet at the ball with the wall beside them. Over 100 seeds a trial ends when the ball is 0.3 m
// from the wall (got out, by the team that touched it last) or after 8 s with it still there
// (pinned).
//
// As shipped: 26 of 100 blue got out (in 3.2 s on average), yellow 29, and 45 were still pinned
// after 8 s: the ball on the wall leaves each robot only kick lines with a component into the
// wall (BallSkill's reachable_dir), the two contact points lie 0.10-0.13 m apart, nearer than two
// bodies, and both robots jam there body to body, each 3-5 cm short of its own. And a robot that
// got the ball without a kick to make (active_def's steal in their half) holds it on the dribbler
// facing the wall: pinned by one robot. With capture.wall_yield_s and wall_back_out on (the
// second half of the test), the robot farther from the ball stands back behind its approach
// point for 1 s after 0.3 s jammed, and a ball held facing a wall, still for 0.5 s, is backed
// out with as in a corner: 1 of 100 still pinned, blue 34 (2.9 s), yellow 65 (yellow's steal
// holds the ball and backs out with it, which counts as yellow's). They are off in
// tactics/capture.yaml: with them main.plb no longer beat the press over 40 matches (the file
// says by how much). Tried before and not kept: the corner's back-out for every ball on a wall
// with an opponent within 0.3 m, kicks too (71 pinned: both robots went at it facing the wall side
// by side and pushed it along the wall).
//
// Run one seed with PLAYMAKER_PINNED_SEED=N (PLAYMAKER_PINNED_REMEDIES=1: with them;
// PLAYMAKER_SCENARIO_VERBOSE=1 prints every tenth of a second of it).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "harness.h"
#include "playmaker/core/random.h"
#include "playmaker/play/ast.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

const char* kGoForTheBallPlay =
    "PLAY Test Go For The Ball\n"
    "ROLE 1\n\tactive_def\n\tnone\n";

enum class Outcome { kBlueOut, kYellowOut, kPinned };

constexpr double kOutM = 0.3;  // the ball this far from the wall is out of the pin
constexpr double kTrialS = 8.0;

struct Trial {
  Outcome outcome = Outcome::kPinned;
  double at_s = kTrialS;
};

Trial pinned_once(const app::AppConfig& config, std::uint64_t seed, bool verbose) {
  app::Harness loop(config, {.seed = seed, .referee = false});
  const FieldGeometry& field = loop.sim().field();
  Rng rng(seed);
  const double sy = rng.uniform(-1.0, 1.0) < 0.0 ? -1.0 : 1.0;
  const double wall_y = sy * field.half_width_m();
  const double ball_r = config.sim.ball.radius_m;
  // Anywhere along the wall clear of the corners, touching it.
  const Vec2 ball{rng.uniform(-0.9, 0.9), wall_y - sy * (ball_r + 0.002)};
  // Blue comes from -x (behind the ball for its attack, on the wall it cannot get round), yellow
  // from +x; both a little off the wall.
  const Vec2 blue = ball + Vec2(-rng.uniform(0.3, 0.6), -sy * rng.uniform(0.1, 0.3));
  const Vec2 yellow = ball + Vec2(rng.uniform(0.3, 0.6), -sy * rng.uniform(0.1, 0.3));
  loop.sim().add_robot(TeamColor::kBlue, 0, {blue, angle_of(Vec2(ball - blue))});
  loop.sim().add_robot(TeamColor::kYellow, 0, {yellow, angle_of(Vec2(ball - yellow))});
  loop.add_team({.color = TeamColor::kBlue, .robot_ids = {0}}, {});
  loop.add_team({.color = TeamColor::kYellow, .robot_ids = {0}, .defends_positive_x = true},
                playbook_from_text({kGoForTheBallPlay}));
  loop.run_tactic(TeamColor::kBlue, 0, make_tactic("shoot", {keyword_param("A")}), 0);
  loop.sim().place_ball(ball);
  const int frames = static_cast<int>(kTrialS * 60.0);
  for (int i = 0; i < frames; ++i) {
    loop.step();
    const auto b = loop.sim().ball();
    if (verbose && i % 6 == 0) {
      std::printf("seed %llu f%3d ball (%.2f %.2f) v %.2f |", static_cast<unsigned long long>(seed),
                  i, b.pos_m.x(), b.pos_m.y(), b.vel_mps.norm());
      for (const auto& t : loop.sim().truth().robots)
        std::printf(" %c%d (%.2f %.2f %.2f)", t.team == TeamColor::kBlue ? 'B' : 'Y', t.id,
                    t.pose.pos_m.x(), t.pose.pos_m.y(), t.pose.theta_rad);
      std::printf("\n");
    }
    if (std::abs(wall_y - b.pos_m.y()) > kOutM) {
      const auto touch = loop.sim().last_touch();
      return {touch == TeamColor::kYellow ? Outcome::kYellowOut : Outcome::kBlueOut, i / 60.0};
    }
  }
  return {};
}

struct Rates {
  int blue = 0, yellow = 0, pinned = 0;
  double blue_s = 0.0;
};

Rates pinned_rates(const app::AppConfig& config, bool verbose) {
  Rates r;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const Trial t = pinned_once(config, seed, verbose);
    if (t.outcome == Outcome::kBlueOut) {
      ++r.blue;
      r.blue_s += t.at_s;
    }
    r.yellow += t.outcome == Outcome::kYellowOut ? 1 : 0;
    r.pinned += t.outcome == Outcome::kPinned ? 1 : 0;
  }
  return r;
}

void print_rates(const char* what, const Rates& r) {
  std::printf(
      "a ball pinned against the wall, %s: blue got it out %d (mean %.1f s), yellow %d, still "
      "pinned after %.0f s %d / 100\n",
      what, r.blue, r.blue > 0 ? r.blue_s / r.blue : 0.0, r.yellow, kTrialS, r.pinned);
}

app::AppConfig with_wall_remedies(app::AppConfig config) {
  config.tactics.capture.wall_yield_s = 1.0;
  config.tactics.capture.wall_back_out = true;
  return config;
}

TEST(PinnedBallScenario, ABallTwoRobotsPinAgainstTheWallIsGotOut) {
  const app::AppConfig config = default_app_config();
  const bool verbose = std::getenv("PLAYMAKER_SCENARIO_VERBOSE") != nullptr;
  if (const char* only = std::getenv("PLAYMAKER_PINNED_SEED")) {
    const bool remedies = std::getenv("PLAYMAKER_PINNED_REMEDIES") != nullptr;
    const Trial t = pinned_once(remedies ? with_wall_remedies(config) : config,
                                std::strtoull(only, nullptr, 10), verbose);
    std::printf("outcome: %s at %.1f s\n",
                t.outcome == Outcome::kBlueOut     ? "blue got it out"
                : t.outcome == Outcome::kYellowOut ? "yellow got it out"
                                                   : "pinned",
                t.at_s);
    EXPECT_NE(t.outcome, Outcome::kPinned);
    return;
  }
  const Rates shipped = pinned_rates(config, verbose);
  const Rates remedies = pinned_rates(with_wall_remedies(config), verbose);
  print_rates("as shipped", shipped);
  print_rates("with the wall remedies", remedies);
  RecordProperty("blue_out_of_100", shipped.blue);
  RecordProperty("pinned_of_100", shipped.pinned);
  RecordProperty("pinned_of_100_with_remedies", remedies.pinned);
  EXPECT_GE(shipped.blue, 20);
  EXPECT_LE(shipped.pinned, 55);
  EXPECT_GE(remedies.blue, 28);
  EXPECT_LE(remedies.pinned, 5);
}

}  // namespace
}  // namespace playmaker::scenarios
