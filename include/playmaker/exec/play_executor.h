#pragma once
// The play executor (the seed paper, section 3.3; play-language-facts.md §1.8, CMDragons
// PlayExecutor): turns the running play into one tactic per robot, every frame.
//
// - Role assignment in priority order by the tactics' estimated times (greedy, or Hungarian within
//   priority tiers), reassigned every frame with a bias toward the current holder; a tactic that
//   reports kBusy keeps its robot; FIXEDROLES when dynamic assignment is off.
// - The goalie (World::game.our_goalie_id) is outside the play. Fewer field robots than roles:
//   the lowest-priority roles are unfilled. More: the extra robots run a safe default.
// - Sequencing: when an active tactic succeeds or completes, every role moves to its next tactic
//   together; a shorter list keeps its last tactic (the same instance, state and all); an active
//   tactic that fails or aborts aborts the play.
// - Opportunism: shoot in offense, clear in defense, for a robot that can within 0.5 s.
// - Who moves: nobody in Halt/Timeout; on our restart only the highest-priority role (and the
//   goalie) until the kick; the goalie not on a neutral restart.
// - Our ball placement (BALL_PLACEMENT for us): the robot that can place the ball soonest (the
//   place_ball tactic's estimate; the goalie only when alone) runs place_ball, kept for the whole
//   placement; every other robot runs what it would (STOP's rules, from apply_rules).
// - The referee's robot limit (GameState::our_max_robots): the robots over it — extras first,
//   then the lowest-priority roles, never the goalie — leave the field to beside the nearer touch
//   line at the half-way line, and play no part (Job::kOff).
// - Termination: DONE conditions, TIMEOUT (counted only while the game runs), an aborted active
//   tactic, and (optionally) the end of the sequence. Goals and referee restarts are the
//   Strategy's business (they need credit across plays).
//
// Owns its tactics. Movable, not copyable.

#include <concepts>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "playmaker/core/log.h"
#include "playmaker/exec/move_permissions.h"
#include "playmaker/exec/play_progress.h"
#include "playmaker/exec/role_assignment.h"
#include "playmaker/exec/strategy_config.h"
#include "playmaker/play/ast.h"
#include "playmaker/tactics/tactic.h"
#include "playmaker/tactics/tactics_config.h"
#include "playmaker/world/world.h"

namespace playmaker::exec {

// Makes a tactic from a play's call; tactics::make_tactic in the controller. Tests may pass
// their own to control statuses and costs. nullptr: unknown tactic (the robot then stops).
using TacticFactory = std::function<std::unique_ptr<tactics::Tactic>(const play::TacticCall& call)>;

// Parses one tactic line of the play language ("shoot A", "block 400 1000 1") with the play
// parser; nullopt and `*error` set (file:line:col form, `where` as the file) when it is not one.
[[nodiscard]] std::optional<play::TacticCall> parse_tactic_text(const std::string& text,
                                                                const std::string& where,
                                                                std::string* error);

// What a robot does this frame and why.
enum class Job {
  kRole,    // holds play role `role_index`
  kGoalie,  // the goalie, outside the play
  kExtra,   // a field robot without a role (the safe default)
  kPlacer,  // places the ball in our BALL_PLACEMENT
  kOff,     // over the referee's robot limit: off the field
};
[[nodiscard]] std::string_view to_string(Job job);

struct RobotOutput {
  int robot_id = -1;
  tactics::Intent intent;  // kStop when held
  std::string tactic;      // the tactic that ran ("" when none ran)
  Job job = Job::kExtra;
  int role_index = -1;       // 0-based play role (kRole), else -1
  bool opportunist = false;  // ran the opportunity tactic instead of its own
  bool held = false;         // not allowed to move this frame (halt, restart)
  tactics::Status status = tactics::Status::kInProgress;
};

// The storage an output slot keeps for its tactic's name, so that a warmed-up frame does not
// allocate when a robot switches to a tactic with a longer name.
inline constexpr std::size_t kTacticNameReserve = 48;

// One frame of the executor.
struct ExecutorFrame {
  // How the play that was running ended by itself this frame; nullopt: it goes on (or none ran).
  std::optional<PlayEnd> end;
  std::vector<RobotOutput> robots;  // one per robot of world.us, in that order
};

class PlayExecutor {
 public:
  // Keeps its own copy of `tactics_config`. Throws std::invalid_argument when a tactic text of
  // `cfg` does not parse (a load-time error; read() reports it located).
  PlayExecutor(const ExecutorConfig& cfg, const tactics::TacticsConfig& tactics_config, Logger log,
               TacticFactory factory);
  PlayExecutor(const PlayExecutor&) = delete;
  PlayExecutor& operator=(const PlayExecutor&) = delete;
  PlayExecutor(PlayExecutor&&) noexcept;
  PlayExecutor& operator=(PlayExecutor&&) noexcept;
  ~PlayExecutor();

  // Begins `play` (copied) at time `t_s`: step 0, a fresh tactic per role, no robots yet.
  void start(const play::Play& play, double t_s);
  // No play: every field robot runs the default, the goalie the goalie tactic.
  void clear();

  // One frame, in this order: advances the play's clocks to `world.t_s` and finds how it ends by
  // itself (an active tactic that failed last frame, DONE, TIMEOUT, the end of the sequence when
  // end_on_sequence_completion); calls `between(end)`; then assigns roles, runs every robot's
  // tactic and sequences. In `between` the owner may start() another play or clear(), and the
  // robots run that play this same frame (the Strategy selects there); nothing of the executor
  // is held across the call. An ended play is not stopped: it runs until start() or clear(), and
  // its end is reported only in the frame it ends.
  // The frame is the executor's own, valid until the next update (copy it to keep it); its
  // storage is reused, so that a warmed-up frame allocates nothing.
  template <std::invocable<const std::optional<PlayEnd>&> Between>
  [[nodiscard]] const ExecutorFrame& update(const world::World& world, Between&& between) {
    frame_.end = advance_and_check_end(world);
    between(std::as_const(frame_.end));
    run_frame(world, frame_.robots);
    return frame_;
  }
  [[nodiscard]] const ExecutorFrame& update(const world::World& world) {
    return update(world, [](const std::optional<PlayEnd>&) {});
  }

  // Between games: tactics parameters (copied) for the tactics to come and running ones.
  void set_tactics_config(const tactics::TacticsConfig& tactics_config);

  [[nodiscard]] const tactics::TacticsConfig& tactics_config() const { return tactics_config_; }
  [[nodiscard]] bool has_play() const { return play_.has_value(); }
  [[nodiscard]] const play::Play* play() const { return play_ ? &*play_ : nullptr; }
  [[nodiscard]] int step() const { return step_; }
  [[nodiscard]] bool sequence_completed() const { return completed_; }
  // Time the game has been running since start(), and time since start() on the world clock.
  [[nodiscard]] double running_time_s() const { return running_time_s_; }
  [[nodiscard]] double elapsed_s() const { return elapsed_s_; }
  // The robot id holding each role (-1: unfilled), as of the last update().
  [[nodiscard]] const std::vector<int>& role_robot_ids() const { return role_robot_ids_; }
  [[nodiscard]] int opportunist_id() const { return opportunist_id_; }
  // The robot placing the ball in our placement (-1: none), and those over the robot limit, as
  // of the last update().
  [[nodiscard]] int placer_id() const { return placer_id_; }
  [[nodiscard]] const std::vector<int>& taken_off_ids() const { return taken_off_; }
  // Tactics made so far (for a play's roles, defaults, the goalie, opportunists): the frames
  // that make one are the ones that may allocate (tests/alloc).
  [[nodiscard]] std::uint64_t tactics_made() const { return tactics_made_; }

 private:
  struct RoleState {
    std::unique_ptr<tactics::Tactic> tactic;  // nullptr: no tactic (empty list or unknown name)
    std::string tactic_name;
    const play::TacticCall* call = nullptr;  // into play_, for the estimate memo
    bool busy = false;                       // the tactic reported kBusy last frame
  };
  struct ExtraState {
    int robot_id = -1;
    std::size_t variant = 0;
    std::unique_ptr<tactics::Tactic> tactic;
  };

  [[nodiscard]] std::unique_ptr<tactics::Tactic> make(const play::TacticCall& call) const;
  [[nodiscard]] std::optional<PlayEnd> advance_and_check_end(const world::World& world);
  // Every robot's output into `out` (one slot per robot of world.us, storage reused).
  void run_frame(const world::World& world, std::vector<RobotOutput>& out);
  // The goalie and field_, roles, opponent roles and the opportunist for this frame.
  void prepare_robots(const world::World& world, const MovePermissions& may);
  void choose_default_variants(const world::World& world);
  [[nodiscard]] tactics::Tactic* default_tactic(int robot_id);
  void run_robot(const world::World& world, const world::RobotState& robot,
                 const MovePermissions& may, int top_role, StepVerdict& verdict, RobotOutput& o);
  void run_goalie(const world::World& world, const world::RobotState& robot,
                  const MovePermissions& may, RobotOutput& o);
  void run_extra(const world::World& world, const world::RobotState& robot,
                 const MovePermissions& may, RobotOutput& o);
  void run_role(const world::World& world, const world::RobotState& robot, int role_index,
                bool held, StepVerdict& verdict, RobotOutput& o);
  // Runs `tactic` (nullptr: nothing runs) into `o`; a tactic that throws is aborted and logged.
  void run_tactic(tactics::Tactic* tactic, int role_index, const world::World& world,
                  const world::RobotState& robot, RobotOutput& o);
  void drop_opportunist();
  // The placer for our placement (kept while it is seen), from field_ or the goalie when alone.
  void choose_placer(const world::World& world);
  // The robots over the referee's limit (kept while the count stays), removed from field_.
  void choose_taken_off(const world::World& world);
  void run_taken_off(const world::World& world, const world::RobotState& robot, RobotOutput& o);
  void make_step_tactics(bool first);
  void assign_roles(const world::World& world, const std::vector<const world::RobotState*>& field);
  // Offense: the goal is open enough from the ball for the opportunity shot to replace a role's
  // own ball action.
  [[nodiscard]] bool shot_is_open(const world::World& world) const;
  void choose_opportunist(const world::World& world,
                          const std::vector<const world::RobotState*>& field);
  void advance_sequence(const std::string& why);
  [[nodiscard]] tactics::Context context(const world::World& world, int role_index) const;

  ExecutorConfig cfg_;
  tactics::TacticsConfig tactics_config_;
  Logger log_;
  TacticFactory factory_;
  play::TacticCall goalie_call_;
  play::TacticCall offense_call_;
  play::TacticCall defense_call_;
  std::vector<play::TacticCall> extra_calls_;

  std::optional<play::Play> play_;
  std::vector<RoleState> roles_;
  std::vector<int> role_robot_ids_;
  std::vector<world::OpponentSelector> opponent_selectors_;
  std::vector<int> opponent_ids_;
  int step_ = 0;
  int n_steps_ = 0;
  bool completed_ = false;
  std::optional<PlayEnd> pending_end_;      // found while running the tactics, reported next frame
  bool end_reported_ = false;               // this play's end was reported (once per start())
  mutable std::uint64_t tactics_made_ = 0;  // a statistic, counted in the const make()
  double start_t_s_ = 0.0;
  double last_t_s_ = 0.0;
  double running_time_s_ = 0.0;
  double elapsed_s_ = 0.0;
  int tactic_errors_logged_ = 0;

  int goalie_id_ = -1;
  std::unique_ptr<tactics::Tactic> goalie_tactic_;
  std::vector<ExtraState> extras_;
  // This frame's robots on a default tactic and the variant each runs (scratch, kept to avoid
  // allocating); one instance per variant to ask for estimates.
  std::vector<const world::RobotState*> default_ids_;
  std::vector<std::size_t> default_variant_;
  std::vector<std::unique_ptr<tactics::Tactic>> default_protos_;

  play::TacticCall placement_call_;
  std::unique_ptr<tactics::Tactic> placement_proto_;  // for the placer's estimates
  std::unique_ptr<tactics::Tactic> placement_tactic_;
  int placer_id_ = -1;
  std::vector<int> taken_off_;
  std::vector<std::pair<int, int>> off_rank_;  // choose_taken_off's scratch: (rank, robot id)

  int opportunist_id_ = -1;
  world::Situation opportunist_situation_ = world::Situation::kSpecial;
  std::unique_ptr<tactics::Tactic> opportunity_offense_;  // prototypes, cloned per opportunist
  std::unique_ptr<tactics::Tactic> opportunity_defense_;
  std::unique_ptr<tactics::Tactic> opportunist_tactic_;
  bool opportunist_busy_ = false;

  // Scratch, kept to avoid allocating every frame.
  ExecutorFrame frame_;
  std::vector<const world::RobotState*> field_;
  std::vector<int> pinned_;
  AssignmentScratch assignment_;    // role assignment's result and work space
  std::vector<int> current_;        // assign_roles: each role's robot (index into field_) now
  std::vector<int> next_role_ids_;  // assign_roles: each role's robot id after it
  std::vector<char> slot_used_;     // assign_roles with FIXEDROLES
  // This frame's role-assignment estimates (role-major, over field_; NaN: not asked), reused by
  // opportunism when a role's tactic is the opportunity tactic's call (see choose_opportunist).
  std::vector<double> memo_s_;
  int memo_robots_ = 0;
};

}  // namespace playmaker::exec
