#pragma once
// The syntax tree of a play (.ply) and a playbook (.plb), as the parser produces it
// (play-language-facts.md §1.2–§1.7). Millimetres in the files, metres here: the parser converts
// lengths once, where the text is read. Every node carries where it came from.

#include <optional>
#include <string>
#include <vector>

#include "playmaker/core/geometry.h"
#include "playmaker/world/opponent_roles.h"
#include "playmaker/world/predicates.h"

namespace playmaker::play {

struct SourceSpan {
  int line = 0;    // 1-based
  int column = 0;  // 1-based
  bool operator==(const SourceSpan&) const = default;
};

// How a coordinate's y is reflected (§1.3 side letter).
enum class SideRef {
  kAbsolute,      // A (default)
  kBall,          // B: y *= sign(ball y threshold)
  kStrong,        // S: y *= sign(sum of opponent y)
  kBallOrStrong,  // O: ball side if |ball y| > goal half-width, else strong side
  kField,         // G: the whole vector *= field side (always +1 in our attack frame)
};
// Where a coordinate is measured from (§1.3 origin letter).
enum class OriginRef { kAbsolute, kBall };

struct Coordinate {
  SideRef side = SideRef::kAbsolute;
  OriginRef origin = OriginRef::kAbsolute;
  bool dynamic = false;  // `d`: re-evaluated every frame; otherwise frozen at first use
  Vec2 vec_m{0.0, 0.0};
  SourceSpan span;
  bool operator==(const Coordinate&) const = default;
};

// A direction argument: the same prefixes, one angle.
struct Direction {
  SideRef side = SideRef::kAbsolute;
  OriginRef origin = OriginRef::kAbsolute;
  bool dynamic = false;
  double angle_rad = 0.0;
  SourceSpan span;
  bool operator==(const Direction&) const = default;
};

// {R p1 p2 w}: the segment p1→p2 widened by ±w (w is a half-width); {C c r}: a circle.
struct Region {
  enum class Kind { kRectangle, kCircle };
  Kind kind = Kind::kRectangle;
  Coordinate p1;            // rectangle start, or the circle's centre
  Coordinate p2;            // rectangle end (unused for a circle)
  double half_width_m = 0;  // rectangle
  double radius_m = 0;      // circle
  SourceSpan span;
  bool operator==(const Region&) const = default;
};

// One tactic parameter, typed by the tactic's signature (play/tactic_registry.h).
struct Param {
  enum class Kind {
    kNumber,
    kLength,
    kAngle,
    kInteger,
    kRole,
    kOpponentRole,
    kKeyword,
    kCoordinate,
    kDirection,
    kRegion
  };
  Kind kind = Kind::kNumber;
  double number = 0.0;  // kNumber raw; kLength metres; kAngle radians
  int integer = 0;      // kInteger; kRole: 0-based play role index; kOpponentRole: OROLE index
  std::string keyword;  // kKeyword, as written (e.g. "A", "N", "D", "from_shot")
  Coordinate coordinate;
  Direction direction;
  Region region;
  SourceSpan span;
  bool operator==(const Param&) const = default;
};

struct TacticCall {
  std::string name;
  std::vector<Param> params;
  SourceSpan span;
  bool operator==(const TacticCall&) const = default;
};

struct PredicateTerm {
  world::Predicate predicate = world::Predicate::kOffense;
  bool negated = false;
  double arg = 0.0;  // SI (metres) or a count
  SourceSpan span;
  bool operator==(const PredicateTerm&) const = default;
};
using Conjunction = std::vector<PredicateTerm>;

// How a play ended, for credit (§1.9).
enum class Outcome { kSucceeded, kCompleted, kAborted, kFailed };

struct DoneCondition {
  Outcome outcome = Outcome::kAborted;
  Conjunction terms;
  SourceSpan span;
  bool operator==(const DoneCondition&) const = default;
};

struct OpponentRoleDecl {
  int number = 0;  // as written (CMDragons ignores it; tactics refer to declaration order)
  world::OpponentSelector selector = world::OpponentSelector::kClosestToBall;
  SourceSpan span;
  bool operator==(const OpponentRoleDecl&) const = default;
};

struct Role {
  std::vector<TacticCall> tactics;  // in sequence; a `none` line ends the list and is not stored
  SourceSpan span;
  bool operator==(const Role&) const = default;
};

inline constexpr double kDefaultTimeoutS = 25.0;

struct Play {
  std::string name;                     // the rest of the PLAY line
  std::string file;                     // where it was read from
  std::vector<Conjunction> applicable;  // OR of ANDs; empty: always applicable
  std::vector<DoneCondition> done;
  double timeout_s = kDefaultTimeoutS;
  std::vector<int> fixed_roles;  // FIXEDROLES, 0-based robot slots per role; empty when absent
  std::vector<OpponentRoleDecl> opponent_roles;
  std::vector<Role> roles;  // priority order; 1 to 5 roles
  SourceSpan span;
  bool operator==(const Play&) const = default;
};

struct PlaybookEntry {
  std::string name;  // as written; the play is <name>.ply beside the playbook
  double weight = 1.0;
  Play play;
  SourceSpan span;
  bool operator==(const PlaybookEntry&) const = default;
};

struct Playbook {
  std::string file;
  std::vector<PlaybookEntry> entries;
  bool operator==(const Playbook&) const = default;
};

}  // namespace playmaker::play
