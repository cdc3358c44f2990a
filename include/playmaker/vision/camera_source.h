#pragma once
// The overhead cameras as a VisionSource: one capture thread per camera (OpenCV VideoCapture on a
// V4L2 device, a video file or an image sequence) keeps the newest image; poll() runs the vision
// on the loop's thread over every camera that has a new one. A camera that fails to open or stops
// delivering is reported once and reopened every reopen_interval_s; the loop goes on.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <thread>
#include <vector>

#include "playmaker/core/clock.h"
#include "playmaker/core/detection.h"
#include "playmaker/core/log.h"
#include "playmaker/vision/media.h"
#include "playmaker/vision/pipeline.h"
#include "playmaker/vision/vision_config.h"

namespace playmaker::vision {

struct CameraStatus {
  int camera_id = 0;
  std::string source;
  bool open = false;
  std::uint64_t frames = 0;    // images captured
  std::uint64_t failures = 0;  // failed opens and lost streams
  std::uint64_t reopens = 0;   // successful opens after the first

  bool operator==(const CameraStatus&) const = default;
};

// Owns its threads; not copyable or movable. `clock` must be thread-safe (MonotonicClock) and
// outlive the source: the capture threads stamp images with it.
class CameraVisionSource {
 public:
  // Cameras with an empty `source` are skipped. Starts the capture threads.
  CameraVisionSource(VisionConfig config, const Clock& clock, Logger log = Logger::null());
  ~CameraVisionSource();
  CameraVisionSource(const CameraVisionSource&) = delete;
  CameraVisionSource& operator=(const CameraVisionSource&) = delete;

  // The detections of each camera that captured a new image since the last call. Waits up to
  // `timeout_s` for the first new image when there is none (0: returns at once).
  [[nodiscard]] std::vector<DetectionFrame> poll(double timeout_s = 0.0);

  [[nodiscard]] std::vector<CameraStatus> status() const;
  [[nodiscard]] VisionPipeline& pipeline() { return pipeline_; }
  // The newest image of a camera that poll() processed (for debug images), or empty.
  [[nodiscard]] cv::Mat last_image(int camera_id) const;

 private:
  struct Camera;
  void capture_loop(Camera& camera);

  const Clock* clock_;
  Logger log_;
  VisionPipeline pipeline_;
  std::vector<std::unique_ptr<Camera>> cameras_;
  mutable std::mutex mutex_;  // guards every Camera's shared part
  std::condition_variable fresh_;
  std::atomic<bool> stop_{false};
};

// Opens `source` as VideoCapture does for us (through vision/media.h): all digits → a device index,
// otherwise a path (a device, a video file, or a printf pattern such as img_%04d.png for an image
// sequence), with the back-end chosen as CaptureBackend says. For YUV formats, asks the device for
// raw 4:2:2. False when it did not open.
bool open_capture(media::VideoCapture& capture, const std::string& source, PixelFormat format,
                  CaptureBackend backend = CaptureBackend::kAuto);
// The OpenCV back-end (cv::CAP_*) that `backend` means for `source`.
[[nodiscard]] int capture_api(const std::string& source, CaptureBackend backend);
// The vision's view of an image VideoCapture returned: BGR, 2-channel YUV 4:2:2, or a raw buffer
// of width × height × 2 bytes; invalid for anything else.
[[nodiscard]] ImageView view_of_capture(const cv::Mat& frame, PixelFormat format, int width_px,
                                        int height_px);

}  // namespace playmaker::vision
