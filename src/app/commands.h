#pragma once
// Each subcommand of `playmaker` lives in its own cmd_<name>.cpp and registers itself here.
// A command's callback returns the process exit code through `*exit_code`.

#include <CLI/CLI.hpp>

namespace playmaker::app {

void add_config_command(CLI::App& app, int* exit_code);
void add_vision_command(CLI::App& app, int* exit_code);
void add_calibrate_colors_command(CLI::App& app, int* exit_code);
void add_check_command(CLI::App& app, int* exit_code);
void add_sim_command(CLI::App& app, int* exit_code);
void add_run_command(CLI::App& app, int* exit_code);

}  // namespace playmaker::app
