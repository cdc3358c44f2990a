#pragma once
// The camera's lens and pose from the white field lines in its image (`playmaker
// calibrate-camera`), as SSL-Vision calibrates: points along every line of the field model (the
// touch and goal lines, the halfway line, the centre circle, the defense areas) are projected with
// the current estimate, the white line is looked for across each one (its centre, to a fraction of
// a pixel), and the focal length, radial distortion k1 and k2, the pose and (where the view can
// tell it) the principal point are fitted by Levenberg-Marquardt to put every point on the middle
// of its line (the residual is across the line, so a point may slide along it). The search
// narrows round after round.
//
// Frames: the field frame is SSL-Vision's, in metres: x along the field's length (toward the goal
// on the image's right when the camera's yaw is 0), y along its width, z up from the floor. A
// solution with the camera below the floor is a mirrored field frame (one axis of the points given
// points the wrong way) and is refused.
//
// One view of a flat field cannot tell the focal length from the camera's height well when the
// camera looks straight down: unless the fit can tell them apart, the focal length is kept as it
// was, or the height (`camera_height_m`, a tape measure's) is fixed and the focal length fitted.
// The principal point likewise joins the fit only where the view tells it from the camera's tilt
// (their correlation in the fit below 0.98); the notes say what was kept and why.

#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "playmaker/core/camera_model.h"
#include "playmaker/core/field.h"
#include "playmaker/vision/vision_config.h"

namespace playmaker::vision {

class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A point on a field line and the line's direction there (z = 0).
struct LinePoint {
  Vec2 pos_m{0.0, 0.0};
  Vec2 tangent{1.0, 0.0};
};
// Every line of `field` sampled every `spacing_m`, its ends kept clear of crossings by a line
// width.
[[nodiscard]] std::vector<LinePoint> field_line_points(const FieldGeometry& field,
                                                       double spacing_m = 0.02);

struct FieldCalibrationSettings {
  std::optional<double> camera_height_m;  // fixed: the focal length is fitted instead
  bool fit_distortion = true;             // k1, k2
  int rounds = 8;
  double first_search_px = 24.0;  // how far across each line its white is looked for, at first
  double last_search_px = 5.0;
};

struct FieldCalibrationResult {
  CameraCalibration camera;
  double line_rms_px = 0.0;  // across the lines, over the points fitted
  std::size_t line_points = 0;
  double held_out_rms_px = 0.0;  // over the line points left out of the fit (every fifth)
  std::size_t held_out_points = 0;
  std::vector<std::string> notes;  // what was fixed and why
};

// From BGR images of one camera and a first estimate (the config's, or pose_from_points'). Throws
// CalibrationError when too few line points are found or the solution is physically wrong.
[[nodiscard]] FieldCalibrationResult calibrate_from_field_lines(
    const std::vector<cv::Mat>& images, const FieldGeometry& field,
    const CameraCalibration& initial, const FieldCalibrationSettings& settings = {});

// The pose (and the focal length when `fit_focal`) from a few field points the user clicked,
// starting from `initial`. Throws CalibrationError naming the flipped axis when the points only
// fit a camera below the floor (a mirrored field frame), or when they fit nothing.
[[nodiscard]] CameraCalibration pose_from_points(const CameraCalibration& initial,
                                                 const std::vector<FieldPointObservation>& points);

// RMS reprojection error of points (for points not used in the fit, such as the penalty mark).
[[nodiscard]] double reprojection_rms_px(const CameraCalibration& camera,
                                         const std::vector<FieldPointObservation>& points);

// The field model drawn over `image` with `camera` (for the debug image).
[[nodiscard]] cv::Mat draw_field_model(const cv::Mat& image, const CameraCalibration& camera,
                                       const FieldGeometry& field);

}  // namespace playmaker::vision
