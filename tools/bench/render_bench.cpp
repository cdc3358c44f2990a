// Pictures of a log (issue 15, `playmaker render`). BM_RenderFrame/1280x720: one video frame
// drawn with cairo (render/scene.h's FrameRenderer: the field copied from its cached surface,
// robots, paths, labels, ball and trail, header) and turned into BGR for the video writer; the
// video's budget is a 30 fps frame at 2x real time, 16 ms with the encoding. BM_RenderPng: the
// same moment drawn and written as a PNG (target with the command's start-up: under 0.2 s). The
// moment is 10 s into a simulated match of main.plb, five robots a side, both teams' overlays.

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>

#include "harness.h"
#include "log_player.h"
#include "match.h"
#include "playmaker/io/log_recorder.h"
#include "render/scene.h"

namespace playmaker {
namespace {

struct RenderFixture {
  app::LogMoment moment;
  app::render::BallTrail trail;
};

// Recorded once for both cases.
const RenderFixture& fixture() {
  static const RenderFixture f = [] {
    const app::AppConfig config = app::load_app_config(app::default_config_path());
    const play::Playbook book = app::load_playbook_or_throw(config.playbook, Logger::null());
    const auto path = std::filesystem::temp_directory_path() /
                      ("playmaker-render-bench-" + std::to_string(::getpid()) + ".log");
    {
      app::Harness h(config, {.seed = 7});
      app::place_match_formation(h, 5);
      h.add_team(app::match_team(h, TeamColor::kBlue, 5), book);
      h.add_team(app::match_team(h, TeamColor::kYellow, 5), book);
      io::LogRecorder recorder(path);
      h.record_to(&recorder);
      h.run(10.5);
      recorder.sync();
    }
    RenderFixture out;
    app::LogPlayer player(path);
    (void)app::render::advance_with_trail(player, 10.0, out.trail);
    out.moment = player.moment();
    std::filesystem::remove(path);
    return out;
  }();
  return f;
}

void BM_RenderFrame(benchmark::State& state) {
  const RenderFixture& f = fixture();
  app::render::FrameRenderer renderer({.width_px = 1280, .height_px = 720});
  for (auto _ : state) {
    const cv::Mat& bgr = renderer.draw(f.moment, f.trail);
    benchmark::DoNotOptimize(bgr.data);
  }
}
BENCHMARK(BM_RenderFrame)->Name("BM_RenderFrame/1280x720")->Unit(benchmark::kMillisecond);

void BM_RenderPng(benchmark::State& state) {
  const RenderFixture& f = fixture();
  const auto png = std::filesystem::temp_directory_path() /
                   ("playmaker-render-bench-" + std::to_string(::getpid()) + ".png");
  for (auto _ : state) app::render::write_png(png, f.moment, f.trail, {});
  std::filesystem::remove(png);
}
BENCHMARK(BM_RenderPng)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace playmaker
