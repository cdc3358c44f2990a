#pragma once
// The registry of every tactic a play may call (play-language-facts.md §1.7): its name, the
// signature of its parameters and whether it is active. The play parser validates every tactic
// line against it; the tactics module builds a tactic from a TacticCall whose params already
// match the signature (kinds, count, ranges), so a tactic never re-checks its arguments.
//
// How the parser fills TacticCall::params from a signature:
// - params appear in signature order; an omitted optional parameter is absent, except an optional
//   keyword with a default, which is stored with its default (its span is the tactic name's), so
//   `shoot` reads as `shoot A` and `mark 0` as `mark 0 ball`.
// - kLength: millimetres (or mm/s for `velocity`) in the file, metres (m/s) in Param::number.
// - kAngle / kNumber: as written (radians, rad/s, plain numbers).
// - kRole: a PLAY-ROLE INDEX, 0-BASED IN THE FILE as in CMDragons (`shoot D 1` in o2_deflect1
//   deflects to ROLE 2; Tactic::getTeammateId indexes teammate_map from 0). Stored 0-based, as
//   written; the parser checks it names a role of the play.
// - kOpponentRole: an OROLE index in declaration order, 0-based (`mark 0`), checked against the
//   play's OROLE lines.
// - kKeyword: the spelling as written (see mark_reference() for the two `mark` spellings).

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "playmaker/play/ast.h"

namespace playmaker::play {

struct ParamSpec {
  Param::Kind kind = Param::Kind::kNumber;
  std::string_view name;  // for messages and the reference, e.g. "min_dist_mm"
  bool optional = false;  // only trailing parameters are optional
  std::span<const std::string_view> keywords{};  // kKeyword: the allowed spellings
  std::string_view default_keyword{};            // kKeyword: stored when omitted (may be empty)
  // When set, the parameter is present (and then required) exactly when the keyword parameter
  // before it is this spelling: `shoot D <role>`.
  std::string_view only_after_keyword{};
  int min_integer = -1000000;  // kInteger: the allowed range, inclusive
  int max_integer = 1000000;
};

struct TacticInfo {
  std::string_view name;
  std::span<const ParamSpec> params;
  // Active tactics handle the ball: their success or completion advances the play's sequence
  // (§1.8). The 2002 release's bugs are fixed: `pass` and `steal <coord>` are active.
  bool active = false;
  std::string_view summary;  // one line for the reference and the linter
};

// Every tactic, in the order of the language reference.
[[nodiscard]] std::span<const TacticInfo> tactic_registry();
// nullptr when `name` is not a tactic (names are case-sensitive).
[[nodiscard]] const TacticInfo* find_tactic(std::string_view name);
// `none`, `None` and `NULL`: the end of a role's tactic list, not a tactic.
[[nodiscard]] bool is_no_tactic(std::string_view name);
// The signature as the reference writes it: "mark <orole> [ball|our_goal|...]".
[[nodiscard]] std::string signature(const TacticInfo& info);
[[nodiscard]] std::string_view to_string(Param::Kind kind);

// `mark`'s reference point. Both spellings are accepted (§1.10 #3): `shot` and `from_shot`.
enum class MarkReference { kBall, kOurGoal, kTheirGoal, kShot };
[[nodiscard]] std::optional<MarkReference> mark_reference(std::string_view keyword);

// `shoot`'s aim mode: A (aim at the widest open angle, the default), N (no aim: straight at the
// goal centre), D (deflect: pass to the role in the next parameter for a one-touch shot).
enum class ShootMode { kAim, kNoAim, kDeflect };
[[nodiscard]] std::optional<ShootMode> shoot_mode(std::string_view keyword);

}  // namespace playmaker::play
