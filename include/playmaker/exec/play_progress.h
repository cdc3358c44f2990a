#pragma once
// How a running play moves on and ends by itself (play-language-facts.md §1.8), as pure rules the
// executor applies every frame:
//
// - Sequencing: when an active tactic succeeds or completes, the play moves to its next step; an
//   active tactic that fails or aborts aborts the play. Only active tactics count.
// - Termination: DONE conditions (Succeeded and Failed credited as Completed and Aborted when
//   mapped, the 2002 rule), then TIMEOUT, counted only while the game runs.
//
// - Credit: a run during which we shot on target that ends Aborted is credited Completed
//   (credited_outcome; the Strategy applies it to every credit, its own ends and the referee's).
//
// Goals and referee restarts are the Strategy's business (they need credit across plays).

#include <optional>
#include <string>
#include <string_view>

#include "playmaker/play/ast.h"
#include "playmaker/tactics/tactic.h"
#include "playmaker/world/world.h"

namespace playmaker::exec {

// How a play ended by itself.
struct PlayEnd {
  play::Outcome outcome = play::Outcome::kAborted;
  std::string reason;
  bool operator==(const PlayEnd&) const = default;
};

// What this frame's role results do to the play's sequence, gathered in role order.
struct StepVerdict {
  std::optional<PlayEnd> abort;            // the first active tactic that failed or aborted
  std::optional<std::string> advance_why;  // the last active tactic that succeeded or completed
  bool operator==(const StepVerdict&) const = default;
};

// Adds role `role_index`'s (0-based) result to `verdict`: nothing unless `active`.
void record_step_result(StepVerdict& verdict, int role_index, std::string_view tactic_name,
                        bool active, tactics::Status status);

// The play's own TIMEOUT, or `default_timeout_s` when the play does not say.
[[nodiscard]] double play_timeout_s(const play::Play& play, double default_timeout_s);

// How `play` ends on `world` by its DONE lines (first that holds, in file order) or its TIMEOUT
// (`running_time_s` of game-running time since it started, against `timeout_s`; the outcome is
// Completed when the sequence completed, else Aborted). nullopt: it goes on.
[[nodiscard]] std::optional<PlayEnd> end_by_rules(const play::Play& play, const world::World& world,
                                                  double running_time_s, double timeout_s,
                                                  bool sequence_completed, bool map_done_outcomes);

// The outcome a run is credited with: Aborted becomes Completed when `shot_on_target` and
// `shot_completes` (CreditConfig::shot_on_target_completes): the play got the ball to their
// goalie, which is what an attack is chosen for. Every other outcome stands: a goal is still
// Succeeded or Failed, and a shot does not excuse a goal against.
[[nodiscard]] play::Outcome credited_outcome(play::Outcome outcome, bool shot_on_target,
                                             bool shot_completes);

}  // namespace playmaker::exec
