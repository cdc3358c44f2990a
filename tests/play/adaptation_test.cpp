#include "playmaker/play/adaptation.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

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

// The candidate sets of a playbook with an offense, a defense and a restart play: plays 0-1
// always applicable together, play 2 (a corner play) only with them, plays 3-4 together, 5 alone.
const std::array<std::vector<std::uint8_t>, 4> kSets{
    std::vector<std::uint8_t>{1, 1, 0, 0, 0, 0}, std::vector<std::uint8_t>{1, 1, 1, 0, 0, 0},
    std::vector<std::uint8_t>{0, 0, 0, 1, 1, 0}, std::vector<std::uint8_t>{0, 0, 0, 0, 0, 1}};

// Every candidate's probability, as select_play computes it.
std::vector<double> probabilities(std::span<const double> w, std::span<const std::uint8_t> set) {
  Rng unused(1);
  std::vector<double> p;
  for (const auto& c : select_play(w, set, unused).candidates) p.push_back(c.probability);
  return p;
}

// A long game's worth of outcomes, drawn so that the defense (3-4) mostly completes, the offense
// mostly aborts, and play 2 first appears after play 0-1's group has been rescaled. Against it,
// the unclamped rule's own weights (plain doubles, which 600 outcomes cannot overflow).
void play_a_long_game(AdaptationRule rule) {
  AdaptationConfig cfg;
  cfg.rule = rule;
  cfg.min_weight = 0.25;  // a narrow range: the groups are rescaled again and again
  cfg.max_weight = 4.0;
  cfg.min_relative_weight = 0.0;  // the floor is the one deliberate change; off here
  PlayWeights w(cfg, std::vector<double>(6, 1.0));
  std::vector<double> unclamped(6, 1.0);
  Rng rng(17);
  int rescaled = 0;
  for (int i = 0; i < 600; ++i) {
    const auto& set = kSets[static_cast<std::size_t>(i < 200 ? i % 4 == 1 ? 0 : i % 4 : i % 4)];
    w.prepare_selection(cfg, set);
    const std::vector<double> ours = probabilities(w.values(), set);
    // Bit for bit: the groups are scaled by powers of two only.
    ASSERT_EQ(ours, probabilities(unclamped, set)) << "selection " << i;
    Rng draw(static_cast<std::uint64_t>(i));
    const Selection s = select_play(w.values(), set, draw);
    ASSERT_TRUE(s.chosen);
    const bool defense = *s.chosen == 3 || *s.chosen == 4;
    const double u = rng.uniform();
    const Outcome o = defense ? (u < 0.8 ? Outcome::kCompleted : Outcome::kFailed)
                              : (u < 0.7   ? Outcome::kAborted
                                 : u < 0.9 ? Outcome::kCompleted
                                           : Outcome::kSucceeded);
    const double before = w[*s.chosen];
    w.adapt(cfg, *s.chosen, s.probability, o);
    unclamped[*s.chosen] = adapted_weight(cfg, unclamped[*s.chosen], s.probability, o);
    if (w[*s.chosen] != adapted_weight(cfg, before, s.probability, o)) ++rescaled;
  }
  EXPECT_GT(rescaled, 10) << "the test must exercise the rescaling";
  double spread = 1.0;
  for (double x : unclamped) spread = std::max(spread, x / unclamped[0]);
  // Far wider than the range: a single range for all plays would have clamped.
  EXPECT_GT(spread, 100.0 * cfg.max_weight / cfg.min_weight) << "the groups drift apart";
  for (double x : w.values()) {
    EXPECT_GT(x, 0.0);
    EXPECT_LE(x, cfg.max_weight);
  }
}

TEST(PlayWeights, RescalingLeavesEverySelectionProbabilityBitForBitTheCompetitionRules) {
  play_a_long_game(AdaptationRule::kCompetition);
}

TEST(PlayWeights, RescalingLeavesEverySelectionProbabilityBitForBitTheNormalisedRules) {
  play_a_long_game(AdaptationRule::kNormalized);
}

TEST(PlayWeights, AGroupThatRisesDoesNotPushAnotherToABound) {
  // What the single safe range did: the defense rose to the ceiling, the whole vector was
  // divided down, and both attacks sat at the floor with the same weight.
  const AdaptationConfig cfg;
  PlayWeights w(cfg, std::vector<double>{1.0, 1.0, 1.0});
  const std::vector<std::uint8_t> offense{1, 1, 0}, defense{0, 0, 1};
  for (int i = 0; i < 300; ++i) {
    w.prepare_selection(cfg, defense);
    w.adapt(cfg, 2, 1.0, Outcome::kCompleted);
  }
  for (int i = 0; i < 40; ++i) {
    w.prepare_selection(cfg, offense);
    w.adapt(cfg, 0, 0.5, Outcome::kAborted);
    w.adapt(cfg, 1, 0.5, i % 4 == 0 ? Outcome::kCompleted : Outcome::kAborted);
  }
  // 40 aborts against 30 aborts and 10 completions: (3/4)^40 and (3/4)^30 (4/3)^10, a ratio
  // of (4/3)^20, and not a bound in sight.
  EXPECT_NEAR(w[1] / w[0], std::pow(4.0 / 3.0, 20.0), 1e-9 * std::pow(4.0 / 3.0, 20.0));
  EXPECT_GE(w[1], cfg.min_weight);
  EXPECT_LE(w[1], cfg.max_weight);
  EXPECT_GE(w[2], cfg.min_weight);
  EXPECT_LE(w[2], cfg.max_weight);
  EXPECT_FALSE(w.same_group(0, 2));
  EXPECT_TRUE(w.same_group(0, 1));
  EXPECT_EQ(w.floored(0), 0);
}

TEST(PlayWeights, APlayThatFailedOftenKeepsASmallChanceAndRecovers) {
  AdaptationConfig cfg;
  cfg.min_relative_weight = 1e-3;
  PlayWeights w(cfg, std::vector<double>{1.0, 1.0});
  const std::vector<std::uint8_t> both{1, 1};
  w.prepare_selection(cfg, both);
  for (int i = 0; i < 100; ++i) w.adapt(cfg, 0, 0.5, Outcome::kFailed);
  EXPECT_LT(w[0], 1e-50);  // the rule's own value, until the next selection...
  w.prepare_selection(cfg, both);
  EXPECT_DOUBLE_EQ(w[0], 1e-3 * w[1]);  // ... raised to the floor below the best candidate
  EXPECT_EQ(w.floored(0), 1);
  EXPECT_EQ(w.floored(1), 0);
  EXPECT_NEAR(probabilities(w.values(), both)[0], 1e-3 / 1.001, 1e-12);
  // From the floor it climbs by its own successes: 4^5 = 1024 times the floor.
  for (int i = 0; i < 5; ++i) w.adapt(cfg, 0, 1e-3, Outcome::kSucceeded);
  w.prepare_selection(cfg, both);
  EXPECT_EQ(w.floored(0), 1);
  EXPECT_GT(w[0], w[1]);
}

TEST(PlayWeights, WithoutAdaptationSelectionChangesNothing) {
  AdaptationConfig cfg;
  cfg.enabled = false;
  PlayWeights w(cfg, std::vector<double>{1.0, 1e-9});
  w.prepare_selection(cfg, std::vector<std::uint8_t>{1, 1});
  EXPECT_DOUBLE_EQ(w[1], 1e-9);
  EXPECT_FALSE(w.same_group(0, 1));
}

TEST(PlayWeights, WeightsTheRulesCannotGiveBecomeTheNearerBound) {
  const AdaptationConfig cfg;
  PlayWeights w(cfg, std::vector<double>{std::numeric_limits<double>::quiet_NaN(),
                                         std::numeric_limits<double>::infinity(), -1.0, 0.0, 2.0});
  EXPECT_EQ(w.values(), (std::vector<double>{cfg.min_weight, cfg.max_weight, cfg.min_weight,
                                             cfg.min_weight, 2.0}));
  w.set(cfg, 4, std::numeric_limits<double>::infinity());
  EXPECT_EQ(w[4], cfg.max_weight);
}

TEST(PlayWeights, AGroupWhoseBestLeavesTheRangeIsRescaledByAPowerOfTwo) {
  AdaptationConfig cfg;
  cfg.min_relative_weight = 0.0;
  PlayWeights w(cfg, std::vector<double>{1.0, 3.0, 5.0});
  w.prepare_selection(cfg, std::vector<std::uint8_t>{1, 1, 0});
  // 3 * 4^6 > 1e4: rescaled into [1, 2) by 2^-13, then once more times 4.
  for (int i = 0; i < 7; ++i) w.adapt(cfg, 1, 0.5, Outcome::kSucceeded);
  EXPECT_EQ(w[1], 6.0);
  EXPECT_EQ(w[1] / w[0], 3.0 * std::pow(4.0, 7));  // exactly
  EXPECT_EQ(w[2], 5.0) << "another group is left alone";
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
    PlayWeights w(cfg, std::vector<double>(4, 1.0));
    for (int trial = 0; trial < 100; ++trial) {
      w.prepare_selection(cfg, applicable);
      const Selection s = select_play(w.values(), applicable, rng);
      const double p_best = s.candidates[0].probability;
      if (trial == 0) c.first += p_best / runs;
      if (trial == 99) c.last += p_best / runs;
      const bool goal = rng.bernoulli(success[*s.chosen]);
      if (trial < 10) c.esr_first10 += (goal ? 1.0 : 0.0) / (10.0 * runs);
      if (trial >= 90) c.esr_last10 += (goal ? 1.0 : 0.0) / (10.0 * runs);
      w.adapt(cfg, *s.chosen, s.probability, goal ? Outcome::kSucceeded : Outcome::kFailed);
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
  auto node = config::Node::load_string(
      "rule: normalized\nmin_weight: 0.01\nmax_weight: 100\nmin_relative_weight: 0.05\n");
  AdaptationConfig cfg;
  read(node, cfg);
  EXPECT_EQ(cfg.rule, AdaptationRule::kNormalized);
  EXPECT_DOUBLE_EQ(cfg.min_weight, 0.01);
  EXPECT_DOUBLE_EQ(cfg.min_relative_weight, 0.05);
  auto narrow = config::Node::load_string("max_weight: 1.5\n", "adaptation.yaml");
  EXPECT_THROW(read(narrow, cfg), config::ConfigError);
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
