#include "app_config.h"
#include "playmaker/source_tree.h"

#include <vector>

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

namespace {

// `base:` chains deeper than this are a loop (a division file on the main one is two).
constexpr int kMaxBaseDepth = 8;

// One file of a `base:` chain read over `c`; its `tactics_overrides` (base first) are collected
// in `overrides`, for the tactics loaded once the whole chain is read.
void read_app_config(config::Node& root, int depth, AppConfig& c,
                     std::vector<config::Node>& overrides) {
  // `base: FILE`: another top-level configuration read first; this file's sections are read over
  // it, key by key (a division's file changes the field, the robot, the team and a few numbers
  // and keeps everything else of config/playmaker.yaml).
  std::string base;
  root.get("base", base);
  if (!base.empty()) {
    if (depth >= kMaxBaseDepth) {
      throw root.error("base", "more than " + std::to_string(kMaxBaseDepth) +
                                   " nested base files: does a base name itself?");
    }
    config::Node base_root = config::Node::load_file(root.folder() / base);
    read_app_config(base_root, depth + 1, c, overrides);
  }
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
  if (base.empty() || root.has("tactics")) {
    std::string tactics = "../tactics";
    root.get("tactics", tactics);
    c.tactics_folder = root.folder() / tactics;
  }
  // Tactic tunables over the folder's files, key by key (a division's kickoff rule).
  if (auto n = root.child("tactics_overrides")) overrides.push_back(std::move(*n));
  if (base.empty() || root.has("playbook")) {
    std::string playbook = "../plays/main.plb";
    root.get("playbook", playbook);
    c.playbook = root.folder() / playbook;
  }
  root.finish();
}

}  // namespace

AppConfig read_app_config(config::Node& root) {
  AppConfig c;
  std::vector<config::Node> overrides;
  read_app_config(root, 0, c, overrides);
  // Once, with the chain's last robot model: the tactics' defaults depend on it.
  c.tactics = tactics::load_tactics_config(c.tactics_folder, c.robot);
  for (config::Node& n : overrides) tactics::read_overrides(n, c.tactics);
  return c;
}

std::filesystem::path default_config_path() {
  return std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config" / "playmaker.yaml";
}

std::optional<std::filesystem::path> division_config_path(std::string_view division) {
  const std::filesystem::path dir = std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config";
  if (division == "2002") return dir / "playmaker.yaml";
  if (division == "b" || division == "B") return dir / "div_b.yaml";
  if (division == "a" || division == "A") return dir / "div_a.yaml";
  return std::nullopt;
}

}  // namespace playmaker::app
