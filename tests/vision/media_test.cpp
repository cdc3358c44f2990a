// Image and video I/O through the media module (playmaker/vision/media.h): loaded on first use,
// the same bytes as OpenCV's own functions.

#include "playmaker/vision/media.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

namespace playmaker::vision {
namespace {

class MediaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("playmaker-media-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

cv::Mat gradient() {
  cv::Mat m(48, 64, CV_8UC3);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x)
      m.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(x * 4), static_cast<uchar>(y * 5), 200);
  return m;
}

TEST_F(MediaTest, TheModuleLoadsFromTheBuildAndSaysWhereFrom) {
  const std::string path = media::module_path();
  EXPECT_TRUE(path.ends_with(media::kModuleName)) << path;
  EXPECT_TRUE(std::filesystem::exists(path)) << path;
}

TEST_F(MediaTest, AnImageWrittenThroughTheModuleIsOpenCVsAndReadsBack) {
  const cv::Mat m = gradient();
  const std::string png = (dir_ / "g.png").string();
  ASSERT_TRUE(media::write_image(png, m));
  // Read by OpenCV directly: the module wrote a real PNG.
  const cv::Mat direct = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_EQ(direct.size(), m.size());
  EXPECT_EQ(cv::norm(direct, m, cv::NORM_INF), 0.0);
  const cv::Mat back = media::read_image(png);
  ASSERT_EQ(back.size(), m.size());
  EXPECT_EQ(cv::norm(back, m, cv::NORM_INF), 0.0);
  EXPECT_TRUE(media::read_image((dir_ / "missing.png").string()).empty());
  EXPECT_FALSE(media::write_image((dir_ / "no" / "dir.png").string(), m));
}

TEST_F(MediaTest, AVideoWrittenThroughTheModuleReadsBackFrameByFrame) {
  const std::string mp4 = (dir_ / "v.mp4").string();
  {
    auto writer =
        media::open_writer(mp4, cv::CAP_FFMPEG, media::fourcc('m', 'p', '4', 'v'), 10.0, {64, 48});
    ASSERT_TRUE(writer->is_opened());
    for (int i = 0; i < 5; ++i) writer->write(gradient());
    writer->release();
  }
  auto capture = media::make_capture();
  EXPECT_FALSE(capture->is_opened());
  ASSERT_TRUE(capture->open(mp4, cv::CAP_FFMPEG));
  EXPECT_EQ(capture->get(cv::CAP_PROP_FRAME_WIDTH), 64.0);
  int frames = 0;
  cv::Mat frame;
  while (capture->read(frame)) ++frames;
  EXPECT_EQ(frames, 5);
}

TEST(MediaFourcc, IsOpenCVsCode) {
  static_assert(media::fourcc('m', 'p', '4', 'v') == 0x7634706d);
  EXPECT_EQ(media::fourcc('U', 'Y', 'V', 'Y'), cv::VideoWriter::fourcc('U', 'Y', 'V', 'Y'));
}

}  // namespace
}  // namespace playmaker::vision
