#include "playmaker/world/predicates.h"

#include <cmath>

namespace playmaker::world {

std::optional<PredicateInfo> find_predicate(std::string_view name) {
  for (const auto& info : kPredicates)
    if (info.name == name) return info;
  return std::nullopt;
}

std::string_view to_string(Predicate p) {
  for (const auto& info : kPredicates)
    if (info.predicate == p) return info.name;
  return "unknown";
}

namespace {

bool restart_is(const World& w, GamePhase phase, Side owner) {
  return w.game.phase == phase && w.game.restart_owner == owner;
}

// The corner test of CMDragons' pred_in_their_corner, on the dead-banded ball: beyond the front
// of the defense area less half a robot, and wider than the defense area.
bool in_corner(const World& w, double sign) {
  const Vec2& b = w.high_level.ball_threshold_m;
  const double x_m =
      w.field.half_length_m() - w.field.defense_depth_m - w.predicate_config.corner_margin_m;
  return sign * b.x() > x_m && std::abs(b.y()) > 0.5 * w.field.defense_width_m;
}

}  // namespace

// Every predicate is wired to its own test (the 2002 parser sent six of them to pred_defense;
// play-language-facts.md §1.10 #1). Ball positions are the dead-banded HighLevel::ball_threshold_m
// as in CMDragons (pred_ball_x_gt reads ballXThreshold), so that a ball resting near a boundary
// does not make a play flicker between applicable and not.
bool evaluate(Predicate p, const World& w, double arg) {
  const HighLevel& hl = w.high_level;
  switch (p) {
    case Predicate::kOffense:
      return hl.situation == Situation::kOffense;
    case Predicate::kDefense:
      return hl.situation == Situation::kDefense;
    case Predicate::kTheirBall:
      return hl.possession == Possession::kTheirs;
    case Predicate::kOurBall:
      return hl.possession == Possession::kOurs;
    case Predicate::kLooseBall:
      return hl.possession == Possession::kLoose;
    case Predicate::kTheirSide:
      return hl.field_position == FieldPosition::kTheirSide;
    case Predicate::kOurSide:
      return hl.field_position == FieldPosition::kOurSide;
    case Predicate::kMidfield:
      return hl.field_position == FieldPosition::kMidfield;
    case Predicate::kOurKickoff:
      return restart_is(w, GamePhase::kKickoff, Side::kUs);
    case Predicate::kTheirKickoff:
      return restart_is(w, GamePhase::kKickoff, Side::kThem);
    case Predicate::kOurFreekick:
      return restart_is(w, GamePhase::kFreeKick, Side::kUs);
    case Predicate::kTheirFreekick:
      return restart_is(w, GamePhase::kFreeKick, Side::kThem);
    case Predicate::kOurPenalty:
      return restart_is(w, GamePhase::kPenalty, Side::kUs);
    case Predicate::kTheirPenalty:
      return restart_is(w, GamePhase::kPenalty, Side::kThem);
    case Predicate::kInOurCorner:
      return in_corner(w, -1.0);
    case Predicate::kInTheirCorner:
      return in_corner(w, 1.0);
    case Predicate::kBallXGt:
      return hl.ball_threshold_m.x() > arg;
    case Predicate::kBallXLt:
      return hl.ball_threshold_m.x() < arg;
    case Predicate::kBallAbsYGt:
      return std::abs(hl.ball_threshold_m.y()) > arg;
    case Predicate::kBallAbsYLt:
      return std::abs(hl.ball_threshold_m.y()) < arg;
    case Predicate::kNOpponentsOurSide: {
      int n = 0;
      for (const auto& r : w.them)
        if (r.pose.pos_m.x() < -w.predicate_config.opponents_our_side_x_m) ++n;
      return n >= arg;
    }
  }
  return false;
}

}  // namespace playmaker::world
