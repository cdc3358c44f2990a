#include "playmaker/core/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace playmaker {
namespace {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    differs |= x != c.next_u64();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, UniformAndGaussianMoments) {
  Rng rng(7);
  constexpr int kN = 200000;
  double sum = 0, sum2 = 0, usum = 0;
  int lo = 0, hi = 0;
  for (int i = 0; i < kN; ++i) {
    const double g = rng.gaussian(2.0);
    sum += g;
    sum2 += g * g;
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    usum += u;
    const int k = rng.uniform_int(-1, 1);
    ASSERT_GE(k, -1);
    ASSERT_LE(k, 1);
    lo += k == -1;
    hi += k == 1;
  }
  EXPECT_NEAR(sum / kN, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum2 / kN), 2.0, 0.02);
  EXPECT_NEAR(usum / kN, 0.5, 0.005);
  EXPECT_NEAR(static_cast<double>(lo) / kN, 1.0 / 3.0, 0.01);
  EXPECT_NEAR(static_cast<double>(hi) / kN, 1.0 / 3.0, 0.01);
}

TEST(Rng, ForkedStreamsAreIndependentAndRepeatable) {
  const Rng base(5);
  Rng f1 = base.fork(1), f1b = base.fork(1), f2 = base.fork(2);
  const auto x = f1.next_u64();
  EXPECT_EQ(x, f1b.next_u64());
  EXPECT_NE(x, f2.next_u64());
}

}  // namespace
}  // namespace playmaker
