#include "playmaker/io/referee_codec.h"

#include <cmath>
#include <limits>

#include "ssl_gc_referee.pb.h"

namespace playmaker::io {
namespace {
constexpr double kMaxDesignatedPositionMm = 20000.0;

// Seconds to whole microseconds of the wire's integer type, saturated at its range (NaN: 0). A
// plain cast of a value beyond the range is undefined: a stage_time_left of INT64_MAX us, read
// into a double, rounds up to 2^63 and did not fit on the way back.
template <typename Int>
Int to_us(double t_s) {
  const double us = t_s * 1e6;
  if (std::isnan(us)) return 0;
  // Both bounds are powers of two, exact as doubles; max() + 1 is the first that does not fit.
  constexpr double kMin = static_cast<double>(std::numeric_limits<Int>::min());
  constexpr double kEnd = 2.0 * static_cast<double>(std::numeric_limits<Int>::max() / 2 + 1);
  if (us <= kMin) return std::numeric_limits<Int>::min();
  if (us >= kEnd) return std::numeric_limits<Int>::max();
  return static_cast<Int>(us);
}
}  // namespace

std::optional<RefereeMessage> decode_referee(std::span<const std::uint8_t> bytes, double now_s,
                                             std::string* error) {
  ssl::Referee packet;
  // ParsePartial, then the check of required fields ourselves: protobuf's own check would also
  // print to stderr for every bad packet.
  if (!packet.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    *error = "malformed Referee message (" + std::to_string(bytes.size()) + " bytes)";
    return std::nullopt;
  }
  if (!packet.IsInitialized()) {
    *error = "incomplete Referee message (" + std::to_string(bytes.size()) + " bytes): missing " +
             packet.InitializationErrorString();
    return std::nullopt;
  }
  RefereeMessage m;
  m.t_s = now_s;
  m.stage = static_cast<RefereeStage>(packet.stage());
  m.stage_time_left_s = static_cast<double>(packet.stage_time_left()) * 1e-6;
  m.command = static_cast<RefereeCommand>(packet.command());
  m.command_counter = packet.command_counter();
  m.score_blue = static_cast<int>(packet.blue().score());
  m.score_yellow = static_cast<int>(packet.yellow().score());
  m.goalie_blue = static_cast<int>(packet.blue().goalkeeper());
  m.goalie_yellow = static_cast<int>(packet.yellow().goalkeeper());
  if (packet.has_designated_position()) {
    // A placement target must be a point near a field (the console's bound), never NaN. A bad
    // one is dropped, not the message: the command it comes with (a HALT) must get through.
    const Vec2 p_mm(packet.designated_position().x(), packet.designated_position().y());
    if (p_mm.allFinite() && p_mm.cwiseAbs().maxCoeff() <= kMaxDesignatedPositionMm)
      m.designated_position_m = p_mm * 1e-3;
  }
  if (packet.has_blue_team_on_positive_half()) {
    m.blue_on_positive_half = packet.blue_team_on_positive_half();
  }
  // A count beyond any team's robots is a bad value, dropped (no limit) rather than trusted.
  constexpr std::uint32_t kMaxBots = 64;
  if (packet.blue().has_max_allowed_bots() && packet.blue().max_allowed_bots() <= kMaxBots)
    m.max_allowed_blue = static_cast<int>(packet.blue().max_allowed_bots());
  if (packet.yellow().has_max_allowed_bots() && packet.yellow().max_allowed_bots() <= kMaxBots)
    m.max_allowed_yellow = static_cast<int>(packet.yellow().max_allowed_bots());
  m.blue_team_name = packet.blue().name();
  m.yellow_team_name = packet.yellow().name();
  return m;
}

std::vector<std::uint8_t> encode_referee(const RefereeMessage& m) {
  ssl::Referee packet;
  packet.set_packet_timestamp(to_us<std::uint64_t>(m.t_s));
  packet.set_stage(static_cast<ssl::Referee::Stage>(m.stage));
  packet.set_stage_time_left(to_us<std::int64_t>(m.stage_time_left_s));
  packet.set_command(static_cast<ssl::Referee::Command>(m.command));
  packet.set_command_counter(m.command_counter);
  packet.set_command_timestamp(to_us<std::uint64_t>(m.t_s));
  for (auto [info, score, goalie, name, max_bots] :
       {std::tuple{packet.mutable_blue(), m.score_blue, m.goalie_blue, &m.blue_team_name,
                   m.max_allowed_blue},
        std::tuple{packet.mutable_yellow(), m.score_yellow, m.goalie_yellow, &m.yellow_team_name,
                   m.max_allowed_yellow}}) {
    if (max_bots) info->set_max_allowed_bots(static_cast<std::uint32_t>(std::max(*max_bots, 0)));
    info->set_name(*name);
    info->set_score(static_cast<std::uint32_t>(score));
    info->set_red_cards(0);
    info->set_yellow_cards(0);
    info->set_timeouts(4);
    info->set_timeout_time(300'000'000);
    info->set_goalkeeper(static_cast<std::uint32_t>(std::max(goalie, 0)));
  }
  if (m.designated_position_m) {
    packet.mutable_designated_position()->set_x(
        static_cast<float>(m.designated_position_m->x() * 1e3));
    packet.mutable_designated_position()->set_y(
        static_cast<float>(m.designated_position_m->y() * 1e3));
  }
  if (m.blue_on_positive_half) packet.set_blue_team_on_positive_half(*m.blue_on_positive_half);
  const std::string bytes = packet.SerializeAsString();
  return {bytes.begin(), bytes.end()};
}

std::optional<LegacyRefereePacket> decode_legacy_referee(std::span<const std::uint8_t> b,
                                                         std::string* error) {
  if (b.size() != 6) {
    *error = "a legacy referee packet has 6 bytes, this one " + std::to_string(b.size());
    return std::nullopt;
  }
  LegacyRefereePacket p;
  p.command = static_cast<char>(b[0]);
  p.counter = b[1];
  p.goals_blue = b[2];
  p.goals_yellow = b[3];
  p.time_left_s = (b[4] << 8) | b[5];
  return p;
}

}  // namespace playmaker::io
