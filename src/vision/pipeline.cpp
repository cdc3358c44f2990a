#include "playmaker/vision/pipeline.h"

namespace playmaker::vision {

VisionPipeline::VisionPipeline(VisionConfig config)
    : config_(std::move(config)), table_(config_.colors), detector_(config_.detector) {}

void VisionPipeline::set_colors(const ColorConfig& colors) {
  config_.colors = colors;
  table_ = ColorTable(colors);
}

DetectionFrame VisionPipeline::process(const ImageView& image, int camera_id,
                                       std::uint64_t frame_number, double t_capture_s,
                                       double t_sent_s, DetectionExplanation* explain) {
  DetectionFrame frame;
  frame.camera_id = camera_id;
  frame.frame_number = frame_number;
  frame.t_capture_s = t_capture_s;
  frame.t_sent_s = t_sent_s;
  const CameraConfig* camera = config_.camera(camera_id);
  if (camera == nullptr || !image.valid()) {
    if (explain != nullptr) explain->clear();
    ++rejected_;
    return frame;
  }
  segmenter_.segment(image, table_);
  detector_.detect(segmenter_, camera->calibration, frame, explain);
  return frame;
}

}  // namespace playmaker::vision
