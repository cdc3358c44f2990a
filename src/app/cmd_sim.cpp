// playmaker sim --scenario FILE [--seed N] [--json] [--tracks]: runs a simulator scenario
// (sim/scenarios/*.yaml) and prints what happened: goals, referee commands, final positions, and
// the ball's and robots' tracks on request. Exit code 1 when the file is wrong or the scenario's
// expectations are not met.

#include <fmt/format.h>

#include <cstdint>
#include <memory>
#include <string>

#include "commands.h"
#include "playmaker/sim/scenario.h"

namespace playmaker::app {
namespace {

struct SimOptions {
  std::string scenario;
  std::uint64_t seed = 0;
  bool seed_given = false;
  bool json = false;
  bool tracks = false;
};

// The scenario half of `playmaker sim`; returns the exit code.
int run_scenario_command(const SimOptions& o) {
  try {
    const sim::Scenario scenario = sim::load_scenario(o.scenario);
    const std::uint64_t seed = o.seed_given ? o.seed : scenario.seed.value_or(1);
    const sim::ScenarioResult result = sim::run_scenario(scenario, seed, o.tracks);
    fmt::print("{}",
               o.json ? sim::format_json(result, o.tracks) : sim::format_text(result, o.tracks));
    return result.expectations_met() ? 0 : 1;
  } catch (const config::ConfigError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 1;
  }
}

}  // namespace

void add_sim_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("sim", "Run the simulator: a scenario file (--scenario)");
  auto o = std::make_shared<SimOptions>();
  cmd->add_option("--scenario", o->scenario, "a scenario YAML file (see sim/scenarios/)");
  cmd->add_option("--seed", o->seed, "the random seed (default: the scenario's, else 1)")
      ->each([o](const std::string&) { o->seed_given = true; });
  cmd->add_flag("--json", o->json, "print one JSON object instead of text");
  cmd->add_flag("--tracks", o->tracks, "also print the ball's and robots' positions every frame");
  cmd->callback([o, exit_code] {
    if (o->scenario.empty()) {
      fmt::print(stderr,
                 "playmaker sim: give a scenario with --scenario FILE (examples in "
                 "sim/scenarios/); full matches without one are not there yet\n");
      *exit_code = 2;
      return;
    }
    *exit_code = run_scenario_command(*o);
  });
}

}  // namespace playmaker::app
