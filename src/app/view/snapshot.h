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
#include <vector>

#include "playmaker/core/field.h"
#include "playmaker/core/geometry.h"
#include "playmaker/core/referee.h"
#include "playmaker/core/team.h"

namespace playmaker::app {

class Harness;
struct LogMoment;

namespace view {

struct ViewRobot {
  TeamColor team = TeamColor::kBlue;
  int id = -1;
  Pose2 pose;  // vision frame
  bool operator==(const ViewRobot&) const = default;
};

// One robot of a team we control: what its tactic wants (Controller::trace()).
struct ViewPlan {
  int id = -1;
  std::string tactic;
  int role_index = -1;  // -1: outside the play (the goalie)
  std::optional<Vec2> target_m;
  std::vector<Vec2> path_m;  // the planned path after the robot's own position
  bool operator==(const ViewPlan&) const = default;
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
  double tick_s = 0.0;  // wall-clock time of its last tick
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
  std::vector<ViewRobot> robots;  // every robot on the field, from the simulator's truth
  std::vector<ViewTeam> teams;
  RefereeCommand command = RefereeCommand::kHalt;
  RefereeStage stage = RefereeStage::kNormalFirstHalfPre;
  double stage_time_left_s = 0.0;
  int score_blue = 0;
  int score_yellow = 0;
  bool match_over = false;
  double speed_x = 0.0;  // the pace asked for (0: as fast as it runs)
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
// `s.match_over` and `s.speed_x` are the caller's; ViewServer::publish numbers `s.frame`.
void fill_snapshot(const Harness& h, std::span<const TeamColor> ours, ViewSnapshot& s);

// Fills `s` from a moment of a log (LogPlayer): what vision saw, the referee, and our frame
// records of each team, turned into the vision frame. The robots' tick times go into
// recent_tick_s, newest last (kept to kRecentTicks). `s.replay` is the caller's.
void fill_snapshot(const LogMoment& m, ViewSnapshot& s);

// The snapshot as the page reads it (web/view/README.md).
[[nodiscard]] std::string to_json(const ViewSnapshot& s);

}  // namespace view
}  // namespace playmaker::app
