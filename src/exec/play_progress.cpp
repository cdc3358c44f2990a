#include "playmaker/exec/play_progress.h"

#include <fmt/format.h>

#include "playmaker/play/conditions.h"

namespace playmaker::exec {
namespace {

[[nodiscard]] bool finished_well(tactics::Status s) {
  return s == tactics::Status::kSucceeded || s == tactics::Status::kCompleted;
}
[[nodiscard]] bool finished_badly(tactics::Status s) {
  return s == tactics::Status::kFailed || s == tactics::Status::kAborted;
}
[[nodiscard]] play::Outcome map_done(play::Outcome o, bool map) {
  if (!map) return o;
  if (o == play::Outcome::kSucceeded) return play::Outcome::kCompleted;
  if (o == play::Outcome::kFailed) return play::Outcome::kAborted;
  return o;
}

}  // namespace

void record_step_result(StepVerdict& verdict, int role_index, std::string_view tactic_name,
                        bool active, tactics::Status status) {
  if (!active) return;
  const auto why = [&] {
    return fmt::format("role {} {} {}", role_index + 1, tactic_name, tactics::to_string(status));
  };
  if (finished_badly(status)) {
    if (!verdict.abort) verdict.abort = PlayEnd{play::Outcome::kAborted, why()};
  } else if (finished_well(status)) {
    verdict.advance_why = why();
  }
}

double play_timeout_s(const play::Play& play, double default_timeout_s) {
  return play.timeout_s == play::kDefaultTimeoutS ? default_timeout_s : play.timeout_s;
}

std::optional<PlayEnd> end_by_rules(const play::Play& play, const world::World& world,
                                    double running_time_s, double timeout_s,
                                    bool sequence_completed, bool map_done_outcomes) {
  for (const auto& d : play.done) {
    if (play::holds(d.terms, world)) {
      const play::Outcome o = map_done(d.outcome, map_done_outcomes);
      return PlayEnd{
          o, fmt::format("DONE {} (line {}) holds{}", play::to_string(d.outcome), d.span.line,
                         o != d.outcome ? fmt::format(", credited as {}", play::to_string(o))
                                        : std::string())};
    }
  }
  // The epsilon: a clock summed from frame periods (0.1 s twenty times) lands a hair below 2 s.
  if (world.game.running() && running_time_s >= timeout_s - 1e-9) {
    return PlayEnd{sequence_completed ? play::Outcome::kCompleted : play::Outcome::kAborted,
                   fmt::format("TIMEOUT {:g} s, sequence {}", timeout_s,
                               sequence_completed ? "completed" : "not completed")};
  }
  return std::nullopt;
}

play::Outcome credited_outcome(play::Outcome outcome, bool shot_on_target, bool shot_completes) {
  if (outcome == play::Outcome::kAborted && shot_on_target && shot_completes)
    return play::Outcome::kCompleted;
  return outcome;
}

}  // namespace playmaker::exec
