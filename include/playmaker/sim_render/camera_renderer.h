#pragma once
// The rendered overhead camera: draws what a calibrated camera above the field would see (the
// field and its lines, robots with dark tops and their standard 2010 patterns, the ball), through
// the camera model and its lens distortion, with a lighting gradient and image noise, so that the
// real vision code runs on it in tests and in `playmaker sim --vision camera`.
//
// Depends on core and OpenCV only: its input is a scene of its own that the caller fills from the
// simulator's truth. Positions are metres in the vision (SSL-Vision) frame.

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "playmaker/core/camera_model.h"
#include "playmaker/core/config.h"
#include "playmaker/core/field.h"
#include "playmaker/core/random.h"
#include "playmaker/core/team.h"

namespace playmaker::sim {

struct SceneRobot {
  TeamColor team = TeamColor::kBlue;
  int id = 0;  // pattern id 0..15
  Pose2 pose;

  bool operator==(const SceneRobot&) const = default;
};

struct SceneBall {
  Vec2 pos_m{0.0, 0.0};
  double height_m = 0.0;  // of the ball's bottom above the floor (0: rolling)

  bool operator==(const SceneBall&) const = default;
};

struct RenderScene {
  std::vector<SceneBall> balls;
  std::vector<SceneRobot> robots;

  bool operator==(const RenderScene&) const = default;
};

// 8-bit B, G, R.
struct Bgr {
  std::uint8_t b = 0, g = 0, r = 0;
  bool operator==(const Bgr&) const = default;
};

struct RenderConfig {
  // Colours as printed: the template colours of ssl-protocols.md §4, a darker field (#146414, a
  // carpet under hall light) and a matte dark robot top.
  Bgr field{20, 100, 20};
  Bgr line{255, 255, 255};
  Bgr floor{70, 70, 70};  // outside the walls
  Bgr wall{40, 40, 40};
  Bgr robot_top{30, 30, 30};
  Bgr robot_side{45, 45, 45};
  Bgr ball{0, 128, 255};
  Bgr blue{255, 0, 0};
  Bgr yellow{0, 255, 255};
  Bgr pink{255, 0, 255};
  Bgr green{0, 255, 0};
  double noise_sigma = 4.0;  // Gaussian noise per channel, in 8-bit levels
  // Lighting: a gain that goes linearly from left to right across the image, times a vignette
  // that darkens the corners by `vignette` (0.1: 10 %).
  double light_gain_left = 0.85;
  double light_gain_right = 1.15;
  double vignette = 0.1;
  // The robots' and ball's size (RobotModel and the rules' ball).
  double robot_radius_m = 0.09;
  double robot_front_m = 0.07;  // centre to the flat front
  double robot_height_m = 0.15;
  double ball_radius_m = 0.0215;

  bool operator==(const RenderConfig&) const = default;
};

void read(config::Node& node, RenderConfig& config);

// Keeps the per-pixel viewing rays and the empty field image of one camera (a few MB). Copyable;
// render() is const and thread-compatible.
class CameraRenderer {
 public:
  CameraRenderer(CameraCalibration camera, FieldGeometry field, RenderConfig config = {});

  // A CV_8UC3 BGR image of camera().image_width_px × image_height_px. The noise comes from `rng`
  // (a seeded run renders the same images).
  [[nodiscard]] cv::Mat render(const RenderScene& scene, Rng& rng) const;
  void render_into(const RenderScene& scene, Rng& rng, cv::Mat& out) const;

  [[nodiscard]] const CameraCalibration& camera() const { return camera_; }
  [[nodiscard]] const FieldGeometry& field() const { return field_; }
  [[nodiscard]] const RenderConfig& config() const { return config_; }

 private:
  struct Ray {
    float dx, dy, dz;
  };
  [[nodiscard]] Bgr field_color(double x_m, double y_m) const;
  // The parts of render_into, in order; `depth` is the nearest hit so far per pixel.
  void draw_robot(const SceneRobot& robot, cv::Mat& out, std::vector<float>& depth) const;
  void draw_ball(const SceneBall& ball, cv::Mat& out, std::vector<float>& depth) const;
  void light_and_noise(cv::Mat& out, Rng& rng) const;

  CameraCalibration camera_;
  FieldGeometry field_;
  RenderConfig config_;
  Vec3 origin_m_;
  std::vector<Ray> rays_;     // per pixel, vision frame, unit
  std::vector<float> gain_;   // lighting per pixel
  cv::Mat background_;        // the field, before lighting and noise
  std::vector<float> noise_;  // a table of N(0, sigma) samples
};

}  // namespace playmaker::sim
