#pragma once
// The top-level configuration file (config/playmaker.yaml): which field, robot model and team,
// and each stage's section. A section names another YAML file (relative to this one) or is
// inline; every section is checked key by key by the component that owns it.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "playmaker/core/config.h"
#include "playmaker/core/field.h"
#include "playmaker/core/robot_model.h"
#include "playmaker/core/team.h"
#include "playmaker/exec/strategy_config.h"
#include "playmaker/io/serial_radio.h"
#include "playmaker/motion/motion_controller.h"
#include "playmaker/nav/obstacles.h"
#include "playmaker/nav/path_planner.h"
#include "playmaker/sim/sim_config.h"
#include "playmaker/tactics/tactics_config.h"
#include "playmaker/world/world_config.h"

namespace playmaker::app {

// The controller loop's own settings (section `loop`).
struct LoopConfig {
  // No fresh camera frame for this long: every robot is told to stop (the vision watchdog).
  double vision_timeout_s = 0.25;
  double frame_period_s = 1.0 / 60.0;  // the control rate when the loop runs on its own clock

  bool operator==(const LoopConfig&) const = default;
};

void read(config::Node& node, LoopConfig& loop);

// Settings of the navigation section (config/nav.yaml: `errt` and `obstacles`).
struct NavConfig {
  nav::ErrtConfig errt;
  nav::ObstacleConfig obstacles;

  bool operator==(const NavConfig&) const = default;
};

void read(config::Node& node, NavConfig& nav);

struct AppConfig {
  std::string source_file;  // where it was read from
  FieldGeometry field;
  RobotModel robot;
  TeamConfig team;
  LoopConfig loop;
  world::WorldConfig world;
  exec::StrategyConfig strategy;
  NavConfig nav;
  motion::MotionConfig motion;
  tactics::TacticsConfig tactics;
  std::filesystem::path tactics_folder;  // where `tactics` was read from (reloaded between games)
  std::filesystem::path playbook;        // the team's playbook (.plb)
  sim::SimConfig sim;
  io::RadioConfig radio;
};

// Reads the top-level file and every section. Throws config::ConfigError naming the file, line
// and key of the first error.
[[nodiscard]] AppConfig load_app_config(const std::filesystem::path& path);
// The same from a top-level mapping already loaded (e.g. config::Node::load_string, as the config
// fuzzer does); sections given as paths are relative to root.folder().
[[nodiscard]] AppConfig read_app_config(config::Node& root);

// config/playmaker.yaml of the source tree.
[[nodiscard]] std::filesystem::path default_config_path();

// The top-level configuration of a division (`--division`): "2002" the paper's five a side on
// the 2.8 × 2.4 m F180 field (config/playmaker.yaml), "b" six a side on 9 × 6 m
// (config/div_b.yaml), "a" eleven a side on 12 × 9 m (config/div_a.yaml). Each picks the field,
// the team size, the robot model and the playbooks together. nullopt for any other name.
[[nodiscard]] std::optional<std::filesystem::path> division_config_path(std::string_view division);

}  // namespace playmaker::app
