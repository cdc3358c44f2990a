// libFuzzer target for the radio wire formats (io/radio_packet.h), both directions:
//   - any bytes as a Playmaker packet and as a CMDragons 2002 packet: decode gives a value or
//     nullopt, and a packet that decodes re-encodes to the same bytes (what the robot's firmware
//     accepts is exactly what we send);
//   - any RobotCommand (every double from the input's bits, NaN and infinities included) encodes
//     without crash or UB to a packet the decoder accepts. For finite values the decoded command is
//     the input saturated to the wire's range and quantised: a huge forward speed never goes out
//     as reverse. For non-finite values only the absence of crashes and UB is checked (what such a
//     command becomes is the job of the safety gate in front of the link).
// Seeds: tools/fuzz/seeds/radio_packet/. Run by `tools/test --fuzz`.

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>
#include <vector>

#include "playmaker/io/radio_packet.h"

namespace {

using playmaker::RobotCommand;
using playmaker::io::DecodedPacket;

void check(bool ok) {
  if (!ok) std::abort();
}

// A Playmaker packet that decodes must be what encode_packet makes of the decoded command, except
// for an int16 of -32768, which the decoder reads and the encoder (symmetric ±32767) never writes,
// and the velocities of a halt packet, which the encoder zeroes.
void check_playmaker(std::span<const std::uint8_t> bytes) {
  const auto p = playmaker::io::decode_packet(bytes);
  if (!p) return;
  check(p->command.id >= 0 && p->command.id <= 15);
  check(p->command.vel_robot_mps.allFinite() && std::isfinite(p->command.angular_radps));
  check(p->command.kick_speed_mps >= 0.0 && p->command.dribbler >= 0.0 &&
        p->command.dribbler <= 1.0);
  std::vector<std::uint8_t> again;
  playmaker::io::encode_packet(p->command, p->sequence, p->halt, &again);
  check(again.size() == playmaker::io::kPacketSize);
  const auto min16 = [&](std::size_t i) { return bytes[i] == 0x00 && bytes[i + 1] == 0x80; };
  if (p->halt || min16(2) || min16(4) || min16(6)) {
    check(again[0] == bytes[0] && again[1] == bytes[1] && again[10] == bytes[10]);
  } else {
    check(std::equal(again.begin(), again.end(), bytes.begin()));
  }
  const auto q = playmaker::io::decode_packet(again);
  check(q.has_value() && q->halt == p->halt && q->sequence == p->sequence &&
        q->command.id == p->command.id);
}

// The same for the CMDragons packet, whose magnitudes carry separate sign flags: a zero magnitude
// with its REVERSE flag set decodes to -0, which re-encodes without the flag.
void check_cmdragons(std::span<const std::uint8_t> bytes) {
  const auto p = playmaker::io::decode_cmdragons_packet(bytes);
  if (!p) return;
  check(p->command.id >= 0 && p->command.id <= 255);
  std::vector<std::uint8_t> again;
  playmaker::io::encode_cmdragons_packet(p->command, p->halt, &again);
  check(again.size() == playmaker::io::kCmdragonsPacketSize);
  check(playmaker::io::decode_cmdragons_packet(again).has_value());
  if (p->halt) {
    check(again[1] == bytes[1] && (again[5] & 0x08) != 0);
    return;
  }
  std::uint8_t expected_flags = bytes[5];
  for (int axis = 0; axis < 3; ++axis)
    if (bytes[2 + axis] == 0) expected_flags &= static_cast<std::uint8_t>(~(1u << axis));
  check(again[1] == bytes[1] && again[2] == bytes[2] && again[3] == bytes[3] &&
        again[4] == bytes[4] && again[5] == expected_flags);
}

// |decoded - input saturated to [lo, hi]| within half a wire unit (plus rounding slack).
void check_quantised(double input, double decoded, double lo, double hi, double unit) {
  const double expected = std::clamp(input, lo, hi);
  check(std::abs(decoded - expected) <= 0.5 * unit + 1e-9);
}

double any_double(FuzzedDataProvider& in) {
  // Half of the values from raw bits (NaN, infinities, denormals, 1e300), half in a robot's range.
  if (in.ConsumeBool()) {
    const auto bits = in.ConsumeIntegral<std::uint64_t>();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  return in.ConsumeFloatingPointInRange(-40.0, 40.0);
}

void check_encode(FuzzedDataProvider& in) {
  RobotCommand cmd;
  cmd.id = in.ConsumeIntegral<int>();
  cmd.vel_robot_mps = {any_double(in), any_double(in)};
  cmd.angular_radps = any_double(in);
  cmd.kick_speed_mps = any_double(in);
  cmd.dribbler = any_double(in);
  cmd.chip = in.ConsumeBool();
  const bool halt = in.ConsumeBool();
  const auto sequence = in.ConsumeIntegral<std::uint8_t>();
  const bool finite = cmd.vel_robot_mps.allFinite() && std::isfinite(cmd.angular_radps) &&
                      std::isfinite(cmd.kick_speed_mps) && std::isfinite(cmd.dribbler);

  std::vector<std::uint8_t> bytes;
  playmaker::io::encode_packet(cmd, sequence, halt, &bytes);
  std::vector<std::uint8_t> cmdragons;
  playmaker::io::encode_cmdragons_packet(cmd, halt, &cmdragons);
  // Decoding what was encoded must not crash whatever it is; beyond that, finite input only.
  const auto p = playmaker::io::decode_packet(bytes);
  const auto c = playmaker::io::decode_cmdragons_packet(cmdragons);
  if (!finite) return;

  check(p.has_value() && c.has_value());
  check(p->command.id == (cmd.id & 0x0F) && p->sequence == sequence);
  check(p->halt == halt && c->halt == halt);
  if (halt) {
    check(p->command.vel_robot_mps.isZero() && p->command.angular_radps == 0.0 &&
          p->command.kick_speed_mps == 0.0 && p->command.dribbler == 0.0);
    check(c->command.vel_robot_mps.isZero() && c->command.angular_radps == 0.0);
    return;
  }
  check(p->command.chip == cmd.chip);
  check_quantised(cmd.vel_robot_mps.x(), p->command.vel_robot_mps.x(), -32.767, 32.767, 1e-3);
  check_quantised(cmd.vel_robot_mps.y(), p->command.vel_robot_mps.y(), -32.767, 32.767, 1e-3);
  check_quantised(cmd.angular_radps, p->command.angular_radps, -32.767, 32.767, 1e-3);
  check_quantised(cmd.kick_speed_mps, p->command.kick_speed_mps, 0.0, 255 * 0.05, 0.05);
  check_quantised(cmd.dribbler, p->command.dribbler, 0.0, 1.0, 1.0 / 255);
  // CMDragons: cm/s magnitudes up to 255 with a sign flag; the rate in units of 15 mrad/s.
  check_quantised(cmd.vel_robot_mps.x(), c->command.vel_robot_mps.x(), -2.55, 2.55, 0.01);
  check_quantised(cmd.vel_robot_mps.y(), c->command.vel_robot_mps.y(), -2.55, 2.55, 0.01);
  check_quantised(cmd.angular_radps, c->command.angular_radps, -255 * 0.015, 255 * 0.015, 0.015);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  // Every offset, as a receiver resynchronising on a byte stream would try them.
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    check_playmaker(bytes.subspan(i));
    check_cmdragons(bytes.subspan(i));
  }
  FuzzedDataProvider in(data, size);
  check_encode(in);
  return 0;
}
