#include "playmaker/core/config.h"

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>

#include "playmaker/core/field.h"
#include "playmaker/core/robot_model.h"
#include "playmaker/core/team.h"
#include "playmaker/source_tree.h"

namespace playmaker {
namespace {

struct BadConfig {
  const char* what;
  const char* text;
  const char* expected;  // the whole error message, with file, line and column
};

std::string case_name(const ::testing::TestParamInfo<BadConfig>& info) {
  std::string name = info.param.what;
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

class ConfigErrors : public ::testing::TestWithParam<BadConfig> {};

TEST_P(ConfigErrors, NameFileLineAndKey) {
  const BadConfig& c = GetParam();
  try {
    config::Node n = config::Node::load_string(c.text, "robot.yaml");
    RobotModel m;
    read(n, m);
    FAIL() << "no error for " << c.what;
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), c.expected) << c.what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, ConfigErrors,
    ::testing::Values(
        BadConfig{"unknown key", "radius_m: 0.09\nmax_sped_mps: 2\n",
                  "robot.yaml:2:1: error: unknown key 'max_sped_mps'"},
        BadConfig{"wrong type", "radius_m: 0.09\nmax_speed_mps: fast\n",
                  "robot.yaml:2:16: error: max_speed_mps: expected a number, saw 'fast'"},
        BadConfig{"out of range", "max_accel_mps2: -1\n",
                  "robot.yaml:1:17: error: max_accel_mps2: -1 is out of range [0.05, 50]"},
        BadConfig{"list expected", "wheel_angles_deg: 60\n",
                  "robot.yaml:1:19: error: wheel_angles_deg: expected a list"},
        BadConfig{"bad list element", "wheel_angles_deg: [60, x, 200]\n",
                  "robot.yaml:1:24: error: wheel_angles_deg: expected a number, saw 'x'"},
        BadConfig{"cross-field check", "radius_m: 0.05\nfront_distance_m: 0.08\n",
                  "robot.yaml:2:19: error: front_distance_m: the flat front lies outside the "
                  "robot's radius"},
        BadConfig{"too few wheels", "wheel_angles_deg: [0, 180]\n",
                  "robot.yaml:1:19: error: wheel_angles_deg: a holonomic robot needs at least "
                  "three wheels"},
        BadConfig{"nan passes no range", "max_speed_mps: .nan\n",
                  "robot.yaml:1:16: error: max_speed_mps: expected a finite number, saw '.nan'"},
        BadConfig{"NaN spelled in capitals", "radius_m: .NaN\n",
                  "robot.yaml:1:11: error: radius_m: expected a finite number, saw '.NaN'"},
        BadConfig{"plus infinity", "max_accel_mps2: .inf\n",
                  "robot.yaml:1:17: error: max_accel_mps2: expected a finite number, saw '.inf'"},
        BadConfig{"minus infinity", "kick_cooldown_s: -.Inf\n",
                  "robot.yaml:1:18: error: kick_cooldown_s: expected a finite number, saw "
                  "'-.Inf'"},
        BadConfig{"overflow is not a number", "mass_kg: 1e999\n",
                  "robot.yaml:1:10: error: mass_kg: expected a number, saw '1e999'"},
        BadConfig{"nan in an unranged list", "wheel_angles_deg: [60, .nan, 200]\n",
                  "robot.yaml:1:24: error: wheel_angles_deg: expected a finite number, saw "
                  "'.nan'"},
        BadConfig{"yaml syntax", "radius_m: [0.09\n",
                  "robot.yaml:2:1: error: end of sequence flow not found"},
        BadConfig{"not a mapping", "- 1\n- 2\n",
                  "robot.yaml:1:1: error: expected a mapping of keys at the top of the file"}),
    case_name);

TEST(Config, TeamErrors) {
  const auto check = [](const char* text, const char* expected) {
    try {
      config::Node n = config::Node::load_string(text, "team.yaml");
      TeamConfig t;
      read(n, t);
      ADD_FAILURE() << "no error for " << text;
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  };
  check("color: green\n", "team.yaml:1:8: error: color: expected one of blue, yellow, saw 'green'");
  check("robot_ids: [1, 1]\n", "team.yaml:1:12: error: robot_ids: robot id 1 is listed twice");
  check("robot_ids: [1, 2]\ngoalie_id: 3\n",
        "team.yaml:2:12: error: goalie_id: the goalie is not one of robot_ids");
  check("goalie_id: 1.5\n", "team.yaml:1:12: error: goalie_id: expected an integer, saw '1.5'");
}

// Every way a number is read (plain, ranged, a pair, a list) refuses NaN and infinities with the
// location of the value.
TEST(Config, NonFiniteNumbersAreRefusedByEveryReader) {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"x: .nan\n", "t.yaml:1:4: error: x: expected a finite number, saw '.nan'"},
      {"x: -.inf\n", "t.yaml:1:4: error: x: expected a finite number, saw '-.inf'"},
      {"p: [1, .inf]\n", "t.yaml:1:8: error: p: expected a finite number, saw '.inf'"},
      {"l: [.nan]\n", "t.yaml:1:5: error: l: expected a finite number, saw '.nan'"},
      {"r: .NAN\n", "t.yaml:1:4: error: r: expected a finite number, saw '.NAN'"},
  };
  for (const Case& c : cases) {
    config::Node n = config::Node::load_string(c.text, "t.yaml");
    double x = 1.0;
    double r = 0.5;
    Vec2 p{0.0, 0.0};
    std::vector<double> l;
    try {
      n.get("x", x).get("p", p).get("l", l).get("r", r, 0.0, 1.0);
      ADD_FAILURE() << "no error for " << c.text;
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(std::string(e.what()), c.expected);
    }
    // Nothing non-finite was stored on the way.
    EXPECT_EQ(x, 1.0);
    EXPECT_EQ(r, 0.5);
  }
}

TEST(Config, ShippedFilesLoad) {
  const std::filesystem::path dir = std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config";
  for (const char* f : {"fields/f180_2002.yaml", "fields/div_b.yaml", "fields/div_a.yaml"}) {
    config::Node n = config::Node::load_file(dir / f);
    FieldGeometry g;
    EXPECT_NO_THROW(read(n, g)) << f;
  }
  config::Node n = config::Node::load_file(dir / "robots/f180.yaml");
  RobotModel m;
  read(n, m);
  EXPECT_EQ(m, RobotModel{});  // the file documents the defaults
}

TEST(Config, ChildFromAnotherFileAndInline) {
  const auto dir = std::filesystem::temp_directory_path() / "playmaker_config_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "field.yaml") << "length_m: 9\nwidth_m: 6\ngoal_width_m: 1\n";
  std::ofstream(dir / "top.yaml") << "field: field.yaml\nteam:\n  color: yellow\n";
  config::Node top = config::Node::load_file(dir / "top.yaml");
  FieldGeometry f;
  config::Node field = *top.child("field");
  read(field, f);
  EXPECT_DOUBLE_EQ(f.length_m, 9.0);
  TeamConfig t;
  config::Node team = *top.child("team");
  read(team, t);
  EXPECT_EQ(t.color, TeamColor::kYellow);
  EXPECT_NO_THROW(top.finish());
  EXPECT_FALSE(top.child("missing"));

  // A folder is not a section that keeps every default.
  for (const char* text : {"field: .\n", "field: \"\"\n"}) {
    config::Node folder = config::Node::load_string(text, (dir / "top.yaml").string());
    try {
      (void)folder.child("field");
      FAIL() << text;
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.line(), 1) << e.what();
      EXPECT_EQ(e.column(), 8) << e.what();
    }
  }

  std::ofstream(dir / "broken.yaml") << "field: nowhere.yaml\n";
  config::Node broken = config::Node::load_file(dir / "broken.yaml");
  try {
    (void)broken.child("field");
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 8);
  }
}

// Also an invariant of tools/fuzz/fuzz_config: yaml-cpp reads .nan and .inf, which passed every
// range check (NaN compares false) and unranged keys.
TEST(Config, NonFiniteNumbersAreErrors) {
  const auto read_robot = [](const char* text) {
    config::Node n = config::Node::load_string(text, "robot.yaml");
    RobotModel m;
    read(n, m);
  };
  for (const char* text : {"radius_m: .nan\n", "max_speed_mps: .inf\n",
                           "wheel_angles_deg: [60, -.Inf, 300]\n", "mass_kg: .NaN\n"}) {
    try {
      read_robot(text);
      FAIL() << "no error for " << text;
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.line(), 1) << text;
      EXPECT_NE(e.message().find("expected a finite number"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(read_robot("radius_m: 0.09\nwheel_angles_deg: [60, 180, 300]\n"));
}

}  // namespace
}  // namespace playmaker
