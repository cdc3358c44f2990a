#pragma once
// Simulator scenarios in YAML, for tests and people: a field, robots with their starting poses,
// the ball's position and velocity, timed robot commands, a duration, optional overrides of the
// sim configuration, and optional expectations. `playmaker sim --scenario FILE` runs one.
//
//   name: kick-at-goal
//   duration_s: 1.5
//   field: ../../config/fields/f180_2002.yaml   # optional: a path or an inline mapping
//   robot: ../../config/robots/f180.yaml        # optional
//   sim: {camera: {latency_s: 0.03}}            # optional: keys of config/sim.yaml
//   ball: {pos_m: [0.9, 0.0], vel_mps: [0, 0]}
//   robots:
//     - {team: blue, id: 0, pos_m: [0.7, 0.0], theta_deg: 0}
//   commands:                                   # each held until the robot's next one
//     - {t_s: 0.0, team: blue, id: 0, vel_robot_mps: [0.5, 0], kick_speed_mps: 5}
//   expect: {goals_blue: 1, goals_yellow: 0}    # optional
//
// In a scenario the referee starts the game running (no kickoff) unless `sim.referee` says
// otherwise. Errors are config::ConfigError with the file, line and column.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "playmaker/core/field.h"
#include "playmaker/core/referee.h"
#include "playmaker/core/robot_command.h"
#include "playmaker/core/robot_model.h"
#include "playmaker/sim/sim_config.h"
#include "playmaker/sim/truth.h"

namespace playmaker::sim {

struct ScenarioRobot {
  TeamColor team = TeamColor::kBlue;
  int id = 0;
  Pose2 pose;

  bool operator==(const ScenarioRobot&) const = default;
};

struct ScenarioCommand {
  double t_s = 0.0;  // from then until the robot's next command
  TeamColor team = TeamColor::kBlue;
  RobotCommand command;  // command.id is the robot

  bool operator==(const ScenarioCommand&) const = default;
};

struct ScenarioExpect {
  std::optional<int> goals_blue;
  std::optional<int> goals_yellow;
  std::optional<Vec2> ball_final_pos_m;  // within ball_final_tolerance_m at the end
  double ball_final_tolerance_m = 0.1;

  bool operator==(const ScenarioExpect&) const = default;
};

struct Scenario {
  std::string source_file;
  std::string name;
  std::string description;
  double duration_s = 1.0;
  std::optional<std::uint64_t> seed;  // used when the command line gives none
  FieldGeometry field;
  RobotModel robot;
  SimConfig sim;
  BallTruth ball;
  std::vector<ScenarioRobot> robots;
  std::vector<ScenarioCommand> commands;  // sorted by time (stable)
  ScenarioExpect expect;

  bool operator==(const Scenario&) const = default;
};

// Throw config::ConfigError naming the file, line and column of the first problem.
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& path);
[[nodiscard]] Scenario parse_scenario(std::string_view text, std::string name = "<string>");

struct ScenarioResult {
  std::string name;
  std::uint64_t seed = 0;
  std::uint64_t frames = 0;
  std::vector<GoalEvent> goals;
  std::vector<RefereeMessage> referee_messages;
  TruthState final_state;
  std::vector<TruthState> tracks;  // one per frame when recorded, the start first
  std::vector<std::string> failed_expectations;

  [[nodiscard]] int goals_of(TeamColor team) const;
  [[nodiscard]] bool expectations_met() const { return failed_expectations.empty(); }
};

[[nodiscard]] ScenarioResult run_scenario(const Scenario& scenario, std::uint64_t seed,
                                          bool record_tracks = false);

// What `playmaker sim` prints: a summary for people, or one JSON object.
[[nodiscard]] std::string format_text(const ScenarioResult& result, bool tracks);
[[nodiscard]] std::string format_json(const ScenarioResult& result, bool tracks);

}  // namespace playmaker::sim
