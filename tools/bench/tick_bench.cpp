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
//
// BM_Tick/5v5/view/0clients and /2clients: the same frame with the live view on, as `playmaker
// sim --view` does it (the snapshot filled in place from the controller and swapped into the
// server's slot after the tick), with no page connected and with two loopback WebSocket clients
// reading everything the server sends. Target (issue 16): /2clients within 5 % of /0clients.

#include <benchmark/benchmark.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <span>
#include <thread>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app_config.h"
#include "controller.h"
#include "harness.h"
#include "playmaker/io/log_recorder.h"
#include "playmaker/play/parser.h"
#include "tick_records.h"
#include "view/snapshot.h"
#include "view/view_server.h"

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

// 20 s of a game between two Playmaker teams in the match runner's harness (seed 7) on the
// configuration at `config_path` with its own team size, as the blue controller receives it.
std::vector<RecordedFrame> record_game(const std::filesystem::path& config_path) {
  const app::AppConfig config = app::load_app_config(config_path);
  const int robots = static_cast<int>(config.team.robot_ids.size());
  app::Harness h(config, {.seed = 7});
  app::place_match_formation(h, robots);
  h.add_team(app::match_team(h, TeamColor::kBlue, robots), main_playbook(config));
  h.add_team(app::match_team(h, TeamColor::kYellow, robots), main_playbook(config));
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

// A browser's part, on a thread of its own: a WebSocket to the view on loopback that reads (and
// drops) everything it is sent until it is destroyed.
class ReadingClient {
 public:
  explicit ReadingClient(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    timeval timeout{.tv_sec = 0, .tv_usec = 100'000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    if (::connect(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) return;
    const std::string hello =
        "GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
    (void)::send(fd_, hello.data(), hello.size(), MSG_NOSIGNAL);
    reader_ = std::thread([this] {
      std::vector<char> buffer(1 << 16);
      while (!stop_.load()) {
        const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), 0);
        if (n > 0) bytes_ += static_cast<std::uint64_t>(n);
        if (n == 0) return;
      }
    });
  }
  ~ReadingClient() {
    stop_.store(true);
    if (reader_.joinable()) reader_.join();
    ::close(fd_);
  }
  ReadingClient(const ReadingClient&) = delete;
  ReadingClient& operator=(const ReadingClient&) = delete;
  [[nodiscard]] std::uint64_t bytes() const { return bytes_.load(); }

 private:
  int fd_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> bytes_{0};
  std::thread reader_;
};

// What one frame adds with the live view on: the snapshot from the controller, swapped in.
void publish_tick(app::view::ViewServer& server, const app::Controller& controller, double now_s,
                  std::span<const float> recent_tick_s, app::view::ViewSnapshot& snapshot) {
  app::view::fill_snapshot(controller, now_s, recent_tick_s, snapshot);
  server.publish(snapshot);
}

enum class Extra { kNone, kRecording, kView };

void run_ticks(benchmark::State& state, Extra extra, int view_clients = 0,
               const std::filesystem::path& config_path = app::default_config_path()) {
  const bool recording = extra == Extra::kRecording;
  // One recording per configuration, made on first use.
  static std::map<std::filesystem::path, std::vector<RecordedFrame>> games;
  auto it = games.find(config_path);
  if (it == games.end()) it = games.emplace(config_path, record_game(config_path)).first;
  const std::vector<RecordedFrame>& game = it->second;
  const app::AppConfig config = app::load_app_config(config_path);
  // Blue's configuration in that game: the harness's own (app::sim_team_config, match_team).
  const int robots = static_cast<int>(config.team.robot_ids.size());
  app::SimTeam blue{.color = TeamColor::kBlue, .robot_ids = {}, .goalie_id = robots - 1};
  for (int k = 0; k < robots; ++k) blue.robot_ids.push_back(k);
  const app::AppConfig cfg = app::sim_team_config(config, blue);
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
  std::optional<app::view::ViewServer> server;
  std::vector<std::unique_ptr<ReadingClient>> clients;
  app::view::ViewSnapshot snapshot;
  std::vector<float> recent_tick_s(app::view::kRecentTicks, 1e-4F);
  if (extra == Extra::kView) {
    server.emplace(app::view::ViewServerSettings{.port = 0});
    for (int k = 0; k < view_clients; ++k) {
      clients.push_back(std::make_unique<ReadingClient>(server->port()));
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (server->clients() < clients.size() && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (server->clients() < clients.size())
      state.SkipWithError("the view's clients did not connect");
  }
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
    if (server) publish_tick(*server, controller, in.now_s, recent_tick_s, snapshot);
    benchmark::DoNotOptimize(commands);
    const auto t1 = std::chrono::steady_clock::now();
    ticks_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  if (!ticks_us.empty()) {
    std::sort(ticks_us.begin(), ticks_us.end());
    state.counters["p50_us"] = ticks_us[ticks_us.size() / 2];
    state.counters["p99_us"] = ticks_us[std::min(ticks_us.size() - 1, ticks_us.size() * 99 / 100)];
  }
  if (server) {
    std::uint64_t bytes = 0;
    for (const auto& c : clients) bytes += c->bytes();
    state.counters["client_kB"] = static_cast<double>(bytes) / 1e3;
    state.counters["sent"] = static_cast<double>(server->messages_sent());
    clients.clear();
    server.reset();
  }
  if (recorder) {
    state.counters["dropped"] = static_cast<double>(recorder->dropped());
    logger.reset();
    recorder.reset();
    std::filesystem::remove(log_path);
  }
}

void BM_Tick(benchmark::State& state) {
  run_ticks(state, Extra::kNone);
}
void BM_TickRecording(benchmark::State& state) {
  run_ticks(state, Extra::kRecording);
}
void BM_TickViewNoClients(benchmark::State& state) {
  run_ticks(state, Extra::kView, 0);
}
void BM_TickViewTwoClients(benchmark::State& state) {
  run_ticks(state, Extra::kView, 2);
}
BENCHMARK(BM_Tick)->Name("BM_Tick/5v5")->Unit(benchmark::kMicrosecond);
// Eleven a side on the 12 x 9 m field (config/div_a.yaml). Target (issue 20): median under
// 400 us, 99th percentile under 2 ms.
void BM_Tick11(benchmark::State& state) {
  run_ticks(state, Extra::kNone, 0, *app::division_config_path("a"));
}
BENCHMARK(BM_Tick11)->Name("BM_Tick/11v11")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TickRecording)->Name("BM_Tick/5v5/recording")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TickViewNoClients)->Name("BM_Tick/5v5/view/0clients")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TickViewTwoClients)->Name("BM_Tick/5v5/view/2clients")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace playmaker
