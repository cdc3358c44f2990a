#pragma once
// The high-level state behind the predicates (play-language-facts.md §1.5, CMDragons
// World::updateHighLevel): the dead-banded ball position, field position, possession with its
// time hysteresis, and the situation. A pure function of the previous HighLevel and the World.

#include "playmaker/world/predicate_config.h"
#include "playmaker/world/world.h"

namespace playmaker::world {

// The state for `world` (tracks and game state filled in), `dt_s` after `previous`. `world`'s
// own high_level is ignored. Without a ball track the previous state is kept.
[[nodiscard]] HighLevel update_high_level(const HighLevel& previous, const World& world,
                                          double dt_s, const PredicateConfig& config);

}  // namespace playmaker::world
