#pragma once
// The high-level predicates that play APPLICABLE and DONE lines test (play-language-facts.md
// §1.5), evaluated on a World. The play language's parser validates names against this table.

#include <array>
#include <optional>
#include <string_view>

#include "playmaker/world/world.h"

namespace playmaker::world {

enum class Predicate {
  kOffense,
  kDefense,
  kTheirBall,
  kOurBall,
  kLooseBall,
  kTheirSide,
  kOurSide,
  kMidfield,
  kOurKickoff,
  kTheirKickoff,
  kOurFreekick,
  kTheirFreekick,
  kOurPenalty,
  kTheirPenalty,
  kInOurCorner,
  kInTheirCorner,
  kBallXGt,            // {ball_x_gt X}: X in metres (mm in the play file)
  kBallXLt,            // {ball_x_lt X}
  kBallAbsYGt,         // {ball_absy_gt Y}
  kBallAbsYLt,         // {ball_absy_lt Y}
  kNOpponentsOurSide,  // {n_opponents_our_side N}: a count
};

enum class PredicateArg { kNone, kLengthMm, kCount };

struct PredicateInfo {
  Predicate predicate;
  std::string_view name;
  PredicateArg arg;
};

inline constexpr std::array<PredicateInfo, 21> kPredicates{{
    {Predicate::kOffense, "offense", PredicateArg::kNone},
    {Predicate::kDefense, "defense", PredicateArg::kNone},
    {Predicate::kTheirBall, "their_ball", PredicateArg::kNone},
    {Predicate::kOurBall, "our_ball", PredicateArg::kNone},
    {Predicate::kLooseBall, "loose_ball", PredicateArg::kNone},
    {Predicate::kTheirSide, "their_side", PredicateArg::kNone},
    {Predicate::kOurSide, "our_side", PredicateArg::kNone},
    {Predicate::kMidfield, "midfield", PredicateArg::kNone},
    {Predicate::kOurKickoff, "our_kickoff", PredicateArg::kNone},
    {Predicate::kTheirKickoff, "their_kickoff", PredicateArg::kNone},
    {Predicate::kOurFreekick, "our_freekick", PredicateArg::kNone},
    {Predicate::kTheirFreekick, "their_freekick", PredicateArg::kNone},
    {Predicate::kOurPenalty, "our_penalty", PredicateArg::kNone},
    {Predicate::kTheirPenalty, "their_penalty", PredicateArg::kNone},
    {Predicate::kInOurCorner, "in_our_corner", PredicateArg::kNone},
    {Predicate::kInTheirCorner, "in_their_corner", PredicateArg::kNone},
    {Predicate::kBallXGt, "ball_x_gt", PredicateArg::kLengthMm},
    {Predicate::kBallXLt, "ball_x_lt", PredicateArg::kLengthMm},
    {Predicate::kBallAbsYGt, "ball_absy_gt", PredicateArg::kLengthMm},
    {Predicate::kBallAbsYLt, "ball_absy_lt", PredicateArg::kLengthMm},
    {Predicate::kNOpponentsOurSide, "n_opponents_our_side", PredicateArg::kCount},
}};

[[nodiscard]] std::optional<PredicateInfo> find_predicate(std::string_view name);
[[nodiscard]] std::string_view to_string(Predicate p);

// True when `p` holds in `world`. `arg` is the predicate's argument in SI (metres, or a count);
// ignored for predicates without one.
[[nodiscard]] bool evaluate(Predicate p, const World& world, double arg = 0.0);

}  // namespace playmaker::world
