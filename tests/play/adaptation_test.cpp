#include "playmaker/play/adaptation.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "playmaker/core/random.h"
#include "playmaker/play/selection.h"

namespace playmaker::play {
namespace {

TEST(Adaptation, TheCompetitionRuleMultipliesByTheOutcomesConstant) {
  const AdaptationConfig cfg;
  EXPECT_DOUBLE_EQ(adapted_weight(cfg, 1.0, 0.3, Outcome::kSucceeded), 4.0);
  EXPECT_DOUBLE_EQ(adapted_weight(cfg, 1.0, 0.3, Outcome::kCompleted), 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(adapted_weight(cfg, 1.0, 0.3, Outcome::kAborted), 0.75);
  EXPECT_DOUBLE_EQ(adapted_weight(cfg, 2.0, 0.3, Outcome::kFailed), 0.5);
}

TEST(Adaptation, TheCompetitionRuleIsThe2002ClosedForm) {
  // w = w0 * 4^(S-F) * (4/3)^(C-A), whatever the order of the outcomes.
  const AdaptationConfig cfg;
  const Outcome seq[] = {Outcome::kSucceeded, Outcome::kAborted, Outcome::kAborted,
                         Outcome::kCompleted, Outcome::kFailed,  Outcome::kSucceeded,
                         Outcome::kAborted};
  double w = 1.0;
  for (Outcome o : seq) w = adapted_weight(cfg, w, 0.5, o);
  EXPECT_NEAR(w, std::pow(4.0, 2 - 1) * std::pow(4.0 / 3.0, 1 - 3), 1e-12);
}

TEST(Adaptation, TheNormalisedRuleUsesTheSelectionProbability) {
  AdaptationConfig cfg;
  cfg.rule = AdaptationRule::kNormalized;
  EXPECT_DOUBLE_EQ(adapted_weight(cfg, 1.0, 0.25, Outcome::kSucceeded), 8.0);
  EXPECT_DOUBLE_EQ(adapted_weight(cfg, 1.0, 0.25, Outcome::kFailed), 0.125);
  EXPECT_DOUBLE_EQ(adapted_weight(cfg, 1.0, 0.25, Outcome::kCompleted), 1.0);
  EXPECT_DOUBLE_EQ(adapted_weight(cfg, 1.0, 0.25, Outcome::kAborted), 1.0);
  EXPECT_TRUE(std::isfinite(adapted_weight(cfg, 1.0, 0.0, Outcome::kSucceeded)));
}

TEST(Adaptation, DisabledLeavesTheWeight) {
  AdaptationConfig cfg;
  cfg.enabled = false;
  EXPECT_DOUBLE_EQ(adapted_weight(cfg, 1.5, 0.25, Outcome::kSucceeded), 1.5);
}

TEST(Adaptation, WeightsStayInTheSafeRangeAndKeepTheirRatios) {
  AdaptationConfig cfg;
  cfg.min_weight = 1e-3;
  cfg.max_weight = 1e3;
  std::vector<double> w{1.0, 1.0, 1.0};
  for (int i = 0; i < 40; ++i) adapt(cfg, w, 0, 0.5, Outcome::kSucceeded);
  EXPECT_DOUBLE_EQ(w[0], 1e3);
  EXPECT_DOUBLE_EQ(w[1], 1e-3);  // scaled down with the leader, then held at the floor
  for (int i = 0; i < 40; ++i) adapt(cfg, w, 2, 0.5, Outcome::kFailed);
  EXPECT_DOUBLE_EQ(w[2], 1e-3);

  std::vector<double> ratios{8.0, 2000.0, 4.0};
  keep_in_range(cfg, ratios);
  EXPECT_DOUBLE_EQ(ratios[1], 1e3);
  EXPECT_DOUBLE_EQ(ratios[0] / ratios[2], 2.0);

  std::vector<double> bad{std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity(), -1.0};
  keep_in_range(cfg, bad);
  for (double x : bad) EXPECT_TRUE(x >= cfg.min_weight && x <= cfg.max_weight) << x;
}

TEST(Adaptation, AFloorLetsAPlayThatFailedOftenRecover) {
  const AdaptationConfig cfg;
  std::vector<double> w{1.0, 1.0};
  for (int i = 0; i < 100; ++i) adapt(cfg, w, 0, 0.5, Outcome::kFailed);
  EXPECT_GT(w[0], 0.0);
  adapt(cfg, w, 0, 0.5, Outcome::kSucceeded);
  EXPECT_DOUBLE_EQ(w[0], 4.0 * cfg.min_weight);
}

// The paper's experiment (section 4, Figure 1): four plays with fixed success probabilities
// (Table 2, against the block defender), each trial a goal or not, 100 trials. Averaged over
// many runs, the probability of selecting the best play rises from 1/4.
struct Curve {
  double first = 0.0;  // mean selection probability of the best play before trial 1
  double last = 0.0;   // ... before trial 100
  double esr_first10 = 0.0, esr_last10 = 0.0;  // mean success rate of trials 1-10 and 91-100
};

Curve run_experiment(AdaptationRule rule) {
  const std::array<double, 4> success{0.723, 0.667, 0.408, 0.492};
  AdaptationConfig cfg;
  cfg.rule = rule;
  Rng rng(2003);
  const int runs = 2000;
  Curve c;
  const std::vector<std::uint8_t> applicable(4, 1);
  for (int run = 0; run < runs; ++run) {
    std::vector<double> w(4, 1.0);
    for (int trial = 0; trial < 100; ++trial) {
      const Selection s = select_play(w, applicable, rng);
      const double p_best = s.candidates[0].probability;
      if (trial == 0) c.first += p_best / runs;
      if (trial == 99) c.last += p_best / runs;
      const bool goal = rng.bernoulli(success[*s.chosen]);
      if (trial < 10) c.esr_first10 += (goal ? 1.0 : 0.0) / (10.0 * runs);
      if (trial >= 90) c.esr_last10 += (goal ? 1.0 : 0.0) / (10.0 * runs);
      adapt(cfg, w, *s.chosen, s.probability, goal ? Outcome::kSucceeded : Outcome::kFailed);
    }
  }
  return c;
}

TEST(Adaptation, TheBestPlaysSelectionProbabilityRisesOver100TrialsWithTheCompetitionRule) {
  const Curve c = run_experiment(AdaptationRule::kCompetition);
  EXPECT_NEAR(c.first, 0.25, 1e-9);
  EXPECT_GT(c.last, 0.4) << c.last;
  RecordProperty("p_best_at_trial_100", std::to_string(c.last));
  EXPECT_GT(c.esr_last10, c.esr_first10 + 0.05) << c.esr_first10 << " -> " << c.esr_last10;
}

TEST(Adaptation, TheBestPlaysSelectionProbabilityRisesOver100TrialsWithTheNormalisedRule) {
  const Curve c = run_experiment(AdaptationRule::kNormalized);
  EXPECT_NEAR(c.first, 0.25, 1e-9);
  EXPECT_GT(c.last, 0.4) << c.last;
  RecordProperty("p_best_at_trial_100", std::to_string(c.last));
  EXPECT_GT(c.esr_last10, c.esr_first10 + 0.05) << c.esr_first10 << " -> " << c.esr_last10;
}

TEST(Adaptation, ReadsItsConfigWithLocatedErrors) {
  auto node = config::Node::load_string("rule: normalized\nmin_weight: 0.01\nmax_weight: 100\n");
  AdaptationConfig cfg;
  read(node, cfg);
  EXPECT_EQ(cfg.rule, AdaptationRule::kNormalized);
  EXPECT_DOUBLE_EQ(cfg.min_weight, 0.01);
  auto bad = config::Node::load_string("rule: greedy\n", "adaptation.yaml");
  try {
    read(bad, cfg);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("competition, normalized"), std::string::npos);
  }
}

}  // namespace
}  // namespace playmaker::play
