// `playmaker vision --explain` (issue 19): the detector says why it kept or rejected every blob
// and which id dots each robot candidate has; the pattern's number of required dots is
// configuration (a centre dot alone in centre-only mode); a robot with dots missing is placed
// without bias toward the missing ones.

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "playmaker/sim_render/camera_renderer.h"
#include "playmaker/vision/opencv_image.h"
#include "playmaker/vision/pattern.h"
#include "playmaker/vision/pipeline.h"
#include "playmaker/vision/vision_config.h"

namespace playmaker::vision {
namespace {

// A frame of the default camera, with robots' id dots painted over (the slots in `hide`).
struct Frame {
  cv::Mat image;
  VisionConfig config = load_vision_config(default_vision_config_path());
};

Frame render(const sim::RenderScene& scene, double ball_radius_m,
             const std::vector<std::pair<sim::SceneRobot, std::vector<int>>>& hide) {
  Frame f;
  sim::RenderConfig look;
  look.ball_radius_m = ball_radius_m;
  const CameraCalibration& camera = f.config.cameras.front().calibration;
  const sim::CameraRenderer renderer(camera, FieldGeometry{}, look);
  Rng rng(3);
  f.image = renderer.render(scene, rng);
  for (const auto& [robot, slots] : hide) {
    for (const int slot : slots) {
      const Vec2 at = robot.pose.pos_m + rotate(kIdDotOffsetsM()[static_cast<std::size_t>(slot)],
                                                robot.pose.theta_rad);
      const auto px = camera.project({at.x(), at.y(), look.robot_height_m});
      if (!px) throw std::logic_error("a hidden dot is not in the image");
      cv::circle(
          f.image,
          cv::Point(static_cast<int>(std::lround(px->x())), static_cast<int>(std::lround(px->y()))),
          9, cv::Scalar(30, 30, 30), cv::FILLED);
    }
  }
  return f;
}

const RobotExplanation* candidate_near(const DetectionExplanation& e, ColorClass team,
                                       const Vec2& pos_m) {
  for (const RobotExplanation& r : e.robots)
    if (r.team == team && (r.centre_m - pos_m).norm() < 0.03) return &r;
  return nullptr;
}

TEST(Explain, ATooSmallBallAndARobotWithOneDotSayWhy) {
  const sim::SceneRobot whole{TeamColor::kBlue, 3, {{-0.4, 0.3}, 0.4}};
  const sim::SceneRobot one_dot{TeamColor::kYellow, 5, {{0.5, 0.4}, 1.0}};
  sim::RenderScene scene;
  scene.balls.push_back({{0.3, -0.2}, 0.0});
  scene.robots = {whole, one_dot};
  // A ball of 16 mm instead of 43: about a seventh of the area the detector expects there.
  const Frame f = render(scene, 0.008, {{one_dot, {kFrontRight, kBackLeft, kBackRight}}});
  VisionPipeline pipeline(f.config);
  DetectionExplanation e;
  const DetectionFrame d = pipeline.process(
      view_of(f.image), f.config.cameras.front().calibration.camera_id, 0, 0.0, 0.0, &e);

  EXPECT_TRUE(d.balls.empty());
  ASSERT_EQ(d.robots_blue.size(), 1u);
  EXPECT_EQ(d.robots_blue[0].id, 3);
  EXPECT_TRUE(d.robots_yellow.empty());

  const auto ball = std::find_if(e.blobs.begin(), e.blobs.end(), [](const BlobExplanation& b) {
    return b.color == ColorClass::kOrange;
  });
  ASSERT_NE(ball, e.blobs.end()) << "the ball's blob is listed";
  EXPECT_EQ(ball->verdict, BlobVerdict::kTooSmall) << ball->detail;
  EXPECT_LT(ball->area_px, 0.25 * ball->expected_area_px);
  ASSERT_TRUE(ball->field_m.has_value());
  EXPECT_LT((*ball->field_m - Vec2{0.3, -0.2}).norm(), 0.02);

  const RobotExplanation* kept = candidate_near(e, ColorClass::kBlue, whole.pose.pos_m);
  ASSERT_NE(kept, nullptr);
  EXPECT_TRUE(kept->kept);
  EXPECT_EQ(kept->dots_used, 4);
  EXPECT_EQ(kept->why, "robot 3");

  const RobotExplanation* lone = candidate_near(e, ColorClass::kYellow, one_dot.pose.pos_m);
  ASSERT_NE(lone, nullptr) << "the centre dot is a candidate";
  EXPECT_FALSE(lone->kept);
  EXPECT_EQ(lone->dots_used, 1);
  const auto used =
      std::count_if(lone->dots.begin(), lone->dots.end(), [](const NearDot& n) { return n.used; });
  EXPECT_EQ(used, 1);
  ASSERT_FALSE(lone->dots.empty());
  EXPECT_NEAR(lone->dots.front().distance_m, 0.065, 0.01);
  EXPECT_TRUE(lone->dots.front().pink == pattern_pink(5)[kFrontLeft]);

  const std::string text = format_explanation(e, f.config.detector);
  EXPECT_NE(text.find("orange"), std::string::npos) << text;
  EXPECT_NE(text.find("rejected: too small"), std::string::npos) << text;
  EXPECT_NE(text.find("rejected: no pattern dots near enough (1 id dot at 65 ± 25 mm, 2 needed)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("robot 3"), std::string::npos) << text;
}

TEST(Explain, ExplainingChangesNothingInTheDetections) {
  sim::RenderScene scene;
  scene.balls.push_back({{0.1, 0.1}, 0.0});
  for (int i = 0; i < 5; ++i)
    scene.robots.push_back({i % 2 ? TeamColor::kBlue : TeamColor::kYellow,
                            i,
                            {{-1.0 + 0.45 * i, 0.2 * (i % 3) - 0.2}, 0.7 * i}});
  const Frame f = render(scene, 0.0215, {});
  VisionPipeline pipeline(f.config);
  const int id = f.config.cameras.front().calibration.camera_id;
  const DetectionFrame plain = pipeline.process(view_of(f.image), id);
  DetectionExplanation e;
  const DetectionFrame explained = pipeline.process(view_of(f.image), id, 0, 0.0, 0.0, &e);
  EXPECT_EQ(plain, explained);
  EXPECT_EQ(plain.robots_blue.size() + plain.robots_yellow.size(), 5u);
  EXPECT_EQ(std::count_if(e.robots.begin(), e.robots.end(),
                          [](const RobotExplanation& r) { return r.kept; }),
            5);
}

TEST(Pattern, CentreOnlyModeKeepsARobotWithoutDotsAtItsCentreDot) {
  const sim::SceneRobot bare{TeamColor::kYellow, 9, {{0.6, -0.5}, 2.0}};
  sim::RenderScene scene;
  scene.robots = {bare};
  Frame f = render(scene, 0.0215, {{bare, {kFrontLeft, kFrontRight, kBackLeft, kBackRight}}});
  const int id = f.config.cameras.front().calibration.camera_id;
  {
    VisionPipeline standard(f.config);
    EXPECT_TRUE(standard.process(view_of(f.image), id).robots_yellow.empty());
  }
  f.config.detector.min_id_dots = 0;
  VisionPipeline centre_only(f.config);
  const DetectionFrame d = centre_only.process(view_of(f.image), id);
  ASSERT_EQ(d.robots_yellow.size(), 1u);
  EXPECT_EQ(d.robots_yellow[0].id, -1);
  EXPECT_LT((d.robots_yellow[0].pos_m - bare.pose.pos_m).norm(), 0.006);
  EXPECT_LE(d.robots_yellow[0].confidence, kCentreOnlyConfidence);
}

TEST(Pattern, MissingDotsDoNotPullThePosition) {
  // The same robot with all four dots, and with the two left ones or the two back ones gone:
  // the position stays where the robot is (a bias toward the missing dots would show as an
  // error of several mm along them).
  const sim::SceneRobot robot{TeamColor::kBlue, 6, {{-0.3, -0.45}, -0.6}};
  sim::RenderScene scene;
  scene.robots = {robot};
  for (const std::vector<int>& hidden :
       {std::vector<int>{}, {kFrontLeft, kBackLeft}, {kBackLeft, kBackRight}, {kFrontRight}}) {
    const Frame f = render(scene, 0.0215, {{robot, hidden}});
    VisionPipeline pipeline(f.config);
    const DetectionFrame d =
        pipeline.process(view_of(f.image), f.config.cameras.front().calibration.camera_id);
    ASSERT_EQ(d.robots_blue.size(), 1u) << hidden.size() << " hidden";
    EXPECT_LT((d.robots_blue[0].pos_m - robot.pose.pos_m).norm(), 0.005) << hidden.size();
    // Two dots of one side are 90° apart, as the other side's are: that pair fits two
    // orientations (the position is right with either); every other set fixes it.
    if (hidden != std::vector<int>{kFrontLeft, kBackLeft}) {
      EXPECT_LT(std::abs(wrap_angle(d.robots_blue[0].orientation_rad - robot.pose.theta_rad)), 0.1)
          << hidden.size();
    }
  }
}

TEST(Pattern, OnlyTheStandardPatternIsAccepted) {
  config::Node n = config::Node::load_string("pattern: \"2008\"\n", "vision.yaml");
  DetectorConfig c;
  EXPECT_THROW(read(n, c), config::ConfigError);
}

}  // namespace
}  // namespace playmaker::vision
