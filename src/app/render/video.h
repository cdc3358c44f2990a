#pragma once
// A log as a video (`playmaker render --video`, issue 15): frames of render/scene.h at a fixed
// rate over a span of log time, at a speed (2: a second of video shows two of the game), written
// with OpenCV's VideoWriter (MPEG-4 part 2, "mp4v").
//
//   render_video({.log = "match.log.gz", .out = "match.mp4", .speed = 2.0},
//                [&](std::size_t done, std::size_t total) { bar.update(done, total); });

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>

#include "render/scene.h"

namespace playmaker::app::render {

struct VideoSettings {
  std::filesystem::path log;
  std::filesystem::path out;
  double from_s = 0.0;         // log time of the first frame
  std::optional<double> to_s;  // of the last; nullopt: the log's end
  double speed = 1.0;          // log seconds per video second
  double fps = 30.0;           // video frames per second
  SceneOptions scene;

  bool operator==(const VideoSettings&) const = default;
};

struct VideoSummary {
  std::size_t frames = 0;
  double from_s = 0.0;
  double to_s = 0.0;  // the last frame's log time
  double log_duration_s = 0.0;
  bool log_ended = false;  // the log ended before `to_s` asked for
};

// The log's duration: from its first record to its last (the index record of 2021 logs not
// counted, as LogPlayer counts). Reads the whole file; throws io::LogFormatError as LogReader.
[[nodiscard]] double log_duration_s(const std::filesystem::path& log);

// Writes the video. `progress(done, total)` after every frame (may be empty). Throws
// std::invalid_argument on settings that make no video (speed or fps not positive, an empty
// span), std::runtime_error when the video cannot be written, io::LogFormatError when the log
// cannot be read.
VideoSummary render_video(const VideoSettings& settings,
                          const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace playmaker::app::render
