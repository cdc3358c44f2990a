#pragma once
// The one simulated game (DESIGN.md "One harness"): the Box2D simulator, a Playmaker Controller
// per team, the auto-referee and the seams between them — the simulator's camera (or its rendered
// image through our own vision) into each controller's world model, each controller's commands
// into the simulator's radio — stepped one control frame at a time. `playmaker sim` (run_match),
// the scenario tests, the acceptance matches and the benchmarks all run this, so that what they
// test is what the match plays: the same team configuration, the same seeds, the same order of
// the frame.
//
//   Harness h(config, {.seed = 3});
//   place_match_formation(h, 5);                 // or h.sim().add_robot(...) for a scenario
//   h.add_team(match_team(h, TeamColor::kBlue, 5), blue_playbook);
//   h.add_team(match_team(h, TeamColor::kYellow, 5), yellow_playbook);
//   while (!h.sim().match_over()) h.step();      // between steps: h.sim().truth(), traces
//
// It lives in playmaker_app beside controller.h and match.h, not in a module of its own: it
// wires the app's Controller to the simulator, which only the app may do (sim/ depends on core
// alone, DESIGN.md §2), and src/app is already the include directory the tests and benchmarks
// reach the Controller through.
//
// Owns the simulator, the controllers, the safety monitor and the rules monitor. Not copyable; not
// movable either: callers hold on to sim() and controller() between steps.

#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "app_config.h"
#include "controller.h"
#include "frame_record.h"
#include "playmaker/core/log.h"
#include "playmaker/io/log_recorder.h"
#include "playmaker/play/ast.h"
#include "playmaker/sim/rules_monitor.h"
#include "playmaker/sim/safety_monitor.h"
#include "playmaker/sim/simulator.h"
#include "playmaker/sim_vision/rendered_vision.h"
#include "playmaker/tactics/tactic.h"
#include "tick_records.h"

namespace playmaker::app {

// One team of a simulated game.
struct SimTeam {
  TeamColor color = TeamColor::kBlue;
  std::vector<int> robot_ids{};  // the robots (in the simulator) this team's controller commands
  int goalie_id = -1;            // -1: no goalie
  bool defends_positive_x = false;
  // true: the controller plays its playbook at fixed uniform weights (every weight 1, adaptation
  // off): the control that shows what adaptation is worth in games (`league --teams FILE:fixed`).
  bool fixed_weights = false;

  bool operator==(const SimTeam&) const = default;
};

// The team's configuration in a simulated game, from the game's configuration (whose `team`
// section is replaced): the one place it is derived.
[[nodiscard]] AppConfig sim_team_config(const AppConfig& config, const SimTeam& team);

struct HarnessSettings {
  std::uint64_t seed = 1;  // the simulator's; the controllers' are derived from it
  // true: the auto-referee runs the game (kickoffs, restarts, goals, halves) as in a match.
  // false: no referee; one FORCE_START in the first frame, so that play starts at once
  // (scenarios).
  bool referee = true;
  // true: the controllers see through our own vision: the simulator's state is rendered as the
  // overhead camera image and run through the colour-blob pipeline, instead of the simulator's
  // detection model (`playmaker sim --vision camera`).
  bool camera_vision = false;
  std::filesystem::path vision_config{};  // empty: config/vision/vision.yaml
};

class Harness {
 public:
  // `config` is the game's (its `team` section is ignored: add_team gives each team its own);
  // each controller logs to `log` prefixed with its colour. Throws std::invalid_argument when
  // config.sim cannot be simulated, config::ConfigError when the vision configuration
  // (camera_vision) cannot be read.
  Harness(const AppConfig& config, const HarnessSettings& settings, Logger log = Logger::null());
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;
  Harness(Harness&&) = delete;
  Harness& operator=(Harness&&) = delete;

  // A Playmaker controller for `team`, running `playbook` (empty: no play is ever applicable, so
  // its robots run the executor's defaults unless a test gives them a tactic). Its robots must be
  // in the simulator by the next step. Controllers tick in the order they were added.
  Controller& add_team(const SimTeam& team, play::Playbook playbook);

  // Tactic-level tests: robot `id` of `team` (a team added above) runs `tactic` for play role
  // `role_index` instead of the strategy's choice, through the controller's own world model,
  // navigation and motion control. nullptr: the strategy's again.
  void run_tactic(TeamColor team, int id, std::unique_ptr<tactics::Tactic> tactic,
                  int role_index = 0);
  // The last result of that tactic; nullptr before its first frame.
  [[nodiscard]] const tactics::Result* tactic_result(TeamColor team, int id) const;

  // One control frame: camera frames and referee messages -> every controller (blue's commands
  // reach the simulator before yellow ticks, as on a shared radio) -> one simulator step. Every
  // command sent and the robots' motion after the step go through the safety monitor; the truth
  // and the referee's state after the step through the rules monitor.
  void step();
  // Steps for `seconds` of simulated time (rounded up to whole frames).
  void run(double seconds);

  [[nodiscard]] sim::Simulator& sim() { return sim_; }
  [[nodiscard]] const sim::Simulator& sim() const { return sim_; }
  // Throws std::invalid_argument when no team of that colour was added.
  [[nodiscard]] Controller& controller(TeamColor color);
  [[nodiscard]] const Controller& controller(TeamColor color) const;
  // The World as that team's controller saw it in the last step (its attack frame).
  [[nodiscard]] const world::World& world(TeamColor color) const {
    return controller(color).world();
  }
  // What the controllers were given in the last step (valid until the next one): benchmarks
  // record a game's input from it.
  [[nodiscard]] TickInput last_input() const {
    return {.now_s = last_now_s_, .frames = frames_, .referee = referee_, .legacy_referee = {}};
  }
  // Records every step into `recorder` (nullptr: stop): the camera frames and referee messages as
  // the controllers got them (standard vision and referee records) and each controller's frame
  // record (io/ssl_log.h), stamped with the simulated time, and the field's geometry packet every
  // kGeometryPeriodS. Call it after add_team. The recorder outlives the recording.
  void record_to(io::LogRecorder* recorder);
  static constexpr double kGeometryPeriodS = 5.0;

  [[nodiscard]] const AppConfig& config() const { return config_; }
  [[nodiscard]] std::uint64_t seed() const { return settings_.seed; }
  [[nodiscard]] const sim::SafetyReport& safety() const { return safety_.report(); }
  // The SSL rules the robots broke so far (sim/rules_monitor.h), judged with the teams added.
  [[nodiscard]] const sim::RulesReport& rules() const { return rules_.report(); }
  // Wall-clock time of every controller tick so far (both teams), for the match report.
  [[nodiscard]] std::span<const double> tick_times_s() const { return tick_s_; }
  [[nodiscard]] std::span<double> tick_times_s() { return tick_s_; }
  void reserve_tick_times(std::size_t ticks) { tick_s_.reserve(ticks); }

 private:
  void take_frames();
  // `m` with the teams' goalies named, as it reads back from its packet.
  void referee_as_sent(RefereeMessage& m) const;
  void record_input();
  [[nodiscard]] std::int64_t log_time_ns() const;

  AppConfig config_;
  HarnessSettings settings_;
  Logger log_;
  sim::Simulator sim_;
  sim::SafetyMonitor safety_;
  sim::RulesMonitor rules_;
  std::vector<std::unique_ptr<Controller>> controllers_;
  bool started_ = false;  // the FORCE_START of a game without a referee was sent
  std::optional<sim::RenderedVision> camera_;
  std::deque<DetectionFrame> in_flight_;  // rendered frames waiting out the camera's latency
  sim::RenderScene scene_;
  // This frame's input, kept to avoid allocating every frame.
  std::vector<DetectionFrame> frames_;
  std::vector<RefereeMessage> referee_;
  double last_now_s_ = 0.0;
  std::vector<double> tick_s_;
  std::optional<TickLogger> recorder_;  // while recording
  double next_geometry_s_ = 0.0;
};

// A match's team as `playmaker sim` plays it: ids 0..robots_per_team-1, the last one the goalie,
// at the end the simulator's referee gives it for the first half.
[[nodiscard]] SimTeam match_team(const Harness& h, TeamColor color, int robots_per_team);
// Both match teams in their kickoff formation (the referee's first kickoff side kicking) and the
// ball on the centre spot, as a match starts.
void place_match_formation(Harness& h, int robots_per_team);

}  // namespace playmaker::app
