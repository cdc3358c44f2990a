// BM_Tick/5v5: one whole controller frame — world model, strategy (selection, executor,
// tactics), ERRT for every robot and motion control — for five robots, on the input of a real
// simulated game (main.plb against itself, recorded from the match runner's harness, noise and
// all).
// The target (issue 7): median under 200 µs, 99th percentile under 1 ms; the camera period is
// 16.7 ms. The percentiles of single ticks are reported as counters p50_us and p99_us.
//
// BM_Tick/5v5/recording: the same frame with recording on, as `playmaker sim --log` does it (the
// frame's vision and referee records and the controller's frame record copied into a batch that
// the recorder's writer thread serialises: app/tick_records.h). Target (issue 15): within 5 % of
// BM_Tick/5v5.

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app_config.h"
#include "controller.h"
#include "harness.h"
#include "playmaker/io/log_recorder.h"
#include "playmaker/play/parser.h"
#include "tick_records.h"

namespace playmaker {
namespace {

struct RecordedFrame {
  double now_s = 0.0;
  std::vector<DetectionFrame> frames;
  std::vector<RefereeMessage> referee;
};

play::Playbook main_playbook(const app::AppConfig& c) {
  auto r = play::load_playbook(c.playbook);
  return r.value ? *r.value : play::Playbook{};
}

// 20 s of a game between two Playmaker teams in the match runner's harness (seed 7), as the blue
// controller receives it.
std::vector<RecordedFrame> record_game() {
  const app::AppConfig config = app::load_app_config(app::default_config_path());
  app::Harness h(config, {.seed = 7});
  app::place_match_formation(h, 5);
  h.add_team(app::match_team(h, TeamColor::kBlue, 5), main_playbook(config));
  h.add_team(app::match_team(h, TeamColor::kYellow, 5), main_playbook(config));
  std::vector<RecordedFrame> out;
  while (h.sim().time_s() < 20.0) {
    h.step();
    const app::TickInput in = h.last_input();
    out.push_back(
        {in.now_s, {in.frames.begin(), in.frames.end()}, {in.referee.begin(), in.referee.end()}});
  }
  return out;
}

// What the harness records of one tick: the input, then the controller's frame record, copied
// into a batch that the recorder's writer serialises.
void record_tick(app::TickLogger& logger, const app::Controller& controller,
                 const app::TickInput& in, const TeamCommands& commands) {
  app::TickRecords& tick = logger.begin(static_cast<std::int64_t>(in.now_s * 1e9));
  tick.set_input(in.frames, in.referee);
  logger.add_frame(0, controller, commands, in.now_s, 1e-4, in.referee);
  (void)logger.commit();
}

void run_ticks(benchmark::State& state, bool recording) {
  static const std::vector<RecordedFrame> game = record_game();
  const app::AppConfig config = app::load_app_config(app::default_config_path());
  // Blue's configuration in that game: the harness's own (app::sim_team_config).
  const app::AppConfig cfg = app::sim_team_config(
      config, {.color = TeamColor::kBlue, .robot_ids = {0, 1, 2, 3, 4}, .goalie_id = 4});
  app::Controller controller(cfg, main_playbook(cfg), Logger::null(), 3);
  // Time the running game, not the kickoff (the recording starts with 6 s of restart): the
  // first third is played untimed, so that the controller has the referee's commands (a
  // controller that never saw NORMAL_START halts its robots, and a halted tick is cheap) and its
  // tracks.
  const std::size_t start = game.size() / 3;
  for (std::size_t k = 0; k < start; ++k) {
    const app::TickInput in{.now_s = game[k].now_s,
                            .frames = game[k].frames,
                            .referee = game[k].referee,
                            .legacy_referee = {}};
    benchmark::DoNotOptimize(controller.tick(in));
  }
  std::size_t i = start;
  double offset_s = 0.0;  // replays continue in time after the end of the recording
  std::vector<double> ticks_us;
  ticks_us.reserve(1 << 16);
  std::vector<DetectionFrame> frames;
  const auto log_path = std::filesystem::temp_directory_path() /
                        ("playmaker-tick-bench-" + std::to_string(::getpid()) + ".log");
  std::optional<io::LogRecorder> recorder;
  std::optional<app::TickLogger> logger;
  if (recording) logger.emplace(recorder.emplace(log_path));
  for (auto _ : state) {
    state.PauseTiming();
    if (i >= game.size()) {
      i = start;
      offset_s += game.back().now_s - game[i].now_s + 1.0 / 60.0;
    }
    frames = game[i].frames;
    for (auto& f : frames) {
      f.t_capture_s += offset_s;
      f.t_sent_s += offset_s;
    }
    const app::TickInput in{.now_s = game[i].now_s + offset_s,
                            .frames = frames,
                            .referee = game[i].referee,
                            .legacy_referee = {}};
    ++i;
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const TeamCommands& commands = controller.tick(in);
    if (logger) record_tick(*logger, controller, in, commands);
    benchmark::DoNotOptimize(commands);
    const auto t1 = std::chrono::steady_clock::now();
    ticks_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  if (!ticks_us.empty()) {
    std::sort(ticks_us.begin(), ticks_us.end());
    state.counters["p50_us"] = ticks_us[ticks_us.size() / 2];
    state.counters["p99_us"] = ticks_us[std::min(ticks_us.size() - 1, ticks_us.size() * 99 / 100)];
  }
  if (recorder) {
    state.counters["dropped"] = static_cast<double>(recorder->dropped());
    logger.reset();
    recorder.reset();
    std::filesystem::remove(log_path);
  }
}

void BM_Tick(benchmark::State& state) {
  run_ticks(state, false);
}
void BM_TickRecording(benchmark::State& state) {
  run_ticks(state, true);
}
BENCHMARK(BM_Tick)->Name("BM_Tick/5v5")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TickRecording)->Name("BM_Tick/5v5/recording")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace playmaker
