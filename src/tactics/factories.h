#pragma once
// One factory per tactic file; make_tactic dispatches on the name. Internal to the module. Each
// takes a call whose parameters already match the registry's signature (play/tactic_registry.h).

#include <memory>

#include "playmaker/play/ast.h"
#include "playmaker/tactics/tactic.h"

namespace playmaker::tactics {

// ball_tactics.cpp: shoot, steal, clear, active_def, pass, receive_pass, dribble_to_shoot,
// dribble_to_region, spin_to_region, dribble_to_position, receive_deflection, charge_ball.
[[nodiscard]] std::unique_ptr<Tactic> make_ball_tactic(const play::TacticCall& call);
// position_tactics.cpp: position, position_for_start, position_for_kick, position_for_penalty,
// position_for_loose_ball, position_for_rebound, position_for_pass, position_for_deflection.
[[nodiscard]] std::unique_ptr<Tactic> make_position_tactic(const play::TacticCall& call);
// defense_tactics.cpp: defend_line, defend_point, defend_lane, block, mark, goalie.
[[nodiscard]] std::unique_ptr<Tactic> make_defense_tactic(const play::TacticCall& call);
// simple_tactics.cpp: stop, brick, velocity, success, complete, and the calibration tactics.
[[nodiscard]] std::unique_ptr<Tactic> make_simple_tactic(const play::TacticCall& call);

// Parameter access by position and kind (absent: nullptr).
[[nodiscard]] const play::Param* param(const play::TacticCall& call, std::size_t index,
                                       play::Param::Kind kind);

}  // namespace playmaker::tactics
