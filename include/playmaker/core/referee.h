#pragma once
// Referee messages as the game controller sends them (ssl-protocols.md §2), in our units. The
// simulator's auto-referee, the network game controller, the legacy serial box and the console
// all produce these; the world model turns them into a game state for our colour.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "playmaker/core/geometry.h"

namespace playmaker {

// The game controller's Command enum, with its wire numbers.
enum class RefereeCommand : int {
  kHalt = 0,
  kStop = 1,
  kNormalStart = 2,
  kForceStart = 3,
  kPrepareKickoffYellow = 4,
  kPrepareKickoffBlue = 5,
  kPreparePenaltyYellow = 6,
  kPreparePenaltyBlue = 7,
  kDirectFreeYellow = 8,
  kDirectFreeBlue = 9,
  kIndirectFreeYellow = 10,
  kIndirectFreeBlue = 11,
  kTimeoutYellow = 12,
  kTimeoutBlue = 13,
  kGoalYellow = 14,
  kGoalBlue = 15,
  kBallPlacementYellow = 16,
  kBallPlacementBlue = 17,
};
inline constexpr int kRefereeCommandCount = 18;

// The game controller's Stage enum, with its wire numbers.
enum class RefereeStage : int {
  kNormalFirstHalfPre = 0,
  kNormalFirstHalf = 1,
  kNormalHalfTime = 2,
  kNormalSecondHalfPre = 3,
  kNormalSecondHalf = 4,
  kExtraTimeBreak = 5,
  kExtraFirstHalfPre = 6,
  kExtraFirstHalf = 7,
  kExtraHalfTime = 8,
  kExtraSecondHalfPre = 9,
  kExtraSecondHalf = 10,
  kPenaltyShootoutBreak = 11,
  kPenaltyShootout = 12,
  kPostGame = 13,
};

[[nodiscard]] std::string_view to_string(RefereeCommand c);
[[nodiscard]] std::string_view to_string(RefereeStage s);

struct RefereeMessage {
  double t_s = 0.0;  // when it arrived, on the loop's clock
  RefereeStage stage = RefereeStage::kNormalFirstHalfPre;
  double stage_time_left_s = 0.0;
  RefereeCommand command = RefereeCommand::kHalt;
  std::uint32_t command_counter = 0;  // changes when a new command is issued
  int score_blue = 0;
  int score_yellow = 0;
  int goalie_blue = -1;
  int goalie_yellow = -1;
  std::optional<Vec2> designated_position_m;  // ball placement target, vision frame
  std::optional<bool> blue_on_positive_half;  // blue's goal at +x
  // How many robots each team may have on the field (TeamInfo.max_allowed_bots, field 13); none:
  // the source does not say (no limit).
  std::optional<int> max_allowed_blue;
  std::optional<int> max_allowed_yellow;
  // The teams' names as the game controller has them (TeamInfo.name); empty from sources that
  // do not name teams (the legacy box, the console, the simulator).
  std::string blue_team_name;
  std::string yellow_team_name;

  bool operator==(const RefereeMessage&) const = default;
};

}  // namespace playmaker
