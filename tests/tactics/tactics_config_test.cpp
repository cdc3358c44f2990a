#include "playmaker/tactics/tactics_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace playmaker::tactics {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("playmaker_tactics_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

TEST(TacticsConfig, TheShippedFolderLoads) {
  const TacticsConfig c = load_tactics_config(default_tactics_folder());
  EXPECT_GT(c.shoot.kick_speed_mps, 0.0);
  EXPECT_NEAR(c.common.position_tolerance_m, 0.02, 1e-12);
}

TEST(TacticsConfig, AbsentFilesKeepDefaultsAndTheRobotIsCopied) {
  RobotModel robot;
  robot.max_speed_mps = 3.0;
  const TacticsConfig c = load_tactics_config(fresh_folder("empty"), robot);
  TacticsConfig d;
  d.robot = robot;
  EXPECT_EQ(c, d);
}

TEST(TacticsConfig, ReadsValues) {
  const fs::path dir = fresh_folder("values");
  write(dir / "shoot.yaml", "kick_speed_mps: 4.0\naim_tolerance_rad: 0.05\n");
  write(dir / "goalie.yaml", "depth_m: 0.05\n");
  const TacticsConfig c = load_tactics_config(dir);
  EXPECT_EQ(c.shoot.kick_speed_mps, 4.0);
  EXPECT_EQ(c.shoot.aim_tolerance_rad, 0.05);
  EXPECT_EQ(c.goalie.depth_m, 0.05);
}

TEST(TacticsConfig, UnknownKeyIsALocatedError) {
  const fs::path dir = fresh_folder("badkey");
  write(dir / "shoot.yaml", "kick_speed_mps: 4.0\nkick_sped_mps: 3.0\n");
  try {
    (void)load_tactics_config(dir);
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(e.file().find("shoot.yaml"), std::string::npos);
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("kick_sped_mps"), std::string::npos);
  }
}

TEST(TacticsConfig, OutOfRangeAndBadTypesAreLocatedErrors) {
  const fs::path dir = fresh_folder("range");
  write(dir / "mark.yaml", "distance_m: -1\n");
  EXPECT_THROW((void)load_tactics_config(dir), config::ConfigError);
  write(dir / "mark.yaml", "distance_m: far\n");
  try {
    (void)load_tactics_config(dir);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_GT(e.column(), 1);
  }
}

TEST(TacticsConfig, AnUnknownFileIsAnError) {
  const fs::path dir = fresh_folder("unknownfile");
  write(dir / "shot.yaml", "kick_speed_mps: 4.0\n");
  EXPECT_THROW((void)load_tactics_config(dir), config::ConfigError);
}

TEST(TacticsConfig, InconsistentToleranceIsAnError) {
  const fs::path dir = fresh_folder("tol");
  write(dir / "shoot.yaml", "aim_tolerance_rad: 0.3\nabort_heading_rad: 0.1\n");
  EXPECT_THROW((void)load_tactics_config(dir), config::ConfigError);
}

}  // namespace
}  // namespace playmaker::tactics
