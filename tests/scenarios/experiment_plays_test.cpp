// `playmaker experiment plays` in small (issue 14): a few real simulated trials per pair, the
// same for the same seed with one thread and with two, and two shards merged give the whole run.

#include <gtest/gtest.h>

#include <vector>

#include "experiment/adapt_experiment.h"
#include "experiment/plays_experiment.h"
#include "experiment/trial.h"
#include "support/scenario_setup.h"

namespace playmaker::app::experiment {
namespace {

const TrialRunner& runner() {
  static const TrialRunner r(scenarios::default_app_config());
  return r;
}

TEST(ExperimentPlays, ATrialIsTheSameForTheSameSeed) {
  const TrialResult a = runner().run(OffensePlay::kShootAimRebound, Defender::kBrick, 42);
  EXPECT_EQ(a, runner().run(OffensePlay::kShootAimRebound, Defender::kBrick, 42));
  EXPECT_LE(a.time_s, kTrialTimeLimitS);
}

TEST(ExperimentPlays, OneThreadAndTwoGiveTheSameTableAndShardsMergeIntoIt) {
  const PlaysSettings one{.trials_per_pair = 2, .seed = 9, .jobs = 1};
  PlaysSettings two = one;
  two.jobs = 2;
  const PlaysResult a = run_plays_experiment(runner(), one);
  const PlaysResult b = run_plays_experiment(runner(), two);
  EXPECT_EQ(a.pairs, b.pairs);
  EXPECT_EQ(to_markdown(a), to_markdown(b));
  int trials = 0, successes = 0;
  for (const PairCount& c : a.pairs) {
    EXPECT_EQ(c.trials, 2);
    trials += c.trials;
    successes += c.successes;
  }
  EXPECT_EQ(trials, 24);
  EXPECT_GT(successes, 0) << "two attackers never scored in 24 trials";

  std::vector<PlaysResult> shards;
  for (int k = 1; k <= 2; ++k) {
    PlaysSettings s = two;
    s.shard = {.index = k, .count = 2};
    shards.push_back(run_plays_experiment(runner(), s));
  }
  const PlaysResult merged = merge(shards);
  EXPECT_TRUE(merged.complete());
  EXPECT_EQ(merged.pairs, a.pairs);
  EXPECT_EQ(to_markdown(merged), to_markdown(a));
}

TEST(ExperimentPlays, OnlineAdaptationLearnsFromRealTrials) {
  const AdaptCurve c = run_online_adaptation(runner(), {.defender = Defender::kBrick,
                                                        .rule = Rule::kMultiplicative,
                                                        .runs = 2,
                                                        .trials = 4,
                                                        .seed = 3,
                                                        .jobs = 2});
  ASSERT_EQ(c.esr.size(), 4u);
  for (double e : c.esr) EXPECT_TRUE(e == 0.0 || e == 0.5 || e == 1.0) << e;  // 2 runs
  for (const auto& p : c.selection) EXPECT_DOUBLE_EQ(p[0], 0.25);
  // After the first outcome the weights moved: trial 2's probabilities are not uniform.
  EXPECT_NE(c.selection[0][1], 0.25);
}

}  // namespace
}  // namespace playmaker::app::experiment
