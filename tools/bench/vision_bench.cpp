// Vision benchmarks (issue 6): the whole colour-blob pipeline on a rendered 780×580 frame with ten
// robots and a ball, against the plain OpenCV way of doing the same job on the same frame.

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

const BenchFrame& bench_frame() {
  static const BenchFrame frame = [] {
    BenchFrame f;
    f.config = vision::load_vision_config(vision::default_vision_config_path());
    const sim::CameraRenderer renderer(f.config.cameras.front().calibration, FieldGeometry{});
    sim::RenderScene scene;
    for (int k = 0; k < 10; ++k)
      scene.robots.push_back({k < 5 ? TeamColor::kBlue : TeamColor::kYellow,
                              k % 5 + 3 * (k / 5),
                              {{-1.1 + 0.5 * (k % 5), k < 5 ? -0.5 : 0.6}, 0.6 * k}});
    scene.balls.push_back({{0.15, 0.05}, 0.0});
    Rng rng(1);
    f.bgr = renderer.render(scene, rng);
    f.uyvy = vision::bgr_to_yuv422(f.bgr, vision::PixelFormat::kUyvy);
    return f;
  }();
  return frame;
}

void check(benchmark::State& state, const DetectionFrame& d) {
  if (d.balls.size() != 1 || d.robots_blue.size() != 5 || d.robots_yellow.size() != 5)
    state.SkipWithError("the pipeline did not see the ten robots and the ball");
}

// The camera's native YUV 4:2:2 (what SSL cameras deliver at 780×580).
void BM_Vision(benchmark::State& state) {
  const BenchFrame& f = bench_frame();
  vision::VisionPipeline pipeline(f.config);
  const vision::ImageView view = vision::view_of(f.uyvy, vision::PixelFormat::kUyvy);
  check(state, pipeline.process(view, 0));
  for (auto _ : state) {
    DetectionFrame d = pipeline.process(view, 0);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_Vision)->Name("BM_Vision/780x580")->Unit(benchmark::kMillisecond);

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
