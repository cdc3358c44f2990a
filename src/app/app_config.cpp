#include "app_config.h"

namespace playmaker::app {

AppConfig load_app_config(const std::filesystem::path& path) {
  AppConfig c;
  c.source_file = path.string();
  config::Node root = config::Node::load_file(path);
  if (auto n = root.child("field")) read(*n, c.field);
  if (auto n = root.child("robot")) read(*n, c.robot);
  if (auto n = root.child("team")) read(*n, c.team);
  root.mark_all_read();
  return c;
}

std::filesystem::path default_config_path() {
  return std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config" / "playmaker.yaml";
}

}  // namespace playmaker::app
