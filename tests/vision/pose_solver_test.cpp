#include "playmaker/vision/pose_solver.h"

#include <gtest/gtest.h>

#include "playmaker/core/random.h"

namespace playmaker::vision {
namespace {

CameraCalibration truth() {
  CameraCalibration c;
  c.intrinsics = {900.0, 900.0, 390.0, 290.0};
  c.distortion = {-0.08, 0.01, 0.0, 0.0, 0.0};
  c.pose = CameraPose::look_at({0.15, -0.1, 4.0}, {0.05, 0.05, 0.0}, 0.03);
  return c;
}

std::vector<FieldPointObservation> observe(const CameraCalibration& c, double noise_px, Rng& rng) {
  // Field markings: the corners, the halfway line's ends, the centre and the defense corners.
  const std::vector<Vec2> marks{{-1.4, -1.2},  {1.4, -1.2}, {1.4, 1.2},  {-1.4, 1.2},
                                {0.0, -1.2},   {0.0, 1.2},  {0.0, 0.0},  {-1.175, 0.5},
                                {1.175, -0.5}, {0.23, 0.0}, {-0.23, 0.0}};
  std::vector<FieldPointObservation> out;
  for (const Vec2& m : marks) {
    const Vec3 p{m.x(), m.y(), 0.0};
    const Vec2 px = *c.project(p) + Vec2{rng.gaussian(noise_px), rng.gaussian(noise_px)};
    out.push_back({p, px});
  }
  return out;
}

TEST(PoseSolver, RecoversThePoseFromFieldMarkings) {
  const CameraCalibration t = truth();
  Rng rng(3);
  for (const double noise_px : {0.0, 0.3}) {
    CameraCalibration guess = t;
    guess.pose = {};
    const auto s = solve_camera_pose(guess, observe(t, noise_px, rng));
    ASSERT_TRUE(s.has_value());
    EXPECT_LT(s->rms_reprojection_error_px, 2.0 * noise_px + 1e-3);  // 2-D error of σ per axis
    EXPECT_LT((s->pose.position_m() - t.pose.position_m()).norm(), noise_px > 0 ? 0.02 : 1e-4);
    // What matters: the field positions the solved camera gives.
    guess.pose = s->pose;
    for (double x = -1.3; x <= 1.3; x += 0.26)
      for (double y = -1.1; y <= 1.1; y += 0.22) {
        const Vec2 px = *t.project({x, y, 0.15});
        EXPECT_LT((*guess.unproject(px, 0.15) - Vec2{x, y}).norm(), 0.005);
      }
  }
}

TEST(PoseSolver, TooFewPointsGiveNothing) {
  Rng rng(1);
  auto pts = observe(truth(), 0.0, rng);
  pts.resize(3);
  EXPECT_FALSE(solve_camera_pose(truth(), pts).has_value());
}

TEST(PoseSolver, ConfigFieldPointsReplaceThePose) {
  Rng rng(2);
  const auto pts = observe(truth(), 0.0, rng);
  std::string text =
      "calibration: {fx_px: 900, fy_px: 900, cx_px: 390, cy_px: 290, distortion: "
      "[-0.08, 0.01, 0, 0, 0]}\nfield_points:\n";
  for (const auto& p : pts)
    text += "  - {field_m: [" + std::to_string(p.field_m.x()) + ", " +
            std::to_string(p.field_m.y()) + "], pixel: [" + std::to_string(p.pixel.x()) + ", " +
            std::to_string(p.pixel.y()) + "]}\n";
  auto n = config::Node::load_string(text, "camera.yaml");
  CameraConfig c;
  read(n, c);
  EXPECT_LT((c.calibration.pose.position_m() - truth().pose.position_m()).norm(), 1e-3);

  auto few = config::Node::load_string("field_points:\n  - {field_m: [0, 0], pixel: [1, 2]}\n",
                                       "camera.yaml");
  try {
    read(few, c);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "camera.yaml:2:3: error: field_points: solvePnP needs at least 4 points, saw 1");
  }
}

// Field points that only a camera under the floor sees as given (the pixels of one looking up):
// solvePnP fits them, and the config refuses the fit as it would refuse such a pose typed in.
TEST(PoseSolver, ConfigRefusesASolvedPoseUnderTheFloor) {
  CameraCalibration below = truth();
  below.pose = CameraPose::look_at({0.15, -0.1, -4.0}, {0.05, 0.05, 0.0}, 0.03);
  Rng rng(4);
  std::string text =
      "calibration: {fx_px: 900, fy_px: 900, cx_px: 390, cy_px: 290, distortion: "
      "[-0.08, 0.01, 0, 0, 0]}\nfield_points:\n";
  for (const auto& p : observe(below, 0.0, rng))
    text += "  - {field_m: [" + std::to_string(p.field_m.x()) + ", " +
            std::to_string(p.field_m.y()) + "], pixel: [" + std::to_string(p.pixel.x()) + ", " +
            std::to_string(p.pixel.y()) + "]}\n";
  auto n = config::Node::load_string(text, "camera.yaml");
  CameraConfig c;
  try {
    read(n, c);
    FAIL() << "a camera 4 m under the floor was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 80),
              "camera.yaml:3:3: error: field_points: the solved pose is not usable: pose: the c");
    EXPECT_NE(std::string(e.what()).find("height -4.000 m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace playmaker::vision
