#pragma once
// A calibrated pinhole camera with OpenCV-style lens distortion, shared by the vision (pixel →
// field) and the simulator's renderer (field → pixel). Pure Eigen: the pose solver (solvePnP)
// lives in vision, which has OpenCV.
//
// Frames (named in the variables, as Drake does): the vision frame is SSL-Vision's, in metres, z
// up from the floor, whichever goal we attack; not the attack frame (`_attack`, +x toward the
// goal we attack) that the strategy works in. The camera frame is OpenCV's: +x to the image
// right, +y to the image bottom, +z along the optical axis. The pose maps vision to camera:
// p_cam = rotation * p_vision + translation_m.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "playmaker/core/config.h"
#include "playmaker/core/geometry.h"

namespace playmaker {

using Vec3 = Eigen::Vector3d;

struct CameraIntrinsics {
  double fx_px = 900.0;  // focal lengths in pixels
  double fy_px = 900.0;
  double cx_px = 390.0;  // principal point
  double cy_px = 290.0;

  bool operator==(const CameraIntrinsics&) const = default;
};

// OpenCV's five-coefficient model (radial k1, k2, k3; tangential p1, p2), on normalised image
// coordinates (x/z, y/z).
struct LensDistortion {
  double k1 = 0.0;
  double k2 = 0.0;
  double p1 = 0.0;
  double p2 = 0.0;
  double k3 = 0.0;

  [[nodiscard]] bool is_zero() const {
    return k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0 && k3 == 0.0;
  }
  // Normalised undistorted → normalised distorted.
  [[nodiscard]] Vec2 distort(const Vec2& xy) const;
  // Normalised distorted → normalised undistorted (Newton iterations; converges for the
  // distortions of real lenses inside the image). Returns the best estimate even when it did not
  // converge to 1e-12.
  [[nodiscard]] Vec2 undistort(const Vec2& xy_distorted) const;

  bool operator==(const LensDistortion&) const = default;
};

// World (field) → camera. Rotation is orthonormal.
struct CameraPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 translation_m = Vec3::Zero();

  // Where the camera's optical centre is in the vision frame.
  [[nodiscard]] Vec3 position_m() const { return -rotation.transpose() * translation_m; }

  // A camera at `position_m` looking at `target_m`; `yaw_rad` is the field direction (in the floor
  // plane) that the image's +x axis points to. Throws std::invalid_argument when the camera looks
  // along `yaw` or position equals target.
  [[nodiscard]] static CameraPose look_at(const Vec3& position_m, const Vec3& target_m,
                                          double yaw_rad = 0.0);
  // From OpenCV's rvec (Rodrigues axis × angle) and tvec.
  [[nodiscard]] static CameraPose from_rodrigues(const Vec3& rvec, const Vec3& tvec_m);
  [[nodiscard]] Vec3 rodrigues() const;

  bool operator==(const CameraPose&) const = default;
};

struct CameraCalibration {
  int camera_id = 0;
  int image_width_px = 780;
  int image_height_px = 580;
  CameraIntrinsics intrinsics;
  LensDistortion distortion;
  CameraPose pose = CameraPose::look_at({0.0, 0.0, 4.0}, {0.0, 0.0, 0.0});

  // Field point → pixel, with distortion; nullopt when the point is behind the camera. The pixel
  // may lie outside the image.
  [[nodiscard]] std::optional<Vec2> project(const Vec3& field_point_m) const;
  // Pixel → the field point on the horizontal plane z = height_m seen through that pixel;
  // nullopt when the ray does not meet the plane in front of the camera.
  [[nodiscard]] std::optional<Vec2> unproject(const Vec2& pixel, double height_m = 0.0) const;
  // The unit viewing ray through a pixel, in the vision frame (from position_m()).
  [[nodiscard]] Vec3 ray_vision(const Vec2& pixel) const;
  [[nodiscard]] bool in_image(const Vec2& pixel, double margin_px = 0.0) const {
    return pixel.x() >= -margin_px && pixel.y() >= -margin_px &&
           pixel.x() <= image_width_px + margin_px && pixel.y() <= image_height_px + margin_px;
  }

  bool operator==(const CameraCalibration&) const = default;
};

// Limits of validate(), shared with the config reader.
struct CameraLimits {
  static constexpr int kMinImageSidePx = 16;
  static constexpr int kMaxImageSidePx = 8192;
  static constexpr double kMinFocalPx = 1.0;
  static constexpr double kMaxFocalPx = 1e5;
  static constexpr double kMaxAbsPrincipalPx = 1e4;
  // A sanity bound, not a property of lenses: calibrated SSL cameras have |k| well under 1 (a
  // wide-angle lens k1 ≈ -0.3). A coefficient of 10 or more is a typo or a unit mix-up (and makes
  // undistort()'s Newton steps diverge inside the image), so it is refused rather than used.
  static constexpr double kMaxAbsDistortion = 10.0;
  // Above the floor (z > 0) and below the roof of any hall the SSL has played in.
  static constexpr double kMaxHeightM = 30.0;
};

// The rules for a camera, whoever supplies it (a config file, solvePnP, an SSL-Vision geometry
// packet): every number finite; image size within [16, 8192] px; focal lengths within [1, 1e5] px
// (positive); the principal point within ±1e4 px; every distortion coefficient |k| < 10; the
// rotation orthonormal; the camera's optical centre above the floor (0 < z <= 30 m). nullopt
// when usable; otherwise the first problem, named by its key in read()'s format
// ("image_size_px", "fx_px", "distortion", "pose", ...).
[[nodiscard]] std::optional<config::Problem> validate(const CameraCalibration& calibration);

// Reads one camera: `id`, `image_size_px: [w, h]`, `fx_px`, `fy_px`, `cx_px`, `cy_px`,
// `distortion: [k1, k2, p1, p2, k3]` and `pose:` with either `rvec` + `tvec_m` (OpenCV) or
// `position_m: [x, y, z]`, optional `look_at_m: [x, y, z]` (default: straight below) and
// `yaw_deg`. Calls node.finish(): a caller that reads more keys of the same mapping reads them
// first. The result passes validate(); a problem is located at its key.
void read(config::Node& node, CameraCalibration& calibration);

}  // namespace playmaker
