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

// Reads one shipped tactics/<name>.yaml over the defaults.
template <typename T>
T read_shipped(const std::string& name) {
  config::Node node = config::Node::load_file(default_tactics_folder() / (name + ".yaml"));
  T c;
  read(node, c);
  return c;
}

// Every shipped file holds its header's defaults, so that a number changed in one and not the
// other fails here rather than differing silently between the unit tests (defaults) and the
// matches (files). A deliberate difference is listed below with its reason.
TEST(TacticsConfig, ShippedFilesHoldTheHeaderDefaults) {
  EXPECT_EQ(read_shipped<CommonConfig>("common"), CommonConfig{})
      << "tactics/common.yaml vs CommonConfig";
  EXPECT_EQ(read_shipped<ShootConfig>("shoot"), ShootConfig{})
      << "tactics/shoot.yaml vs ShootConfig";
  EXPECT_EQ(read_shipped<PassConfig>("pass"), PassConfig{}) << "tactics/pass.yaml vs PassConfig";
  EXPECT_EQ(read_shipped<ReceiveConfig>("receive"), ReceiveConfig{})
      << "tactics/receive.yaml vs ReceiveConfig";
  EXPECT_EQ(read_shipped<ClearConfig>("clear"), ClearConfig{})
      << "tactics/clear.yaml vs ClearConfig";
  EXPECT_EQ(read_shipped<CaptureConfig>("capture"), CaptureConfig{})
      << "tactics/capture.yaml vs CaptureConfig";
  EXPECT_EQ(read_shipped<DribbleConfig>("dribble"), DribbleConfig{})
      << "tactics/dribble.yaml vs DribbleConfig";
  EXPECT_EQ(read_shipped<DefendConfig>("defend"), DefendConfig{})
      << "tactics/defend.yaml vs DefendConfig";
  EXPECT_EQ(read_shipped<MarkConfig>("mark"), MarkConfig{}) << "tactics/mark.yaml vs MarkConfig";
  EXPECT_EQ(read_shipped<PositionConfig>("position"), PositionConfig{})
      << "tactics/position.yaml vs PositionConfig";

  // Allowed differences.
  GoalieConfig goalie;
  // 76ae976 raised the shot threshold in play from 0.5 to 1.0 m/s (a slow roll's crossing point
  // walked the goalie off-centre; goalie-outside frames in two seeded matches 571 -> 415) and
  // left the header's 0.5, which the unit tests run with.
  goalie.shot_speed_mps = 1.0;
  EXPECT_EQ(read_shipped<GoalieConfig>("goalie"), goalie) << "tactics/goalie.yaml vs GoalieConfig";
}

TEST(TacticsConfig, EveryShippedFileIsOneTheLoaderReads) {
  // load_tactics_config throws on any other *.yaml; this pins that none is missing either.
  for (const char* name : {"common", "shoot", "pass", "receive", "clear", "capture", "dribble",
                           "goalie", "defend", "mark", "position"})
    EXPECT_TRUE(fs::exists(default_tactics_folder() / (std::string(name) + ".yaml"))) << name;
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
  write(dir / "shoot.yaml",
        "kick_speed_mps: 4.0\naim_tolerance_rad: 0.05\naim: lead\nlead_edge_margin_rad: 0.03\n");
  write(dir / "goalie.yaml", "depth_m: 0.05\n");
  const TacticsConfig c = load_tactics_config(dir);
  EXPECT_EQ(c.shoot.aim, ShootConfig::Aim::kLead);
  EXPECT_EQ(c.shoot.lead_edge_margin_rad, 0.03);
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

// Bad values of the keys that BallSkill and the ball and position tactics read: each error names
// the file, the line and the key.
TEST(TacticsConfig, BadValuesAreErrorsAtTheirKey) {
  struct Bad {
    const char* file;
    const char* text;
    int line;
    const char* says;
  };
  const Bad cases[] = {
      {"capture", "intercept_beyond_m: -0.1\n", 1, "intercept_beyond_m"},
      {"capture", "lead_time_s: 0.1\nkick_thru_m: 0.05\n", 2, "kick_thru_m"},
      {"capture", "final_entry_slack_m: 0.2\nfinal_abort_slack_m: 0.1\n", 2, "final_abort_slack_m"},
      {"capture", "lateral_tolerance_m: 0.08\nabort_lateral_m: 0.06\n", 2, "abort_lateral_m"},
      {"capture", "on_front_tolerance_m: near\n", 1, "on_front_tolerance_m"},
      {"common", "kick_detect_window_s: -1\n", 1, "kick_detect_window_s"},
      {"shoot", "charge_aim_tolerance_rad: 0.3\ncharge_abort_heading_rad: 0.2\n", 2,
       "charge_abort_heading_rad"},
      {"shoot", "charge_lateral_tolerance_m: 0.09\ncharge_abort_lateral_m: 0.06\n", 2,
       "charge_abort_lateral_m"},
      {"shoot", "aim: sideways\n", 1, "aim"},
      {"shoot", "aim: lead\nlead_samples: 0\n", 2, "lead_samples"},
      {"receive", "deflect_max_turn_rad: 4\n", 1, "deflect_max_turn_rad"},
      {"clear", "abort_tolerance_scale: 0.5\n", 1, "abort_tolerance_scale"},
      {"dribble", "held_turn_step_rad: 0\n", 1, "held_turn_step_rad"},
      {"position", "pass_lane_cap_m: -1\n", 1, "pass_lane_cap_m"},
      {"position", "region_samples: 12\nscore_floor: 0.1\n", 2, "score_floor"},
  };
  for (const auto& b : cases) {
    const fs::path dir = fresh_folder("bad_value");
    write(dir / (std::string(b.file) + ".yaml"), b.text);
    try {
      (void)load_tactics_config(dir);
      ADD_FAILURE() << b.file << ": accepted: " << b.text;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(e.file().find(std::string(b.file) + ".yaml"), std::string::npos) << e.what();
      EXPECT_EQ(e.line(), b.line) << e.what();
      EXPECT_NE(std::string(e.what()).find(b.says), std::string::npos) << e.what();
    }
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
