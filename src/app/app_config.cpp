#include "app_config.h"
#include "playmaker/source_tree.h"

namespace playmaker::app {

void read(config::Node& n, LoopConfig& loop) {
  n.get("vision_timeout_s", loop.vision_timeout_s, 0.01, 10.0);
  n.get("frame_period_s", loop.frame_period_s, 0.001, 1.0);
  n.finish();
}

void read(config::Node& n, NavConfig& nav) {
  if (auto e = n.child("errt")) read(*e, nav.errt);
  if (auto o = n.child("obstacles")) read(*o, nav.obstacles);
  n.finish();
}

AppConfig load_app_config(const std::filesystem::path& path) {
  config::Node root = config::Node::load_file(path);
  return read_app_config(root);
}

AppConfig read_app_config(config::Node& root) {
  AppConfig c;
  c.source_file = root.file();
  if (auto n = root.child("field")) read(*n, c.field);
  if (auto n = root.child("robot")) read(*n, c.robot);
  if (auto n = root.child("team")) read(*n, c.team);
  if (auto n = root.child("loop")) read(*n, c.loop);
  if (auto n = root.child("world")) read(*n, c.world);
  if (auto n = root.child("strategy")) read(*n, c.strategy);
  if (auto n = root.child("nav")) read(*n, c.nav);
  if (auto n = root.child("motion")) read(*n, c.motion);
  if (auto n = root.child("sim")) read(*n, c.sim);
  if (auto n = root.child("radio")) read(*n, c.radio);
  std::string tactics = "../tactics";
  root.get("tactics", tactics);
  c.tactics_folder = root.folder() / tactics;
  c.tactics = tactics::load_tactics_config(c.tactics_folder, c.robot);
  std::string playbook = "../plays/main.plb";
  root.get("playbook", playbook);
  c.playbook = root.folder() / playbook;
  root.finish();
  return c;
}

std::filesystem::path default_config_path() {
  return std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config" / "playmaker.yaml";
}

}  // namespace playmaker::app
