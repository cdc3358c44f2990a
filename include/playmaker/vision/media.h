#pragma once
// Image files, video files and cameras: OpenCV's imgcodecs and videoio, reached through a module
// loaded the first time one of these is used (libplaymaker_media.so, built beside the
// executable). Linked into playmaker, those two libraries bring some 230 shared libraries with
// them (FFmpeg, GStreamer, GDAL, DICOM, ...), which every start of every command would load and
// relocate: a quarter of a second before `playmaker render --png` drew anything. Now only the
// commands that read or write images and video pay it, once.
//
// The module is looked for at $PLAYMAKER_MEDIA_MODULE when that is set, and only there;
// otherwise beside the executable, then in ../lib/playmaker/ from it (an installed tree), then
// where the build put it. When it cannot be loaded, every call throws MediaUnavailable saying
// where it looked and why.
//
// The constants (cv::IMREAD_*, cv::CAP_*) are OpenCV's own, from its headers.

#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <string>

namespace playmaker::vision::media {

class MediaUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// cv::VideoWriter::fourcc, which is not inline (it would link videoio).
[[nodiscard]] constexpr int fourcc(char a, char b, char c, char d) {
  const auto u = [](char x) { return static_cast<unsigned>(static_cast<unsigned char>(x)); };
  return static_cast<int>(u(a) | u(b) << 8 | u(c) << 16 | u(d) << 24);
}

// What Playmaker uses of cv::VideoCapture (the same meanings).
class VideoCapture {
 public:
  virtual ~VideoCapture() = default;
  virtual bool open(int device, int api) = 0;
  virtual bool open(const std::string& source, int api) = 0;
  [[nodiscard]] virtual bool is_opened() const = 0;
  virtual bool set(int property, double value) = 0;
  [[nodiscard]] virtual double get(int property) const = 0;
  virtual bool read(cv::Mat& image) = 0;
  virtual void release() = 0;
};

// What Playmaker uses of cv::VideoWriter.
class VideoWriter {
 public:
  virtual ~VideoWriter() = default;
  [[nodiscard]] virtual bool is_opened() const = 0;
  virtual void write(const cv::Mat& image) = 0;
  virtual void release() = 0;
};

// cv::imread: empty when the file cannot be read.
[[nodiscard]] cv::Mat read_image(const std::string& path, int flags = cv::IMREAD_COLOR);
// cv::imwrite: false when it cannot be written (OpenCV may also throw cv::Exception).
[[nodiscard]] bool write_image(const std::string& path, const cv::Mat& image);
// A capture, not yet open.
[[nodiscard]] std::unique_ptr<VideoCapture> make_capture();
// cv::VideoWriter(path, api, fourcc, fps, size): check is_opened().
[[nodiscard]] std::unique_ptr<VideoWriter> open_writer(const std::string& path, int api, int fourcc,
                                                       double fps, cv::Size size);
// The file the module was loaded from (loading it).
[[nodiscard]] std::string module_path();

// The module's one entry point, `playmaker_media_api` (extern "C"): a table of the functions
// above, checked by version (the module and the executable come from one build).
struct Api {
  int version = 0;
  cv::Mat (*read_image)(const std::string& path, int flags) = nullptr;
  bool (*write_image)(const std::string& path, const cv::Mat& image) = nullptr;
  std::unique_ptr<VideoCapture> (*make_capture)() = nullptr;
  std::unique_ptr<VideoWriter> (*open_writer)(const std::string& path, int api, int fourcc,
                                              double fps, cv::Size size) = nullptr;
};
inline constexpr int kApiVersion = 1;
inline constexpr const char* kApiSymbol = "playmaker_media_api";
inline constexpr const char* kModuleName = "libplaymaker_media.so";

}  // namespace playmaker::vision::media
