// The experiments' arithmetic (issue 14), without the simulator: adaptation curves on a success
// table, the Wilson interval, shards and their merge, the files' round trips, the progress bar.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <stdexcept>

#include "experiment/adapt_experiment.h"
#include "experiment/plays_experiment.h"
#include "experiment/progress.h"

namespace playmaker::app::experiment {
namespace {

const std::vector<double> kBlockRow{0.723, 0.667, 0.408, 0.492};

AdaptCurve curve(Rule rule, const std::vector<double>& success, int runs = 4000, int trials = 100,
                 std::uint64_t seed = 7) {
  return run_adaptation(
      {.success = success, .rule = rule, .runs = runs, .trials = trials, .seed = seed});
}

TEST(AdaptExperiment, TheFirstTrialsEsrIsTheMeanSuccessProbabilityForEveryRule) {
  const double mean = std::accumulate(kBlockRow.begin(), kBlockRow.end(), 0.0) / 4.0;
  for (Rule rule : kRules) {
    const AdaptCurve c = curve(rule, kBlockRow, 4000, 5);
    EXPECT_DOUBLE_EQ(c.random, mean);
    EXPECT_DOUBLE_EQ(c.best, 0.723);
    // Exact for the weight rules (uniform weights); the one-hot choice of Thompson sampling is a
    // sample: 4000 runs give a standard error of about 0.0027 on the mean.
    EXPECT_NEAR(c.esr[0], mean, rule == Rule::kThompson ? 0.012 : 1e-12) << name(rule);
    for (const auto& p : c.selection)
      EXPECT_NEAR(p[0], 0.25, rule == Rule::kThompson ? 0.03 : 1e-12);
  }
}

TEST(AdaptExperiment, WithOneDominantPlayTheEsrAtTrial100LiesNearTheUpperBound) {
  const std::vector<double> dominant{0.9, 0.2, 0.2, 0.2};
  for (Rule rule : kRules) {
    const AdaptCurve c = curve(rule, dominant, 2000);
    const double last = c.esr.back();
    EXPECT_GT(last, c.random) << name(rule);
    EXPECT_LT(last, c.best + 1e-9) << name(rule);
    EXPECT_GT(last - c.random, c.best - last) << name(rule) << ": " << last;  // nearer the top
    EXPECT_GT(c.selection[0].back(), 0.5) << name(rule);
  }
}

TEST(AdaptExperiment, TheSameSeedGivesTheSameNumbersAndAnotherSeedOthers) {
  for (Rule rule : kRules) {
    EXPECT_EQ(curve(rule, kBlockRow, 300, 50, 11), curve(rule, kBlockRow, 300, 50, 11));
    EXPECT_NE(curve(rule, kBlockRow, 300, 50, 11).esr, curve(rule, kBlockRow, 300, 50, 12).esr);
  }
}

TEST(AdaptExperiment, SelectionProbabilitiesSumToOneAtEveryTrial) {
  for (Rule rule : kRules) {
    const AdaptCurve c = curve(rule, kBlockRow, 500, 40);
    for (std::size_t t = 0; t < 40; ++t) {
      double sum = 0.0;
      for (const auto& p : c.selection) sum += p[t];
      EXPECT_NEAR(sum, 1.0, 1e-9) << name(rule) << " trial " << t + 1;
    }
  }
}

TEST(AdaptExperiment, WeightsStayFiniteOverLongRunsOfOneOutcome) {
  // Every play always succeeds (x4 or x2/Pr each time) or always fails: the weights are
  // renormalised, so neither rule overflows nor leaves a probability undefined.
  for (const double s : {0.0, 1.0}) {
    for (Rule rule : {Rule::kNormalized, Rule::kMultiplicative}) {
      const AdaptCurve c = curve(rule, {s, s, s}, 3, 3000);
      for (const auto& p : c.selection)
        for (double x : p) ASSERT_TRUE(std::isfinite(x)) << name(rule);
      EXPECT_DOUBLE_EQ(c.esr.back(), s);
    }
  }
}

TEST(AdaptExperiment, RegretIsTheSumOfTheGapToTheBestPlay) {
  AdaptCurve c;
  c.best = 0.8;
  c.esr = {0.5, 0.6, 0.8};
  EXPECT_NEAR(c.regret(2), 0.3 + 0.2, 1e-12);
  EXPECT_NEAR(c.regret(3), 0.5, 1e-12);
  EXPECT_NEAR(c.regret(10), 0.5, 1e-12);
}

TEST(AdaptExperiment, BadSettingsAreRefusedWithWhatIsWrong) {
  EXPECT_THROW((void)curve(Rule::kNormalized, {}), std::invalid_argument);
  EXPECT_THROW((void)curve(Rule::kNormalized, {0.5, 1.5}), std::invalid_argument);
  EXPECT_THROW((void)curve(Rule::kNormalized, kBlockRow, 0), std::invalid_argument);
}

TEST(AdaptExperiment, TheJsonHasTheCurveTheSelectionAndTheBounds) {
  AdaptReport r;
  r.curve = curve(Rule::kNormalized, kBlockRow, 50, 30);
  r.table = "paper";
  const std::string json = to_json(r);
  for (const char* key : {"\"esr\"", "\"selection\"", "\"random\"", "\"best\"", "\"regret\"",
                          "\"shoot_aim_rebound\"", "\"rule\": \"normalized\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  const std::string csv = to_csv(r);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 31);
  EXPECT_EQ(csv.rfind("trial,esr,p_shoot_aim_rebound", 0), 0u);
}

TEST(PlaysExperiment, TheWilsonIntervalMatchesItsFormula) {
  // 72.3 % of 750 (the paper's best against block): 0.689 .. 0.754.
  const Interval ci = wilson95(542, 750);
  EXPECT_NEAR(ci.lo, 0.6893, 5e-4);
  EXPECT_NEAR(ci.hi, 0.7535, 5e-4);
  const Interval none = wilson95(0, 10), all = wilson95(10, 10);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.2775, 5e-4);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  EXPECT_NEAR(all.lo, 0.7225, 5e-4);
}

TEST(PlaysExperiment, ShardsAreParsedAsKOfN) {
  EXPECT_EQ(parse_shard("2/5"), (Shard{2, 5}));
  EXPECT_EQ(parse_shard("1/1"), (Shard{1, 1}));
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/", "/2", "1/2x", "-1/2"})
    EXPECT_FALSE(parse_shard(bad).has_value()) << bad;
}

TEST(PlaysExperiment, TrialSeedsDependOnTheSeedAndTheTrialOnly) {
  EXPECT_EQ(trial_seed(1, 17), trial_seed(1, 17));
  EXPECT_NE(trial_seed(1, 17), trial_seed(1, 18));
  EXPECT_NE(trial_seed(1, 17), trial_seed(2, 17));
}

// A result with made-up counts, as a shard of `count` would hold.
PlaysResult made_up(int shard, int count, int salt) {
  PlaysResult r;
  r.seed = 5;
  r.trials_per_pair = 20;
  r.shards_in = {shard};
  r.shard_count = count;
  for (Defender d : kDefenders)
    for (OffensePlay p : kOffensePlays) {
      const int trials = 20 / count;
      r.pairs.push_back(
          {.defender = d,
           .play = p,
           .trials = trials,
           .successes = (salt + static_cast<int>(p) * 3 + static_cast<int>(d)) % (trials + 1),
           .goal_time_ms = 1000 + salt});
    }
  return r;
}

TEST(PlaysExperiment, MergingShardsAddsTheirCountsAndRefusesWhatDoesNotFit) {
  const std::vector<PlaysResult> shards{made_up(1, 2, 1), made_up(2, 2, 4)};
  const PlaysResult m = merge(shards);
  EXPECT_TRUE(m.complete());
  EXPECT_EQ(m.shards_in, (std::vector<int>{1, 2}));
  for (std::size_t i = 0; i < m.pairs.size(); ++i) {
    EXPECT_EQ(m.pairs[i].trials, 20);
    EXPECT_EQ(m.pairs[i].successes, shards[0].pairs[i].successes + shards[1].pairs[i].successes);
  }
  EXPECT_FALSE(merge(std::vector<PlaysResult>{made_up(1, 2, 1)}).complete());
  EXPECT_THROW((void)merge(std::vector<PlaysResult>{made_up(1, 2, 1), made_up(1, 2, 3)}),
               std::invalid_argument);  // shard 1 twice
  PlaysResult other_seed = made_up(2, 2, 1);
  other_seed.seed = 6;
  EXPECT_THROW((void)merge(std::vector<PlaysResult>{made_up(1, 2, 1), other_seed}),
               std::invalid_argument);
  EXPECT_THROW((void)merge(std::vector<PlaysResult>{}), std::invalid_argument);
}

TEST(PlaysExperiment, TheJsonReadsBackAsTheSameResult) {
  const PlaysResult r = made_up(2, 4, 3);
  EXPECT_EQ(plays_result_from_json(to_json(r), "r.json"), r);
  try {
    (void)plays_result_from_json("{\"experiment\": \"adapt\"}", "x.json");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("x.json"), std::string::npos);
  }
  EXPECT_THROW((void)plays_result_from_json("{", "broken.json"), std::invalid_argument);
}

TEST(PlaysExperiment, TheMarkdownTableMarksTheBestPlayPerDefender) {
  PlaysResult r = made_up(1, 1, 0);
  for (PairCount& c : r.pairs) c.successes = c.play == OffensePlay::kShootAimScreen ? 15 : 5;
  const std::string md = to_markdown(r);
  EXPECT_NE(md.find("| block | 25.0 (11.2–46.9) | 25.0 (11.2–46.9) | **75.0** (53.1–88.8) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("The paper's Table 2"), std::string::npos);
  EXPECT_NE(md.find("**72.3**"), std::string::npos);  // the paper's best against block
}

TEST(PlaysExperiment, OurCsvAndJsonAreTablesForTheAdaptationExperiment) {
  PlaysResult r = made_up(1, 1, 2);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("playmaker-experiment-test-" +
                    std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "t.csv") << to_csv(r);
  std::ofstream(dir / "t.json") << to_json(r);
  const SuccessTable from_csv = load_success_table((dir / "t.csv").string());
  const SuccessTable from_json = load_success_table((dir / "t.json").string());
  for (Defender d : kDefenders)
    for (OffensePlay p : kOffensePlays) {
      const PairCount& c = r.pair(d, p);
      const double rate = static_cast<double>(c.successes) / c.trials;
      EXPECT_DOUBLE_EQ(from_csv.rate[static_cast<std::size_t>(d)][static_cast<std::size_t>(p)],
                       rate);
      EXPECT_DOUBLE_EQ(from_json.rate[static_cast<std::size_t>(d)][static_cast<std::size_t>(p)],
                       rate);
    }
  std::ofstream(dir / "bad.csv") << "defender,play,trials,successes\nblock,shoot_sideways,3,1\n";
  try {
    (void)load_success_table((dir / "bad.csv").string());
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:2: error: unknown play 'shoot_sideways'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)load_success_table((dir / "missing.json").string()), std::invalid_argument);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(load_success_table("paper").rate[1][3], 0.660);
}

TEST(ProgressBar, SaysDoneTotalRateAndTimeLeft) {
  EXPECT_EQ(ProgressBar::render("trials", 300, 900, 10.0),
            "trials  [########----------------]  300/900  30.0/s  0:20 left");
  EXPECT_EQ(ProgressBar::render("trials", 0, 900, 0.0),
            "trials  [------------------------]  0/900  0.0/s  --:-- left");
  std::FILE* pipe = std::tmpfile();
  ProgressBar bar("x", pipe);  // a file is not a terminal: nothing drawn
  EXPECT_FALSE(bar.shown());
  bar.update(1, 2);
  EXPECT_EQ(std::ftell(pipe), 0);
  std::fclose(pipe);
}

}  // namespace
}  // namespace playmaker::app::experiment
