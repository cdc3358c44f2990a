// Issue 17, "outcomes that mean something": the weights after a whole game. A 20-minute
// simulated match (two halves of 10 minutes) of plays/main.plb against itself, as `playmaker sim`
// plays it, seed 1: afterwards no play's weight was ever held at a bound (the floor relative to
// the best candidate, play/adaptation.h) or lies at the range's ends, and each team's two attacks
// still have different weights, which is what adaptation learned. About 8 s of CPU.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "match.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

const exec::PlayStats* find(const app::TeamReport& t, const std::string& name) {
  for (const auto& p : t.plays)
    if (p.name == name) return &p;
  return nullptr;
}

TEST(AdaptationInAGame, AfterTwentyMinutesNoWeightIsAtABoundAndTheAttacksStillDiffer) {
  app::MatchSettings s;
  s.config = default_app_config();
  s.config.sim.referee.half_length_s = 600.0;
  s.seed = 1;
  const app::MatchReport r = app::run_match(s, Logger::null());
  ASSERT_GT(r.sim_seconds, 1199.0);
  const play::AdaptationConfig& a = s.config.strategy.adaptation;
  for (const app::TeamReport* t : {&r.blue, &r.yellow}) {
    std::printf("%s (%s), %d goals:\n  %-20s %4s %4s %4s %4s %4s %5s %7s %10s\n",
                std::string(to_string(t->color)).c_str(), t->playbook.c_str(), t->goals, "play",
                "sel", "succ", "comp", "abrt", "fail", "shots", "floored", "weight");
    for (const auto& p : t->plays) {
      std::printf("  %-20s %4d %4d %4d %4d %4d %5d %7d %10.4g\n", p.name.c_str(), p.selections,
                  p.succeeded, p.completed, p.aborted, p.failed, p.shots_on_target, p.floored,
                  p.weight);
      EXPECT_EQ(p.floored, 0) << p.name << " was held at the floor";
      EXPECT_GT(p.weight, a.min_weight * a.min_relative_weight) << p.name;
      EXPECT_LT(p.weight, a.max_weight) << p.name;
      EXPECT_NE(p.weight, a.min_weight) << p.name;
    }
    const exec::PlayStats* screen = find(*t, "o_dribble_screen");
    const exec::PlayStats* follow = find(*t, "o_dribble_shoot");
    ASSERT_TRUE(screen && follow);
    EXPECT_GT(screen->selections + follow->selections, 50);
    // Neither attack is down at the floor below the other...
    const double low = std::min(screen->weight, follow->weight);
    const double high = std::max(screen->weight, follow->weight);
    EXPECT_GT(low, a.min_relative_weight * high);
    // ... and they differ by what was learned, not a tie at a clamp: a tenth apart at least.
    const double ratio = follow->weight / screen->weight;
    EXPECT_TRUE(ratio > 1.1 || ratio < 1.0 / 1.1) << follow->weight << " vs " << screen->weight;
    // The attacks shot on target, and those runs were credited as goals (succeeded) or, saved,
    // as completed (exec/shot_watch.h; in this game every shot on target of main.plb went in).
    EXPECT_GT(screen->shots_on_target + follow->shots_on_target, 0);
    EXPECT_GT(screen->succeeded + screen->completed + follow->succeeded + follow->completed, 0);
  }
}

}  // namespace
}  // namespace playmaker::scenarios
