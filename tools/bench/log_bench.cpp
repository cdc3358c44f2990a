// Recording (issue 15). BM_LogFrame/5v5: one controller's frame record serialised
// (app/frame_record.h) and handed to the recorder (io/log_recorder.h), which writes it on its own
// thread. Target: under 10 µs. The controller is mid-game: five robots of main.plb against five,
// 10 s into a simulated match.
// BM_LogFrame/5v5/deferred: what recording costs the frame as `--log` does it now: the tick's
// input and the controller's state copied into a batch (app/tick_records.h) that the recorder's
// thread serialises.

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>

#include "frame_record.h"
#include "harness.h"
#include "playmaker/io/log_recorder.h"
#include "playmaker/play/parser.h"
#include "tick_records.h"

namespace playmaker {
namespace {

// A match 10 s in, and blue's commands of one more tick on the frame's own input: what a
// record holds.
struct MidGame {
  app::AppConfig config = app::load_app_config(app::default_config_path());
  app::Harness h{config, {.seed = 7}};
  TeamCommands commands;
  MidGame() {
    auto book = play::load_playbook(config.playbook);
    app::place_match_formation(h, 5);
    h.add_team(app::match_team(h, TeamColor::kBlue, 5), *book.value);
    h.add_team(app::match_team(h, TeamColor::kYellow, 5), *book.value);
    h.run(10.0);
    commands = blue().tick(h.last_input());
  }
  app::Controller& blue() { return h.controller(TeamColor::kBlue); }
};

void BM_LogFrame(benchmark::State& state) {
  MidGame game;
  const auto path = std::filesystem::temp_directory_path() /
                    ("playmaker-bench-" + std::to_string(::getpid()) + ".log");
  {
    io::LogRecorder recorder(path);
    std::int64_t t = 0;
    app::FrameRecordEncoder encoder;
    for (auto _ : state) {
      (void)recorder.record({.timestamp_ns = t++,
                             .type = static_cast<std::int32_t>(io::LogMessageType::kPlaymakerFrame),
                             .payload = encoder.encode(game.blue(), game.commands, 10.0, 1e-4)});
    }
    state.counters["dropped"] = static_cast<double>(recorder.dropped());
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_LogFrame)->Name("BM_LogFrame/5v5")->Unit(benchmark::kMicrosecond);

void BM_LogFrameDeferred(benchmark::State& state) {
  MidGame game;
  const app::TickInput in = game.h.last_input();
  const auto path = std::filesystem::temp_directory_path() /
                    ("playmaker-bench-deferred-" + std::to_string(::getpid()) + ".log");
  {
    io::LogRecorder recorder(path);
    app::TickLogger logger(recorder);
    std::int64_t t = 0;
    for (auto _ : state) {
      app::TickRecords& tick = logger.begin(t++);
      tick.set_input(in.frames, in.referee);
      logger.add_frame(0, game.blue(), game.commands, 10.0, 1e-4, in.referee);
      (void)logger.commit();
      // A game makes 60 a second: let the writer keep up (untimed) rather than queue millions.
      if (t % 256 == 0) {
        state.PauseTiming();
        recorder.sync();
        state.ResumeTiming();
      }
    }
    state.counters["dropped"] = static_cast<double>(recorder.dropped());
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_LogFrameDeferred)->Name("BM_LogFrame/5v5/deferred")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace playmaker
