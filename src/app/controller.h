#pragma once
// One team's controller: the frame loop of DESIGN.md §1 as one function, `tick`, that takes what
// arrived (camera frames, referee messages) and returns the commands for every robot.
//
//   detections + referee + last commands -> WorldModel -> World
//   World -> Strategy (selection, executor, tactics) -> one Intent per robot
//   Intent -> obstacles -> ERRT -> motion control -> RobotCommand (robot frame)
//
// The same object runs in a simulated match, in tests and at a competition; only the sources and
// the link around it change (the seams of DESIGN.md §3). Owns every stage: not copyable.

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app_config.h"
#include "playmaker/core/detection.h"
#include "playmaker/core/log.h"
#include "playmaker/core/referee.h"
#include "playmaker/core/robot_command.h"
#include "playmaker/exec/strategy.h"
#include "playmaker/motion/motion_controller.h"
#include "playmaker/nav/path_planner.h"
#include "playmaker/play/ast.h"
#include "playmaker/world/world_model.h"

namespace playmaker::app {

struct TickInput {
  double now_s = 0.0;
  std::span<const DetectionFrame> frames;   // camera frames that arrived since the last tick
  std::span<const RefereeMessage> referee;  // referee messages that arrived since the last tick
  std::span<const char> legacy_referee;     // characters from a legacy serial referee box
};

// What one robot did this frame, for logs, the match report and tests.
struct RobotTrace {
  int id = -1;
  std::string tactic;
  int role_index = -1;
  tactics::Intent intent;
  // Why it runs what it runs, as the executor says (exec::RobotOutput): its job, whether it ran
  // the opportunity tactic instead of its own, whether it is held (halt, a restart's wait), and
  // its tactic's status.
  exec::Job job = exec::Job::kExtra;
  bool opportunist = false;
  bool held = false;
  tactics::Status status = tactics::Status::kInProgress;
  nav::PlanStatus plan = nav::PlanStatus::kStopped;
  Vec2 waypoint_m{0.0, 0.0};  // the next point of the path (attack frame)
  // The planned path after the robot's own position (attack frame), its first kTracePathPoints
  // points; empty when no path was planned (velocity commands, stopped).
  std::vector<Vec2> path_m;
};
inline constexpr std::size_t kTracePathPoints = 32;

struct TickTrace {
  std::string play;
  int step = 0;
  // The team watchdog stopped every robot: no accepted detection of any of our robots for
  // loop.vision_timeout_s.
  bool vision_stale = false;
  // The referee's HALT, as the world model's game state has it (game controller, legacy box or
  // console alike): the one place the loop's halt bit comes from.
  bool referee_halt = true;
  std::vector<int> unseen_ids;  // configured robots halted this frame: untracked or unseen
  // Time since the newest camera frame's capture, on the loop's clock, at this tick; nullopt
  // before the first frame with a capture time.
  std::optional<double> vision_age_s;
  std::vector<RobotTrace> robots;
};

class Controller {
 public:
  // `config.team` says which team this controller plays for. The playbook is run as given.
  Controller(const AppConfig& config, play::Playbook playbook, Logger log, std::uint64_t seed);
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  // One frame. Never throws: on an internal error every robot is stopped for the frame and the
  // error is logged. The commands stay valid until the next tick (they are the controller's own,
  // rebuilt in place each frame so that a warmed-up frame allocates nothing).
  [[nodiscard]] const TeamCommands& tick(const TickInput& input);

  [[nodiscard]] const world::World& world() const { return world_; }
  [[nodiscard]] const TickTrace& trace() const { return trace_; }
  // The commands of the last tick (what tick() returned).
  [[nodiscard]] const TeamCommands& commands() const { return last_commands_; }
  [[nodiscard]] exec::Strategy& strategy() { return strategy_; }
  [[nodiscard]] const exec::Strategy& strategy() const { return strategy_; }
  [[nodiscard]] TeamColor color() const { return config_.team.color; }
  // The world is in our attack frame turned half a circle from the vision frame (we defend its
  // +x goal) right now.
  [[nodiscard]] bool flipped() const { return world_model_.flipped(); }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }
  [[nodiscard]] const AppConfig& config() const { return config_; }
  // Between games: a new playbook (weights of plays with the same name are kept) and tactics.
  void replace_playbook(play::Playbook playbook) {
    strategy_.replace_playbook(std::move(playbook));
  }
  void set_tactics_config(const tactics::TacticsConfig& tactics);
  void set_field(const FieldGeometry& field);

  // Tactic-level tests (harness.h): robot `robot_id` runs `tactic` for play role `role_index`
  // (-1: outside the play, as the goalie) instead of what the strategy gives it; the rest of the
  // frame (world model, watchdogs, navigation, motion control) is the match's own. Its Context's
  // role ids are those of the robots given a tactic here. nullptr: the strategy's again.
  void set_tactic(int robot_id, std::unique_ptr<tactics::Tactic> tactic, int role_index = 0);
  // The last result of the tactic set for `robot_id`; nullptr before its first frame.
  [[nodiscard]] const tactics::Result* tactic_result(int robot_id) const;

 private:
  struct SetTactic {
    int robot_id = -1;
    int role_index = 0;
    std::unique_ptr<tactics::Tactic> tactic;
    std::optional<tactics::Result> last;
  };

  const TeamCommands& tick_unguarded(const TickInput& input);
  // The watchdog's clocks from this frame's detections of our robots: last_seen_s_, last_fresh_s_.
  void note_fresh_vision(const TickInput& input);
  // trace_.robots[index], cleared for this frame (its storage kept).
  [[nodiscard]] RobotTrace& next_trace_slot(std::size_t index);
  // What `robot` is to do this frame: the strategy's output for it, or a test's tactic
  // (run_tactic); recorded in `rt`.
  [[nodiscard]] tactics::Intent robot_intent(const world::RobotState& robot,
                                             const exec::StrategyOutput& out, RobotTrace& rt);
  // The command for `robot` into `cmd` (last frame's command of that slot: its storage is reused).
  void drive(const world::RobotState& robot, const tactics::Intent& intent, RobotTrace& trace,
             RobotCommand& cmd);
  // The motion layer's regions for this intent into keep_out_ / keep_in_.
  void build_regions(const world::RobotState& robot, const tactics::Intent& intent);
  void build_plan_request(const world::RobotState& robot, const tactics::Intent& intent,
                          nav::PlanRequest& req) const;

  AppConfig config_;
  Logger log_;
  world::WorldModel world_model_;
  exec::Strategy strategy_;
  motion::MotionController motion_;  // every robot's: a speed limit is part of the input
  motion::MotionOutput motion_out_;
  std::map<int, nav::PathPlanner> planners_;
  std::uint64_t seed_;
  world::World world_;
  TeamCommands last_commands_;
  bool have_commands_ = false;
  // Loop time of the latest frame with an accepted detection of one of our robots (the team
  // watchdog), and per configured id (index as in team.robot_ids) of that robot's own (the
  // per-robot watchdog: one camera of several dying stops only what only it saw).
  double last_fresh_s_ = -1e9;
  std::optional<double> newest_capture_s_;  // of any camera frame, for TickTrace::vision_age_s
  std::vector<double> last_seen_s_;
  std::vector<bool> unseen_reported_;
  bool seen_frame_ = false;  // before the first sight of our robots they wait without an error
  bool stale_reported_ = false;
  TickTrace trace_;
  std::vector<SetTactic> set_tactics_;  // set_tactic's, usually none
  std::vector<int> set_tactic_roles_;   // robot id per role of set_tactics_ (-1: unfilled)
  nav::PlanRequest request_;            // scratch, to avoid allocating every frame
  nav::PlanResult plan_;
  std::vector<Rect> keep_out_;    // scratch: a field robot's keep-out rectangles
  Rect keep_in_;                  // the goalie's keep-in rectangle
  std::vector<Circle> keep_off_;  // scratch: the robots near this one
  // Robots further than this cannot be reached by the next frames' braking distance at 2 m/s.
  static constexpr double kKeepOffRange_m = 1.2;
  // The goalie's centre stays this far inside its area (its targets are 2 cm inside).
  static constexpr double kGoalieKeepInMargin_m = 0.01;
};

}  // namespace playmaker::app
