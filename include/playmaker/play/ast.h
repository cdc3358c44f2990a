#pragma once
// The syntax tree of a play (.ply) and a playbook (.plb), as the parser produces it
// (play-language-facts.md §1.2–§1.7). Millimetres in the files, metres here: the parser converts
// lengths once, where the text is read. Every node carries where it came from.

#include <optional>
#include <string>
#include <vector>

#include "playmaker/core/geometry.h"
#include "playmaker/play/field_length.h"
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
  Vec2 vec_m{0.0, 0.0};  // the constant part (all of it for a plain `{x y}`)
  SourceSpan span;
  // Field-relative parts of x and y (`{(their_defense - 300) (0.5 hw)}`), added to vec_m on the
  // world's field before the side letter reflects and the ball origin adds (play/coordinates.h).
  // Last, so that aggregate initialisers written before field lengths still mean the same.
  FieldCoefficients x_per_size{};
  FieldCoefficients y_per_size{};

  [[nodiscard]] FieldLength x() const { return {vec_m.x(), x_per_size}; }
  [[nodiscard]] FieldLength y() const { return {vec_m.y(), y_per_size}; }
  [[nodiscard]] bool relative() const { return any(x_per_size) || any(y_per_size); }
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
  double half_width_m = 0;  // rectangle (the constant part)
  double radius_m = 0;      // circle (the constant part)
  SourceSpan span;
  FieldCoefficients half_width_per_size{};  // field-relative parts of the two
  FieldCoefficients radius_per_size{};

  [[nodiscard]] FieldLength half_width() const { return {half_width_m, half_width_per_size}; }
  [[nodiscard]] FieldLength radius() const { return {radius_m, radius_per_size}; }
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
  double number = 0.0;  // kNumber raw; kLength metres (the constant part); kAngle radians
  int integer = 0;      // kInteger; kRole: 0-based play role index; kOpponentRole: OROLE index
  std::string keyword;  // kKeyword, as written (e.g. "A", "N", "D", "from_shot")
  Coordinate coordinate;
  Direction direction;
  Region region;
  SourceSpan span;
  FieldCoefficients per_size{};  // kLength: its field-relative part (`(dd + 150)`)

  // kLength as written: resolve it with on(world.field) where the tactic runs.
  [[nodiscard]] FieldLength length() const { return {number, per_size}; }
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
  double arg = 0.0;  // SI (metres; the constant part of a length) or a count
  SourceSpan span;
  FieldCoefficients arg_per_size{};  // a length argument's field-relative part

  [[nodiscard]] FieldLength length_arg() const { return {arg, arg_per_size}; }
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
  std::vector<Role> roles;  // priority order; 1 to kMaxRoles (10) roles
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

// Team sizes (robots on the field, the goalie included) a playbook is for: `robots N` or
// `robots N-M`; any when absent.
inline constexpr int kMaxTeamRobots = 11;

struct Playbook {
  std::string file;
  std::vector<PlaybookEntry> entries;
  int min_robots = 1;
  int max_robots = kMaxTeamRobots;
  // Whether a team of `robots` is one the playbook says it is for.
  [[nodiscard]] bool fits_team(int robots) const {
    return robots >= min_robots && robots <= max_robots;
  }
  bool operator==(const Playbook&) const = default;
};

}  // namespace playmaker::play
