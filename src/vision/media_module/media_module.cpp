// libplaymaker_media.so: OpenCV's imgcodecs and videoio behind playmaker/vision/media.h's table,
// loaded by src/vision/media.cpp when first needed. It links OpenCV alone (no module of ours, so
// no second copy of any state of theirs).

#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>

#include "playmaker/vision/media.h"

namespace playmaker::vision::media {
namespace {

class Capture final : public VideoCapture {
 public:
  bool open(int device, int api) override { return capture_.open(device, api); }
  bool open(const std::string& source, int api) override { return capture_.open(source, api); }
  [[nodiscard]] bool is_opened() const override { return capture_.isOpened(); }
  bool set(int property, double value) override { return capture_.set(property, value); }
  [[nodiscard]] double get(int property) const override { return capture_.get(property); }
  bool read(cv::Mat& image) override { return capture_.read(image); }
  void release() override { capture_.release(); }

 private:
  cv::VideoCapture capture_;
};

class Writer final : public VideoWriter {
 public:
  Writer(const std::string& path, int api, int fourcc, double fps, cv::Size size)
      : writer_(path, api, fourcc, fps, size) {}
  [[nodiscard]] bool is_opened() const override { return writer_.isOpened(); }
  void write(const cv::Mat& image) override { writer_.write(image); }
  void release() override { writer_.release(); }

 private:
  cv::VideoWriter writer_;
};

const Api kApi{
    .version = kApiVersion,
    .read_image = [](const std::string& path, int flags) { return cv::imread(path, flags); },
    .write_image = [](const std::string& path,
                      const cv::Mat& image) { return cv::imwrite(path, image); },
    .make_capture = []() -> std::unique_ptr<VideoCapture> { return std::make_unique<Capture>(); },
    .open_writer = [](const std::string& path, int api, int fourcc, double fps,
                      cv::Size size) -> std::unique_ptr<VideoWriter> {
      return std::make_unique<Writer>(path, api, fourcc, fps, size);
    },
};

}  // namespace
}  // namespace playmaker::vision::media

extern "C" __attribute__((visibility("default"))) const playmaker::vision::media::Api*
playmaker_media_api() {
  return &playmaker::vision::media::kApi;
}
