#include "playmaker/vision/camera_source.h"

#include <algorithm>
#include <cctype>
#include <chrono>

#include "playmaker/vision/opencv_image.h"

namespace playmaker::vision {

struct CameraVisionSource::Camera {
  CameraConfig config;
  std::thread thread;
  // Shared with the capture thread, under CameraVisionSource::mutex_.
  cv::Mat latest;
  double t_capture_s = 0.0;
  bool fresh = false;
  CameraStatus status;
  // The loop's side only.
  cv::Mat processing;
  std::uint64_t frame_number = 0;
};

namespace {

bool is_device_index(const std::string& source) {
  return !source.empty() && std::all_of(source.begin(), source.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

}  // namespace

int capture_api(const std::string& source, CaptureBackend backend) {
  switch (backend) {
    case CaptureBackend::kAny:
      return cv::CAP_ANY;
    case CaptureBackend::kV4l2:
      return cv::CAP_V4L2;
    case CaptureBackend::kFfmpeg:
      return cv::CAP_FFMPEG;
    case CaptureBackend::kGstreamer:
      return cv::CAP_GSTREAMER;
    case CaptureBackend::kImages:
      return cv::CAP_IMAGES;
    case CaptureBackend::kAuto:
      break;
  }
  if (is_device_index(source) || source.starts_with("/dev/video")) return cv::CAP_V4L2;
  if (source.find('%') != std::string::npos) return cv::CAP_IMAGES;
  return cv::CAP_FFMPEG;
}

bool open_capture(media::VideoCapture& capture, const std::string& source, PixelFormat format,
                  CaptureBackend backend) {
  const int api = capture_api(source, backend);
  try {
    if (is_device_index(source))
      capture.open(std::stoi(source), api);
    else
      capture.open(source, api);
    if (!capture.is_opened()) return false;
    if (format != PixelFormat::kBgr) {
      const int fourcc = format == PixelFormat::kUyvy ? media::fourcc('U', 'Y', 'V', 'Y')
                                                      : media::fourcc('Y', 'U', 'Y', 'V');
      capture.set(cv::CAP_PROP_FOURCC, fourcc);
      capture.set(cv::CAP_PROP_CONVERT_RGB, 0);
    }
  } catch (const cv::Exception&) {
    return false;
  } catch (const std::exception&) {
    return false;
  }
  return capture.is_opened();
}

ImageView view_of_capture(const cv::Mat& frame, PixelFormat format, int width_px, int height_px) {
  if (frame.empty() || frame.depth() != CV_8U) return {};
  if (frame.channels() == 3) return view_of(frame);
  if (frame.channels() == 2)
    return view_of(frame, format == PixelFormat::kYuyv ? format : PixelFormat::kUyvy);
  // V4L2 without conversion hands back the raw buffer as one row of bytes.
  if (frame.channels() == 1 && frame.isContinuous() && format != PixelFormat::kBgr &&
      frame.total() ==
          static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 2) {
    ImageView v;
    v.data = frame.data;
    v.width_px = width_px;
    v.height_px = height_px;
    v.stride_bytes = 2 * width_px;
    v.format = format;
    return v;
  }
  return {};
}

CameraVisionSource::CameraVisionSource(VisionConfig config, const Clock& clock, Logger log)
    : clock_(&clock), log_(std::move(log)), pipeline_(std::move(config)) {
  for (const CameraConfig& c : pipeline_.config().cameras) {
    if (c.source.empty()) continue;
    auto cam = std::make_unique<Camera>();
    cam->config = c;
    cam->status.camera_id = c.calibration.camera_id;
    cam->status.source = c.source;
    cameras_.push_back(std::move(cam));
  }
  for (auto& cam : cameras_) cam->thread = std::thread([this, c = cam.get()] { capture_loop(*c); });
}

CameraVisionSource::~CameraVisionSource() {
  stop_ = true;
  fresh_.notify_all();
  for (auto& cam : cameras_)
    if (cam->thread.joinable()) cam->thread.join();
}

void CameraVisionSource::capture_loop(Camera& cam) {
  std::unique_ptr<media::VideoCapture> made;
  try {
    made = media::make_capture();
  } catch (const media::MediaUnavailable& e) {
    // Nothing to retry: this build cannot capture at all. Said once; the loop goes on without
    // this camera.
    log_.error("vision.camera", "camera {}: {}", cam.config.calibration.camera_id, e.what());
    return;
  }
  media::VideoCapture& capture = *made;
  cv::Mat image;
  bool ever_opened = false;
  bool reported = false;  // one message per failure streak
  const int id = cam.config.calibration.camera_id;
  auto wait_retry = [&] {
    std::unique_lock lock(mutex_);
    fresh_.wait_for(lock, std::chrono::duration<double>(cam.config.reopen_interval_s),
                    [&] { return stop_.load(); });
  };
  while (!stop_) {
    if (!capture.is_opened()) {
      if (!open_capture(capture, cam.config.source, cam.config.format, cam.config.backend)) {
        {
          std::lock_guard lock(mutex_);
          ++cam.status.failures;
          cam.status.open = false;
        }
        if (!reported)
          log_.warn("vision.camera", "camera {}: cannot open '{}'; retrying every {:.1f} s", id,
                    cam.config.source, cam.config.reopen_interval_s);
        reported = true;
        wait_retry();
        continue;
      }
      std::lock_guard lock(mutex_);
      if (ever_opened) ++cam.status.reopens;
      ever_opened = true;
      cam.status.open = true;
      if (reported) log_.info("vision.camera", "camera {}: '{}' open again", id, cam.config.source);
      reported = false;
    }
    bool ok = false;
    try {
      ok = capture.read(image) && !image.empty();
    } catch (const cv::Exception&) {
      ok = false;
    }
    if (!ok) {
      capture.release();
      {
        std::lock_guard lock(mutex_);
        ++cam.status.failures;
        cam.status.open = false;
      }
      log_.warn("vision.camera", "camera {}: '{}' stopped delivering images; reopening", id,
                cam.config.source);
      reported = true;
      wait_retry();
      continue;
    }
    const double t = clock_->now_s();
    {
      std::lock_guard lock(mutex_);
      // The newest image wins: a loop slower than the camera drops the older ones.
      cv::swap(cam.latest, image);
      cam.t_capture_s = t;
      cam.fresh = true;
      ++cam.status.frames;
    }
    fresh_.notify_all();
  }
}

std::vector<DetectionFrame> CameraVisionSource::poll(double timeout_s) {
  std::vector<DetectionFrame> frames;
  std::vector<std::pair<Camera*, double>> ready;
  {
    std::unique_lock lock(mutex_);
    auto any_fresh = [&] {
      return std::any_of(cameras_.begin(), cameras_.end(), [](const auto& c) { return c->fresh; });
    };
    if (timeout_s > 0.0 && !any_fresh())
      fresh_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                      [&] { return any_fresh() || stop_.load(); });
    for (auto& cam : cameras_) {
      if (!cam->fresh) continue;
      cv::swap(cam->processing, cam->latest);
      cam->fresh = false;
      ready.emplace_back(cam.get(), cam->t_capture_s);
    }
  }
  for (auto& [cam, t_capture] : ready) {
    const CameraCalibration& cal = cam->config.calibration;
    const ImageView view = view_of_capture(cam->processing, cam->config.format, cal.image_width_px,
                                           cal.image_height_px);
    DetectionFrame f =
        pipeline_.process(view, cal.camera_id, cam->frame_number++, t_capture, clock_->now_s());
    frames.push_back(std::move(f));
  }
  return frames;
}

std::vector<CameraStatus> CameraVisionSource::status() const {
  std::lock_guard lock(mutex_);
  std::vector<CameraStatus> out;
  for (const auto& cam : cameras_) out.push_back(cam->status);
  return out;
}

cv::Mat CameraVisionSource::last_image(int camera_id) const {
  for (const auto& cam : cameras_)
    if (cam->config.calibration.camera_id == camera_id) return cam->processing;
  return {};
}

}  // namespace playmaker::vision
