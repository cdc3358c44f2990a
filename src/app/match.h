#pragma once
// A headless match in the simulator: a Playmaker controller on each side, the auto-referee
// running kickoffs, restarts and goals, lock-step at the control rate (DESIGN.md §5). The same
// seed gives the same match.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app_config.h"
#include "playmaker/core/log.h"
#include "playmaker/exec/strategy.h"
#include "playmaker/play/ast.h"
#include "playmaker/sim/auto_referee.h"
#include "playmaker/sim/rules_monitor.h"
#include "playmaker/sim/safety_monitor.h"
#include "playmaker/sim/truth.h"

namespace playmaker::app {

class Harness;

// A team of a match: its playbook, and whether it plays it at fixed uniform weights with
// adaptation off (SimTeam::fixed_weights). Commands name it as the playbook's path, with ":fixed"
// after it for fixed weights (`plays/main.plb:fixed`), the control for adaptation's worth.
struct TeamSpec {
  std::filesystem::path playbook;  // empty: config.playbook
  bool fixed_weights = false;
};
[[nodiscard]] TeamSpec parse_team_spec(const std::string& spec);

struct MatchSettings {
  AppConfig config;  // field, robot, stages, sim; config.team is ignored
  TeamSpec blue;
  TeamSpec yellow;
  std::uint64_t seed = 1;
  // Simulated seconds to play; 0: until the referee ends the match (two halves of
  // config.sim.referee.half_length_s).
  double duration_s = 0.0;
  // Robots a side, ids 0..n-1, the last one the goalie; 0: as many as config.team.robot_ids
  // (the division's team size: 5 in 2002, 6 in Division B, 11 in Division A).
  int robots_per_team = 0;
  // true: the controllers see through our own vision: the simulator's state is rendered as the
  // overhead camera image (lens distortion, noise, lighting) and run through the colour-blob
  // pipeline, instead of the simulator's detection model (`playmaker sim --vision camera`).
  bool camera_vision = false;
  std::filesystem::path vision_config;  // empty: config/vision/vision.yaml
  // Records the match into this SSL log file (`playmaker sim --log`; ".gz": compressed); empty:
  // none.
  std::filesystem::path log_path;
  // Simulated seconds per wall-clock second to pace the match at (`playmaker sim --speed`; 1:
  // real time, for a person watching the live view); 0: as fast as it runs.
  double speed_x = 0.0;
  // Called after every step, on the match's thread: the live view publishes its snapshot here,
  // and moves the ball or a robot where its page asks (Harness::sim()).
  std::function<void(Harness&)> on_step;
};

struct TeamReport {
  TeamColor color = TeamColor::kBlue;
  std::string playbook;  // the file's name, ":fixed" after it at fixed uniform weights
  int goals = 0;
  std::vector<exec::PlayStats> plays;
};

struct MatchReport {
  int score_blue = 0;
  int score_yellow = 0;
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
  double speed_x = 0.0;  // simulated seconds per wall-clock second
  std::vector<sim::GoalEvent> goals;
  TeamReport blue;
  TeamReport yellow;
  // Both teams' commands and the robots' motion against the robot model (sim/safety_monitor.h).
  sim::SafetyReport safety;
  RobotModel robot;                 // the limits the safety report is judged against
  std::uint64_t lost_commands = 0;  // robot commands the simulated radio lost
  // The SSL rules the robots broke (sim/rules_monitor.h): per team and rule, frames and episodes.
  sim::RulesReport rules;
  // The auto-referee's robots' placements (sim.referee.placement: robots; all zero with teleport).
  bool placement_by_robots = false;
  sim::PlacementStats placements;
  // The recording (--log): where, how many records were written and dropped, and why it
  // stopped if it did.
  std::string log_path;
  std::uint64_t log_records = 0;
  std::uint64_t log_dropped = 0;
  std::string log_error;
  // Wall-clock time of one controller's tick (either team), over the match.
  double tick_max_s = 0.0;
  double tick_p99_s = 0.0;
};

// Plays the match. Throws config::ConfigError or std::runtime_error when a playbook cannot be
// loaded (a load-time error, before the first frame).
[[nodiscard]] MatchReport run_match(const MatchSettings& settings, const Logger& log);

// A playbook file, its diagnostics logged; throws std::runtime_error when no play of it loads.
[[nodiscard]] play::Playbook load_playbook_or_throw(const std::filesystem::path& path,
                                                    const Logger& log);

// A warning naming the playbook when its `robots` line does not include a team of `robots`
// (the match is played all the same: somebody may be trying it on another field).
void warn_unless_fits_team(const play::Playbook& book, int robots, const Logger& log);

// config/sim_realistic.yaml of the source tree: the realistic simulation preset (`playmaker sim
// --realism`), read over a configuration's sim section with sim::load_sim_config(path, base).
[[nodiscard]] std::filesystem::path realistic_sim_config_path();

[[nodiscard]] std::string to_json(const MatchReport& report);
[[nodiscard]] std::string to_text(const MatchReport& report);

}  // namespace playmaker::app
