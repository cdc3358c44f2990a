#include "view/cmd_view.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "commands.h"
#include "view/replay.h"
#include "view/snapshot.h"
#include "view/stop_signal.h"
#include "view/view_server.h"

namespace playmaker::app {
namespace view {

std::optional<int> parse_view_port(const std::string& text) {
  if (text.empty()) return 8090;
  try {
    std::size_t used = 0;
    const int port = std::stoi(text, &used);
    if (used == text.size() && port >= 0 && port <= 65535) return port;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

bool start_view_server(std::string_view command, const std::string& port_text,
                       const std::string& address, std::optional<ViewServer>& out) {
  const std::optional<int> port = parse_view_port(port_text);
  if (!port) {
    fmt::print(stderr, "playmaker {}: --view: expected a port 0..65535, saw '{}'\n", command,
               port_text);
    return false;
  }
  out.emplace(ViewServerSettings{.address = address, .port = *port});
  fmt::print(stderr, "view: {}\n", out->url());
  std::fflush(stderr);
  return true;
}

}  // namespace view

namespace {

struct ViewOptions {
  std::string file;
  std::string port;
  std::string address = "127.0.0.1";
  double speed_x = 1.0;
};

// The display's pace: the page gets at most 30 snapshots a second, so 60 keeps it fed.
constexpr double kFrameS = 1.0 / 60.0;

int run_view(const ViewOptions& o) {
  const std::optional<int> port = view::parse_view_port(o.port);
  if (!port) {
    fmt::print(stderr, "playmaker view: expected a port 0..65535, saw '{}'\n", o.port);
    return 2;
  }
  if (!(o.speed_x > 0.0)) {
    fmt::print(stderr, "playmaker view: --speed must be > 0\n");
    return 2;
  }
  return guarded("view", [&] {
    view::Replay replay(o.file);
    replay.handle(fmt::format(R"({{"cmd":"speed","x":{}}})", o.speed_x));
    view::ViewServer server({.address = o.address, .port = *port});
    server.set_timeline(replay.timeline_json());
    fmt::print(stderr, "view: {} ({}: {:.1f} s, {} marks on the timeline)\n", server.url(), o.file,
               replay.duration_s(), replay.timeline().size());
    std::fflush(stderr);
    view::install_stop_handlers();
    view::ViewSnapshot snapshot;
    auto last = std::chrono::steady_clock::now();
    auto next = last;
    while (!view::stop_requested()) {
      for (const view::ViewMessage& m : server.take_messages()) {
        if (!replay.handle(m.text)) {
          server.reply(m.client, view::error_reply(m.text, "not a replay command (README.md)"));
        }
      }
      const auto now = std::chrono::steady_clock::now();
      replay.advance(std::chrono::duration<double>(now - last).count());
      last = now;
      view::fill_snapshot(replay.moment(), snapshot);
      replay.describe(snapshot.replay);
      server.publish(snapshot);
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(kFrameS));
      if (next < now) next = now;  // a slow seek: no burst of frames after it
      std::this_thread::sleep_until(next);
    }
    return 0;
  });
}

}  // namespace

void add_view_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "view", "Serve the live view of a log in the browser: play, pause, step, seek");
  auto o = std::make_shared<ViewOptions>();
  cmd->add_option("file", o->file, "the log (.log or .log.gz)")->required();
  cmd->add_option("port", o->port, "the port (default 8090; 0: any free port)");
  cmd->add_option("--view-address", o->address,
                  "the address to listen on (default 127.0.0.1, this machine only)");
  cmd->add_option("--speed", o->speed_x, "log seconds per second to start playing at (default 1)");
  cmd->callback([o, exit_code] { *exit_code = run_view(*o); });
}

}  // namespace playmaker::app
