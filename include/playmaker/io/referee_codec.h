#pragma once
// The game controller's referee packets (ssl-protocols.md §2) to and from RefereeMessage:
// protobuf on 224.5.23.1:10003, and the 2008-2013 six-byte legacy packet on port 10001.
// Millimetres and microseconds are converted here, once.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "playmaker/core/referee.h"

namespace playmaker::io {

// A protobuf Referee packet received at `now_s`. nullopt, with why in `*error`, when it is not a
// complete Referee message (truncated, missing required fields, an unknown command or stage). A
// designated position that is not finite or lies more than 20 m out is left out of the message.
[[nodiscard]] std::optional<RefereeMessage> decode_referee(std::span<const std::uint8_t> bytes,
                                                           double now_s, std::string* error);
// The inverse, for tests and for our own referee console.
[[nodiscard]] std::vector<std::uint8_t> encode_referee(const RefereeMessage& message);

// A legacy UDP packet: char command, uint8 counter, uint8 goals blue, uint8 goals yellow,
// uint16 seconds left (network order).
struct LegacyRefereePacket {
  char command = 'H';
  std::uint8_t counter = 0;
  int goals_blue = 0;
  int goals_yellow = 0;
  int time_left_s = 0;

  bool operator==(const LegacyRefereePacket&) const = default;
};
[[nodiscard]] std::optional<LegacyRefereePacket> decode_legacy_referee(
    std::span<const std::uint8_t> bytes, std::string* error);

}  // namespace playmaker::io
