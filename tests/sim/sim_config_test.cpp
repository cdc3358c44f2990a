// The sim configuration and scenario files: defaults, and a table of bad files with the message,
// file and line each must give.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "playmaker/sim/scenario.h"
#include "playmaker/sim/sim_config.h"
#include "playmaker/source_tree.h"

namespace playmaker::sim {
namespace {

const std::filesystem::path kSource = PLAYMAKER_SOURCE_DIR;

TEST(SimConfig, CheckedInFileHoldsTheDefaults) {
  SimConfig from_file = load_sim_config(kSource / "config/sim.yaml");
  // 1/60 s is written with ten digits.
  EXPECT_NEAR(from_file.physics.frame_dt_s, SimConfig{}.physics.frame_dt_s, 1e-9);
  from_file.physics.frame_dt_s = SimConfig{}.physics.frame_dt_s;
  EXPECT_NEAR(from_file.ball.rolling_speed_ratio, 5.0 / 7.0, 1e-6);
  from_file.ball.rolling_speed_ratio = SimConfig{}.ball.rolling_speed_ratio;
  EXPECT_EQ(from_file, SimConfig{});
}

TEST(SimConfig, RealisticPresetChangesOnlyItsKeysOverTheBase) {
  SimConfig base;
  base.referee.half_length_s = 60.0;
  const SimConfig c = load_sim_config(kSource / "config/sim_realistic.yaml", base);
  EXPECT_EQ(c.camera.latency_s, 0.035);
  EXPECT_EQ(c.camera.ball_miss_probability, 0.05);
  EXPECT_EQ(c.camera.robot_miss_probability, 0.03);
  EXPECT_EQ(c.camera.count, 2);
  EXPECT_GT(c.camera.overlap_m, 0.0);
  EXPECT_EQ(c.radio.command_loss_probability, 0.03);
  EXPECT_GT(c.robot.kick_speed_sigma_mps, 0.0);
  // Everything else is the base's.
  SimConfig rest = c;
  rest.camera.latency_s = base.camera.latency_s;
  rest.camera.ball_miss_probability = base.camera.ball_miss_probability;
  rest.camera.robot_miss_probability = base.camera.robot_miss_probability;
  rest.camera.count = base.camera.count;
  rest.camera.overlap_m = base.camera.overlap_m;
  rest.radio = base.radio;
  rest.robot.kick_speed_sigma_mps = base.robot.kick_speed_sigma_mps;
  EXPECT_EQ(rest, base);
}

TEST(SimConfig, ReadsOverridesOverTheValuesAlreadyThere) {
  config::Node n = config::Node::load_string(
      "camera:\n  latency_s: 0.03\n  count: 2\nreferee:\n  first_kickoff: yellow\n", "s.yaml");
  SimConfig c;
  c.ball.rolling_decel_mps2 = 0.5;
  read(n, c);
  EXPECT_EQ(c.camera.latency_s, 0.03);
  EXPECT_EQ(c.camera.count, 2);
  EXPECT_EQ(c.referee.first_kickoff, TeamColor::kYellow);
  EXPECT_EQ(c.ball.rolling_decel_mps2, 0.5);
}

struct BadFile {
  const char* what;
  const char* text;
  const char* expected;  // the whole what() of the error
};

TEST(SimConfig, BadFilesGiveLocatedErrors) {
  const BadFile cases[] = {
      {"unknown section", "physics:\n  substeps: 4\ncameras:\n  count: 1\n",
       "sim.yaml:3:1: error: unknown key 'cameras'"},
      {"unknown key in a section", "ball:\n  radius_m: 0.0215\n  spin: 3\n",
       "sim.yaml:3:3: error: unknown key 'ball.spin'"},
      {"not a number", "camera:\n  latency_s: soon\n",
       "sim.yaml:2:14: error: camera.latency_s: expected a number, saw 'soon'"},
      {"out of range", "camera:\n  ball_miss_probability: 1.5\n",
       "sim.yaml:2:26: error: camera.ball_miss_probability: 1.5 is out of range [0, 1]"},
      {"not an integer", "physics:\n  substeps: 2.5\n",
       "sim.yaml:2:13: error: physics.substeps: expected an integer, saw '2.5'"},
      {"bad enum", "referee:\n  first_kickoff: red\n",
       "sim.yaml:2:18: error: referee.first_kickoff: expected one of blue, yellow, saw 'red'"},
      {"not a bool", "camera:\n  occlusion: maybe\n",
       "sim.yaml:2:14: error: camera.occlusion: expected true or false, saw 'maybe'"},
      {"section not a mapping", "ball: 3\n", "sim.yaml:1:7: error: ball: cannot open '3'"},
      {"step too long", "physics:\n  frame_dt_s: 0.05\n  substeps: 2\n",
       "sim.yaml:2:3: error: physics: the physics step frame_dt_s / substeps is above 0.01 s"},
  };
  for (const BadFile& c : cases) {
    SimConfig config;
    try {
      config::Node n = config::Node::load_string(c.text, "sim.yaml");
      read(n, config);
      ADD_FAILURE() << c.what << ": no error";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(std::string(e.what()), c.expected) << c.what;
    }
  }
}

TEST(Scenario, BadFilesGiveLocatedErrors) {
  const BadFile cases[] = {
      {"no duration", "name: x\nball: {pos_m: [0, 0]}\n",
       "scn.yaml:1:1: error: missing required key 'duration_s'"},
      {"unknown key", "duration_s: 1\nbal: {pos_m: [0, 0]}\n",
       "scn.yaml:2:1: error: unknown key 'bal'"},
      {"ball without position", "duration_s: 1\nball:\n  vel_mps: [1, 0]\n",
       "scn.yaml:3:3: error: missing required key 'ball.pos_m'"},
      {"bad vector", "duration_s: 1\nball: {pos_m: [0, 0, 1]}\n",
       "scn.yaml:2:15: error: ball.pos_m: expected a pair [x, y]"},
      {"robot team", "duration_s: 1\nrobots:\n  - {team: green, id: 0, pos_m: [0, 0]}\n",
       "scn.yaml:3:12: error: robots[0].team: expected one of blue, yellow, saw 'green'"},
      {"robot id range", "duration_s: 1\nrobots:\n  - {team: blue, id: 16, pos_m: [0, 0]}\n",
       "scn.yaml:3:22: error: robots[0].id: 16 is out of range [0, 15]"},
      {"robot twice",
       "duration_s: 1\nrobots:\n  - {team: blue, id: 1, pos_m: [0, 0]}\n"
       "  - {team: blue, id: 1, pos_m: [1, 0]}\n",
       "scn.yaml:4:22: error: robots[1].id: blue robot 1 is listed twice"},
      {"robot without position", "duration_s: 1\nrobots:\n  - {team: blue, id: 1}\n",
       "scn.yaml:3:5: error: missing required key 'robots[0].pos_m'"},
      {"command for a missing robot",
       "duration_s: 1\nrobots:\n  - {team: blue, id: 1, pos_m: [0, 0]}\ncommands:\n"
       "  - {t_s: 0, team: blue, id: 2, vel_robot_mps: [1, 0]}\n",
       "scn.yaml:5:30: error: commands[0].id: no blue robot 2 in robots"},
      {"command after the end",
       "duration_s: 1\nrobots:\n  - {team: blue, id: 1, pos_m: [0, 0]}\ncommands:\n"
       "  - {t_s: 2, team: blue, id: 1}\n",
       "scn.yaml:5:11: error: commands[0].t_s: 2 is outside the scenario's 0..1 s"},
      {"command typo",
       "duration_s: 1\nrobots:\n  - {team: blue, id: 1, pos_m: [0, 0]}\ncommands:\n"
       "  - {t_s: 0, team: blue, id: 1, kick_mps: 3}\n",
       "scn.yaml:5:33: error: unknown key 'commands[0].kick_mps'"},
      {"dribbler range",
       "duration_s: 1\nrobots:\n  - {team: blue, id: 1, pos_m: [0, 0]}\ncommands:\n"
       "  - {t_s: 0, team: blue, id: 1, dribbler: 2}\n",
       "scn.yaml:5:43: error: commands[0].dribbler: 2 is out of range [0, 1]"},
      {"sim override", "duration_s: 1\nsim:\n  camera:\n    latency_s: -1\n",
       "scn.yaml:4:16: error: sim.camera.latency_s: -1 is out of range [0, 2]"},
      {"field override", "duration_s: 1\nfield:\n  goal_width_m: 3\n  width_m: 2\n",
       "scn.yaml:3:17: error: field.goal_width_m: the goal is wider than the field"},
      {"expectation", "duration_s: 1\nexpect: {goals_blue: lots}\n",
       "scn.yaml:2:22: error: expect.goals_blue: expected an integer, saw 'lots'"},
      {"bad YAML", "duration_s: 1\nrobots: [\n",
       "scn.yaml:3:1: error: end of sequence flow not found"},
  };
  for (const BadFile& c : cases) {
    try {
      (void)parse_scenario(c.text, "scn.yaml");
      ADD_FAILURE() << c.what << ": no error";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(std::string(e.what()), c.expected) << c.what;
    }
  }
}

TEST(Scenario, ErrorInAnIncludedFieldFileNamesThatFile) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "playmaker_sim_config_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "field.yaml") << "length_m: 9\nwidth_m: wide\n";
  std::ofstream(dir / "scn.yaml") << "duration_s: 1\nfield: field.yaml\n";
  try {
    (void)load_scenario(dir / "scn.yaml");
    ADD_FAILURE() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.file(), (dir / "field.yaml").string());
    EXPECT_EQ(e.line(), 2);
  }
  std::filesystem::remove_all(dir);
}

TEST(Scenario, ReadsPosesCommandsAndExpectations) {
  const Scenario s = parse_scenario(R"(name: t
duration_s: 2
seed: 5
ball: {pos_m: [0.1, 0.2], vel_mps: [1, 0]}
robots:
  - {team: yellow, id: 3, pos_m: [0.5, -0.5], theta_deg: 90}
commands:
  - {t_s: 1.0, team: yellow, id: 3, angular_radps: 2}
  - {t_s: 0.5, team: yellow, id: 3, vel_robot_mps: [1, 0], kick_speed_mps: 3, dribbler: 0.5}
expect: {goals_yellow: 0}
)");
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.seed, std::uint64_t{5});
  EXPECT_FALSE(s.sim.referee.start_with_kickoff);
  EXPECT_EQ(s.ball.vel_mps, Vec2(1.0, 0.0));
  ASSERT_EQ(s.robots.size(), 1u);
  EXPECT_EQ(s.robots[0].team, TeamColor::kYellow);
  EXPECT_NEAR(s.robots[0].pose.theta_rad, kPi / 2.0, 1e-12);
  ASSERT_EQ(s.commands.size(), 2u);
  EXPECT_EQ(s.commands[0].t_s, 0.5);  // sorted by time
  EXPECT_EQ(s.commands[0].command.kick_speed_mps, 3.0);
  EXPECT_EQ(s.commands[0].command.dribbler, 0.5);
  EXPECT_EQ(s.commands[1].command.angular_radps, 2.0);
  EXPECT_EQ(s.expect.goals_yellow, 0);
  EXPECT_FALSE(s.expect.goals_blue);
}

TEST(Scenario, ExampleScenariosMeetTheirExpectations) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSource / "sim/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = load_scenario(entry.path());
    const ScenarioResult r = run_scenario(s, 1, true);
    EXPECT_TRUE(r.expectations_met())
        << entry.path() << ": " << (r.failed_expectations.empty() ? "" : r.failed_expectations[0]);
    EXPECT_EQ(r.tracks.size(), r.frames + 1);
    // The JSON is one object, and a run repeats.
    const std::string json = format_json(r, false);
    EXPECT_EQ(json.front(), '{');
    EXPECT_EQ(json, format_json(run_scenario(s, 1, false), false));
    ++count;
  }
  EXPECT_GE(count, 3);
}

}  // namespace
}  // namespace playmaker::sim
