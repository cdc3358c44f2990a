#include "playmaker/play/tactic_registry.h"

#include <array>

namespace playmaker::play {
namespace {

using K = Param::Kind;

constexpr std::array<std::string_view, 3> kShootModes{"A", "N", "D"};
constexpr std::array<std::string_view, 8> kMarkRefs{
    "ball",      "our_goal",      "their_goal",      "shot",
    "from_ball", "from_our_goal", "from_their_goal", "from_shot"};

constexpr std::array<ParamSpec, 0> kNone{};
constexpr std::array<ParamSpec, 2> kShoot{{
    {.kind = K::kKeyword,
     .name = "mode",
     .optional = true,
     .keywords = kShootModes,
     .default_keyword = "A"},
    {.kind = K::kRole, .name = "role", .only_after_keyword = "D"},
}};
constexpr std::array<ParamSpec, 1> kOptCoord{{
    {.kind = K::kCoordinate, .name = "target", .optional = true},
}};
constexpr std::array<ParamSpec, 1> kRoleOnly{{{.kind = K::kRole, .name = "role"}}};
constexpr std::array<ParamSpec, 1> kRegionOnly{{{.kind = K::kRegion, .name = "region"}}};
constexpr std::array<ParamSpec, 4> kDefendLine{{
    {.kind = K::kCoordinate, .name = "p1"},
    {.kind = K::kCoordinate, .name = "p2"},
    {.kind = K::kLength, .name = "min_dist_mm"},
    {.kind = K::kLength, .name = "max_dist_mm"},
}};
constexpr std::array<ParamSpec, 3> kDefendPoint{{
    {.kind = K::kCoordinate, .name = "point"},
    {.kind = K::kLength, .name = "min_dist_mm"},
    {.kind = K::kLength, .name = "max_dist_mm"},
}};
constexpr std::array<ParamSpec, 2> kDefendLane{{
    {.kind = K::kCoordinate, .name = "p1"},
    {.kind = K::kCoordinate, .name = "p2"},
}};
constexpr std::array<ParamSpec, 3> kBlock{{
    {.kind = K::kLength, .name = "min_dist_mm"},
    {.kind = K::kLength, .name = "max_dist_mm"},
    {.kind = K::kInteger, .name = "side_pref", .min_integer = -1, .max_integer = 1},
}};
constexpr std::array<ParamSpec, 2> kMark{{
    {.kind = K::kOpponentRole, .name = "orole"},
    {.kind = K::kKeyword,
     .name = "from",
     .optional = true,
     .keywords = kMarkRefs,
     .default_keyword = "ball"},
}};
constexpr std::array<ParamSpec, 3> kVelocity{{
    {.kind = K::kLength, .name = "vx_mmps"},
    {.kind = K::kLength, .name = "vy_mmps"},
    {.kind = K::kNumber, .name = "va_radps"},
}};
constexpr std::array<ParamSpec, 2> kPose{{
    {.kind = K::kCoordinate, .name = "point"},
    {.kind = K::kDirection, .name = "facing", .optional = true},
}};

constexpr std::array<TacticInfo, 37> kTactics{{
    // Ball handling (active).
    {"shoot", kShoot, true, "kick at their goal: A aims (default), N does not, D <role> deflects"},
    {"steal", kOptCoord, true, "take the ball from an opponent, then face the coordinate"},
    {"clear", kNone, true, "kick the ball away from our goal"},
    {"active_def", kOptCoord, true, "defend at the ball: clear or steal as the situation says"},
    {"pass", kRoleOnly, true, "pass the ball to the robot holding the role"},
    {"receive_pass", kNone, true, "receive a pass on the ball's line"},
    {"dribble_to_shoot", kRegionOnly, true, "dribble to a good shooting spot in the region"},
    {"dribble_to_region", kRegionOnly, true, "dribble the ball into the region"},
    {"spin_to_region", kRegionOnly, true, "spin the ball off the wall into the region"},
    {"dribble_to_position", kPose, true, "dribble the ball to the point, facing the direction"},
    {"receive_deflection", kNone, true, "receive a pass and deflect it at their goal"},
    {"charge_ball", kNone, true, "drive through the ball toward their goal (penalty, kickoff)"},
    {"place_ball", kOptCoord, true,
     "our ball placement: carry the ball to the point (default: the referee's target), leave it"},
    // Positioning (not active).
    {"position_for_loose_ball", kRegionOnly, false, "wait in the region where the ball may go"},
    {"position_for_rebound", kRegionOnly, false, "wait in the region for a rebound off the goalie"},
    {"position_for_pass", kRegionOnly, false, "get open for a pass in the region"},
    {"position_for_deflection", kRegionOnly, false, "get open in the region for a deflection"},
    {"position", kPose, false, "go to the point, facing the direction (default: the ball)"},
    {"position_for_start", kPose, false, "restart positioning: go to the point, face the ball"},
    {"position_for_kick", kNone, false, "line up behind the ball for our restart kick"},
    {"position_for_penalty", kNone, false, "legal positioning for a penalty"},
    // Defence (not active).
    {"defend_line", kDefendLine, false,
     "between the ball and the segment, min..max out from the segment"},
    {"defend_point", kDefendPoint, false,
     "between the ball and the point, min..max out from the point"},
    {"defend_lane", kDefendLane, false, "block the lane between the two points"},
    {"block", kBlock, false, "block the ball's line to our goal, min..max from the goal"},
    {"mark", kMark, false, "mark an opponent role, between it and the reference"},
    {"goalie", kNone, false, "keep goal"},
    {"stop", kNone, false, "stop where it is"},
    {"brick", kNone, false, "stand still (the paper's brick defender)"},
    {"velocity", kVelocity, false, "drive at a fixed field velocity (mm/s, rad/s)"},
    // Utility and calibration.
    {"success", kNone, true, "report Succeeded at once (advances the sequence)"},
    {"complete", kNone, true, "report Completed at once (advances the sequence)"},
    {"latency", kNone, false, "calibration: measure the system latency"},
    {"test_step", kNone, false, "calibration: a velocity step"},
    {"test_ramp", kNone, false, "calibration: a velocity ramp"},
    {"test_kick", kNone, false, "calibration: kick"},
    {"test_dribbler", kNone, false, "calibration: run the dribbler"},
}};

}  // namespace

std::span<const TacticInfo> tactic_registry() {
  return kTactics;
}

const TacticInfo* find_tactic(std::string_view name) {
  for (const auto& t : kTactics)
    if (t.name == name) return &t;
  return nullptr;
}

bool is_no_tactic(std::string_view name) {
  return name == "none" || name == "None" || name == "NULL";
}

std::string_view to_string(Param::Kind kind) {
  switch (kind) {
    case K::kNumber:
      return "number";
    case K::kLength:
      return "length";
    case K::kAngle:
      return "angle";
    case K::kInteger:
      return "integer";
    case K::kRole:
      return "role";
    case K::kOpponentRole:
      return "orole";
    case K::kKeyword:
      return "keyword";
    case K::kCoordinate:
      return "coordinate";
    case K::kDirection:
      return "direction";
    case K::kRegion:
      return "region";
  }
  return "?";
}

std::string signature(const TacticInfo& info) {
  std::string s(info.name);
  for (std::size_t k = 0; k < info.params.size(); ++k) {
    const ParamSpec& p = info.params[k];
    std::string one;
    if (p.kind == K::kKeyword) {
      for (std::size_t i = 0; i < p.keywords.size(); ++i) {
        if (i) one += '|';
        one += p.keywords[i];
      }
    } else {
      one = "<" + std::string(p.name) + ">";
    }
    // `shoot [A|N|D <role>]`: a parameter that follows a keyword is written inside its bracket.
    if (k + 1 < info.params.size() && !info.params[k + 1].only_after_keyword.empty())
      one += " <" + std::string(info.params[k + 1].name) + ">";
    if (!p.only_after_keyword.empty()) continue;
    s += ' ';
    s += p.optional ? "[" + one + "]" : one;
  }
  return s;
}

std::optional<MarkReference> mark_reference(std::string_view keyword) {
  if (keyword.starts_with("from_")) keyword.remove_prefix(5);
  if (keyword == "ball") return MarkReference::kBall;
  if (keyword == "our_goal") return MarkReference::kOurGoal;
  if (keyword == "their_goal") return MarkReference::kTheirGoal;
  if (keyword == "shot") return MarkReference::kShot;
  return std::nullopt;
}

std::optional<ShootMode> shoot_mode(std::string_view keyword) {
  if (keyword == "A") return ShootMode::kAim;
  if (keyword == "N") return ShootMode::kNoAim;
  if (keyword == "D") return ShootMode::kDeflect;
  return std::nullopt;
}

}  // namespace playmaker::play
