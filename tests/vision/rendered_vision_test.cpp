// The whole vision on rendered images with known truth: every id, any orientation, across the
// field, through lens distortion, with noise and a lighting gradient.

#include "playmaker/sim_vision/rendered_vision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "playmaker/vision/vision_config.h"

namespace playmaker {
namespace {

struct Errors {
  double ball_max_m = 0.0;
  double robot_max_m = 0.0;
  double orientation_max_rad = 0.0;
  int robots = 0;
  int missed = 0;
  int wrong_id = 0;
};

const RobotDetection* find_robot(const std::vector<RobotDetection>& list, const Vec2& pos_m) {
  const RobotDetection* best = nullptr;
  for (const auto& r : list)
    if ((r.pos_m - pos_m).norm() < 0.09 &&
        (!best || (r.pos_m - pos_m).norm() < (best->pos_m - pos_m).norm()))
      best = &r;
  return best;
}

void compare(const sim::RenderScene& scene, const DetectionFrame& frame, Errors& e) {
  for (const auto& b : scene.balls) {
    ASSERT_FALSE(frame.balls.empty()) << "ball at " << b.pos_m.transpose() << " not seen";
    e.ball_max_m = std::max(e.ball_max_m, (frame.balls.front().pos_m - b.pos_m).norm());
  }
  for (const auto& r : scene.robots) {
    const auto& list = r.team == TeamColor::kBlue ? frame.robots_blue : frame.robots_yellow;
    const RobotDetection* d = find_robot(list, r.pose.pos_m);
    ++e.robots;
    if (d == nullptr) {
      ++e.missed;
      ADD_FAILURE() << "robot " << r.id << " at " << r.pose.pos_m.transpose() << " not seen";
      continue;
    }
    if (d->id != r.id) {
      ++e.wrong_id;
      ADD_FAILURE() << "robot " << r.id << " at " << r.pose.pos_m.transpose() << " read as "
                    << d->id;
    }
    e.robot_max_m = std::max(e.robot_max_m, (d->pos_m - r.pose.pos_m).norm());
    e.orientation_max_rad =
        std::max(e.orientation_max_rad, std::abs(angle_diff(d->orientation_rad, r.pose.theta_rad)));
  }
}

vision::VisionConfig default_config() {
  return vision::load_vision_config(vision::default_vision_config_path());
}

TEST(RenderedVision, EveryIdAnyOrientationAcrossTheFieldWithNoise) {
  const FieldGeometry field;
  sim::RenderedVision cam(default_config(), field, {}, 42);
  Rng rng(2024);
  Errors e;
  // 40 frames of ten robots each (both teams, random ids so that each id appears often) and a
  // ball, placed at random without overlap over the whole field.
  for (int frame = 0; frame < 40; ++frame) {
    sim::RenderScene scene;
    auto free_at = [&](const Vec2& p, double clearance_m) {
      for (const auto& r : scene.robots)
        if ((r.pose.pos_m - p).norm() < clearance_m) return false;
      return true;
    };
    for (int k = 0; k < 10; ++k) {
      for (int attempt = 0; attempt < 100; ++attempt) {
        const Vec2 p{rng.uniform(-1.3, 1.3), rng.uniform(-1.1, 1.1)};
        if (!free_at(p, 0.2)) continue;
        sim::SceneRobot r;
        r.team = k % 2 == 0 ? TeamColor::kBlue : TeamColor::kYellow;
        r.id = (frame * 5 + k / 2) % 16;  // every id, in both colours, over the frames
        r.pose = {p, rng.uniform(-kPi, kPi)};
        scene.robots.push_back(r);
        break;
      }
    }
    for (int attempt = 0; attempt < 100; ++attempt) {
      const Vec2 p{rng.uniform(-1.35, 1.35), rng.uniform(-1.15, 1.15)};
      if (!free_at(p, 0.13)) continue;
      scene.balls.push_back({p, 0.0});
      break;
    }
    const auto frames = cam.detect(scene, static_cast<std::uint64_t>(frame), frame / 60.0);
    ASSERT_EQ(frames.size(), 1u);
    compare(scene, frames.front(), e);
    EXPECT_EQ(frames.front().robots_blue.size() + frames.front().robots_yellow.size(),
              scene.robots.size())
        << "no phantom robots";
  }
  RecordProperty("ball_max_mm", std::to_string(e.ball_max_m * 1000));
  RecordProperty("robot_max_mm", std::to_string(e.robot_max_m * 1000));
  RecordProperty("orientation_max_deg", std::to_string(e.orientation_max_rad * 180 / kPi));
  std::printf("ball max %.2f mm, robot max %.2f mm, orientation max %.2f deg, %d robots\n",
              e.ball_max_m * 1e3, e.robot_max_m * 1e3, e.orientation_max_rad * 180 / kPi, e.robots);
  EXPECT_LT(e.ball_max_m, 0.010);
  EXPECT_LT(e.robot_max_m, 0.010);
  EXPECT_LT(e.orientation_max_rad, 3.0 * kPi / 180.0);
  EXPECT_EQ(e.missed, 0);
  EXPECT_EQ(e.wrong_id, 0);
}

TEST(RenderedVision, AllSixteenIdsInOneFrameAtEveryQuarterTurn) {
  const FieldGeometry field;
  sim::RenderedVision cam(default_config(), field, {}, 3);
  for (int turn = 0; turn < 8; ++turn) {
    sim::RenderScene scene;
    for (int id = 0; id < 16; ++id) {
      sim::SceneRobot r;
      r.team = turn % 2 == 0 ? TeamColor::kBlue : TeamColor::kYellow;
      r.id = id;
      r.pose = {{-1.2 + 0.8 * (id % 4), -0.9 + 0.6 * (id / 4)}, wrap_angle(turn * kPi / 4 + 0.1)};
      scene.robots.push_back(r);
    }
    const auto frames = cam.detect(scene, static_cast<std::uint64_t>(turn), 0.0);
    Errors e;
    compare(scene, frames.front(), e);
    EXPECT_EQ(e.wrong_id, 0) << "turn " << turn;
    EXPECT_LT(e.robot_max_m, 0.010);
    EXPECT_LT(e.orientation_max_rad, 3.0 * kPi / 180.0);
  }
}

TEST(RenderedVision, UyvyInputGivesTheSameDetections) {
  const FieldGeometry field;
  const vision::VisionConfig config = default_config();
  sim::CameraRenderer renderer(config.cameras.front().calibration, field);
  vision::VisionPipeline pipeline(config);
  sim::RenderScene scene;
  scene.balls.push_back({{0.4, -0.3}, 0.0});
  for (int id = 0; id < 6; ++id)
    scene.robots.push_back({id % 2 ? TeamColor::kYellow : TeamColor::kBlue,
                            id,
                            {{-1.0 + 0.4 * id, 0.5 - 0.2 * id}, 0.3 * id}});
  Rng rng(5);
  const cv::Mat bgr = renderer.render(scene, rng);
  const DetectionFrame a = pipeline.process(vision::view_of(bgr), 0);
  const cv::Mat yuv = vision::bgr_to_yuv422(bgr, vision::PixelFormat::kUyvy);
  const DetectionFrame b = pipeline.process(vision::view_of(yuv, vision::PixelFormat::kUyvy), 0);
  ASSERT_EQ(a.balls.size(), 1u);
  ASSERT_EQ(b.balls.size(), 1u);
  EXPECT_LT((a.balls[0].pos_m - b.balls[0].pos_m).norm(), 0.005);
  ASSERT_EQ(b.robots_blue.size(), 3u);
  ASSERT_EQ(b.robots_yellow.size(), 3u);
  Errors e;
  compare(scene, b, e);
  EXPECT_EQ(e.wrong_id, 0);
  EXPECT_LT(e.robot_max_m, 0.010);
}

TEST(RenderedVision, EmptyFieldHasNoDetectionsAndBadImagesAreRejected) {
  const FieldGeometry field;
  sim::RenderedVision cam(default_config(), field, {}, 9);
  const auto frames = cam.detect({}, 0, 0.0);
  EXPECT_TRUE(frames.front().balls.empty());
  EXPECT_TRUE(frames.front().robots_blue.empty());
  EXPECT_TRUE(frames.front().robots_yellow.empty());
  vision::ImageView bad;
  const DetectionFrame f = cam.pipeline().process(bad, 0);
  EXPECT_TRUE(f.balls.empty());
  EXPECT_EQ(cam.pipeline().rejected_images(), 1u);
  const cv::Mat image(580, 780, CV_8UC3, cv::Scalar(0, 0, 0));
  (void)cam.pipeline().process(vision::view_of(image), 7);  // no camera 7
  EXPECT_EQ(cam.pipeline().rejected_images(), 2u);
}

}  // namespace
}  // namespace playmaker

namespace playmaker {
namespace {

TEST(RenderedVision, TwoCamerasEachWithItsIdAndTiltedPose) {
  vision::VisionConfig config = vision::load_vision_config(vision::default_vision_config_path());
  // Two cameras over the two halves, looking slightly outward, with different lenses.
  vision::CameraConfig left = config.cameras.front();
  left.calibration.camera_id = 0;
  left.calibration.intrinsics = {650.0, 650.0, 390.0, 290.0};
  left.calibration.pose = CameraPose::look_at({-0.7, 0.0, 3.5}, {-0.8, 0.05, 0.0}, 0.0);
  vision::CameraConfig right = left;
  right.calibration.camera_id = 1;
  right.calibration.distortion = {-0.15, 0.03, 0.0005, -0.0005, 0.0};
  right.calibration.pose = CameraPose::look_at({0.7, 0.0, 3.5}, {0.8, -0.05, 0.0}, 0.0);
  config.cameras = {left, right};
  sim::RenderedVision cams(config, FieldGeometry{}, {}, 8);
  sim::RenderScene scene;
  scene.robots.push_back({TeamColor::kBlue, 5, {{-1.0, 0.6}, 2.0}});
  scene.robots.push_back({TeamColor::kYellow, 12, {{1.1, -0.7}, -1.0}});
  scene.balls.push_back({{0.9, 0.4}, 0.0});
  const auto frames = cams.detect(scene, 3, 0.05);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].camera_id, 0);
  EXPECT_EQ(frames[1].camera_id, 1);
  ASSERT_EQ(frames[0].robots_blue.size(), 1u);
  EXPECT_EQ(frames[0].robots_blue[0].id, 5);
  EXPECT_LT((frames[0].robots_blue[0].pos_m - Vec2{-1.0, 0.6}).norm(), 0.01);
  EXPECT_LT(std::abs(angle_diff(frames[0].robots_blue[0].orientation_rad, 2.0)), 3 * kPi / 180);
  ASSERT_EQ(frames[1].robots_yellow.size(), 1u);
  EXPECT_EQ(frames[1].robots_yellow[0].id, 12);
  EXPECT_LT((frames[1].robots_yellow[0].pos_m - Vec2{1.1, -0.7}).norm(), 0.01);
  ASSERT_EQ(frames[1].balls.size(), 1u);
  EXPECT_LT((frames[1].balls[0].pos_m - Vec2{0.9, 0.4}).norm(), 0.01);
  // The views overlap (as SSL cameras do): where both see the ball, both place it right.
  for (const auto& b : frames[0].balls) EXPECT_LT((b.pos_m - Vec2{0.9, 0.4}).norm(), 0.01);
}

TEST(Detector, BallShapeChecksRejectAStripeOfOrange) {
  vision::VisionConfig config = vision::load_vision_config(vision::default_vision_config_path());
  const CameraCalibration& cam = config.cameras.front().calibration;
  cv::Mat img(cam.image_height_px, cam.image_width_px, CV_8UC3, cv::Scalar(20, 100, 20));
  // A ball-sized disc and a stripe of the same area.
  cv::circle(img, {300, 300}, 5, cv::Scalar(0, 128, 255), cv::FILLED);
  cv::rectangle(img, cv::Rect(500, 300, 40, 2), cv::Scalar(0, 128, 255), cv::FILLED);
  vision::VisionPipeline pipeline(config);
  const DetectionFrame f = pipeline.process(vision::view_of(img), cam.camera_id);
  ASSERT_EQ(f.balls.size(), 1u);
  EXPECT_NEAR(f.balls[0].pixel.x(), 300.0, 0.01);
  EXPECT_NEAR(f.balls[0].pixel.y(), 300.0, 0.01);
}

}  // namespace
}  // namespace playmaker
