#pragma once
// The radio's wire format: what one RobotCommand becomes on the serial link to the transmitter.
//
// Playmaker packet (12 bytes per robot, little-endian; all robots of a frame back to back):
//   0      0xA5 start byte
//   1      bits 0-3 robot id, bit 4 chip kick, bit 5 halt (stop now), bits 6-7 zero
//   2-3    vx   int16, mm/s, robot frame (+x forward)
//   4-5    vy   int16, mm/s, robot frame (+y left)
//   6-7    w    int16, mrad/s, counter-clockwise
//   8      kick speed, 0.05 m/s units (0: kicker not armed)
//   9      dribbler effort 0..255
//   10     sequence number (per robot, wraps), so the robot can drop stale or repeated packets
//   11     CRC-8 (polynomial 0x07, init 0) of bytes 0-10
// Velocities saturate at the int16 range (±32.767 m/s), far beyond any robot.
//
// CMDragons 2002 packet (8 bytes, play-language-facts.md §1.11), for robots of that design:
//   0x33, id, |dx|, |dy|, |da| (cm/s; da scaled by 15/1000), flags (REVERSE_DX 0x01,
//   REVERSE_DY 0x02, REVERSE_DA 0x04, HALT 0x08, KICK 0x10, DRIBBLE 0x20), checksum, 0x55,
//   checksum u = id ^ dx<<1 ^ dy<<2 ^ da<<3 ^ flags<<4; (u & 0xFF) ^ (u >> 8).

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "playmaker/core/robot_command.h"

namespace playmaker::io {

inline constexpr std::size_t kPacketSize = 12;
inline constexpr std::uint8_t kPacketStart = 0xA5;
inline constexpr std::size_t kCmdragonsPacketSize = 8;

enum class RadioProtocol { kPlaymaker, kCmdragons2002 };

[[nodiscard]] std::uint8_t crc8(std::span<const std::uint8_t> bytes);

// Appends one robot's packet. `halt` (or the command's own halt, or any non-finite number in it)
// stops the robot whatever the velocities say: a halt packet carries zeros and the halt bit.
void encode_packet(const RobotCommand& cmd, std::uint8_t sequence, bool halt,
                   std::vector<std::uint8_t>* out);
void encode_cmdragons_packet(const RobotCommand& cmd, bool halt, std::vector<std::uint8_t>* out);

struct DecodedPacket {
  RobotCommand command;  // quantised as on the wire
  std::uint8_t sequence = 0;
  bool halt = false;
};
// Decodes one packet at the front of `bytes`; nullopt when it is short, has a bad start byte,
// reserved bits set or a bad CRC. What the robot's firmware does; used by tests and the bench.
[[nodiscard]] std::optional<DecodedPacket> decode_packet(std::span<const std::uint8_t> bytes);
[[nodiscard]] std::optional<DecodedPacket> decode_cmdragons_packet(
    std::span<const std::uint8_t> bytes);

}  // namespace playmaker::io
