// playmaker config [FILE]: reads a configuration and says what it holds, or where it is wrong.

#include <fmt/format.h>

#include "app_config.h"
#include "commands.h"

namespace playmaker::app {

void add_config_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("config", "Check a configuration file and print its summary");
  auto path = std::make_shared<std::string>(default_config_path().string());
  cmd->add_option("file", *path, "the top-level configuration (default config/playmaker.yaml)");
  cmd->callback([path, exit_code] {
    *exit_code = guarded("config", [&] {
      const AppConfig c = load_app_config(*path);
      fmt::print("{}: field {} ({:.2f} x {:.2f} m), team {} with {} robots, goalie {}\n",
                 c.source_file, c.field.name, c.field.length_m, c.field.width_m,
                 to_string(c.team.color), c.team.robot_ids.size(), c.team.goalie_id);
      return 0;
    });
  });
}

}  // namespace playmaker::app
