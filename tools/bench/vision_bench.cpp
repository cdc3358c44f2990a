// Vision benchmarks (issue 6): the whole colour-blob pipeline on a rendered 780×580 frame with ten
// robots and a ball, against the plain OpenCV way of doing the same job on the same frame; and
// (issue 19) the same scene at 1280×1024, the resolution of today's SSL cameras.

#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "playmaker/sim_render/camera_renderer.h"
#include "playmaker/vision/opencv_image.h"
#include "playmaker/vision/pipeline.h"
#include "playmaker/vision/vision_config.h"

namespace {

using namespace playmaker;

struct BenchFrame {
  vision::VisionConfig config;
  cv::Mat bgr;
  cv::Mat uyvy;
};

// The scene through the configured camera, or (`width_px` > 0) through one of that many pixels
// across with the focal length scaled to see the same field, at the image's aspect.
BenchFrame make_frame(int width_px, int height_px) {
  BenchFrame f;
  f.config = vision::load_vision_config(vision::default_vision_config_path());
  CameraCalibration& camera = f.config.cameras.front().calibration;
  if (width_px > 0) {
    const double scale = static_cast<double>(width_px) / camera.image_width_px;
    camera.image_width_px = width_px;
    camera.image_height_px = height_px;
    camera.intrinsics.fx_px *= scale;
    camera.intrinsics.fy_px *= scale;
    camera.intrinsics.cx_px = 0.5 * width_px;
    camera.intrinsics.cy_px = 0.5 * height_px;
  }
  {
    const sim::CameraRenderer renderer(camera, FieldGeometry{});
    sim::RenderScene scene;
    for (int k = 0; k < 10; ++k)
      scene.robots.push_back({k < 5 ? TeamColor::kBlue : TeamColor::kYellow,
                              k % 5 + 3 * (k / 5),
                              {{-1.1 + 0.5 * (k % 5), k < 5 ? -0.5 : 0.6}, 0.6 * k}});
    scene.balls.push_back({{0.15, 0.05}, 0.0});
    Rng rng(1);
    f.bgr = renderer.render(scene, rng);
    f.uyvy = vision::bgr_to_yuv422(f.bgr, vision::PixelFormat::kUyvy);
  }
  return f;
}

const BenchFrame& bench_frame() {
  static const BenchFrame frame = make_frame(0, 0);
  return frame;
}

void check(benchmark::State& state, const DetectionFrame& d) {
  if (d.balls.size() != 1 || d.robots_blue.size() != 5 || d.robots_yellow.size() != 5)
    state.SkipWithError("the pipeline did not see the ten robots and the ball");
}

// The camera's native YUV 4:2:2 (what SSL cameras deliver at 780×580).
// The pipeline over one frame's camera YUV 4:2:2, again and again.
void run_uyvy(benchmark::State& state, const BenchFrame& f) {
  vision::VisionPipeline pipeline(f.config);
  const vision::ImageView view = vision::view_of(f.uyvy, vision::PixelFormat::kUyvy);
  check(state, pipeline.process(view, 0));
  for (auto _ : state) {
    DetectionFrame d = pipeline.process(view, 0);
    benchmark::DoNotOptimize(d);
  }
}

void BM_Vision(benchmark::State& state) {
  run_uyvy(state, bench_frame());
}
BENCHMARK(BM_Vision)->Name("BM_Vision/780x580")->Unit(benchmark::kMillisecond);

void BM_VisionLarge(benchmark::State& state) {
  static const BenchFrame f = make_frame(1280, 1024);
  run_uyvy(state, f);
}
BENCHMARK(BM_VisionLarge)->Name("BM_Vision/1280x1024")->Unit(benchmark::kMillisecond);

// The same pipeline on the BGR rendering (one lookup per pixel from the BGR table).
void BM_VisionBgr(benchmark::State& state) {
  const BenchFrame& f = bench_frame();
  vision::VisionPipeline pipeline(f.config);
  const vision::ImageView view = vision::view_of(f.bgr);
  check(state, pipeline.process(view, 0));
  for (auto _ : state) {
    DetectionFrame d = pipeline.process(view, 0);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_VisionBgr)->Name("BM_VisionBgr/780x580")->Unit(benchmark::kMillisecond);

// The plain OpenCV way: convert the camera's YUV 4:2:2 to a 3-channel colour space, threshold
// each class with inRange, and label each mask with connectedComponentsWithStats (the region
// statistics the detector needs: area, bounding box, centroid).
void BM_VisionOpenCvBaseline(benchmark::State& state) {
  const BenchFrame& f = bench_frame();
  const auto& classes = f.config.colors.classes;
  cv::Mat bgr, ycrcb, mask, labels, stats, centroids;
  // One thread, as ours: the loop's thread is the budget (and the machine's other core is busy).
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  for (auto _ : state) {
    cv::cvtColor(f.uyvy, bgr, cv::COLOR_YUV2BGR_UYVY);
    cv::cvtColor(bgr, ycrcb, cv::COLOR_BGR2YCrCb);
    int regions = 0;
    for (int c = 1; c < vision::kColorClassCount; ++c) {
      const auto& t = classes[static_cast<std::size_t>(c)];
      cv::inRange(ycrcb, cv::Scalar(t.y[0], t.v[0], t.u[0]), cv::Scalar(t.y[1], t.v[1], t.u[1]),
                  mask);
      regions += cv::connectedComponentsWithStats(mask, labels, stats, centroids, 4, CV_32S);
    }
    benchmark::DoNotOptimize(regions);
  }
  cv::setNumThreads(threads);
}
BENCHMARK(BM_VisionOpenCvBaseline)
    ->Name("BM_VisionOpenCvBaseline/780x580")
    ->Unit(benchmark::kMillisecond);

}  // namespace
