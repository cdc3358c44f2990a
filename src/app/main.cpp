// playmaker: the team controller and the programs beside it, as subcommands.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"Playmaker: a real-time team controller for RoboCup Small Size League soccer"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "playmaker 0.1");
  int exit_code = 0;
  playmaker::app::add_config_command(app, &exit_code);
  playmaker::app::add_vision_command(app, &exit_code);
  playmaker::app::add_calibrate_colors_command(app, &exit_code);
  playmaker::app::add_calibrate_camera_command(app, &exit_code);
  playmaker::app::add_check_command(app, &exit_code);
  playmaker::app::add_sim_command(app, &exit_code);
  playmaker::app::add_run_command(app, &exit_code);
  playmaker::app::add_experiment_command(app, &exit_code);
  playmaker::app::add_league_command(app, &exit_code);
  playmaker::app::add_log_command(app, &exit_code);
  playmaker::app::add_render_command(app, &exit_code);
  playmaker::app::add_report_command(app, &exit_code);
  playmaker::app::add_view_command(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "playmaker: error: %s\n", e.what());
    return 1;
  }
  return exit_code;
}
