#include "render/video.h"

#include <fmt/format.h>

#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "playmaker/io/ssl_log.h"
#include "playmaker/vision/media.h"

namespace playmaker::app::render {
namespace {

// The encoder on a thread of its own, so that drawing the next frame and encoding this one
// overlap: each takes about half of a frame's time (measured: MPEG-4 encoding with its colour
// conversion 42 %, cairo 33 %). Frames go through a few reused buffers; the drawing waits when
// all are full.
class EncoderThread {
 public:
  EncoderThread(vision::media::VideoWriter& writer, int width_px, int height_px) : writer_(writer) {
    for (auto& slot : slots_) {
      slot.create(height_px, width_px, CV_8UC3);
    }
    for (std::size_t i = 0; i < kSlots; ++i) free_.push_back(i);
    thread_ = std::thread([this] { run(); });
  }
  EncoderThread(const EncoderThread&) = delete;
  EncoderThread& operator=(const EncoderThread&) = delete;
  ~EncoderThread() { finish_quietly(); }

  // Queues a copy of `bgr`. Rethrows what the encoder threw.
  void write(const cv::Mat& bgr) {
    std::size_t slot = 0;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return !free_.empty() || error_; });
      if (error_) std::rethrow_exception(error_);
      slot = free_.front();
      free_.pop_front();
    }
    bgr.copyTo(slots_[slot]);
    {
      std::lock_guard lock(mutex_);
      full_.push_back(slot);
    }
    changed_.notify_all();
  }

  // Waits for every queued frame to be written; rethrows what the encoder threw.
  void finish() {
    finish_quietly();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  static constexpr std::size_t kSlots = 4;

  void run() {
    for (;;) {
      std::size_t slot = 0;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return !full_.empty() || done_; });
        if (full_.empty()) return;  // done, and nothing left
        slot = full_.front();
        full_.pop_front();
      }
      try {
        writer_.write(slots_[slot]);
      } catch (...) {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
        full_.clear();
        done_ = true;
      }
      {
        std::lock_guard lock(mutex_);
        free_.push_back(slot);
        if (error_) {
          changed_.notify_all();
          return;
        }
      }
      changed_.notify_all();
    }
  }

  void finish_quietly() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

  vision::media::VideoWriter& writer_;
  cv::Mat slots_[kSlots];
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::size_t> free_;  // slot indices, guarded by mutex_
  std::deque<std::size_t> full_;  // in frame order
  bool done_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace

double log_duration_s(const std::filesystem::path& log) {
  io::LogReader reader(log);
  std::optional<std::int64_t> first_ns, last_ns;
  while (const auto r = reader.next()) {
    if (r->type == static_cast<std::int32_t>(io::LogMessageType::kIndex2021)) continue;
    if (!first_ns) first_ns = r->timestamp_ns;
    last_ns = r->timestamp_ns;
  }
  return first_ns ? 1e-9 * static_cast<double>(*last_ns - *first_ns) : 0.0;
}

VideoSummary render_video(const VideoSettings& s,
                          const std::function<void(std::size_t, std::size_t)>& progress) {
  if (!(s.speed > 0.0) || !(s.fps > 0.0))
    throw std::invalid_argument(
        fmt::format("render: --speed and --fps must be positive, not {} and {}", s.speed, s.fps));
  VideoSummary summary;
  summary.log_duration_s = log_duration_s(s.log);
  summary.from_s = s.from_s;
  const double to_s = s.to_s.value_or(summary.log_duration_s);
  if (to_s < s.from_s)
    throw std::invalid_argument(
        fmt::format("render: --to {:.3f} s is before --from {:.3f} s (the log is {:.3f} s long)",
                    to_s, s.from_s, summary.log_duration_s));
  summary.log_ended = to_s > summary.log_duration_s + 1e-9;
  const double step_s = s.speed / s.fps;  // log time between frames
  // Frames at from, from + step, ... up to `to_s` (a hair of rounding allowed).
  const auto total = static_cast<std::size_t>(std::floor((to_s - s.from_s) / step_s + 1e-9)) + 1;

  LogPlayer player(s.log);
  FrameRenderer renderer(s.scene);  // checks the size before a file is made
  // FFmpeg's, named: left to choose, OpenCV tries GStreamer first, which prints its own errors
  // for a file it cannot open.
  const std::unique_ptr<vision::media::VideoWriter> out = vision::media::open_writer(
      s.out.string(), cv::CAP_FFMPEG, vision::media::fourcc('m', 'p', '4', 'v'), s.fps,
      cv::Size(s.scene.width_px, s.scene.height_px));
  vision::media::VideoWriter& writer = *out;
  if (!writer.is_opened())
    throw std::runtime_error(
        fmt::format("cannot write the video {}: OpenCV's VideoWriter (mp4v) could not open it "
                    "(does its folder exist, and does the name end in .mp4?)",
                    s.out.string()));
  BallTrail trail;
  {
    EncoderThread encoder(writer, s.scene.width_px, s.scene.height_px);
    for (std::size_t i = 0; i < total; ++i) {
      const double t_s = s.from_s + static_cast<double>(i) * step_s;
      (void)advance_with_trail(player, t_s, trail);
      encoder.write(renderer.draw(player.moment(), trail));
      summary.to_s = t_s;
      ++summary.frames;
      if (progress) progress(i + 1, total);
    }
    encoder.finish();
  }
  writer.release();
  return summary;
}

}  // namespace playmaker::app::render
