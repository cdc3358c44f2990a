// `playmaker calibrate-camera` as a user runs it (issue 19): the real binary on rendered frames of
// a camera with a lens and a tilt the config does not know, and a config with a rough camera. It
// fits the lines, reports the errors (a check point included), writes the camera section back into
// the config (which then reads as the true camera) and a debug image; points of a mirrored field
// frame are refused with exit 3 and the config is left as it was.

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "playmaker/sim_render/camera_renderer.h"
#include "playmaker/source_tree.h"
#include "playmaker/vision/vision_config.h"

namespace playmaker::app {
namespace {

namespace fs = std::filesystem;

struct ProcessRun {
  int exit_code = -1;
  std::string out;  // stdout and stderr
};

ProcessRun run(const std::string& args) {
  ProcessRun r;
  const std::string command = std::string(PLAYMAKER_BINARY) + " " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) r.out += buffer;
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

class CalibrateCameraCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("playmaker-calibrate-camera-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    truth_.intrinsics = {900.0, 900.0, 390.0, 290.0};
    truth_.distortion = {-0.08, 0.01, 0.0, 0.0, 0.0};
    truth_.pose = CameraPose::look_at({0.06, -0.04, 4.0}, {0.12, 0.05, 0.0}, 0.02);
    const sim::CameraRenderer renderer(truth_, FieldGeometry{});
    Rng rng(5);
    for (int k = 0; k < 2; ++k) {
      sim::RenderScene scene;
      scene.robots.push_back({TeamColor::kBlue, 1, {{-0.5 + 0.2 * k, 0.3}, 0.4}});
      scene.robots.push_back({TeamColor::kYellow, 2, {{0.7, -0.4 + 0.1 * k}, 1.4}});
      ASSERT_TRUE(cv::imwrite((dir_ / ("f" + std::to_string(k) + ".png")).string(),
                              renderer.render(scene, rng)));
    }
    config_ = dir_ / "vision.yaml";
    std::ofstream(config_) << "# a rough camera\ncolors: " << PLAYMAKER_SOURCE_DIR
                           << "/config/vision/colors.yaml\n"
                           << "cameras:\n"
                              "  - source: \"\"\n"
                              "    calibration:\n"
                              "      id: 0\n"
                              "      image_size_px: [780, 580]\n"
                              "      fx_px: 860\n"
                              "      fy_px: 860\n"
                              "      cx_px: 390\n"
                              "      cy_px: 290\n"
                              "      distortion: [0.0, 0.0, 0.0, 0.0, 0.0]\n"
                              "      pose:\n"
                              "        position_m: [0.0, 0.0, 4.0]\n"
                              "        yaw_deg: 0\n"
                              "\n# the end\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string images() const {
    return "--image " + (dir_ / "f0.png").string() + " --image " + (dir_ / "f1.png").string();
  }
  std::string point(const Vec3& field, bool mirror_y = false) const {
    const Vec2 px = *truth_.project(field);
    return fmt::format(" --{} {},{}={:.2f},{:.2f}", mirror_y ? "point" : "check", field.x(),
                       mirror_y ? -field.y() : field.y(), px.x(), px.y());
  }

  fs::path dir_, config_;
  CameraCalibration truth_;
};

TEST_F(CalibrateCameraCli, FitsTheLinesAndWritesTheCameraBack) {
  const fs::path debug = dir_ / "debug.png";
  // The penalty mark, clicked, as a point the fit does not use.
  const ProcessRun r =
      run("calibrate-camera " + images() + " --config " + config_.string() +
          " --height 4.0 --debug-image " + debug.string() + point({0.95, 0.0, 0.0}));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("lines: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("check points: 1 at 0."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("note: the camera's height is fixed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote camera 0 into"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(debug));
  EXPECT_FALSE(fs::exists(config_.string() + ".tmp"));
  const std::string text = read_text(config_);
  EXPECT_NE(text.find("# a rough camera"), std::string::npos) << "the rest of the file is kept";
  EXPECT_NE(text.find("# the end"), std::string::npos);
  const vision::VisionConfig back = vision::load_vision_config(config_);
  const CameraCalibration& c = back.cameras.at(0).calibration;
  EXPECT_LT((c.pose.position_m() - truth_.pose.position_m()).norm(), 0.01);
  EXPECT_NEAR(c.intrinsics.fx_px, 900.0, 9.0);
}

TEST_F(CalibrateCameraCli, AMirroredFrameIsRefusedAndTheConfigKept) {
  const std::string before = read_text(config_);
  std::string points;
  for (const Vec3& p : {Vec3{-1.4, -1.2, 0}, Vec3{1.4, -1.2, 0}, Vec3{1.4, 1.2, 0},
                        Vec3{-1.4, 1.2, 0}, Vec3{0.0, 0.23, 0}})
    points += point(p, true);
  const ProcessRun r =
      run("calibrate-camera " + images() + " --config " + config_.string() + points);
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("mirrored"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("y axis"), std::string::npos) << r.out;
  EXPECT_EQ(read_text(config_), before);
  const ProcessRun bad =
      run("calibrate-camera " + images() + " --config " + config_.string() + " --point 1,2,3");
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("expected X,Y=PX,PY"), std::string::npos) << bad.out;
}

}  // namespace
}  // namespace playmaker::app
