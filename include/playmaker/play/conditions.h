#pragma once
// When a play may start and when it is over (play-language-facts.md §1.2, §1.8): APPLICABLE lines
// are OR'ed, each line an AND of its terms; the first DONE line whose terms all hold gives the
// play's outcome. Pure functions of the play and the World (predicates: world/predicates.h).

#include <optional>

#include "playmaker/play/ast.h"
#include "playmaker/world/world.h"

namespace playmaker::play {

// The term's predicate, negated when written with `!`.
[[nodiscard]] bool holds(const PredicateTerm& term, const world::World& world);
// Every term holds (an empty conjunction holds).
[[nodiscard]] bool holds(const Conjunction& terms, const world::World& world);
// Some APPLICABLE line holds; a play without APPLICABLE lines is always applicable.
[[nodiscard]] bool applicable(const Play& play, const world::World& world);
// The outcome of the first DONE line that holds, in file order; nullopt while none does. (The
// executor maps Succeeded to Completed and Failed to Aborted for play-level credit, §1.8.)
[[nodiscard]] std::optional<Outcome> done_outcome(const Play& play, const world::World& world);

[[nodiscard]] std::string_view to_string(Outcome o);

}  // namespace playmaker::play
