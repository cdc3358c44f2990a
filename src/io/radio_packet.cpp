#include "playmaker/io/radio_packet.h"

#include <algorithm>
#include <cmath>

namespace playmaker::io {
namespace {

// Clamped before rounding: lround of a value beyond the range of long (1e300, or an infinity
// that a finite velocity times 1000 can become) returns LONG_MIN, full reverse.
std::int16_t saturate16(double v) {
  return static_cast<std::int16_t>(std::lround(std::clamp(v, -32767.0, 32767.0)));
}
std::uint8_t saturate8(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}
void put16(std::vector<std::uint8_t>* out, std::int16_t v) {
  const auto u = static_cast<std::uint16_t>(v);
  out->push_back(static_cast<std::uint8_t>(u & 0xFF));
  out->push_back(static_cast<std::uint8_t>(u >> 8));
}
std::int16_t get16(std::span<const std::uint8_t> b, std::size_t i) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(b[i] | (b[i + 1] << 8)));
}

}  // namespace

std::uint8_t crc8(std::span<const std::uint8_t> bytes) {
  std::uint8_t crc = 0;
  for (const std::uint8_t byte : bytes) {
    crc ^= byte;
    for (int i = 0; i < 8; ++i)
      crc = (crc & 0x80) ? static_cast<std::uint8_t>((crc << 1) ^ 0x07)
                         : static_cast<std::uint8_t>(crc << 1);
  }
  return crc;
}

void encode_packet(const RobotCommand& cmd, std::uint8_t sequence, bool halt,
                   std::vector<std::uint8_t>* out) {
  const std::size_t start = out->size();
  out->push_back(kPacketStart);
  std::uint8_t head = static_cast<std::uint8_t>(cmd.id & 0x0F);
  if (cmd.chip) head |= 0x10;
  if (halt) head |= 0x20;
  out->push_back(head);
  put16(out, halt ? 0 : saturate16(cmd.vel_robot_mps.x() * 1000.0));
  put16(out, halt ? 0 : saturate16(cmd.vel_robot_mps.y() * 1000.0));
  put16(out, halt ? 0 : saturate16(cmd.angular_radps * 1000.0));
  out->push_back(halt ? 0 : saturate8(cmd.kick_speed_mps / 0.05));
  out->push_back(halt ? 0 : saturate8(cmd.dribbler * 255.0));
  out->push_back(sequence);
  out->push_back(crc8(std::span(*out).subspan(start, kPacketSize - 1)));
}

std::optional<DecodedPacket> decode_packet(std::span<const std::uint8_t> b) {
  if (b.size() < kPacketSize || b[0] != kPacketStart || (b[1] & 0xC0) != 0) return std::nullopt;
  if (crc8(b.first(kPacketSize - 1)) != b[kPacketSize - 1]) return std::nullopt;
  DecodedPacket p;
  p.command.id = b[1] & 0x0F;
  p.command.chip = (b[1] & 0x10) != 0;
  p.halt = (b[1] & 0x20) != 0;
  p.command.vel_robot_mps = {get16(b, 2) / 1000.0, get16(b, 4) / 1000.0};
  p.command.angular_radps = get16(b, 6) / 1000.0;
  p.command.kick_speed_mps = b[8] * 0.05;
  p.command.dribbler = b[9] / 255.0;
  p.sequence = b[10];
  return p;
}

void encode_cmdragons_packet(const RobotCommand& cmd, bool halt, std::vector<std::uint8_t>* out) {
  // cm/s magnitudes with sign flags; the angular rate is scaled by 15/1000 as in robocomms.cc.
  const double dx_cmps = halt ? 0.0 : cmd.vel_robot_mps.x() * 100.0;
  const double dy_cmps = halt ? 0.0 : cmd.vel_robot_mps.y() * 100.0;
  const double da = halt ? 0.0 : cmd.angular_radps * 1000.0 / 15.0;
  const std::uint8_t dx = saturate8(std::abs(dx_cmps));
  const std::uint8_t dy = saturate8(std::abs(dy_cmps));
  const std::uint8_t dan = saturate8(std::abs(da));
  std::uint8_t flags = 0;
  if (dx_cmps < 0) flags |= 0x01;
  if (dy_cmps < 0) flags |= 0x02;
  if (da < 0) flags |= 0x04;
  if (halt) flags |= 0x08;
  if (!halt && cmd.kick_speed_mps > 0.0) flags |= 0x10;
  if (!halt && cmd.dribbler > 0.0) flags |= 0x20;
  const unsigned id = static_cast<unsigned>(cmd.id) & 0xFF;
  const unsigned u = id ^ (dx << 1) ^ (dy << 2) ^ (dan << 3) ^ (flags << 4);
  const auto checksum = static_cast<std::uint8_t>((u & 0xFF) ^ (u >> 8));
  out->insert(out->end(),
              {0x33, static_cast<std::uint8_t>(id), dx, dy, dan, flags, checksum, 0x55});
}

std::optional<DecodedPacket> decode_cmdragons_packet(std::span<const std::uint8_t> b) {
  if (b.size() < kCmdragonsPacketSize || b[0] != 0x33 || b[7] != 0x55) return std::nullopt;
  const unsigned u = b[1] ^ (b[2] << 1) ^ (b[3] << 2) ^ (b[4] << 3) ^ (b[5] << 4);
  if (static_cast<std::uint8_t>((u & 0xFF) ^ (u >> 8)) != b[6]) return std::nullopt;
  // Unlike the 2002 verifyPacket, which rejected any flag above 0x0F (and so KICK and DRIBBLE),
  // we accept the six flags the encoder sets.
  if ((b[5] & 0xC0) != 0) return std::nullopt;
  DecodedPacket p;
  p.command.id = b[1];
  const double sx = (b[5] & 0x01) ? -1.0 : 1.0, sy = (b[5] & 0x02) ? -1.0 : 1.0,
               sa = (b[5] & 0x04) ? -1.0 : 1.0;
  p.command.vel_robot_mps = {sx * b[2] / 100.0, sy * b[3] / 100.0};
  p.command.angular_radps = sa * b[4] * 15.0 / 1000.0;
  p.halt = (b[5] & 0x08) != 0;
  p.command.kick_speed_mps = (b[5] & 0x10) ? 1.0 : 0.0;  // the 2002 kicker had one strength
  p.command.dribbler = (b[5] & 0x20) ? 1.0 : 0.0;
  return p;
}

}  // namespace playmaker::io
