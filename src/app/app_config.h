#pragma once
// The top-level configuration file (config/playmaker.yaml): which field, robot model and team,
// and each stage's section. Sections name another YAML file (relative to this one) or are inline.

#include <filesystem>
#include <string>

#include "playmaker/core/config.h"
#include "playmaker/core/field.h"
#include "playmaker/core/robot_model.h"
#include "playmaker/core/team.h"

namespace playmaker::app {

struct AppConfig {
  std::string source_file;  // where it was read from
  FieldGeometry field;
  RobotModel robot;
  TeamConfig team;
};

// Reads the top-level file and the core sections; the other sections are read by the components
// that own them (they are left marked as read here, and each checks its own keys).
[[nodiscard]] AppConfig load_app_config(const std::filesystem::path& path);

// config/playmaker.yaml of the source tree.
[[nodiscard]] std::filesystem::path default_config_path();

}  // namespace playmaker::app
