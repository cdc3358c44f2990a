#include "playmaker/core/camera_model.h"

#include <gtest/gtest.h>

#include "playmaker/core/random.h"

namespace playmaker {
namespace {

CameraCalibration overhead(const LensDistortion& d) {
  CameraCalibration c;
  c.intrinsics = {900.0, 900.0, 390.0, 290.0};
  c.distortion = d;
  c.pose = CameraPose::look_at({0.1, -0.05, 4.0}, {0.0, 0.0, 0.0}, 0.02);
  return c;
}

class CameraRoundTrip : public ::testing::TestWithParam<LensDistortion> {};

TEST_P(CameraRoundTrip, ProjectThenUnprojectRecoversFieldPointsWithin5mm) {
  const CameraCalibration cam = overhead(GetParam());
  Rng rng(7);
  int seen = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p{rng.uniform(-1.6, 1.6), rng.uniform(-1.3, 1.3), rng.uniform(0.0, 0.2)};
    const auto px = cam.project(p);
    ASSERT_TRUE(px.has_value());
    if (!cam.in_image(*px)) continue;
    ++seen;
    const auto back = cam.unproject(*px, p.z());
    ASSERT_TRUE(back.has_value());
    EXPECT_LT((*back - p.head<2>()).norm(), 0.005) << p.transpose();
    EXPECT_LT((*back - p.head<2>()).norm(), 1e-6) << "exact up to the undistortion's tolerance";
  }
  EXPECT_GT(seen, 1000);
}

INSTANTIATE_TEST_SUITE_P(Lenses, CameraRoundTrip,
                         ::testing::Values(LensDistortion{}, LensDistortion{-0.08, 0.01, 0, 0, 0},
                                           LensDistortion{-0.25, 0.08, 0.001, -0.002, -0.01},
                                           LensDistortion{0.1, -0.02, 0.0, 0.0, 0.0}));

TEST(CameraModel, LookingStraightDownMapsFieldAxesToTheImage) {
  CameraCalibration cam = overhead({});
  cam.pose = CameraPose::look_at({0, 0, 4}, {0, 0, 0}, 0.0);
  const Vec2 c = *cam.project({0, 0, 0});
  EXPECT_NEAR(c.x(), 390.0, 1e-9);
  EXPECT_NEAR(c.y(), 290.0, 1e-9);
  // +x field is image right, +y field is image up; 1 m at 4 m is fx / 4 pixels.
  EXPECT_NEAR(cam.project({1, 0, 0})->x(), 390.0 + 225.0, 1e-9);
  EXPECT_NEAR(cam.project({0, 1, 0})->y(), 290.0 - 225.0, 1e-9);
  EXPECT_NEAR(cam.pose.position_m().z(), 4.0, 1e-12);
}

TEST(CameraModel, PointsBehindTheCameraDoNotProject) {
  const CameraCalibration cam = overhead({});
  EXPECT_FALSE(cam.project({0, 0, 5.0}).has_value());
  EXPECT_FALSE(cam.unproject({390, 290}, 5.0).has_value());
}

TEST(CameraModel, UndistortInvertsDistort) {
  const LensDistortion d{-0.25, 0.08, 0.001, -0.002, -0.01};
  for (double x = -0.5; x <= 0.5; x += 0.05)
    for (double y = -0.4; y <= 0.4; y += 0.05) {
      const Vec2 p{x, y};
      EXPECT_LT((d.undistort(d.distort(p)) - p).norm(), 1e-10);
    }
}

TEST(CameraModel, RodriguesRoundTrip) {
  const CameraPose pose = CameraPose::look_at({0.3, 0.2, 3.5}, {0.1, 0.0, 0.0}, 0.7);
  const CameraPose back = CameraPose::from_rodrigues(pose.rodrigues(), pose.translation_m);
  EXPECT_LT((back.rotation - pose.rotation).norm(), 1e-12);
}

TEST(CameraModel, ReadsPoseAndIntrinsics) {
  auto n = config::Node::load_string(R"(id: 2
image_size_px: [640, 480]
fx_px: 700
fy_px: 710
cx_px: 320
cy_px: 240
distortion: [-0.1, 0.02, 0, 0, 0]
pose: {position_m: [1.0, 0.5, 3.0], yaw_deg: 90}
)",
                                     "cam.yaml");
  CameraCalibration c;
  read(n, c);
  EXPECT_EQ(c.camera_id, 2);
  EXPECT_EQ(c.image_width_px, 640);
  EXPECT_EQ(c.intrinsics.fy_px, 710.0);
  EXPECT_EQ(c.distortion.k1, -0.1);
  EXPECT_LT((c.pose.position_m() - Vec3{1.0, 0.5, 3.0}).norm(), 1e-12);
  // yaw 90°: the image's +x is the field's +y.
  const Vec2 a = *c.project({1.0, 0.5, 0.0}), b = *c.project({1.0, 0.6, 0.0});
  EXPECT_GT(b.x() - a.x(), 20.0);
  EXPECT_NEAR(b.y() - a.y(), 0.0, 1e-6);
}

TEST(CameraModel, BadConfigNamesFileLineAndKey) {
  auto bad = [](const char* text) {
    try {
      auto n = config::Node::load_string(text, "cam.yaml");
      CameraCalibration c;
      read(n, c);
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(bad("distortion: [1, 2]\n"),
            "cam.yaml:1:13: error: distortion: expected [k1], [k1, k2, p1, p2] or [k1, k2, p1, p2, "
            "k3]");
  EXPECT_EQ(bad("pose: {position_m: [0, 0]}\n"),
            "cam.yaml:1:20: error: pose.position_m: expected [x, y, z], saw 2 numbers");
  EXPECT_NE(bad("pose: {position_m: [0, 0, -1]}\n").find("must be above"), std::string::npos);
  EXPECT_NE(bad("fx_px: 0\n").find("cam.yaml:1:8"), std::string::npos);
  EXPECT_NE(bad("lens: 3\n").find("lens"), std::string::npos);
}

}  // namespace
}  // namespace playmaker
