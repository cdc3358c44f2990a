#pragma once
// What the live view shows of one frame (`playmaker sim --view`, web/view/): a plain value the
// frame loop fills in place every frame (its strings and vectors keep their storage, so that a
// warmed-up frame allocates nothing) and hands to the ViewServer, which turns it into the JSON
// documented in web/view/README.md on its own thread. Everything is in the vision frame, SI: the
// page draws one picture for both teams, whatever half each defends.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "playmaker/core/field.h"
#include "playmaker/core/geometry.h"
#include "playmaker/core/referee.h"
#include "playmaker/core/team.h"

namespace playmaker::app {

class Controller;
class Harness;
struct LogMoment;

namespace view {

struct ViewRobot {
  TeamColor team = TeamColor::kBlue;
  int id = -1;
  Pose2 pose;  // vision frame
  bool operator==(const ViewRobot&) const = default;
};

// The command a robot was sent (robot frame, as RobotCommand).
struct ViewCommand {
  Vec2 vel_robot_mps{0.0, 0.0};
  double angular_radps = 0.0;
  double kick_speed_mps = 0.0;  // > 0: the kicker is armed
  bool chip = false;
  double dribbler = 0.0;
  bool halt = false;
  bool operator==(const ViewCommand&) const = default;
};

// One robot of a team we control: what its tactic wants (Controller::trace()) and why, what it
// was sent, and how its world model tracks it.
struct ViewPlan {
  int id = -1;
  std::string tactic;
  // The tactic's parameters as the play gives them, in the play language's units (mm, degrees);
  // empty when it has none or when it is not the play's (the goalie's, an opportunist's).
  std::string params;
  int role_index = -1;  // -1: outside the play (the goalie)
  std::optional<Vec2> target_m;
  std::vector<Vec2> path_m;  // the planned path after the robot's own position
  // Why: the executor's job for it ("role", "goalie", "extra"), whether it runs the opportunity
  // tactic, whether it is held, its tactic's status, and how navigation found its path. Static
  // strings (to_string of the enums): empty in a replay, whose records do not keep them.
  std::string_view job;
  bool opportunist = false;
  bool held = false;
  std::string_view status;
  std::string_view plan;
  // Tracked by its team's world model (vision frame); nullopt in a replay.
  std::optional<Vec2> vel_mps;
  double angular_radps = 0.0;
  std::optional<ViewCommand> command;  // nullopt in a replay
  bool operator==(const ViewPlan&) const = default;
};

// A play of a team's playbook and its weight now.
struct ViewWeight {
  std::string play;
  double weight = 0.0;
  bool operator==(const ViewWeight&) const = default;
};

// A team we control.
struct ViewTeam {
  TeamColor color = TeamColor::kBlue;
  std::string play;
  int step = 0;
  std::string phase;  // its world model's game phase (world::to_string(GamePhase))
  bool vision_stale = false;
  bool defends_positive_x = false;
  // Bit i set: world::kPredicates[i] holds (those without an argument, as the frame record).
  std::uint32_t predicates = 0;
  std::vector<ViewPlan> robots;
  double tick_s = 0.0;                 // wall-clock time of its last tick
  double play_elapsed_s = 0.0;         // how long the play has run (world clock)
  std::optional<double> vision_age_s;  // since the newest camera frame's capture (TickTrace)
  // Every play of its playbook with its weight now (empty in a replay, whose records do not keep
  // them); the page draws their history.
  std::vector<ViewWeight> weights;
  bool operator==(const ViewTeam&) const = default;
};

// A log's replay (`playmaker view LOG`): where it is and how it plays.
struct ViewReplay {
  bool active = false;      // false: a live match
  double duration_s = 0.0;  // of the log, from its first record to its last
  bool playing = false;
  double speed_x = 1.0;  // log seconds per wall-clock second
  bool operator==(const ViewReplay&) const = default;
};

struct ViewSnapshot {
  std::uint64_t frame = 0;  // snapshots published so far, this one included (publish sets it)
  double t_s = 0.0;         // simulated time
  FieldGeometry field;
  double robot_radius_m = 0.09;
  double ball_radius_m = 0.0215;
  bool ball_valid = false;
  Vec2 ball_m{0.0, 0.0};
  double ball_height_m = 0.0;     // a chipped ball in the air: the gap under it
  std::vector<ViewRobot> robots;  // every robot on the field, from the simulator's truth
  std::vector<ViewTeam> teams;
  RefereeCommand command = RefereeCommand::kHalt;
  RefereeStage stage = RefereeStage::kNormalFirstHalfPre;
  double stage_time_left_s = 0.0;
  int score_blue = 0;
  int score_yellow = 0;
  bool match_over = false;
  double speed_x = 0.0;  // the pace asked for (0: as fast as it runs)
  // The page may steer the simulator: its referee buttons and dragging (sim --view only).
  bool sim_control = false;
  // The wall-clock time of the last frames' ticks (both teams), newest last, for p50 and p99.
  std::vector<double> recent_tick_s;
  ViewReplay replay;
  bool operator==(const ViewSnapshot&) const = default;
};

// How many ticks recent_tick_s keeps: about two seconds of both teams at 60 Hz.
inline constexpr std::size_t kRecentTicks = 240;

// Fills `s` from the harness after a step, reusing its storage: the simulator's truth and
// referee, and of each team in `ours` (teams added to the harness) its controller's play and
// trace, whose paths and targets are turned from its attack frame into the vision frame.
// `s.match_over`, `s.speed_x` and `s.sim_control` are the caller's; ViewServer::publish numbers
// `s.frame`.
void fill_snapshot(const Harness& h, std::span<const TeamColor> ours, ViewSnapshot& s);

// Fills `s` from a competition run's controller after its tick (`playmaker run --view`): the
// field, the ball and the robots as its world model tracks them and the game state as its
// referee gave it, in the vision frame, and its team. `recent_tick_s` are the loop's frame times,
// newest last (the last kRecentTicks are kept). The clock is `now_s`, the loop's.
void fill_snapshot(const Controller& c, double now_s, std::span<const float> recent_tick_s,
                   ViewSnapshot& s);

// Fills `t` from one controller after its tick, reusing its storage (the competition loop's
// frame; fill_snapshot of a harness calls it for each team).
void fill_team(const Controller& c, ViewTeam& t);

// Fills `s` from a moment of a log (LogPlayer): what vision saw, the referee, and our frame
// records of each team, turned into the vision frame. The robots' tick times go into
// recent_tick_s, newest last (kept to kRecentTicks). `s.replay` is the caller's.
void fill_snapshot(const LogMoment& m, ViewSnapshot& s);

// The snapshot as the page reads it (web/view/README.md).
[[nodiscard]] std::string to_json(const ViewSnapshot& s);

}  // namespace view
}  // namespace playmaker::app
