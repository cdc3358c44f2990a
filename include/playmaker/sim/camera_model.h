#pragma once
// The simulator's cameras: from the ground truth to SSL-Vision-like detection frames, with
// Gaussian noise, missed detections, occlusion of the ball by robots and latency.

#include <cstdint>
#include <deque>
#include <vector>

#include "playmaker/core/detection.h"
#include "playmaker/core/field.h"
#include "playmaker/core/random.h"
#include "playmaker/core/robot_model.h"
#include "playmaker/sim/sim_config.h"
#include "playmaker/sim/truth.h"

namespace playmaker::sim {

// Copyable value (the copy continues the same random sequence and holds the same queue).
class CameraModel {
 public:
  CameraModel(const CameraConfig& config, const FieldGeometry& field, const RobotModel& robot,
              double ball_radius_m, Rng rng);

  // Takes a picture of `truth` when a capture is due at truth.t_s (at the camera rate); the
  // frames wait in a queue for their latency.
  void observe(const TruthState& truth);
  // The frames whose delivery time t_sent_s is at or before `now_s`, oldest first.
  [[nodiscard]] std::vector<DetectionFrame> take(double now_s);

  // True when a robot hides the ball from camera `camera` (the segment from the camera to the
  // ball's centre passes through a robot's body, taken as a cylinder of the robot's radius).
  // `ball_height_m`: the gap under a ball in the air (0 on the floor).
  [[nodiscard]] bool occluded(int camera, const Vec2& ball_m, double ball_height_m,
                              const std::vector<RobotTruth>& robots) const;
  // Whether camera `camera` sees the point (two cameras: each its half plus the overlap).
  [[nodiscard]] bool in_view(int camera, const Vec2& p_m) const;
  // The camera's position on the floor below it.
  [[nodiscard]] Vec2 ground_point(int camera) const;

 private:
  DetectionFrame capture(int camera, const TruthState& truth);

  CameraConfig config_;
  FieldGeometry field_;
  RobotModel robot_;
  double ball_radius_m_;
  Rng rng_;
  double next_capture_s_ = 0.0;
  std::uint64_t frame_number_ = 0;
  std::deque<DetectionFrame> queue_;
};

}  // namespace playmaker::sim
