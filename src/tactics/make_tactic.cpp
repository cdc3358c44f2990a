#include "factories.h"

namespace playmaker::tactics {

const play::Param* param(const play::TacticCall& call, std::size_t index, play::Param::Kind kind) {
  if (index >= call.params.size() || call.params[index].kind != kind) return nullptr;
  return &call.params[index];
}

std::unique_ptr<Tactic> make_tactic(const play::TacticCall& call) {
  if (auto t = make_ball_tactic(call)) return t;
  if (auto t = make_position_tactic(call)) return t;
  if (auto t = make_defense_tactic(call)) return t;
  return make_simple_tactic(call);
}

}  // namespace playmaker::tactics
