#pragma once
// One camera's detections for one frame: what a VisionSource produces (our colour-blob vision,
// SSL-Vision packets, the simulator's camera model, a log). Positions are metres in the vision
// frame (the SSL-Vision frame, not yet flipped to our attack direction; DESIGN.md §4).

#include <cstdint>
#include <vector>

#include "playmaker/core/geometry.h"

namespace playmaker {

struct BallDetection {
  Vec2 pos_m{0.0, 0.0};
  double confidence = 1.0;  // 0..1
  Vec2 pixel{0.0, 0.0};     // image coordinates where known, else (0, 0)

  bool operator==(const BallDetection&) const = default;
};

struct RobotDetection {
  int id = -1;  // pattern id 0..15; -1 when the pattern was not read
  Vec2 pos_m{0.0, 0.0};
  double orientation_rad = 0.0;
  double confidence = 1.0;  // 0..1
  Vec2 pixel{0.0, 0.0};

  bool operator==(const RobotDetection&) const = default;
};

struct DetectionFrame {
  int camera_id = 0;
  std::uint64_t frame_number = 0;
  double t_capture_s = 0.0;  // when the image was taken, on the loop's clock
  double t_sent_s = 0.0;     // when the detections were ready
  std::vector<BallDetection> balls;
  std::vector<RobotDetection> robots_blue;
  std::vector<RobotDetection> robots_yellow;

  bool operator==(const DetectionFrame&) const = default;
};

}  // namespace playmaker
