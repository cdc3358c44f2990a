#pragma once
// The vision's configuration (config/vision/vision.yaml): colour classes, detector limits and the
// cameras, each with its id, frame source and calibration.

#include <filesystem>
#include <string>
#include <vector>

#include "playmaker/core/camera_model.h"
#include "playmaker/core/config.h"
#include "playmaker/vision/color_table.h"
#include "playmaker/vision/detector.h"
#include "playmaker/vision/image.h"

namespace playmaker::vision {

// A field point of known position and where it appears in the image, for solvePnP.
struct FieldPointObservation {
  Vec3 field_m{0.0, 0.0, 0.0};
  Vec2 pixel{0.0, 0.0};

  bool operator==(const FieldPointObservation&) const = default;
};

// Which OpenCV capture back-end opens a camera's source. kAuto picks one from the source: V4L2
// for a device index or /dev/video*, the image-sequence reader for a name with '%', FFmpeg for
// any other file or URL. kAny lets OpenCV try every back-end it has, which includes gphoto2's
// still-camera drivers: a second per attempt spent probing USB, on every reopen.
enum class CaptureBackend { kAuto, kAny, kV4l2, kFfmpeg, kGstreamer, kImages };

struct CameraConfig {
  CameraCalibration calibration;
  // What VideoCapture opens: a device index ("0"), a device path ("/dev/video0"), a video file
  // or an image sequence ("frames/img_%04d.png"). Empty: the camera is fed by the caller.
  std::string source;
  PixelFormat format = PixelFormat::kBgr;  // kUyvy/kYuyv ask the device for raw YUV 4:2:2
  CaptureBackend backend = CaptureBackend::kAuto;
  double reopen_interval_s = 1.0;  // after a failure, wait this long before reopening
  // When given (at least four), the pose is found from them with solvePnP and replaces any
  // `pose` of the calibration.
  std::vector<FieldPointObservation> field_points;
  double max_reprojection_error_px = 3.0;  // solvePnP results worse than this are rejected

  bool operator==(const CameraConfig&) const = default;
};

struct VisionConfig {
  ColorConfig colors;
  DetectorConfig detector;
  std::vector<CameraConfig> cameras{CameraConfig{}};

  [[nodiscard]] const CameraConfig* camera(int camera_id) const {
    for (const auto& c : cameras)
      if (c.calibration.camera_id == camera_id) return &c;
    return nullptr;
  }
  bool operator==(const VisionConfig&) const = default;
};

void read(config::Node& node, CameraConfig& camera);
void read(config::Node& node, VisionConfig& vision);
// Throws config::ConfigError located in the file.
[[nodiscard]] VisionConfig load_vision_config(const std::filesystem::path& path);
// config/vision/vision.yaml of the source tree.
[[nodiscard]] std::filesystem::path default_vision_config_path();

}  // namespace playmaker::vision
