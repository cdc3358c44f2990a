#include "playmaker/play/conditions.h"

#include <algorithm>

#include "playmaker/world/predicates.h"

namespace playmaker::play {

bool holds(const PredicateTerm& term, const world::World& world) {
  // A length argument may be field-relative (`{ball_x_gt (0.3 hl)}`): resolved on this world.
  const double arg = term.length_arg().on(world.field);
  return world::evaluate(term.predicate, world, arg) != term.negated;
}

bool holds(const Conjunction& terms, const world::World& world) {
  return std::all_of(terms.begin(), terms.end(),
                     [&](const PredicateTerm& t) { return holds(t, world); });
}

bool applicable(const Play& play, const world::World& world) {
  if (play.applicable.empty()) return true;
  return std::any_of(play.applicable.begin(), play.applicable.end(),
                     [&](const Conjunction& c) { return holds(c, world); });
}

std::optional<Outcome> done_outcome(const Play& play, const world::World& world) {
  for (const DoneCondition& d : play.done)
    if (holds(d.terms, world)) return d.outcome;
  return std::nullopt;
}

std::string_view to_string(Outcome o) {
  switch (o) {
    case Outcome::kSucceeded:
      return "succeeded";
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kAborted:
      return "aborted";
    case Outcome::kFailed:
      return "failed";
  }
  return "?";
}

}  // namespace playmaker::play
