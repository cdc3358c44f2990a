#pragma once
// Every setting of the play executor, selection, credit and adaptation, with the CMDragons 2002
// value as its default (play-language-facts.md §1.1, §1.8, §1.9; config/strategy.yaml). Tactic
// settings are play-language text ("shoot A"), parsed as a tactic line of a play would be.

#include <optional>
#include <string>
#include <vector>

#include "playmaker/core/config.h"
#include "playmaker/play/adaptation.h"

namespace playmaker::exec {

enum class AssignmentMethod {
  kGreedy,   // CMDragons: each role in priority order takes the cheapest robot left
  kOptimal,  // Hungarian within priority tiers (optimal_tier_ends)
};

struct ExecutorConfig {
  AssignmentMethod assignment = AssignmentMethod::kGreedy;
  // kOptimal: role counts that close each priority tier; {1}: role 1 first (it usually handles
  // the ball), then the other roles together.
  std::vector<int> optimal_tier_ends{1};
  // PLAYEXEC_ROLE_SWITCHING = 1: roles are reassigned every frame...
  bool role_switching = true;
  // ... and the current holder's cost is lowered by this (2002: 0.3 s), so
  // that two equally placed robots do not swap roles back and forth.
  double role_switch_bias_s = 0.3;
  // PLAYEXEC_FIXED_ROLES = 0. When on, roles are not assigned dynamically: role r goes to field
  // robot slot FIXEDROLES[r] (slots: field robots sorted by id), or slot r without FIXEDROLES.
  bool fixed_roles = false;
  // PLAYEXEC_OPPORTUNISM = 1: in offense a robot that can start `offense_opportunity` within
  // opportunism_time_s does so, in defense `defense_opportunity`; the current opportunist's time
  // is lowered by opportunism_bias_s (hysteresis). Never while the ball is out of play.
  bool opportunism = true;
  double opportunism_time_s = 0.5;
  double opportunism_bias_s = 0.2;
  // Ours: a robot carrying out its role's own ball action (a pass, a dribble: an active tactic)
  // gives it up for the offense's shot only when the goal is open from the ball by at least this
  // angle past every robot but the one at the ball. In 2002 every robot at the ball shot, so no
  // play's pass or dribble was ever carried out. 0: as in 2002.
  double opportunism_min_open_angle_rad = 0.1;
  // ... and, when set, only when the shot has at least this lead over every opponent's touch
  // (tactics evaluation.h best_shot at shoot.kick_speed_mps, the keeper's reach above all): a
  // dribble carries on until its shot would beat the keeper. Unset: the angle alone (2002).
  std::optional<double> opportunism_min_shot_lead_s;
  std::string offense_opportunity = "shoot A";
  std::string defense_opportunity = "clear";
  // The goalie (World::game.our_goalie_id) is outside the play and runs this.
  std::string goalie_tactic = "goalie";
  // Field robots beyond the play's roles run these, the k-th extra robot (by id) the
  // (k mod size)-th; so do robots of a role whose tactic list is empty, and all field robots
  // while no play is applicable. Defensive: block between the ball and our goal, then cover
  // both wings of our half.
  // Four variants, so that a whole team without a play (in Stop after a goal) takes four places
  // and nobody runs to the same spot as another.
  std::vector<std::string> extra_robot_tactics{"block 400 1000 1", "block 400 1000 -1",
                                               "position {-700 600}", "position {-700 -600}"};
  // A play's TIMEOUT when it gives none (the parser stores play::kDefaultTimeoutS then; a play
  // that writes that value explicitly cannot be told apart). Counted only while the game runs.
  double default_timeout_s = 25.0;
  // PlayExecutor::isDone in 2002 maps a play-level DONE's Succeeded to Completed and Failed to
  // Aborted, so that only goals give Succeeded/Failed credit. Off: DONE statuses as written.
  bool map_done_outcomes = true;
  // 2002: a play whose sequence has finished keeps running (until DONE, TIMEOUT -> Completed, a
  // goal or a restart). On: it ends at once with Completed.
  bool end_on_sequence_completion = false;
  // 2002: the goalie runs in every state but a neutral restart (no restart owner).
  bool goalie_stops_on_neutral_restart = true;

  bool operator==(const ExecutorConfig&) const = default;
};

struct CreditConfig {
  double credit_min_runtime_s = 1.0;       // CREDIT_MIN_RUNTIME: shorter runs get no credit
  double responsible_min_runtime_s = 2.0;  // RESPONSIBLE_MIN_RUNTIME: the current play is
                                           // responsible for a stoppage if it ran this long
  double responsible_max_runtime_s = 4.0;  // RESPONSIBLE_MAX_RUNTIME: else the last play, if
                                           // it ended less than this before the stoppage
  // Ours (false: 2002). A play during which we shot on target (exec/shot_watch.h) and that then
  // ends Aborted (the ball lost, a restart for them) is credited Completed: it did what an attack
  // is chosen for, and the goalie saved it. Without this every attack that does not score ends
  // Aborted, however well it played (plays/README.md, "Outcomes").
  bool shot_on_target_completes = true;
  // A ball slower than this is no shot. The shoot tactics kick at 5.5 m/s; a clear or pass that
  // happens to roll on target at 1 m/s is a shot too.
  double shot_min_speed_mps = 1.0;
  bool operator==(const CreditConfig&) const = default;
};

struct StrategyConfig {
  ExecutorConfig executor;
  CreditConfig credit;
  play::AdaptationConfig adaptation;
  // Where learned weights are kept (.plb format), written atomically when the game enters Stop
  // or Halt and when the Strategy is destroyed, read at construction. Empty: not persisted. Two
  // teams in one process need two paths.
  std::string weights_path;
  bool load_weights_at_start = true;

  bool operator==(const StrategyConfig&) const = default;
};

// Sections `executor`, `credit`, `adaptation` (play::read) and keys `weights_path`,
// `load_weights_at_start`; the tactic texts are checked with the play parser, errors located at
// their key. A relative weights_path is relative to the process's working directory.
void read(config::Node& node, ExecutorConfig& cfg);
void read(config::Node& node, CreditConfig& cfg);
void read(config::Node& node, StrategyConfig& cfg);

}  // namespace playmaker::exec
