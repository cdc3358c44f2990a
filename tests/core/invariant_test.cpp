// PLAYMAKER_INVARIANT with assertions on (the test and sanitizer presets): a broken invariant
// stops the program at its line. The release behaviour is in invariant_release_test.cpp.
#include "playmaker/core/invariant.h"

#include <gtest/gtest.h>

#include <vector>

namespace playmaker {
namespace {

int element_or_zero(const std::vector<int>& v, std::size_t i) {
  if (!PLAYMAKER_INVARIANT(i < v.size())) return 0;
  return v[i];
}

TEST(Invariant, AHeldInvariantIsTrueAndEvaluatesOnce) {
  int evaluations = 0;
  EXPECT_TRUE(PLAYMAKER_INVARIANT(++evaluations == 1));
  EXPECT_EQ(evaluations, 1);
  EXPECT_EQ(element_or_zero({4, 5, 6}, 2), 6);
}

TEST(InvariantDeathTest, ABrokenInvariantAbortsNamingTheConditionAndLine) {
#ifdef NDEBUG
  GTEST_SKIP() << "built with NDEBUG: invariants fall back instead of aborting";
#else
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH((void)element_or_zero({4, 5, 6}, 3),
               "invariant_test.cpp:13: invariant failed: i < v.size\\(\\)");
#endif
}

}  // namespace
}  // namespace playmaker
