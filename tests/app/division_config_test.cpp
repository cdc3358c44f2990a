// The divisions' configurations (config/div_a.yaml, config/div_b.yaml) and what they build on:
// `base:` reads another top-level file first and this one's sections over it; a match's team
// size comes from the configuration, or --robots.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app_config.h"
#include "harness.h"
#include "match.h"
#include "playmaker/core/config.h"

namespace playmaker::app {
namespace {

namespace fs = std::filesystem;

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("playmaker-division-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

TEST(DivisionConfig, EachDivisionPicksFieldTeamRobotAndPlaybook) {
  const AppConfig base = load_app_config(default_config_path());
  const AppConfig b = load_app_config(*division_config_path("b"));
  EXPECT_EQ(b.field.name, "ssl-div-b");
  EXPECT_EQ(b.team.robot_ids.size(), 6u);
  EXPECT_EQ(b.team.goalie_id, 5);
  EXPECT_DOUBLE_EQ(b.robot.max_speed_mps, 3.0);
  EXPECT_LE(b.robot.max_kick_speed_mps, 6.5);  // the rules' limit
  EXPECT_EQ(b.playbook.filename(), "main.plb");
  EXPECT_EQ(b.playbook.parent_path().filename(), "divisions");
  EXPECT_EQ(b.strategy.executor.assignment, exec::AssignmentMethod::kOptimal);
  // What the division does not set is the base's.
  EXPECT_EQ(b.nav.errt.max_nodes, base.nav.errt.max_nodes);
  EXPECT_EQ(b.world.latency_s, base.world.latency_s);
  EXPECT_EQ(b.loop.frame_period_s, base.loop.frame_period_s);
  EXPECT_EQ(b.strategy.adaptation.rule, base.strategy.adaptation.rule);
  // Today's kickoff rule, through tactics_overrides; the 2002 configuration keeps it off.
  EXPECT_TRUE(b.tactics.common.kickoff_keep_own_half);
  EXPECT_FALSE(base.tactics.common.kickoff_keep_own_half);
  EXPECT_EQ(b.tactics.dribble.max_speed_mps, base.tactics.dribble.max_speed_mps);

  const AppConfig a = load_app_config(*division_config_path("a"));
  EXPECT_EQ(a.field.name, "ssl-div-a");
  EXPECT_EQ(a.team.robot_ids.size(), 11u);
  EXPECT_EQ(a.team.goalie_id, 10);
  EXPECT_GT(a.robot.max_speed_mps, b.robot.max_speed_mps);

  EXPECT_EQ(division_config_path("2002"), default_config_path());
  EXPECT_FALSE(division_config_path("c").has_value());
}

TEST(DivisionConfig, BaseIsReadFirstAndOverriddenKeyByKey) {
  const fs::path p = write_temp("three.yaml", "base: " + default_config_path().string() +
                                                  "\nteam:\n  robot_ids: [0, 1, 2]\n"
                                                  "  goalie_id: 2\nrobot:\n  max_speed_mps: 1.5\n");
  const AppConfig base = load_app_config(default_config_path());
  const AppConfig c = load_app_config(p);
  EXPECT_EQ(c.team.robot_ids, (std::vector<int>{0, 1, 2}));
  EXPECT_DOUBLE_EQ(c.robot.max_speed_mps, 1.5);
  // Keys of a section the file does not name keep the base's value.
  EXPECT_DOUBLE_EQ(c.robot.max_accel_mps2, base.robot.max_accel_mps2);
  EXPECT_EQ(c.field, base.field);
  EXPECT_EQ(c.playbook, base.playbook);
  EXPECT_EQ(c.tactics_folder, base.tactics_folder);
  EXPECT_EQ(c.source_file, p.string());
}

TEST(DivisionConfig, TacticsOverridesAreReadOverTheFolderAlongTheBaseChain) {
  const fs::path lower =
      write_temp("lower.yaml", "base: " + default_config_path().string() +
                                   "\ntactics_overrides:\n  dribble:\n    max_speed_mps: 1.1\n");
  const fs::path upper =
      write_temp("upper.yaml",
                 "base: lower.yaml\ntactics_overrides:\n  common:\n    stop_max_speed_mps: 1.2\n");
  const AppConfig c = load_app_config(upper);
  EXPECT_DOUBLE_EQ(c.tactics.dribble.max_speed_mps, 1.1);
  EXPECT_DOUBLE_EQ(c.tactics.common.stop_max_speed_mps, 1.2);
  const fs::path bad = write_temp("bad.yaml", "base: " + default_config_path().string() +
                                                  "\ntactics_overrides:\n  dribbel: {}\n");
  try {
    (void)load_app_config(bad);
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("dribbel"), std::string::npos) << e.what();
  }
}

TEST(DivisionConfig, ABaseThatNamesItselfIsAnErrorAtItsKey) {
  const fs::path p = write_temp("loop.yaml", "base: loop.yaml\n");
  try {
    (void)load_app_config(p);
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("base"), std::string::npos) << e.what();
  }
  const fs::path missing = write_temp("missing.yaml", "base: no-such-file.yaml\n");
  EXPECT_THROW((void)load_app_config(missing), config::ConfigError);
}

TEST(DivisionConfig, AMatchHasTheConfigurationsTeamSizeOrRobotsOverride) {
  for (const int robots : {0, 3}) {
    MatchSettings s;
    s.config = load_app_config(*division_config_path("b"));
    s.duration_s = 1.0;
    s.robots_per_team = robots;
    int seen = 0;
    s.on_step = [&](Harness& h) { seen = static_cast<int>(h.sim().truth().robots.size()); };
    const MatchReport r = run_match(s, Logger::null());
    EXPECT_EQ(seen, 2 * (robots > 0 ? robots : 6)) << robots;
    EXPECT_GT(r.sim_seconds, 0.9);
  }
}

}  // namespace
}  // namespace playmaker::app
