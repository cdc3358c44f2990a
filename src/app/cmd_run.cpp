// playmaker run [--config FILE] [--division a|b|2002] [--dry-run] [--grsim]
//               [--link radio|grsim|none] [--vision ssl_vision|camera] [--vision-port N]
//               [--duration S]
//               [--frame-log FILE] [--log FILE] [--weights FILE] [--no-console]
//               [--log-level LEVEL] [--view [PORT]] [--view-address ADDR]
//   the competition loop (DESIGN.md §7): vision and referee in, commands out over the radio (or
//   grSim, or nowhere with --dry-run), at the configured rate, until SIGINT/SIGTERM. SIGHUP
//   reloads the playbook and the tactics (so does the referee's HALT). At exit the robots are
//   halted, the learned weights saved, and the frame timing printed. --view serves the live view
//   (web/view/) of what the controller sees and does at http://127.0.0.1:PORT/ (default 8090).

#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include <unistd.h>

#include "commands.h"
#include "competition_loop.h"
#include "playmaker/core/async_log.h"
#include "playmaker/core/invariant.h"
#include "playmaker/core/log.h"
#include "playmaker/source_tree.h"
#include "view/cmd_view.h"
#include "view/view_server.h"

namespace playmaker::app {
namespace {

// Signal handlers can reach nothing else: lock-free flags, read by the loop every frame.
std::atomic<bool> g_stop{false};
std::atomic<bool> g_reload{false};
std::atomic<bool> g_halt_sent{false};  // set by the shutdown once its first halt frame is out
static_assert(std::atomic<bool>::is_always_lock_free);

// The first SIGINT/SIGTERM asks the loop to stop: it finishes its frame, halts the robots, saves
// the weights and exits 0. A second one exits at once (130) once the halt is out: the operator
// does not wait for a disk. Before the halt is out the loop is at most a frame from sending it,
// and it exits right after (run() sees g_stop, shutdown() halts first).
extern "C" void on_stop_signal(int /*signal*/) {
  if (g_stop.load() && g_halt_sent.load()) ::_exit(130);
  g_stop.store(true);
}
extern "C" void on_reload_signal(int /*signal*/) {
  g_reload.store(true);
}

struct RunOptions {
  std::string config_path;
  std::string division;  // empty: the competition file's controller configuration
  bool dry_run = false;
  bool grsim = false;
  std::string link;
  std::string vision;
  int vision_port = 0;
  double duration_s = 0.0;
  std::string frame_log;
  std::string ssl_log;
  std::string weights;
  bool no_console = false;
  std::string log_level = "info";
  bool view = false;
  std::string view_port;  // empty: 8090
  std::string view_address = "127.0.0.1";
};

void install_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  sa.sa_handler = on_reload_signal;
  ::sigaction(SIGHUP, &sa, nullptr);
  // Run in the background (`playmaker run &`), reading the terminal would stop the process with
  // SIGTTIN; ignored, the read fails with EIO and the console referee turns itself off.
  sa.sa_handler = SIG_IGN;
  ::sigaction(SIGTTIN, &sa, nullptr);
  // A closed pipe (stderr into a pager that quit, a peer gone) is an EPIPE for the writer to
  // report, never a signal that kills the process with the robots still driving.
  ::sigaction(SIGPIPE, &sa, nullptr);
}

int run_command(const RunOptions& o) {
  LogLevel level = LogLevel::kInfo;
  if (!parse_log_level_option("run", o.log_level, &level)) return 2;
  install_handlers();
  // Every line to stderr goes through a writer thread: a stalled terminal or a full pipe drops
  // lines (counted, and said when it drains) instead of stopping the frame.
  AsyncLogSink sink;
  const Logger log = sink.logger(level);
  return guarded("run", [&] {
    const std::filesystem::path path =
        o.config_path.empty()
            ? std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config" / "competition.yaml"
            : std::filesystem::path(o.config_path);
    CompetitionConfig c = load_competition_config(path);
    if (o.grsim) {
      c.link = LinkKind::kGrSim;
      c.vision_input = VisionInput::kSslVision;
      c.ssl_vision.network.port = 10020;  // grSim's vision (ssl-protocols.md §3)
    }
    if (o.link == "radio") c.link = LinkKind::kRadio;
    if (o.link == "grsim") c.link = LinkKind::kGrSim;
    if (o.link == "none" || o.dry_run) c.link = LinkKind::kNone;
    if (o.vision == "ssl_vision") c.vision_input = VisionInput::kSslVision;
    if (o.vision == "camera") c.vision_input = VisionInput::kCamera;
    if (o.vision_port > 0) c.ssl_vision.network.port = o.vision_port;
    if (!o.frame_log.empty()) c.frame_log = o.frame_log;
    if (!o.weights.empty()) c.weights_path = o.weights;
    if (o.no_console) c.console_referee = false;
    if (!o.division.empty()) {
      const auto division = division_config_path(o.division);
      if (!division) {
        fmt::print(stderr, "playmaker run: --division: expected a, b or 2002, saw '{}'\n",
                   o.division);
        return 2;
      }
      c.controller_config = *division;
    }

    const AppConfig app = load_app_config(c.controller_config);
    // Before the sockets and the radio: a port that is taken stops the run before it starts.
    std::optional<view::ViewServer> view_server;
    if (o.view && !view::start_view_server("run", o.view_port, o.view_address, view_server))
      return 2;
    MonotonicClock clock;
    LoopParts parts = make_loop_parts(c, app, clock, log);
    LoopSettings settings{.weights_path = c.weights_path,
                          .frame_log = c.frame_log,
                          .ssl_log = o.ssl_log,
                          .reload_on_halt = c.reload_on_halt,
                          .seed = c.seed,
                          .halt_sent = &g_halt_sent,
                          .view = view_server ? &*view_server : nullptr};
    CompetitionLoop loop(app, settings, std::move(parts), clock, log);
    log.info(
        "run", "{} at {:.0f} Hz; vision {}; link {}{}", to_string(app.team.color),
        1.0 / app.loop.frame_period_s,
        c.vision_input == VisionInput::kSslVision
            ? fmt::format("SSL-Vision {}:{}", c.ssl_vision.network.group, c.ssl_vision.network.port)
            : std::string("camera"),
        c.link == LinkKind::kRadio   ? app.radio.device
        : c.link == LinkKind::kGrSim ? fmt::format("grSim {}:{}", c.grsim.address, c.grsim.port)
                                     : std::string("none (dry run)"),
        c.console_referee ? "; console referee on stdin" : "");
    loop.run(g_stop, &g_reload, o.duration_s);
    fmt::print("{}", to_text(loop.stats()));
    // Our own broken invariants, which the release build survived by its fallbacks: rare, and
    // each one a bug to report with its place.
    if (const std::uint64_t broken = invariant_failures(); broken > 0) {
      const InvariantSite first = first_invariant_failure();
      fmt::print("invariants: {} broken; the first at {}:{}: {}\n", broken, first.file, first.line,
                 first.condition);
    }
    if (sink.dropped() > 0) fmt::print("log: {} lines dropped (stderr too slow)\n", sink.dropped());
    return 0;
  });
}

}  // namespace

void add_run_command(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "The competition loop: vision and referee in, robot commands out, in real time");
  cmd->add_option("--config", opts->config_path, "Competition file (config/competition.yaml)");
  cmd->add_option("--division", opts->division,
                  "a, b or 2002: the controller's configuration (config/div_a.yaml, "
                  "config/div_b.yaml, config/playmaker.yaml) instead of the competition file's");
  cmd->add_flag("--dry-run", opts->dry_run, "Send no commands (a null link)");
  cmd->add_flag("--grsim", opts->grsim,
                "Play in grSim: commands to its port 20011, vision from 224.5.23.2:10020");
  cmd->add_option("--link", opts->link, "radio | grsim | none")
      ->check(CLI::IsMember({"radio", "grsim", "none"}));
  cmd->add_option("--vision", opts->vision, "ssl_vision | camera")
      ->check(CLI::IsMember({"ssl_vision", "camera"}));
  cmd->add_option("--vision-port", opts->vision_port, "SSL-Vision multicast port")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--duration", opts->duration_s,
                  "Stop after this many seconds (0: until a signal)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--frame-log", opts->frame_log,
                  "Frame log (JSON lines; the run's UTC start is added to the name)");
  cmd->add_option("--log", opts->ssl_log,
                  "Record the run into this SSL log file (.log, or .log.gz compressed): "
                  "vision, referee and our frame records; `playmaker log` reads it");
  cmd->add_option("--weights", opts->weights, "Learned weights file (.plb)");
  cmd->add_flag("--no-console", opts->no_console, "Do not read referee commands from stdin");
  add_log_level_option(cmd, &opts->log_level);
  auto* view = cmd->add_option("--view", opts->view_port,
                               "serve the live view at http://127.0.0.1:PORT/ (default 8090; 0: "
                               "any free port)")
                   ->expected(0, 1);
  cmd->add_option("--view-address", opts->view_address,
                  "the address the live view listens on (default 127.0.0.1, this machine only)");
  cmd->callback([opts, exit_code, view] {
    opts->view = view->count() > 0;
    *exit_code = run_command(*opts);
  });
}

}  // namespace playmaker::app
