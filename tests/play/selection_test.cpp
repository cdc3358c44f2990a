#include "playmaker/play/selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace playmaker::play {
namespace {

TEST(Selection, DrawsOnlyApplicablePlaysInProportionToTheirWeights) {
  const std::vector<double> weights{1.0, 2.0, 100.0, 5.0};
  const std::vector<std::uint8_t> applicable{1, 1, 0, 1};
  Rng rng(3);
  std::vector<int> count(4, 0);
  const int n = 80000;
  for (int i = 0; i < n; ++i) {
    const Selection s = select_play(weights, applicable, rng);
    ASSERT_TRUE(s.chosen);
    ++count[*s.chosen];
  }
  EXPECT_EQ(count[2], 0);
  const double expected[] = {1.0 / 8, 2.0 / 8, 0.0, 5.0 / 8};
  for (int i : {0, 1, 3}) {
    const double p = expected[i];
    const double sigma = std::sqrt(p * (1 - p) / n);
    EXPECT_NEAR(count[static_cast<std::size_t>(i)] / static_cast<double>(n), p, 5 * sigma) << i;
  }
}

TEST(Selection, ReportsTheCandidatesAndTheChosenProbability) {
  Rng rng(1);
  const Selection s =
      select_play(std::vector<double>{1.0, 3.0, 4.0}, std::vector<std::uint8_t>{1, 1, 0}, rng);
  ASSERT_EQ(s.candidates.size(), 2u);
  EXPECT_EQ(s.candidates[0], (SelectionCandidate{0, 1.0, 0.25}));
  EXPECT_EQ(s.candidates[1], (SelectionCandidate{1, 3.0, 0.75}));
  ASSERT_TRUE(s.chosen);
  EXPECT_DOUBLE_EQ(s.probability, *s.chosen == 0 ? 0.25 : 0.75);
}

TEST(Selection, NothingApplicableOrNoPositiveWeightSelectsNothingAndDrawsNothing) {
  Rng rng(9);
  const Rng before = rng;
  EXPECT_FALSE(select_play(std::vector<double>{1.0}, std::vector<std::uint8_t>{0}, rng).chosen);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Selection s =
      select_play(std::vector<double>{0.0, -1.0, nan}, std::vector<std::uint8_t>{1, 1, 1}, rng);
  EXPECT_FALSE(s.chosen);
  EXPECT_EQ(s.candidates.size(), 3u);
  Rng copy = before;
  EXPECT_EQ(rng.next_u64(), copy.next_u64()) << "no random number was drawn";
}

TEST(Selection, ZeroWeightCandidatesAreNeverDrawn) {
  Rng rng(4);
  for (int i = 0; i < 1000; ++i) {
    const Selection s =
        select_play(std::vector<double>{0.0, 1.0, 0.0}, std::vector<std::uint8_t>{1, 1, 1}, rng);
    ASSERT_EQ(s.chosen, std::optional<std::size_t>(1));
  }
}

TEST(Selection, TheSameSeedGivesTheSameChoices) {
  const std::vector<double> w{1.0, 1.0, 1.0, 1.0, 1.0};
  const std::vector<std::uint8_t> a{1, 1, 1, 1, 1};
  Rng r1(42), r2(42);
  for (int i = 0; i < 200; ++i)
    ASSERT_EQ(select_play(w, a, r1).chosen, select_play(w, a, r2).chosen);
}

TEST(Selection, DescribeNamesTheSetTheWeightsAndTheProbabilities) {
  Playbook pb;
  pb.entries.push_back({.name = "o2_shoot1"});
  pb.entries.push_back({.name = "d_cross1"});
  Rng rng(1);
  const Selection s =
      select_play(std::vector<double>{1.0, 3.0}, std::vector<std::uint8_t>{1, 1}, rng);
  const std::string text = describe(s, pb);
  EXPECT_NE(text.find("[o2_shoot1 w=1 p=0.250, d_cross1 w=3 p=0.750]"), std::string::npos) << text;
}

}  // namespace
}  // namespace playmaker::play
