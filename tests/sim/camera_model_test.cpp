// The camera model: noise, latency, missed detections, occlusion, two cameras.

#include <gtest/gtest.h>

#include <cmath>

#include "playmaker/sim/camera_model.h"

namespace playmaker::sim {
namespace {

constexpr double kFrame_s = 1.0 / 60.0;
constexpr double kBallRadius_m = 0.0215;

TruthState scene(double t_s) {
  TruthState s;
  s.t_s = t_s;
  s.ball.pos_m = Vec2(0.5, -0.3);
  s.robots.push_back({TeamColor::kBlue, 3, {{-0.4, 0.2}, 1.0}, {0.0, 0.0}, 0.0, false});
  s.robots.push_back({TeamColor::kYellow, 5, {{0.7, 0.6}, -2.0}, {0.0, 0.0}, 0.0, false});
  return s;
}

struct Stats {
  double mean = 0.0, sigma = 0.0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (const double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (const double x : v) s.sigma += (x - s.mean) * (x - s.mean);
  s.sigma = std::sqrt(s.sigma / static_cast<double>(v.size() - 1));
  return s;
}

TEST(CameraModel, NoiseHasTheConfiguredMeanAndSpread) {
  CameraConfig config;
  config.ball_pos_sigma_m = 0.004;
  config.robot_pos_sigma_m = 0.003;
  config.robot_heading_sigma_rad = 0.05;
  CameraModel camera(config, FieldGeometry{}, RobotModel{}, kBallRadius_m, Rng(3));
  std::vector<double> bx, by, rx, rth;
  for (int i = 1; i <= 4000; ++i) {
    camera.observe(scene(i * kFrame_s));
    for (const DetectionFrame& f : camera.take(i * kFrame_s)) {
      ASSERT_EQ(f.balls.size(), 1u);
      ASSERT_EQ(f.robots_blue.size(), 1u);
      ASSERT_EQ(f.robots_yellow.size(), 1u);
      EXPECT_EQ(f.robots_blue[0].id, 3);
      EXPECT_EQ(f.robots_yellow[0].id, 5);
      bx.push_back(f.balls[0].pos_m.x());
      by.push_back(f.balls[0].pos_m.y());
      rx.push_back(f.robots_yellow[0].pos_m.x());
      rth.push_back(angle_diff(f.robots_blue[0].orientation_rad, 1.0));
    }
  }
  ASSERT_EQ(bx.size(), 4000u);
  EXPECT_NEAR(stats(bx).mean, 0.5, 0.0005);
  EXPECT_NEAR(stats(by).mean, -0.3, 0.0005);
  EXPECT_NEAR(stats(bx).sigma, 0.004, 0.0004);
  EXPECT_NEAR(stats(by).sigma, 0.004, 0.0004);
  EXPECT_NEAR(stats(rx).mean, 0.7, 0.0005);
  EXPECT_NEAR(stats(rx).sigma, 0.003, 0.0003);
  EXPECT_NEAR(stats(rth).mean, 0.0, 0.005);
  EXPECT_NEAR(stats(rth).sigma, 0.05, 0.005);
}

TEST(CameraModel, FramesArriveAfterTheirLatencyInOrder) {
  CameraConfig config;
  config.latency_s = 0.05;  // three frames
  CameraModel camera(config, FieldGeometry{}, RobotModel{}, kBallRadius_m, Rng(1));
  std::vector<DetectionFrame> got;
  for (int i = 1; i <= 60; ++i) {
    const double t = i * kFrame_s;
    camera.observe(scene(t));
    const std::vector<DetectionFrame> frames = camera.take(t);
    if (i <= 3) {
      EXPECT_TRUE(frames.empty()) << "frame " << i;
    }
    for (const DetectionFrame& f : frames) {
      EXPECT_NEAR(f.t_sent_s - f.t_capture_s, 0.05, 1e-9);
      EXPECT_LE(f.t_sent_s, t + 1e-9);
      EXPECT_GT(f.t_sent_s, t - kFrame_s);  // delivered in the first frame it could be
      got.push_back(f);
    }
  }
  ASSERT_EQ(got.size(), 57u);
  for (std::size_t i = 1; i < got.size(); ++i)
    EXPECT_EQ(got[i].frame_number, got[i - 1].frame_number + 1);
}

TEST(CameraModel, CapturesAtItsOwnRate) {
  CameraConfig config;
  config.rate_hz = 30.0;
  CameraModel camera(config, FieldGeometry{}, RobotModel{}, kBallRadius_m, Rng(1));
  int frames = 0;
  for (int i = 1; i <= 60; ++i) {
    camera.observe(scene(i * kFrame_s));
    frames += static_cast<int>(camera.take(i * kFrame_s).size());
  }
  EXPECT_EQ(frames, 30);
}

TEST(CameraModel, MissesObjectsAtTheConfiguredRate) {
  CameraConfig config;
  config.ball_miss_probability = 0.2;
  config.robot_miss_probability = 0.05;
  CameraModel camera(config, FieldGeometry{}, RobotModel{}, kBallRadius_m, Rng(9));
  int balls = 0, robots = 0;
  constexpr int kFrames = 10000;
  for (int i = 1; i <= kFrames; ++i) {
    camera.observe(scene(i * kFrame_s));
    for (const DetectionFrame& f : camera.take(i * kFrame_s)) {
      balls += static_cast<int>(f.balls.size());
      robots += static_cast<int>(f.robots_blue.size() + f.robots_yellow.size());
    }
  }
  EXPECT_NEAR(1.0 - balls / static_cast<double>(kFrames), 0.2, 0.015);
  EXPECT_NEAR(1.0 - robots / (2.0 * kFrames), 0.05, 0.01);
}

TEST(CameraModel, BallUnderOrBehindARobotIsNotSeen) {
  CameraConfig config;
  config.height_m = 4.0;
  const RobotModel model;
  CameraModel camera(config, FieldGeometry{}, model, kBallRadius_m, Rng(1));
  const std::vector<RobotTruth> robots{
      {TeamColor::kBlue, 0, {{1.0, 0.0}, 0.0}, {0.0, 0.0}, 0.0, false}};
  const double touching = model.radius_m + kBallRadius_m + 0.002;
  // Under the robot.
  EXPECT_TRUE(camera.occluded(0, {1.03, 0.01}, 0.0, robots));
  // Just behind it as seen from the camera above the centre: in its shadow.
  EXPECT_TRUE(camera.occluded(0, {1.0 + touching, 0.0}, 0.0, robots));
  // In front of it, beside it, far from it.
  EXPECT_FALSE(camera.occluded(0, {1.0 - touching, 0.0}, 0.0, robots));
  EXPECT_FALSE(camera.occluded(0, {1.0, touching + 0.03}, 0.0, robots));
  EXPECT_FALSE(camera.occluded(0, {-0.5, 0.4}, 0.0, robots));
  // A camera straight above the robot sees a ball touching it on any side.
  CameraModel low(config, FieldGeometry{}, model, kBallRadius_m, Rng(1));
  const std::vector<RobotTruth> centre{
      {TeamColor::kBlue, 0, {{0.0, 0.0}, 0.0}, {0.0, 0.0}, 0.0, false}};
  EXPECT_FALSE(low.occluded(0, {touching, 0.0}, 0.0, centre));

  // And the frames leave the hidden ball out, unless occlusion is off.
  TruthState s;
  s.t_s = kFrame_s;
  s.ball.pos_m = Vec2(1.0 + touching, 0.0);
  s.robots = robots;
  camera.observe(s);
  EXPECT_TRUE(camera.take(1.0)[0].balls.empty());
  config.occlusion = false;
  CameraModel seeing(config, FieldGeometry{}, model, kBallRadius_m, Rng(1));
  seeing.observe(s);
  EXPECT_EQ(seeing.take(1.0)[0].balls.size(), 1u);
}

TEST(CameraModel, TwoCamerasBothReportObjectsInTheOverlap) {
  CameraConfig config;
  config.count = 2;
  config.overlap_m = 0.3;
  CameraModel camera(config, FieldGeometry{}, RobotModel{}, kBallRadius_m, Rng(1));
  TruthState s;
  s.t_s = kFrame_s;
  s.ball.pos_m = Vec2(0.1, 0.0);  // in the overlap
  s.robots.push_back({TeamColor::kBlue, 1, {{-1.0, 0.0}, 0.0}, {0.0, 0.0}, 0.0, false});
  s.robots.push_back({TeamColor::kBlue, 2, {{1.0, 0.0}, 0.0}, {0.0, 0.0}, 0.0, false});
  camera.observe(s);
  const std::vector<DetectionFrame> frames = camera.take(1.0);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].camera_id, 0);
  EXPECT_EQ(frames[1].camera_id, 1);
  EXPECT_EQ(frames[0].balls.size(), 1u);
  EXPECT_EQ(frames[1].balls.size(), 1u);
  ASSERT_EQ(frames[0].robots_blue.size(), 1u);
  EXPECT_EQ(frames[0].robots_blue[0].id, 1);
  ASSERT_EQ(frames[1].robots_blue.size(), 1u);
  EXPECT_EQ(frames[1].robots_blue[0].id, 2);
}

}  // namespace
}  // namespace playmaker::sim
