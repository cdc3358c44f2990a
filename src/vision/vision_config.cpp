#include "playmaker/vision/vision_config.h"

#include <fmt/format.h>

#include "playmaker/source_tree.h"
#include "playmaker/vision/pose_solver.h"

namespace playmaker::vision {

void read(config::Node& n, CameraConfig& c) {
  n.get("source", c.source);
  n.get_enum(
      "format", c.format,
      {{"bgr", PixelFormat::kBgr}, {"uyvy", PixelFormat::kUyvy}, {"yuyv", PixelFormat::kYuyv}});
  n.get_enum("backend", c.backend,
             {{"auto", CaptureBackend::kAuto},
              {"any", CaptureBackend::kAny},
              {"v4l2", CaptureBackend::kV4l2},
              {"ffmpeg", CaptureBackend::kFfmpeg},
              {"gstreamer", CaptureBackend::kGstreamer},
              {"images", CaptureBackend::kImages}});
  n.get("reopen_interval_s", c.reopen_interval_s, 0.0, 3600.0);
  n.get("max_reprojection_error_px", c.max_reprojection_error_px, 0.0, 1000.0);
  c.field_points.clear();
  for (config::Node& p : n.children("field_points")) {
    FieldPointObservation o;
    Vec2 xy{0.0, 0.0};
    double height_m = 0.0;
    p.require("field_m", xy);
    p.get("height_m", height_m, -1.0, 10.0);
    p.require("pixel", o.pixel);
    p.finish();
    o.field_m = {xy.x(), xy.y(), height_m};
    c.field_points.push_back(o);
  }
  if (auto cal = n.child("calibration")) read(*cal, c.calibration);
  n.finish();
  if (!c.field_points.empty()) {
    if (c.field_points.size() < 4)
      throw n.error("field_points",
                    fmt::format("solvePnP needs at least 4 points, saw {}", c.field_points.size()));
    const auto solution = solve_camera_pose(c.calibration, c.field_points);
    if (!solution) throw n.error("field_points", "solvePnP found no camera pose for these points");
    if (solution->rms_reprojection_error_px > c.max_reprojection_error_px)
      throw n.error(
          "field_points",
          fmt::format("the solved pose reprojects the points {:.2f} px off (limit {:.2f})",
                      solution->rms_reprojection_error_px, c.max_reprojection_error_px));
    CameraCalibration solved = c.calibration;
    solved.pose = solution->pose;
    // solvePnP fits any four points, also ones typed in the wrong order or unit: a fit that puts
    // the camera under the floor is refused as a calibration from the file would be.
    if (const auto problem = validate(solved))
      throw n.error("field_points", "the solved pose is not usable: " + problem->to_string());
    c.calibration = solved;
  }
}

void read(config::Node& n, VisionConfig& v) {
  if (auto colors = n.child("colors")) read(*colors, v.colors);
  if (auto detector = n.child("detector")) read(*detector, v.detector);
  if (n.has("cameras")) {
    v.cameras.clear();
    for (config::Node& c : n.children("cameras")) {
      CameraConfig cam;
      read(c, cam);
      for (const auto& other : v.cameras)
        if (other.calibration.camera_id == cam.calibration.camera_id)
          throw c.error("calibration",
                        fmt::format("camera id {} is given twice", cam.calibration.camera_id));
      v.cameras.push_back(std::move(cam));
    }
  }
  n.finish();
}

VisionConfig load_vision_config(const std::filesystem::path& path) {
  config::Node n = config::Node::load_file(path);
  VisionConfig v;
  read(n, v);
  return v;
}

std::filesystem::path default_vision_config_path() {
  return std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config" / "vision" / "vision.yaml";
}

}  // namespace playmaker::vision
