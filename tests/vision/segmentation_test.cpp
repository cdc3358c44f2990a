#include "playmaker/vision/segmentation.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "playmaker/vision/opencv_image.h"
#include "playmaker/vision/pattern.h"

namespace playmaker::vision {
namespace {

// A colour that the default tables put in `c` (the template colours).
cv::Scalar bgr_of(ColorClass c) {
  switch (c) {
    case ColorClass::kOrange:
      return {0, 128, 255};
    case ColorClass::kYellow:
      return {0, 255, 255};
    case ColorClass::kBlue:
      return {255, 0, 0};
    case ColorClass::kPink:
      return {255, 0, 255};
    case ColorClass::kGreen:
      return {0, 255, 0};
    case ColorClass::kNone:
      break;
  }
  return {20, 100, 20};
}

TEST(ColorTable, TemplateColoursFallInTheirClassesAndTheFieldInNone) {
  const ColorTable t;
  for (std::size_t c = 1; c < kColorClassNames.size(); ++c) {
    const cv::Scalar s = bgr_of(static_cast<ColorClass>(c));
    EXPECT_EQ(t.classify_bgr(int(s[0]), int(s[1]), int(s[2])), static_cast<ColorClass>(c))
        << kColorClassNames[c];
    const Yuv y = bgr_to_yuv(int(s[0]), int(s[1]), int(s[2]));
    EXPECT_EQ(t.classify_yuv(y.y, y.u, y.v), static_cast<ColorClass>(c)) << kColorClassNames[c];
  }
  EXPECT_EQ(t.classify_bgr(20, 100, 20), ColorClass::kNone);    // field
  EXPECT_EQ(t.classify_bgr(255, 255, 255), ColorClass::kNone);  // lines
  EXPECT_EQ(t.classify_bgr(30, 30, 30), ColorClass::kNone);     // robot tops
}

TEST(Segmenter, RegionsHaveExactAreaCentroidAndBox) {
  cv::Mat img(60, 100, CV_8UC3, cv::Scalar(20, 100, 20));
  cv::rectangle(img, cv::Rect(10, 5, 20, 10), bgr_of(ColorClass::kOrange), cv::FILLED);
  cv::rectangle(img, cv::Rect(50, 30, 6, 4), bgr_of(ColorClass::kPink), cv::FILLED);
  // An L of blue: two rectangles that touch, one region.
  cv::rectangle(img, cv::Rect(70, 10, 4, 20), bgr_of(ColorClass::kBlue), cv::FILLED);
  cv::rectangle(img, cv::Rect(74, 26, 10, 4), bgr_of(ColorClass::kBlue), cv::FILLED);
  // Too small to be kept (min_area_px 6 for yellow).
  cv::rectangle(img, cv::Rect(90, 50, 2, 2), bgr_of(ColorClass::kYellow), cv::FILLED);
  const ColorTable table;
  Segmenter s;
  for (const PixelFormat f : {PixelFormat::kBgr, PixelFormat::kUyvy, PixelFormat::kYuyv}) {
    const cv::Mat in = f == PixelFormat::kBgr ? img : bgr_to_yuv422(img, f);
    s.segment(view_of(in, f), table);
    ASSERT_EQ(s.regions(ColorClass::kOrange).size(), 1u);
    const Region& o = s.regions(ColorClass::kOrange)[0];
    EXPECT_EQ(o.area_px, 200);
    EXPECT_DOUBLE_EQ(o.cx_px, 19.5);
    EXPECT_DOUBLE_EQ(o.cy_px, 9.5);
    EXPECT_EQ(o.x_min, 10);
    EXPECT_EQ(o.x_max, 29);
    EXPECT_EQ(o.y_min, 5);
    EXPECT_EQ(o.y_max, 14);
    ASSERT_EQ(s.regions(ColorClass::kPink).size(), 1u);
    EXPECT_EQ(s.regions(ColorClass::kPink)[0].area_px, 24);
    ASSERT_EQ(s.regions(ColorClass::kBlue).size(), 1u);
    EXPECT_EQ(s.regions(ColorClass::kBlue)[0].area_px, 80 + 40);
    EXPECT_TRUE(s.regions(ColorClass::kYellow).empty());
    EXPECT_TRUE(s.regions(ColorClass::kGreen).empty());
  }
}

TEST(Segmenter, URegionsMergeAndRegionsAreSortedBySize) {
  cv::Mat img(40, 40, CV_8UC3, cv::Scalar(20, 100, 20));
  const cv::Scalar g = bgr_of(ColorClass::kGreen);
  // A U: two prongs that meet only at the bottom row (the union-find must merge late).
  cv::rectangle(img, cv::Rect(5, 5, 3, 20), g, cv::FILLED);
  cv::rectangle(img, cv::Rect(15, 5, 3, 20), g, cv::FILLED);
  cv::rectangle(img, cv::Rect(5, 24, 13, 2), g, cv::FILLED);
  cv::rectangle(img, cv::Rect(25, 30, 4, 4), g, cv::FILLED);
  cv::rectangle(img, cv::Rect(32, 5, 3, 3), g, cv::FILLED);
  Segmenter s;
  s.segment(view_of(img), ColorTable{});
  const auto& r = s.regions(ColorClass::kGreen);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].area_px, 3 * 20 * 2 + 13 * 2 - 6);  // the prongs and the bar share 6 pixels
  EXPECT_EQ(r[1].area_px, 16);
  EXPECT_EQ(r[2].area_px, 9);
}

TEST(Segmenter, InvalidImagesGiveNoRegions) {
  Segmenter s;
  ImageView v;
  s.segment(v, ColorTable{});
  EXPECT_TRUE(s.regions(ColorClass::kOrange).empty());
  std::vector<std::uint8_t> bytes(100);
  v = {bytes.data(), 5, 5, 10, PixelFormat::kUyvy};  // odd width for 4:2:2
  s.segment(v, ColorTable{});
  EXPECT_EQ(s.width_px(), 0);
}

TEST(Pattern, SixteenDistinctIdsThatDecodeBack) {
  for (int id = 0; id < 16; ++id) EXPECT_EQ(pattern_id(pattern_pink(id)), id);
  // The rules' examples: id 0 is P P G P, id 8 all green, id 9 all pink.
  EXPECT_EQ(pattern_pink(0), (std::array<bool, 4>{true, true, false, true}));
  EXPECT_EQ(pattern_pink(8), (std::array<bool, 4>{false, false, false, false}));
  EXPECT_EQ(pattern_pink(9), (std::array<bool, 4>{true, true, true, true}));
  for (const Vec2& o : kIdDotOffsetsM()) EXPECT_NEAR(o.norm(), 0.065, 1e-4);
}

TEST(ColorConfig, WritesYamlThatReadsBack) {
  ColorConfig c;
  c.classes[static_cast<int>(ColorClass::kPink)].y = {40, 210};
  c.classes[static_cast<int>(ColorClass::kGreen)].enabled = false;
  auto n = config::Node::load_string(to_yaml(c), "colors.yaml");
  ColorConfig back;
  read(n, back);
  EXPECT_EQ(back, c);
}

TEST(ColorConfig, BadThresholdsAreLocated) {
  auto n = config::Node::load_string("pink: {y: [200, 100]}\n", "colors.yaml");
  ColorConfig c;
  try {
    read(n, c);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "colors.yaml:1:11: error: pink.y: expected [lo, hi] with 0 <= lo <= hi <= 255");
  }
  auto unknown = config::Node::load_string("purple: {y: [0, 1]}\n", "colors.yaml");
  EXPECT_THROW(read(unknown, c), config::ConfigError);
}

}  // namespace
}  // namespace playmaker::vision
