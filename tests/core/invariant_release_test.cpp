// PLAYMAKER_INVARIANT as the release build (NDEBUG) has it, whatever this build's preset: a broken
// invariant is counted, its first site kept, and the caller's fallback taken; nothing aborts.
#ifndef NDEBUG
#define NDEBUG  // this file only: the macro picks its release form
#endif
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "playmaker/core/invariant.h"

namespace playmaker {
namespace {

int element_or_zero(const std::vector<int>& v, std::size_t i) {
  if (!PLAYMAKER_INVARIANT(i < v.size())) return 0;  // the safe fallback
  return v[i];
}

TEST(InvariantRelease, ABrokenInvariantTakesTheFallbackAndIsCounted) {
  const std::uint64_t before = invariant_failures();
  EXPECT_EQ(element_or_zero({4, 5, 6}, 1), 5);
  EXPECT_EQ(invariant_failures(), before);

  EXPECT_EQ(element_or_zero({4, 5, 6}, 7), 0);
  EXPECT_EQ(element_or_zero({}, 0), 0);
  EXPECT_EQ(invariant_failures(), before + 2);

  // The first failure of the process is kept (in this binary, the first of this test).
  const InvariantSite site = first_invariant_failure();
  ASSERT_NE(site.condition, nullptr);
  EXPECT_STREQ(site.condition, "i < v.size()");
  EXPECT_NE(std::strstr(site.file, "invariant_release_test.cpp"), nullptr) << site.file;
  EXPECT_EQ(site.line, 18);
}

}  // namespace
}  // namespace playmaker
