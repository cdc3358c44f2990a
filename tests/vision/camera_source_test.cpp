#include "playmaker/vision/camera_source.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "playmaker/sim_render/camera_renderer.h"

namespace playmaker::vision {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("playmaker_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(CameraVisionSource, ReadsAnImageSequenceAndReopensItWhenItEnds) {
  const auto dir = temp_dir("camera_source");
  VisionConfig config = load_vision_config(default_vision_config_path());
  const sim::CameraRenderer renderer(config.cameras.front().calibration, FieldGeometry{});
  Rng rng(11);
  for (int i = 0; i < 3; ++i) {
    sim::RenderScene scene;
    scene.balls.push_back({{0.1 * i, -0.2}, 0.0});
    scene.robots.push_back({TeamColor::kYellow, 7, {{-0.5, 0.4}, 0.5 * i}});
    char name[32];
    std::snprintf(name, sizeof name, "img_%04d.png", i);
    ASSERT_TRUE(cv::imwrite((dir / name).string(), renderer.render(scene, rng)));
  }
  config.cameras.front().source = (dir / "img_%04d.png").string();
  config.cameras.front().reopen_interval_s = 0.01;
  MonotonicClock clock;
  std::vector<LogRecord> records;
  CameraVisionSource source(config, clock, Logger::capture(&records, LogLevel::kInfo));
  int seen = 0;
  for (int i = 0; i < 400 && seen < 6; ++i) {
    for (const DetectionFrame& f : source.poll(0.05)) {
      ASSERT_EQ(f.balls.size(), 1u);
      ASSERT_EQ(f.robots_yellow.size(), 1u);
      EXPECT_EQ(f.robots_yellow[0].id, 7);
      EXPECT_LT((f.robots_yellow[0].pos_m - Vec2{-0.5, 0.4}).norm(), 0.01);
      EXPECT_LE(f.t_capture_s, f.t_sent_s);
      ++seen;
    }
  }
  EXPECT_GE(seen, 6) << "frames kept coming after the sequence ended and was reopened";
  const auto status = source.status();
  ASSERT_EQ(status.size(), 1u);
  EXPECT_GE(status[0].reopens, 1u);
  std::filesystem::remove_all(dir);
}

TEST(CameraVisionSource, AMissingCameraIsReportedAndPollDoesNotBlock) {
  VisionConfig config = load_vision_config(default_vision_config_path());
  config.cameras.front().source = "/nonexistent/playmaker_camera";
  config.cameras.front().reopen_interval_s = 0.01;
  MonotonicClock clock;
  std::vector<LogRecord> records;
  CameraVisionSource source(config, clock, Logger::capture(&records, LogLevel::kWarn));
  const double t0 = clock.now_s();
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(source.poll(0.01).empty());
  EXPECT_LT(clock.now_s() - t0, 1.0);
  for (int i = 0; i < 500 && source.status().front().failures < 3; ++i) (void)source.poll(0.01);
  EXPECT_GE(source.status().front().failures, 3u);
  // With the back-end chosen from the source, a failed open is quick: no probing of USB still
  // cameras (gphoto2), which took a second per attempt here.
  EXPECT_LT(clock.now_s() - t0, 2.0);
  EXPECT_FALSE(source.status().front().open);
  // Reported once per failure streak, not once per retry.
  ASSERT_GE(records.size(), 1u);
  EXPECT_NE(records.front().message.find("cannot open"), std::string::npos);
  EXPECT_EQ(records.size(), 1u);
}

TEST(CameraCapture, TheBackEndIsChosenFromTheSourceUnlessTheConfigNamesOne) {
  EXPECT_EQ(capture_api("0", CaptureBackend::kAuto), cv::CAP_V4L2);
  EXPECT_EQ(capture_api("/dev/video2", CaptureBackend::kAuto), cv::CAP_V4L2);
  EXPECT_EQ(capture_api("frames/img_%04d.png", CaptureBackend::kAuto), cv::CAP_IMAGES);
  EXPECT_EQ(capture_api("match.mp4", CaptureBackend::kAuto), cv::CAP_FFMPEG);
  EXPECT_EQ(capture_api("rtsp://10.0.0.2/cam", CaptureBackend::kAuto), cv::CAP_FFMPEG);
  EXPECT_EQ(capture_api("match.mp4", CaptureBackend::kGstreamer), cv::CAP_GSTREAMER);
  EXPECT_EQ(capture_api("0", CaptureBackend::kAny), cv::CAP_ANY);
}

TEST(CameraCapture, RawYuvBuffersAreViewedWithTheConfiguredSize) {
  const cv::Mat raw(1, 8 * 4 * 2, CV_8UC1, cv::Scalar(128));
  const ImageView v = view_of_capture(raw, PixelFormat::kYuyv, 8, 4);
  EXPECT_TRUE(v.valid());
  EXPECT_EQ(v.stride_bytes, 16);
  EXPECT_FALSE(view_of_capture(raw, PixelFormat::kYuyv, 9, 4).valid());
  EXPECT_FALSE(view_of_capture(cv::Mat(4, 8, CV_8UC1), PixelFormat::kBgr, 8, 4).valid());
}

}  // namespace
}  // namespace playmaker::vision
