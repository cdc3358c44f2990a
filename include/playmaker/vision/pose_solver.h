#pragma once
// The camera's pose from known field points (OpenCV solvePnP), given its intrinsics and
// distortion.

#include <optional>
#include <vector>

#include "playmaker/core/camera_model.h"
#include "playmaker/vision/vision_config.h"

namespace playmaker::vision {

struct PoseSolution {
  CameraPose pose;
  double rms_reprojection_error_px = 0.0;
};

// nullopt with fewer than four points or when solvePnP fails.
[[nodiscard]] std::optional<PoseSolution> solve_camera_pose(
    const CameraCalibration& intrinsics_and_distortion,
    const std::vector<FieldPointObservation>& points);

}  // namespace playmaker::vision
