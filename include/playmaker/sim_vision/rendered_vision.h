#pragma once
// The rendered camera run through the real vision: what `playmaker sim --vision camera` and the
// vision tests use. Header-only glue (the playmaker_sim_vision target) between
// playmaker_sim_render (core only) and playmaker_vision, so that neither depends on the other.
//
//   sim::RenderedVision camera_vision(vision_config, field, render_config, seed);
//   std::vector<DetectionFrame> frames = camera_vision.detect(scene, frame_number, t_s);

#include <cstdint>
#include <vector>

#include "playmaker/core/detection.h"
#include "playmaker/sim_render/camera_renderer.h"
#include "playmaker/vision/opencv_image.h"
#include "playmaker/vision/pipeline.h"

namespace playmaker::sim {

// One renderer per configured camera and one pipeline for all. Movable, not copyable.
class RenderedVision {
 public:
  RenderedVision(vision::VisionConfig config, const FieldGeometry& field,
                 const RenderConfig& render = {}, std::uint64_t seed = 1)
      : pipeline_(std::move(config)), rng_(seed) {
    for (const auto& camera : pipeline_.config().cameras)
      renderers_.emplace_back(camera.calibration, field, render);
  }

  // Renders `scene` through every camera and runs the vision on each image: one frame per camera,
  // stamped with `frame_number` and `t_capture_s` (t_sent_s = t_capture_s: the simulator adds
  // its own latency).
  [[nodiscard]] std::vector<DetectionFrame> detect(const RenderScene& scene,
                                                   std::uint64_t frame_number, double t_capture_s) {
    std::vector<DetectionFrame> frames;
    for (const CameraRenderer& r : renderers_) {
      r.render_into(scene, rng_, image_);
      frames.push_back(pipeline_.process(vision::view_of(image_), r.camera().camera_id,
                                         frame_number, t_capture_s, t_capture_s));
    }
    return frames;
  }

  // The last rendered image (of the last camera), BGR.
  [[nodiscard]] const cv::Mat& last_image() const { return image_; }
  [[nodiscard]] vision::VisionPipeline& pipeline() { return pipeline_; }
  [[nodiscard]] const std::vector<CameraRenderer>& renderers() const { return renderers_; }

 private:
  vision::VisionPipeline pipeline_;
  std::vector<CameraRenderer> renderers_;
  Rng rng_;
  cv::Mat image_;
};

// One image through one pipeline (for callers that keep their own renderer).
[[nodiscard]] inline DetectionFrame render_and_detect(const CameraRenderer& renderer,
                                                      vision::VisionPipeline& pipeline,
                                                      const RenderScene& scene, Rng& rng,
                                                      std::uint64_t frame_number = 0,
                                                      double t_capture_s = 0.0) {
  const cv::Mat image = renderer.render(scene, rng);
  return pipeline.process(vision::view_of(image), renderer.camera().camera_id, frame_number,
                          t_capture_s, t_capture_s);
}

}  // namespace playmaker::sim
