// playmaker sim [--config FILE] [--seed N] [--duration S] [--blue PLAYBOOK] [--yellow PLAYBOOK]
//               [--realism] [--json] [--log-level LEVEL] [--log FILE]
//   plays a headless match in the simulator, a Playmaker controller on each side, and prints the
//   score, the plays chosen, their outcomes, the adapted weights and the safety report (commands
//   and motion against the robot model, the worst tick). --realism reads config/sim_realistic.yaml
//   over the configuration's sim section: latency, missed detections, two cameras, lost commands,
//   kick-speed spread.
// playmaker sim --scenario FILE [--seed N] [--json] [--tracks]
//   runs a simulator scenario (sim/scenarios/*.yaml) and prints what happened: goals, referee
//   commands, final positions, and the ball's and robots' tracks on request. Exit code 1 when the
//   file is wrong or the scenario's expectations are not met.

#include <fmt/format.h>

#include <cstdint>
#include <memory>
#include <string>

#include "app_config.h"
#include "commands.h"
#include "match.h"
#include "playmaker/core/log.h"
#include "playmaker/sim/scenario.h"
#include "playmaker/sim/sim_config.h"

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
  std::string config_path;
  double duration_s = 0.0;
  std::string blue_playbook;
  std::string yellow_playbook;
  std::string log_level = "warn";
  std::string vision = "model";
  std::string vision_config;
  std::string log_path;
};

// The match half of `playmaker sim`; returns the exit code.
int run_match_command(const SimOptions& o) {
  LogLevel level = LogLevel::kWarn;
  if (!parse_log_level_option("sim", o.log_level, &level)) return 2;
  const Logger log(level);
  return guarded("sim", [&] {
    MatchSettings s;
    s.config = load_app_config(o.config_path.empty() ? default_config_path()
                                                     : std::filesystem::path(o.config_path));
    if (o.realism) s.config.sim = sim::load_sim_config(realistic_sim_config_path(), s.config.sim);
    s.seed = o.seed_given ? o.seed : 1;
    s.duration_s = o.duration_s;
    s.blue_playbook = o.blue_playbook;
    s.yellow_playbook = o.yellow_playbook;
    s.camera_vision = o.vision == "camera";
    s.vision_config = o.vision_config;
    s.log_path = o.log_path;
    const MatchReport report = run_match(s, log);
    fmt::print("{}\n", o.json ? to_json(report) : to_text(report));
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
  cmd->add_option("--config", o->config_path, "the configuration (default config/playmaker.yaml)");
  cmd->add_option("--duration", o->duration_s,
                  "simulated seconds to play (default: two halves, as the referee says)");
  cmd->add_option("--blue", o->blue_playbook, "blue's playbook (default: the config's)");
  cmd->add_option("--yellow", o->yellow_playbook, "yellow's playbook (default: the config's)");
  cmd->add_flag("--realism", o->realism,
                "the realistic simulation preset: config/sim_realistic.yaml over the sim section "
                "(35 ms latency, missed detections, two cameras, lost commands, kick spread)");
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
  cmd->callback([o, exit_code] {
    *exit_code = o->scenario.empty() ? run_match_command(*o) : run_scenario_command(*o);
  });
}

}  // namespace playmaker::app
