#include "playmaker/core/camera_model.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>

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

// Each bad camera in the file is refused with the error located at its key; the message pins the
// rule (validate(): finite, focal lengths positive, |k| < 10, image size positive, above the
// floor).
struct BadCamera {
  const char* what;
  const char* text;
  const char* expected;
};

class CameraConfigErrors : public ::testing::TestWithParam<BadCamera> {};

TEST_P(CameraConfigErrors, NameFileLineKeyAndRule) {
  const BadCamera& c = GetParam();
  try {
    auto n = config::Node::load_string(c.text, "cam.yaml");
    CameraCalibration cal;
    read(n, cal);
    FAIL() << "no error for " << c.what;
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), c.expected) << c.what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, CameraConfigErrors,
    ::testing::Values(
        BadCamera{"nan focal length", "fx_px: .nan\n",
                  "cam.yaml:1:8: error: fx_px: expected a finite number, saw '.nan'"},
        BadCamera{"negative focal length", "fy_px: -900\n",
                  "cam.yaml:1:8: error: fy_px: -900 is out of range [1, 100000]"},
        BadCamera{"infinite principal point", "cx_px: .inf\n",
                  "cam.yaml:1:8: error: cx_px: expected a finite number, saw '.inf'"},
        BadCamera{"nan distortion", "distortion: [.nan, 0, 0, 0, 0]\n",
                  "cam.yaml:1:14: error: distortion: expected a finite number, saw '.nan'"},
        BadCamera{"huge radial distortion", "distortion: [-0.1, 12, 0, 0, 0]\n",
                  "cam.yaml:1:13: error: distortion: k2 = 12 is not within ±10"},
        BadCamera{"huge tangential distortion", "distortion: [0, 0, 0, -10, 0]\n",
                  "cam.yaml:1:13: error: distortion: p2 = -10 is not within ±10"},
        BadCamera{"zero image size", "image_size_px: [0, 580]\n",
                  "cam.yaml:1:16: error: image_size_px: expected [width, height] between 16 "
                  "and 8192"},
        BadCamera{"negative image size", "image_size_px: [780, -580]\n",
                  "cam.yaml:1:16: error: image_size_px: expected [width, height] between 16 "
                  "and 8192"},
        BadCamera{"nan camera position", "pose: {position_m: [0, .nan, 4]}\n",
                  "cam.yaml:1:24: error: pose.position_m: expected a finite number, saw '.nan'"},
        BadCamera{"infinite translation", "pose: {rvec: [3.14159, 0, 0], tvec_m: [0, 0, -.inf]}\n",
                  "cam.yaml:1:46: error: pose.tvec_m: expected a finite number, saw '-.inf'"},
        BadCamera{"camera under the floor (OpenCV pose)",
                  "pose: {rvec: [3.14159265, 0, 0], tvec_m: [0, 0, -4]}\n",
                  "cam.yaml:1:7: error: pose: the camera is at height -4.000 m, not above the "
                  "floor and below 30 m"},
        BadCamera{"camera on the floor looking at a point below it",
                  "pose: {position_m: [0, 0, 0], look_at_m: [0, 0, -1]}\n",
                  "cam.yaml:1:7: error: pose: the camera is at height 0.000 m, not above the "
                  "floor and below 30 m"},
        BadCamera{"camera through the roof", "pose: {position_m: [0, 0, 300]}\n",
                  "cam.yaml:1:7: error: pose: the camera is at height 300.000 m, not above the "
                  "floor and below 30 m"}),
    [](const ::testing::TestParamInfo<BadCamera>& p) {
      std::string name = p.param.what;
      for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return name;
    });

TEST(CameraModel, ValidateAcceptsTheDefaultAndRefusesABrokenRotation) {
  CameraCalibration c;
  EXPECT_EQ(validate(c), std::nullopt);
  c.pose.rotation(0, 0) = 2.0;
  const auto problem = validate(c);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->key, "pose");
  EXPECT_NE(problem->message.find("not a rotation"), std::string::npos) << problem->message;
  c = CameraCalibration{};
  c.intrinsics.fx_px = std::nan("");
  EXPECT_EQ(validate(c)->to_string(), "fx_px: focal length nan px is not within [1, 100000]");
}

}  // namespace
}  // namespace playmaker
