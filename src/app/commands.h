#pragma once
// Each subcommand of `playmaker` lives in its own cmd_<name>.cpp and registers itself here.
// A command's callback returns the process exit code through `*exit_code`.
//
// What every subcommand does alike is here once: its errors, its --log-level. Exit codes: 0 done,
// 1 the input (a config, a file, a device) was bad or the work failed, 2 the command line was.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <string_view>

#include "playmaker/core/log.h"

namespace playmaker::app {

void add_config_command(CLI::App& app, int* exit_code);
void add_vision_command(CLI::App& app, int* exit_code);
void add_calibrate_colors_command(CLI::App& app, int* exit_code);
void add_calibrate_camera_command(CLI::App& app, int* exit_code);
void add_check_command(CLI::App& app, int* exit_code);
void add_sim_command(CLI::App& app, int* exit_code);
void add_run_command(CLI::App& app, int* exit_code);
void add_experiment_command(CLI::App& app, int* exit_code);
void add_league_command(CLI::App& app, int* exit_code);
void add_log_command(CLI::App& app, int* exit_code);
void add_render_command(CLI::App& app, int* exit_code);
void add_report_command(CLI::App& app, int* exit_code);
void add_view_command(CLI::App& app, int* exit_code);  // view/cmd_view.cpp

// Runs `body`, which returns the exit code, so that nothing it throws reaches main: a
// config::ConfigError prints as it is (it says "file:line:col: error: ..."), anything else as
// "playmaker <command>: error: <what>"; both return 1.
[[nodiscard]] int guarded(std::string_view command, const std::function<int()>& body);

// The --log-level option every long-running subcommand has, with its default.
void add_log_level_option(CLI::App* cmd, std::string* level);
// Parses a --log-level value; false (after saying so on stderr) when it is not a level: the
// caller exits 2.
[[nodiscard]] bool parse_log_level_option(std::string_view command, std::string_view text,
                                          LogLevel* out);

}  // namespace playmaker::app
