// `playmaker calibrate-camera` (issue 19): the lens and the pose from the field lines of rendered
// frames of the simulator's camera (with distortion), from a rough first estimate; a few clicked
// points give that estimate, and points of a mirrored field frame are refused naming the axis.

#include "playmaker/vision/field_calibration.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "playmaker/sim_render/camera_renderer.h"

namespace playmaker::vision {
namespace {

CameraCalibration truth() {
  CameraCalibration c;
  c.intrinsics = {900.0, 900.0, 390.0, 290.0};
  c.distortion = {-0.08, 0.01, 0.0, 0.0, 0.0};
  c.pose = CameraPose::look_at({0.06, -0.04, 4.0}, {0.12, 0.05, 0.0}, 0.02);
  return c;
}

// Two frames with robots on the field (they hide bits of the lines) and the image noise.
std::vector<cv::Mat> frames() {
  const sim::CameraRenderer renderer(truth(), FieldGeometry{});
  std::vector<cv::Mat> out;
  Rng rng(7);
  for (int k = 0; k < 2; ++k) {
    sim::RenderScene scene;
    scene.balls.push_back({{0.2 * k, -0.3}, 0.0});
    for (int i = 0; i < 6; ++i)
      scene.robots.push_back({i % 2 ? TeamColor::kBlue : TeamColor::kYellow,
                              i,
                              {{-1.2 + 0.45 * i + 0.1 * k, 0.3 * (i % 3) - 0.35}, 0.5 * i}});
    out.push_back(renderer.render(scene, rng));
  }
  return out;
}

CameraCalibration rough() {
  CameraCalibration c;
  c.intrinsics = {860.0, 860.0, 390.0, 290.0};
  c.pose = CameraPose::look_at({0.0, 0.0, 4.0}, {0.0, 0.0, 0.0}, 0.0);
  return c;
}

TEST(FieldCalibration, RecoversTheLensAndThePoseFromTheLines) {
  const CameraCalibration t = truth();
  FieldCalibrationSettings s;
  s.camera_height_m = t.pose.position_m().z();  // measured: the focal length is fitted
  const FieldCalibrationResult r =
      calibrate_from_field_lines(frames(), FieldGeometry{}, rough(), s);
  EXPECT_GT(r.line_points, 400u);
  EXPECT_LT(r.line_rms_px, 0.5);
  EXPECT_GT(r.held_out_points, 100u);
  EXPECT_LT(r.held_out_rms_px, 0.5);
  EXPECT_LT((r.camera.pose.position_m() - t.pose.position_m()).norm(), 0.01)
      << r.camera.pose.position_m().transpose();
  EXPECT_NEAR(r.camera.intrinsics.fx_px, 900.0, 9.0);
  // k1 and k2 trade against each other over a field's radii: the lens as a whole is checked below.
  EXPECT_NEAR(r.camera.distortion.k1, -0.08, 0.03);
  // Every field point lands where the true camera puts it, to a fraction of a pixel.
  double worst = 0.0;
  for (const LinePoint& p : field_line_points(FieldGeometry{}, 0.1)) {
    const Vec3 a{p.pos_m.x(), p.pos_m.y(), 0.0};
    worst = std::max(worst, (*r.camera.project(a) - *t.project(a)).norm());
  }
  EXPECT_LT(worst, 1.0);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.front().find("height is fixed"), std::string::npos) << r.notes.front();
  // Looking nearly straight down, the principal point cannot be told from the tilt: kept, said.
  EXPECT_NE(r.notes.back().find("principal point"), std::string::npos) << r.notes.back();
  EXPECT_EQ(r.camera.intrinsics.cx_px, 390.0);
}

TEST(FieldCalibration, WithoutTheHeightOneViewSaysWhatItKept) {
  const FieldCalibrationResult r = calibrate_from_field_lines(frames(), FieldGeometry{}, rough());
  bool said = false;
  for (const std::string& n : r.notes) said |= n.find("focal length") != std::string::npos;
  EXPECT_TRUE(said);
  EXPECT_LT(r.line_rms_px, 1.0);
}

TEST(FieldCalibration, AnImageOfAnotherSizeOrNoLinesIsAnError) {
  EXPECT_THROW(
      (void)calibrate_from_field_lines({cv::Mat(100, 100, CV_8UC3)}, FieldGeometry{}, rough()),
      CalibrationError);
  const cv::Mat green(580, 780, CV_8UC3, cv::Scalar(20, 100, 20));
  try {
    (void)calibrate_from_field_lines({green}, FieldGeometry{}, rough());
    FAIL() << "no lines, no error";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("points of the field lines were found"), std::string::npos)
        << e.what();
  }
}

std::vector<FieldPointObservation> clicked(const CameraCalibration& c) {
  std::vector<FieldPointObservation> out;
  for (const Vec3& p : {Vec3{-1.4, -1.2, 0}, Vec3{1.4, -1.2, 0}, Vec3{1.4, 1.2, 0},
                        Vec3{-1.4, 1.2, 0}, Vec3{0.0, 0.23, 0}, Vec3{1.175, 0.5, 0}})
    out.push_back({p, *c.project(p)});
  return out;
}

TEST(FieldCalibration, AFewClickedPointsGiveTheFirstEstimate) {
  const CameraCalibration t = truth();
  CameraCalibration start = rough();
  start.intrinsics = t.intrinsics;
  start.distortion = t.distortion;
  const CameraCalibration c = pose_from_points(start, clicked(t));
  EXPECT_LT((c.pose.position_m() - t.pose.position_m()).norm(), 0.01);
  EXPECT_LT(reprojection_rms_px(c, clicked(t)), 0.1);
}

TEST(FieldCalibration, AMirroredFieldFrameIsRefusedNamingTheAxis) {
  const CameraCalibration t = truth();
  std::vector<FieldPointObservation> points = clicked(t);
  for (auto& p : points) p.field_m.y() = -p.field_m.y();  // image down taken as +y
  CameraCalibration start = rough();
  start.intrinsics = t.intrinsics;
  try {
    (void)pose_from_points(start, points);
    FAIL() << "a mirrored frame was accepted";
  } catch (const CalibrationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("below the floor"), std::string::npos) << what;
    EXPECT_NE(what.find("its y axis points the wrong way"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace playmaker::vision
