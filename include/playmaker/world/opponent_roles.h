#pragma once
// Opponent roles (OROLE, play-language-facts.md §1.6): each play declares selectors in order, and
// every frame opponents are assigned to them greedily in that order, each opponent at most once,
// their goalie excluded except for the `goalie` selector.

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "playmaker/world/world.h"

namespace playmaker::world {

enum class OpponentSelector {
  kBestShot,       // widest open angle to our goal
  kMostDownfield,  // largest x (nearest their goal... in our attack frame: deepest in their half)
  kMostUpfield,    // smallest x
  kClosestToBall,
  kClosestToShot,  // nearest the segment ball -> their goal... (see the .cpp for the exact rule)
  kBestPass,       // open angle > 0.2442 rad, then nearest the ball
  kGoalie,
};

struct OpponentSelectorInfo {
  OpponentSelector selector;
  std::string_view name;
};

inline constexpr std::array<OpponentSelectorInfo, 7> kOpponentSelectors{{
    {OpponentSelector::kBestShot, "best_shot"},
    {OpponentSelector::kMostDownfield, "most_downfield"},
    {OpponentSelector::kMostUpfield, "most_upfield"},
    {OpponentSelector::kClosestToBall, "closest_to_ball"},
    {OpponentSelector::kClosestToShot, "closest_to_shot"},
    {OpponentSelector::kBestPass, "best_pass"},
    {OpponentSelector::kGoalie, "goalie"},
}};

[[nodiscard]] std::optional<OpponentSelector> find_opponent_selector(std::string_view name);
[[nodiscard]] std::string_view to_string(OpponentSelector s);

// For each selector in order, the id of the opponent robot it picked, or -1 when none is left.
[[nodiscard]] std::vector<int> assign_opponent_roles(const World& world,
                                                     std::span<const OpponentSelector> selectors);
// The same into `out` (its size set to the selectors'), allocating nothing once `out` has held
// as many: the play executor's every frame.
void assign_opponent_roles(const World& world, std::span<const OpponentSelector> selectors,
                           std::vector<int>& out);

}  // namespace playmaker::world
