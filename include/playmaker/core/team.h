#pragma once
// Which team we are: colour, the goal we defend, our robots' pattern ids and the goalie.

#include <string_view>
#include <vector>

#include "playmaker/core/config.h"

namespace playmaker {

enum class TeamColor { kBlue, kYellow };

[[nodiscard]] constexpr TeamColor opponent(TeamColor c) {
  return c == TeamColor::kBlue ? TeamColor::kYellow : TeamColor::kBlue;
}
[[nodiscard]] std::string_view to_string(TeamColor c);

struct TeamConfig {
  TeamColor color = TeamColor::kBlue;
  // In the vision (SSL-Vision) frame: true when our goal is at +x. The world model flips so that
  // strategy always attacks +x.
  bool defends_positive_x = false;
  std::vector<int> robot_ids{0, 1, 2, 3, 4};  // pattern ids of our robots, 0..15
  int goalie_id = 4;                          // -1: no goalie

  bool operator==(const TeamConfig&) const = default;
};

void read(config::Node& node, TeamConfig& team);

}  // namespace playmaker
