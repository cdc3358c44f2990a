// libFuzzer target for the referee inputs and the state machine behind them:
//   - any bytes as a game-controller Referee packet (io::decode_referee): nullopt with a reason, or
//     a message with a known command and stage, finite times and a finite placement target that
//     re-encodes to a packet that decodes to the same command, stage, counter and scores;
//   - the same bytes as a six-byte legacy UDP packet (io::decode_legacy_referee);
//   - every byte as a legacy serial referee character (world::parse_legacy_referee_char);
//   - all of it fed, in order, to one world::RefereeState, whose game state must stay valid (a
//     known phase, scores >= 0, goalie ids 0..15 or -1, a finite placement target).
// Seeds: tools/fuzz/seeds/referee/. Run by `tools/test --fuzz`.

#include <google/protobuf/stubs/logging.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>

#include "playmaker/io/referee_codec.h"
#include "playmaker/world/referee_state.h"

namespace {

using playmaker::RefereeCommand;
using playmaker::RefereeMessage;
using playmaker::RefereeStage;

void check(bool ok) {
  if (!ok) std::abort();
}

bool known(RefereeCommand c) {
  const int wire = static_cast<int>(c);
  return wire >= 0 && wire < playmaker::kRefereeCommandCount;
}
bool known(RefereeStage s) {
  const int wire = static_cast<int>(s);
  return wire >= 0 && wire <= static_cast<int>(RefereeStage::kPostGame);
}

void check_state(const playmaker::world::RefereeState& referee) {
  using playmaker::world::GamePhase;
  const auto& s = referee.state();
  check(static_cast<int>(s.phase) >= 0 && static_cast<int>(s.phase) <= 7);
  check(known(s.stage) && known(s.last_command));
  check(s.our_score >= 0 && s.their_score >= 0);
  check(s.our_goalie_id >= -1 && s.our_goalie_id <= 15);
  check(s.their_goalie_id >= -1 && s.their_goalie_id <= 15);
  check(std::isfinite(s.since_command_s) && s.since_command_s >= 0.0);
  if (s.placement_target_m) check(s.placement_target_m->allFinite());
  // Whatever the referee said, a stopped game never lets our robots at the ball.
  if (s.stopped()) check(!s.we_may_touch_ball());
  check(s.phase != GamePhase::kHalt || s.restart_owner == playmaker::world::Side::kNone);
}

// protobuf's own log lines go to stderr, outside our logger and its bounded sink: a packet that
// makes protobuf log (a missing required field, a string that is not UTF-8) is a finding.
void abort_on_protobuf_log(google::protobuf::LogLevel, const char* file, int line,
                           const std::string& message) {
  std::fprintf(stderr, "protobuf logged at %s:%d: %s\n", file, line, message.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  google::protobuf::SetLogHandler(abort_on_protobuf_log);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  playmaker::world::RefereeState referee({}, playmaker::TeamColor::kBlue, 4,
                                         playmaker::Logger::null());
  double now_s = 1.0;

  std::string error;
  const auto m = playmaker::io::decode_referee(bytes, now_s, &error);
  check(m.has_value() == error.empty());
  if (m) {
    check(known(m->command) && known(m->stage));
    check(m->t_s == now_s && std::isfinite(m->stage_time_left_s));
    if (m->designated_position_m) check(m->designated_position_m->allFinite());
    std::string again_error;
    const auto again =
        playmaker::io::decode_referee(playmaker::io::encode_referee(*m), now_s, &again_error);
    check(again.has_value());
    check(again->command == m->command && again->stage == m->stage &&
          again->command_counter == m->command_counter && again->score_blue == m->score_blue &&
          again->score_yellow == m->score_yellow &&
          again->blue_on_positive_half == m->blue_on_positive_half &&
          again->designated_position_m.has_value() == m->designated_position_m.has_value());
    referee.on_message(*m);
    referee.update(now_s, playmaker::Vec2(0.0, 0.0));
    check_state(referee);
  }

  std::string legacy_error;
  const auto legacy = playmaker::io::decode_legacy_referee(bytes, &legacy_error);
  check(legacy.has_value() == (size == 6) && legacy.has_value() == legacy_error.empty());
  if (legacy) {
    check(legacy->time_left_s >= 0 && legacy->time_left_s <= 65535);
    check(legacy->goals_blue >= 0 && legacy->goals_blue <= 255);
  }

  for (const std::uint8_t byte : bytes) {
    const char c = static_cast<char>(byte);
    const auto event = playmaker::world::parse_legacy_referee_char(c);
    if (event) check(known(event->command) && known(event->stage));
    now_s += 0.01;
    referee.on_legacy_char(c, now_s);
    // A ball that moves a little every character, so restarts are taken now and then.
    referee.update(now_s, playmaker::Vec2(0.01 * static_cast<double>(byte % 8), 0.0));
    check_state(referee);
  }
  return 0;
}
