#pragma once
// From regions to detections: the ball (orange, size and shape checks) and robots (a team-colour
// centre dot with the pink and green id dots of the standard 2010 pattern around it). Pixels
// become field positions through the camera's calibration at the height of what is seen.

#include <vector>

#include "playmaker/core/camera_model.h"
#include "playmaker/core/config.h"
#include "playmaker/core/detection.h"
#include "playmaker/vision/segmentation.h"

namespace playmaker::vision {

struct DetectorConfig {
  double robot_height_m = 0.15;   // where the pattern is: the top of the robots
  double ball_radius_m = 0.0215;  // the ball's centre is seen at its radius above the floor
  // The centre dot's area, as a fraction of the area its 50 mm disc would have at that place in
  // the image (so the limits hold for any camera height and lens).
  double center_min_area_ratio = 0.35;
  double center_max_area_ratio = 2.5;
  double dot_min_area_ratio = 0.25;  // id dots, relative to a 40 mm disc
  double dot_max_area_ratio = 2.5;
  double dot_distance_tolerance_m = 0.025;  // id dots are 65 mm ± this from the centre
  double robot_merge_distance_m = 0.135;    // two centre dots closer than this are one robot
  double ball_min_area_ratio = 0.25;        // relative to the 43 mm ball's image
  double ball_max_area_ratio = 3.0;
  double ball_max_aspect = 2.5;  // bounding box long side / short side
  double ball_min_fill = 0.4;    // area / bounding box area (a disc: 0.785)
  int max_balls = 4;
  int max_robots_per_team = 16;

  bool operator==(const DetectorConfig&) const = default;
};

void read(config::Node& node, DetectorConfig& config);

// Stateless apart from scratch buffers (copyable; not thread-safe).
class Detector {
 public:
  explicit Detector(DetectorConfig config = {}) : config_(config) {}

  // Fills frame.balls, robots_blue and robots_yellow (the rest of `frame` is the caller's).
  void detect(const Segmenter& regions, const CameraCalibration& camera,
              DetectionFrame& frame) const;

  [[nodiscard]] const DetectorConfig& config() const { return config_; }

 private:
  struct Dot {
    Vec2 pos_m;
    Vec2 pixel;
    bool pink = false;
    double area_ratio = 1.0;
  };
  void detect_team(const Segmenter& regions, ColorClass team, const CameraCalibration& camera,
                   const std::vector<Dot>& dots, std::vector<RobotDetection>& out) const;

  DetectorConfig config_;
  mutable std::vector<Dot> dots_;
};

// The area in pixels of a horizontal disc of `diameter_m` at `field_point_m` (the camera's local
// scale there); 0 when it is behind the camera.
[[nodiscard]] double expected_disc_area_px(const CameraCalibration& camera,
                                           const Vec3& field_point_m, double diameter_m);

}  // namespace playmaker::vision
