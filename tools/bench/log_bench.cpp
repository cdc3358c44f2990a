// Recording (issue 15). BM_LogFrame/5v5: one controller's frame record serialised
// (app/frame_record.h) and handed to the recorder (io/log_recorder.h), which writes it on its own
// thread; what recording adds to a frame. Target: under 10 µs. The controller is mid-game: five
// robots of main.plb against five, 10 s into a simulated match.

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>

#include "frame_record.h"
#include "harness.h"
#include "playmaker/io/log_recorder.h"
#include "playmaker/play/parser.h"

namespace playmaker {
namespace {

void BM_LogFrame(benchmark::State& state) {
  const app::AppConfig config = app::load_app_config(app::default_config_path());
  auto book = play::load_playbook(config.playbook);
  app::Harness h(config, {.seed = 7});
  app::place_match_formation(h, 5);
  h.add_team(app::match_team(h, TeamColor::kBlue, 5), *book.value);
  h.add_team(app::match_team(h, TeamColor::kYellow, 5), *book.value);
  h.run(10.0);
  app::Controller& blue = h.controller(TeamColor::kBlue);
  // Its commands of this frame (one more tick on the frame's own input): what the record holds.
  const TeamCommands commands = blue.tick(h.last_input());
  const auto path = std::filesystem::temp_directory_path() /
                    ("playmaker-bench-" + std::to_string(::getpid()) + ".log");
  {
    io::LogRecorder recorder(path);
    std::int64_t t = 0;
    app::FrameRecordEncoder encoder;
    for (auto _ : state) {
      (void)recorder.record({.timestamp_ns = t++,
                             .type = static_cast<std::int32_t>(io::LogMessageType::kPlaymakerFrame),
                             .payload = encoder.encode(blue, commands, 10.0, 1e-4)});
    }
    state.counters["dropped"] = static_cast<double>(recorder.dropped());
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_LogFrame)->Name("BM_LogFrame/5v5")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace playmaker
