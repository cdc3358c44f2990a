// Colour boxes that overlap (issue 19): every pair of enabled classes sharing YUV values, the
// shared box, and which class wins there (the one listed first), as calibrate-colors reports them.

#include <gtest/gtest.h>

#include "playmaker/vision/color_table.h"

namespace playmaker::vision {
namespace {

ColorThresholds box(std::array<int, 2> y, std::array<int, 2> u, std::array<int, 2> v) {
  return {true, y, u, v, 5};
}

TEST(ColorOverlap, TheDefaultBoxesAreApart) {
  EXPECT_TRUE(box_overlaps(ColorConfig{}).empty());
}

TEST(ColorOverlap, EveryOverlappingPairWithItsSharedBoxAndItsWinner) {
  ColorConfig c;
  // Orange widened over pink's chroma (the classic mistake), and blue touching pink at one
  // level of u; yellow and green apart from everything.
  c.classes[static_cast<std::size_t>(ColorClass::kOrange)] = box({70, 235}, {0, 180}, {162, 255});
  c.classes[static_cast<std::size_t>(ColorClass::kPink)] = box({50, 200}, {165, 255}, {175, 255});
  c.classes[static_cast<std::size_t>(ColorClass::kBlue)] = box({8, 120}, {255, 255}, {60, 175});
  const std::vector<BoxOverlap> o = box_overlaps(c);
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].winner, ColorClass::kOrange);
  EXPECT_EQ(o[0].loser, ColorClass::kPink);
  EXPECT_EQ(o[0].shared.y, (std::array<int, 2>{70, 200}));
  EXPECT_EQ(o[0].shared.u, (std::array<int, 2>{165, 180}));
  EXPECT_EQ(o[0].shared.v, (std::array<int, 2>{175, 255}));
  EXPECT_EQ(o[1].winner, ColorClass::kBlue);
  EXPECT_EQ(o[1].loser, ColorClass::kPink);
  EXPECT_EQ(o[1].shared.u, (std::array<int, 2>{255, 255}));
  EXPECT_EQ(o[1].shared.v, (std::array<int, 2>{175, 175}));
  // What the table does in the shared box: the winner.
  const ColorTable table(c);
  EXPECT_EQ(table.classify_yuv(150, 172, 220), ColorClass::kOrange);
  // A disabled class overlaps nothing.
  c.classes[static_cast<std::size_t>(ColorClass::kPink)].enabled = false;
  EXPECT_TRUE(box_overlaps(c).empty());
}

}  // namespace
}  // namespace playmaker::vision
