#pragma once
// The whole colour-blob vision for one or more cameras: image → lookup → runs → regions →
// ball and robots → DetectionFrame. The same object serves every camera (they are processed one
// after another on the loop's thread).

#include <cstdint>
#include <optional>
#include <vector>

#include "playmaker/core/detection.h"
#include "playmaker/vision/color_table.h"
#include "playmaker/vision/detector.h"
#include "playmaker/vision/image.h"
#include "playmaker/vision/segmentation.h"
#include "playmaker/vision/vision_config.h"

namespace playmaker::vision {

// Movable, not copyable (large buffers).
class VisionPipeline {
 public:
  explicit VisionPipeline(VisionConfig config = {});
  VisionPipeline(const VisionPipeline&) = delete;
  VisionPipeline& operator=(const VisionPipeline&) = delete;
  VisionPipeline(VisionPipeline&&) = default;
  VisionPipeline& operator=(VisionPipeline&&) = default;

  // One image of camera `camera_id`. Never throws for bad input: an unknown camera or an invalid
  // image gives a frame with no detections (and counts in rejected_images()).
  // With `explain`, also why each blob was kept or rejected (detector.h).
  [[nodiscard]] DetectionFrame process(const ImageView& image, int camera_id,
                                       std::uint64_t frame_number = 0, double t_capture_s = 0.0,
                                       double t_sent_s = 0.0,
                                       DetectionExplanation* explain = nullptr);

  // Changes the colour thresholds (recompiles the tables).
  void set_colors(const ColorConfig& colors);

  [[nodiscard]] const VisionConfig& config() const { return config_; }
  [[nodiscard]] const ColorTable& table() const { return table_; }
  // The segmentation of the last processed image (for debug drawing).
  [[nodiscard]] const Segmenter& segmenter() const { return segmenter_; }
  [[nodiscard]] std::uint64_t rejected_images() const { return rejected_; }

 private:
  VisionConfig config_;
  ColorTable table_;
  Segmenter segmenter_;
  Detector detector_;
  std::uint64_t rejected_ = 0;
};

}  // namespace playmaker::vision
