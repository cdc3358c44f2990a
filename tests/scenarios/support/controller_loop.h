#pragma once
// The real stack in the simulator, for the acceptance scenarios: each team is a
// playmaker::app::Controller (world model, strategy, tactics, ERRT, motion control) fed by the
// simulator's camera model, lock-step at the control rate like run_match (src/app/match.cpp).
// Unlike run_match it exposes the simulator between frames, so that a test can check the truth
// every frame, and it can run without the auto-referee (then it sends one FORCE_START so that
// the game runs at once).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app_config.h"
#include "controller.h"
#include "playmaker/play/ast.h"
#include "playmaker/sim/safety_monitor.h"
#include "playmaker/sim/simulator.h"

namespace playmaker::scenarios {

// config/playmaker.yaml of the source tree, loaded once per call.
[[nodiscard]] app::AppConfig default_app_config();

// A playbook from play texts written in the test (one entry per text, weight 1). Fails the
// calling test (ADD_FAILURE) on a parse error.
[[nodiscard]] play::Playbook playbook_from_text(const std::vector<std::string>& play_texts);
// A .plb file of the source tree, e.g. "plays/main.plb".
[[nodiscard]] play::Playbook playbook_from_file(const std::string& relative_path);

struct TeamSetup {
  TeamColor color = TeamColor::kBlue;
  std::vector<int> ids;  // robots in the simulator, all commanded by this team's controller
  int goalie_id = -1;    // -1: no goalie
  bool defends_positive_x = false;
  play::Playbook playbook;
};

class ControllerLoop {
 public:
  // `referee`: run the simulator's auto-referee (a match); otherwise one FORCE_START at once.
  ControllerLoop(const app::AppConfig& config, std::uint64_t seed, bool referee);
  ControllerLoop(const ControllerLoop&) = delete;
  ControllerLoop& operator=(const ControllerLoop&) = delete;

  // The team's robots must already be in the simulator (add_robot or a formation).
  void add_team(TeamSetup team);

  // One control frame: detections and referee -> every controller -> sim step. Every command
  // sent and the robots' motion after the step go through the safety monitor.
  void step();

  [[nodiscard]] sim::Simulator& sim() { return sim_; }
  [[nodiscard]] const sim::SafetyReport& safety() const { return safety_.report(); }
  [[nodiscard]] app::Controller& controller(TeamColor color);

 private:
  app::AppConfig config_;
  std::uint64_t seed_;
  bool referee_;
  bool started_ = false;
  sim::Simulator sim_;
  sim::SafetyMonitor safety_;
  std::vector<std::unique_ptr<app::Controller>> controllers_;
};

// config/playmaker.yaml with the realistic simulation preset (config/sim_realistic.yaml) read over
// its sim section, as `playmaker sim --realism` plays.
[[nodiscard]] app::AppConfig realistic_app_config();

// Goals of `team` into the goal at +x (`positive`) or -x so far.
[[nodiscard]] int goals(const sim::Simulator& sim, TeamColor team, bool positive_x_goal);

}  // namespace playmaker::scenarios

namespace playmaker::scenarios {

// A whole match like run_match (kickoff formation, the auto-referee, two halves), with the
// truth checked every frame against the defense-area rules, and the commands and motion against
// the robot model's limits.
struct CheckedMatch {
  int score_blue = 0;
  int score_yellow = 0;
  double sim_seconds = 0.0;
  // Frames in which a field robot's centre was inside its own defense area, per team.
  int field_in_own_area_frames_blue = 0;
  int field_in_own_area_frames_yellow = 0;
  // Frames in which a goalie's centre was outside its own defense area, per team.
  int goalie_outside_frames_blue = 0;
  int goalie_outside_frames_yellow = 0;
  std::string first_violation;  // when and who, for the test's message
  sim::SafetyReport safety;     // both teams' commands and every robot's motion
  std::uint64_t lost_commands = 0;
};

[[nodiscard]] CheckedMatch run_checked_match(const app::AppConfig& config,
                                             const std::string& blue_playbook,
                                             const std::string& yellow_playbook, std::uint64_t seed,
                                             double duration_s = 0.0);

}  // namespace playmaker::scenarios
