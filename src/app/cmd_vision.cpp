// playmaker vision (--image FILE | --video FILE | --device DEV) [--config FILE] [--json]
//                  [--debug-image OUT.png] [--explain]: runs the colour-blob vision on images
// and prints what it sees: pixel and field positions, ids, orientations and confidences; with
// --explain also why every blob was kept or rejected and the id dots around every robot
// candidate (vision/detector.h).

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "playmaker/vision/camera_source.h"
#include "playmaker/vision/media.h"
#include "playmaker/vision/opencv_image.h"
#include "playmaker/vision/pipeline.h"
#include "playmaker/vision/vision_config.h"

namespace playmaker::app {

namespace {

struct VisionOptions {
  std::string image, video, device;
  std::string config = vision::default_vision_config_path().string();
  std::string format = "bgr";
  std::string debug_image;
  int camera_id = -1;  // -1: the first camera of the config
  int frames = 0;      // 0: every frame of a video, 1 of an image, 30 of a device
  bool json = false;
  bool explain = false;
};

nlohmann::json to_json(const DetectionFrame& f) {
  nlohmann::json j;
  j["camera_id"] = f.camera_id;
  j["frame_number"] = f.frame_number;
  j["balls"] = nlohmann::json::array();
  for (const auto& b : f.balls)
    j["balls"].push_back({{"x_m", b.pos_m.x()},
                          {"y_m", b.pos_m.y()},
                          {"pixel_x", b.pixel.x()},
                          {"pixel_y", b.pixel.y()},
                          {"confidence", b.confidence}});
  auto robots = [](const std::vector<RobotDetection>& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& r : list)
      a.push_back({{"id", r.id},
                   {"x_m", r.pos_m.x()},
                   {"y_m", r.pos_m.y()},
                   {"orientation_rad", r.orientation_rad},
                   {"pixel_x", r.pixel.x()},
                   {"pixel_y", r.pixel.y()},
                   {"confidence", r.confidence}});
    return a;
  };
  j["robots_blue"] = robots(f.robots_blue);
  j["robots_yellow"] = robots(f.robots_yellow);
  return j;
}

nlohmann::json to_json(const vision::DetectionExplanation& e) {
  nlohmann::json blobs = nlohmann::json::array();
  for (const vision::BlobExplanation& b : e.blobs) {
    nlohmann::json j = {{"class", vision::to_string(b.color)},
                        {"pixel_x", b.pixel.x()},
                        {"pixel_y", b.pixel.y()},
                        {"area_px", b.area_px},
                        {"expected_area_px", b.expected_area_px},
                        {"verdict", vision::to_string(b.verdict)},
                        {"detail", b.detail}};
    if (b.field_m) {
      j["x_m"] = b.field_m->x();
      j["y_m"] = b.field_m->y();
    }
    blobs.push_back(j);
  }
  nlohmann::json robots = nlohmann::json::array();
  for (const vision::RobotExplanation& r : e.robots) {
    nlohmann::json dots = nlohmann::json::array();
    for (const vision::NearDot& d : r.dots)
      dots.push_back({{"pink", d.pink},
                      {"distance_m", d.distance_m},
                      {"pixel_x", d.pixel.x()},
                      {"pixel_y", d.pixel.y()},
                      {"used", d.used}});
    robots.push_back({{"team", vision::to_string(r.team)},
                      {"pixel_x", r.pixel.x()},
                      {"pixel_y", r.pixel.y()},
                      {"x_m", r.centre_m.x()},
                      {"y_m", r.centre_m.y()},
                      {"kept", r.kept},
                      {"why", r.why},
                      {"dots_used", r.dots_used},
                      {"dots", dots}});
  }
  return {{"blobs", blobs}, {"robots", robots}};
}

void print_text(const DetectionFrame& f) {
  fmt::print("frame {} camera {}: {} ball(s), {} blue, {} yellow\n", f.frame_number, f.camera_id,
             f.balls.size(), f.robots_blue.size(), f.robots_yellow.size());
  for (const auto& b : f.balls)
    fmt::print("  ball        pixel ({:7.2f}, {:7.2f})  field ({:+.4f}, {:+.4f}) m  conf {:.2f}\n",
               b.pixel.x(), b.pixel.y(), b.pos_m.x(), b.pos_m.y(), b.confidence);
  auto robots = [](const char* team, const std::vector<RobotDetection>& list) {
    for (const auto& r : list)
      fmt::print(
          "  {:6} id {:2}  pixel ({:7.2f}, {:7.2f})  field ({:+.4f}, {:+.4f}) m  "
          "{:+7.2f} deg  conf {:.2f}\n",
          team, r.id, r.pixel.x(), r.pixel.y(), r.pos_m.x(), r.pos_m.y(),
          r.orientation_rad * 180.0 / kPi, r.confidence);
  };
  robots("blue", f.robots_blue);
  robots("yellow", f.robots_yellow);
}

int run_vision(const VisionOptions& o) {
  const vision::VisionConfig config = vision::load_vision_config(o.config);  // guarded()
  if (config.cameras.empty()) {
    fmt::print(stderr, "{}: error: no cameras configured\n", o.config);
    return 1;
  }
  const int camera_id =
      o.camera_id >= 0 ? o.camera_id : config.cameras.front().calibration.camera_id;
  const vision::CameraConfig* camera = config.camera(camera_id);
  if (camera == nullptr) {
    fmt::print(stderr, "{}: error: no camera with id {}\n", o.config, camera_id);
    return 1;
  }
  vision::PixelFormat format = vision::PixelFormat::kBgr;
  if (o.format == "uyvy") format = vision::PixelFormat::kUyvy;
  if (o.format == "yuyv") format = vision::PixelFormat::kYuyv;
  const int width = camera->calibration.image_width_px;
  const int height = camera->calibration.image_height_px;
  vision::VisionPipeline pipeline(config);

  std::unique_ptr<vision::media::VideoCapture> capture;
  cv::Mat image;
  int limit = o.frames;
  if (!o.image.empty()) {
    image = vision::media::read_image(o.image, cv::IMREAD_COLOR);
    if (image.empty()) {
      fmt::print(stderr, "{}: error: cannot read the image\n", o.image);
      return 1;
    }
    format = vision::PixelFormat::kBgr;
    limit = 1;
  } else {
    const std::string& source = o.video.empty() ? o.device : o.video;
    capture = vision::media::make_capture();
    if (!vision::open_capture(*capture, source,
                              o.video.empty() ? format : vision::PixelFormat::kBgr)) {
      fmt::print(stderr, "{}: error: cannot open\n", source);
      return 1;
    }
    if (!o.video.empty()) format = vision::PixelFormat::kBgr;
    if (limit == 0 && o.video.empty()) limit = 30;
  }

  nlohmann::json all = nlohmann::json::array();
  vision::DetectionExplanation explain;
  cv::Mat debug;
  int n = 0;
  for (; limit == 0 || n < limit; ++n) {
    if (capture && capture->is_opened() && (!capture->read(image) || image.empty())) break;
    const vision::ImageView view = vision::view_of_capture(image, format, width, height);
    if (!view.valid()) {
      fmt::print(stderr, "frame {}: error: unsupported image ({}x{}, {} channels)\n", n, image.cols,
                 image.rows, image.channels());
      return 1;
    }
    if (view.width_px != width || view.height_px != height)
      fmt::print(stderr,
                 "frame {}: warning: the image is {}x{} but camera {} is calibrated for {}x{}\n", n,
                 view.width_px, view.height_px, camera_id, width, height);
    const DetectionFrame f = pipeline.process(view, camera_id, static_cast<std::uint64_t>(n), 0.0,
                                              0.0, o.explain ? &explain : nullptr);
    if (o.json) {
      all.push_back(to_json(f));
      if (o.explain) all.back()["explain"] = to_json(explain);
    } else {
      print_text(f);
      if (o.explain) fmt::print("{}", vision::format_explanation(explain, config.detector));
    }
    if (!o.debug_image.empty() && n == 0)
      debug = vision::draw_debug_image(view, pipeline.table(), pipeline.segmenter(), f);
  }
  if (o.json) fmt::print("{}\n", all.dump(2));
  if (!o.debug_image.empty()) {
    if (debug.empty() || !vision::media::write_image(o.debug_image, debug)) {
      fmt::print(stderr, "{}: error: cannot write the debug image\n", o.debug_image);
      return 1;
    }
  }
  if (n == 0) {
    fmt::print(stderr, "error: no frames\n");
    return 1;
  }
  return 0;
}

}  // namespace

void add_vision_command(CLI::App& app, int* exit_code) {
  auto* cmd =
      app.add_subcommand("vision", "Run the colour-blob vision on images and print the detections");
  auto o = std::make_shared<VisionOptions>();
  auto* image = cmd->add_option("--image", o->image, "an image file");
  auto* video =
      cmd->add_option("--video", o->video, "a video file or an image sequence (img_%04d.png)");
  auto* device = cmd->add_option("--device", o->device, "a camera: index (0) or /dev/videoN");
  image->excludes(video)->excludes(device);
  video->excludes(device);
  cmd->add_option("--config", o->config,
                  "the vision configuration (default config/vision/vision.yaml)");
  cmd->add_option("--camera", o->camera_id, "which configured camera the images come from");
  cmd->add_option("--format", o->format, "the device's pixel format")
      ->check(CLI::IsMember({"bgr", "uyvy", "yuyv"}));
  cmd->add_option("--frames", o->frames,
                  "how many frames (default: every frame of a video, 30 of a device)");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->add_flag("--explain", o->explain,
                "say why every blob was kept or rejected and which id dots each robot candidate "
                "has (text; with --json an \"explain\" list per frame)");
  cmd->add_option("--debug-image", o->debug_image,
                  "write the first frame's segmentation and detections here (PNG)");
  cmd->callback([o, exit_code] {
    if (o->image.empty() && o->video.empty() && o->device.empty()) {
      fmt::print(stderr, "playmaker vision: give one of --image, --video, --device\n");
      *exit_code = 2;
      return;
    }
    *exit_code = guarded("vision", [&] { return run_vision(*o); });
  });
}

}  // namespace playmaker::app
