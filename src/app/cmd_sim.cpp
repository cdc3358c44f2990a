// playmaker sim [--config FILE | --division a|b|2002] [--robots N] [--seed N] [--duration S]
//               [--blue PLAYBOOK] [--yellow PLAYBOOK] [--realism] [--placement teleport|robots]
//               [--json] [--log-level LEVEL] [--log FILE] [--view [PORT]] [--view-address ADDR]
//               [--speed X|max]
//   plays a headless match in the simulator, a Playmaker controller on each side, and prints the
//   score, the plays chosen, their outcomes, the adapted weights and the safety report (commands
//   and motion against the robot model, the worst tick). --realism reads config/sim_realistic.yaml
//   over the configuration's sim section: latency, missed detections, two cameras, lost commands,
//   kick-speed spread. --placement robots has the auto-referee issue BALL_PLACEMENT before a free
//   kick after the ball out, the robots carrying the ball (the report counts the placements).
//   --view serves the live view (src/app/view/, web/view/) at
//   http://127.0.0.1:PORT/ (default 8090) and paces the match at real time (--speed X: X times
//   real time, max: as fast as it runs); the page can act as the referee and drag the ball or a
//   robot to a new place;
//   once the match is over the page shows the final state until SIGINT or SIGTERM.
// playmaker sim --scenario FILE [--seed N] [--json] [--tracks]
//   runs a simulator scenario (sim/scenarios/*.yaml) and prints what happened: goals, referee
//   commands, final positions, and the ball's and robots' tracks on request. Exit code 1 when the
//   file is wrong or the scenario's expectations are not met.

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "app_config.h"
#include "commands.h"
#include "harness.h"
#include "match.h"
#include "playmaker/core/log.h"
#include "playmaker/sim/scenario.h"
#include "playmaker/sim/sim_config.h"
#include "view/cmd_view.h"
#include "view/sim_control.h"
#include "view/snapshot.h"
#include "view/stop_signal.h"
#include "view/view_server.h"

namespace playmaker::app {
namespace {

struct SimOptions {
  std::string scenario;
  std::uint64_t seed = 0;
  bool seed_given = false;
  bool json = false;
  bool tracks = false;
  // Match options.
  bool realism = false;
  std::string placement;  // empty: the configuration's
  std::string config_path;
  std::string division;  // empty: --config's
  int robots = 0;        // 0: the configuration's team size
  double duration_s = 0.0;
  std::string blue_playbook;
  std::string yellow_playbook;
  std::string log_level = "warn";
  std::string vision = "model";
  std::string vision_config;
  std::string log_path;
  // The live view.
  bool view = false;
  std::string view_port;  // empty: 8090
  std::string view_address = "127.0.0.1";
  std::string speed;  // empty: 1 with --view, else max
};

// The pace --speed asks for, in simulated seconds per wall-clock second (0: max); nullopt when
// the text is neither "max" nor a positive number.
std::optional<double> parse_speed(const std::string& text, bool view) {
  if (text.empty()) return view ? 1.0 : 0.0;
  if (text == "max") return 0.0;
  try {
    std::size_t used = 0;
    const double x = std::stod(text, &used);
    if (used == text.size() && x > 0.0 && x < 1e6) return x;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// What the live view adds to a match: the server, the snapshot the loop fills in place, and the
// cost of filling and publishing it (measured here, on the loop's side, for the closing line).
struct LiveView {
  std::optional<view::ViewServer> server;
  view::ViewSnapshot snapshot;
  std::array<TeamColor, 2> ours{TeamColor::kBlue, TeamColor::kYellow};
  double speed_x = 0.0;
  double publish_total_s = 0.0;
  double publish_max_s = 0.0;
  std::uint64_t publishes = 0;

  void on_step(Harness& h) {
    // What the page asked since the last frame (usually nothing): before the snapshot, so that it
    // shows the ball where it was dragged.
    for (const view::ViewMessage& m : server->take_messages()) {
      const view::SimControlResult r = view::apply_sim_message(m.text, h.sim());
      if (!r.ok) server->reply(m.client, view::error_reply(m.text, r.error));
    }
    const auto start = std::chrono::steady_clock::now();
    view::fill_snapshot(h, ours, snapshot);
    snapshot.speed_x = speed_x;
    snapshot.sim_control = true;
    server->publish(snapshot);
    const double cost_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    publish_total_s += cost_s;
    publish_max_s = std::max(publish_max_s, cost_s);
    ++publishes;
  }
};

// The match half of `playmaker sim`; returns the exit code.
int run_match_command(const SimOptions& o) {
  LogLevel level = LogLevel::kWarn;
  if (!parse_log_level_option("sim", o.log_level, &level)) return 2;
  const Logger log(level);
  return guarded("sim", [&] {
    MatchSettings s;
    std::filesystem::path config_path =
        o.config_path.empty() ? default_config_path() : std::filesystem::path(o.config_path);
    if (!o.division.empty()) {
      const auto division = division_config_path(o.division);
      if (!division) {
        fmt::print(stderr, "playmaker sim: --division: expected a, b or 2002, saw '{}'\n",
                   o.division);
        return 2;
      }
      config_path = *division;
    }
    s.config = load_app_config(config_path);
    s.robots_per_team = o.robots;
    if (o.realism) s.config.sim = sim::load_sim_config(realistic_sim_config_path(), s.config.sim);
    if (!o.placement.empty())
      s.config.sim.referee.placement =
          o.placement == "robots" ? sim::PlacementMode::kRobots : sim::PlacementMode::kTeleport;
    s.seed = o.seed_given ? o.seed : 1;
    s.duration_s = o.duration_s;
    s.blue = parse_team_spec(o.blue_playbook);
    s.yellow = parse_team_spec(o.yellow_playbook);
    s.camera_vision = o.vision == "camera";
    s.vision_config = o.vision_config;
    s.log_path = o.log_path;
    const std::optional<double> speed_x = parse_speed(o.speed, o.view);
    if (!speed_x) {
      fmt::print(stderr, "playmaker sim: --speed: expected a positive number or max, saw '{}'\n",
                 o.speed);
      return 2;
    }
    s.speed_x = *speed_x;
    LiveView live;
    if (o.view) {
      if (!view::start_view_server("sim", o.view_port, o.view_address, live.server)) return 2;
      live.speed_x = s.speed_x;
      s.on_step = [&live](Harness& h) { live.on_step(h); };
    }
    const MatchReport report = run_match(s, log);
    fmt::print("{}\n", o.json ? to_json(report) : to_text(report));
    std::fflush(stdout);
    if (!live.server) return 0;
    live.server->end_match();
    // Before the line that says so: a script that stops us once it reads it is not ignored.
    view::install_stop_handlers();
    fmt::print(
        stderr,
        "view: {} snapshots published, {:.1f} us each on average (max {:.1f} us); the "
        "final state stays at {} until Ctrl-C\n",
        live.publishes,
        live.publishes > 0 ? 1e6 * live.publish_total_s / static_cast<double>(live.publishes) : 0.0,
        1e6 * live.publish_max_s, live.server->url());
    std::fflush(stderr);
    while (!view::stop_requested()) {
      // Nothing steers a match that is over; the page is told so.
      for (const view::ViewMessage& m : live.server->take_messages()) {
        live.server->reply(m.client, view::error_reply(m.text, "the match is over"));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return 0;
  });
}

// The scenario half of `playmaker sim`; returns the exit code.
int run_scenario_command(const SimOptions& o) {
  return guarded("sim", [&] {
    const sim::Scenario scenario = sim::load_scenario(o.scenario);
    const std::uint64_t seed = o.seed_given ? o.seed : scenario.seed.value_or(1);
    const sim::ScenarioResult result = sim::run_scenario(scenario, seed, o.tracks);
    fmt::print("{}",
               o.json ? sim::format_json(result, o.tracks) : sim::format_text(result, o.tracks));
    return result.expectations_met() ? 0 : 1;
  });
}

}  // namespace

void add_sim_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "sim", "Play a headless simulated match, or run a scenario file (--scenario)");
  auto o = std::make_shared<SimOptions>();
  cmd->add_option("--scenario", o->scenario, "a scenario YAML file (see sim/scenarios/)");
  cmd->add_option("--seed", o->seed, "the random seed (default: the scenario's, else 1)")
      ->each([o](const std::string&) { o->seed_given = true; });
  cmd->add_flag("--json", o->json, "print one JSON object instead of text");
  cmd->add_flag("--tracks", o->tracks, "also print the ball's and robots' positions every frame");
  auto* config_opt = cmd->add_option("--config", o->config_path,
                                     "the configuration (default config/playmaker.yaml)");
  cmd->add_option("--division", o->division,
                  "a (11 a side, 12 x 9 m), b (6 a side, 9 x 6 m) or 2002 (5 a side, 2.8 x 2.4 m): "
                  "the field, team size, robot model and playbooks together (config/div_a.yaml, "
                  "config/div_b.yaml, config/playmaker.yaml)")
      ->excludes(config_opt);
  cmd->add_option("--robots", o->robots,
                  "robots a side, ids 0..N-1, the last the goalie (default: the configuration's "
                  "team)")
      ->check(CLI::Range(1, 11));
  cmd->add_option("--duration", o->duration_s,
                  "simulated seconds to play (default: two halves, as the referee says)");
  cmd->add_option("--blue", o->blue_playbook,
                  "blue's playbook (default: the config's); FILE:fixed at fixed uniform weights");
  cmd->add_option("--yellow", o->yellow_playbook,
                  "yellow's playbook (default: the config's); FILE:fixed at fixed uniform weights");
  cmd->add_flag("--realism", o->realism,
                "the realistic simulation preset: config/sim_realistic.yaml over the sim section "
                "(35 ms latency, missed detections, two cameras, lost commands, kick spread)");
  cmd->add_option("--placement", o->placement,
                  "how the ball gets to a free kick's spot: teleport (default) or robots "
                  "(BALL_PLACEMENT for the free kick's team)")
      ->check(CLI::IsMember({"teleport", "robots"}));
  add_log_level_option(cmd, &o->log_level);  // info: every play selection
  cmd->add_option("--vision", o->vision,
                  "model: the simulator's detections (default); camera: render the overhead "
                  "camera image and run our own vision on it")
      ->check(CLI::IsMember({"model", "camera"}));
  cmd->add_option(
      "--vision-config", o->vision_config,
      "the vision configuration for --vision camera (default config/vision/vision.yaml)");
  cmd->add_option("--log", o->log_path,
                  "record the match into this SSL log file (.log, or .log.gz compressed): "
                  "vision, referee and our frame records; `playmaker log info` reads it");
  auto* view = cmd->add_option("--view", o->view_port,
                               "serve the live view at http://127.0.0.1:PORT/ (default 8090; 0: "
                               "any free port) and play at real time (see --speed)")
                   ->expected(0, 1);
  cmd->add_option("--view-address", o->view_address,
                  "the address the live view listens on (default 127.0.0.1, this machine only)");
  cmd->add_option("--speed", o->speed,
                  "simulated seconds per second: a number, or max (default: 1 with --view, "
                  "else max)");
  cmd->callback([o, exit_code, view] {
    o->view = view->count() > 0;
    if (o->view && !o->scenario.empty()) {
      fmt::print(stderr, "playmaker sim: --view shows matches, not scenarios\n");
      *exit_code = 2;
      return;
    }
    *exit_code = o->scenario.empty() ? run_match_command(*o) : run_scenario_command(*o);
  });
}

}  // namespace playmaker::app
