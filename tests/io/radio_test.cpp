#include <fcntl.h>
#include <gtest/gtest.h>

#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "playmaker/core/clock.h"
#include "playmaker/io/radio_packet.h"
#include "playmaker/io/serial_radio.h"

namespace playmaker::io {
namespace {

RobotCommand sample_command(int id) {
  RobotCommand c;
  c.id = id;
  c.vel_robot_mps = {1.234, -0.5};
  c.angular_radps = -3.2;
  c.kick_speed_mps = 4.5;
  c.dribbler = 0.5;
  c.chip = true;
  return c;
}

TEST(RadioPacket, RoundTripsQuantisedCommand) {
  std::vector<std::uint8_t> bytes;
  encode_packet(sample_command(7), 42, false, &bytes);
  ASSERT_EQ(bytes.size(), kPacketSize);
  const auto p = decode_packet(bytes);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->command.id, 7);
  EXPECT_NEAR(p->command.vel_robot_mps.x(), 1.234, 1e-3);
  EXPECT_NEAR(p->command.vel_robot_mps.y(), -0.5, 1e-3);
  EXPECT_NEAR(p->command.angular_radps, -3.2, 1e-3);
  EXPECT_NEAR(p->command.kick_speed_mps, 4.5, 0.05);
  EXPECT_NEAR(p->command.dribbler, 0.5, 1.0 / 255);
  EXPECT_TRUE(p->command.chip);
  EXPECT_FALSE(p->halt);
  EXPECT_EQ(p->sequence, 42);
}

TEST(RadioPacket, HaltZeroesEverything) {
  std::vector<std::uint8_t> bytes;
  encode_packet(sample_command(3), 0, true, &bytes);
  const auto p = decode_packet(bytes);
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->halt);
  EXPECT_EQ(p->command.vel_robot_mps, Vec2(0, 0));
  EXPECT_EQ(p->command.kick_speed_mps, 0.0);
}

TEST(RadioPacket, SaturatesInsteadOfWrapping) {
  RobotCommand c;
  c.id = 1;
  c.vel_robot_mps = {100.0, -100.0};
  c.kick_speed_mps = 50.0;
  std::vector<std::uint8_t> bytes;
  encode_packet(c, 0, false, &bytes);
  const auto p = decode_packet(bytes);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->command.vel_robot_mps.x(), 32.767, 1e-9);
  EXPECT_NEAR(p->command.vel_robot_mps.y(), -32.767, 1e-9);
  EXPECT_NEAR(p->command.kick_speed_mps, 12.75, 1e-9);
}

TEST(RadioPacket, RejectsCorruptPackets) {
  std::vector<std::uint8_t> good;
  encode_packet(sample_command(2), 1, false, &good);
  ASSERT_TRUE(decode_packet(good));
  EXPECT_FALSE(decode_packet(std::span(good).first(kPacketSize - 1)));  // short
  for (std::size_t i = 0; i < kPacketSize; ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      auto bad = good;
      bad[i] ^= static_cast<std::uint8_t>(1 << bit);
      EXPECT_FALSE(decode_packet(bad)) << "byte " << i << " bit " << bit;  // CRC-8 catches all
    }
  }
}

TEST(RadioPacket, CmdragonsFormatWithKickAndDribble) {
  RobotCommand c;
  c.id = 4;
  c.vel_robot_mps = {-0.8, 0.3};
  c.angular_radps = 1.5;
  c.kick_speed_mps = 3.0;
  c.dribbler = 1.0;
  std::vector<std::uint8_t> bytes;
  encode_cmdragons_packet(c, false, &bytes);
  ASSERT_EQ(bytes.size(), kCmdragonsPacketSize);
  EXPECT_EQ(bytes[0], 0x33);
  EXPECT_EQ(bytes[7], 0x55);
  EXPECT_EQ(bytes[2], 80);                  // |dx| cm/s
  EXPECT_EQ(bytes[5], 0x01 | 0x10 | 0x20);  // REVERSE_DX, KICK, DRIBBLE
  const auto p = decode_cmdragons_packet(bytes);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->command.vel_robot_mps.x(), -0.8, 1e-9);
  EXPECT_NEAR(p->command.angular_radps, 1.5, 0.015);
  bytes[3] ^= 1;
  EXPECT_FALSE(decode_cmdragons_packet(bytes));
}

// A pseudo-terminal stands in for the transmitter: the link writes the slave side, the test
// reads the master side like the transmitter's firmware would.
class Pty {
 public:
  Pty() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (master_ >= 0 && grantpt(master_) == 0 && unlockpt(master_) == 0) slave_ = ptsname(master_);
  }
  ~Pty() { close(); }
  void close() {
    if (master_ >= 0) ::close(master_);
    master_ = -1;
  }
  [[nodiscard]] bool ok() const { return master_ >= 0 && !slave_.empty(); }
  [[nodiscard]] const std::string& slave() const { return slave_; }
  std::vector<std::uint8_t> read_all() {
    std::vector<std::uint8_t> out(4096);
    const ssize_t n = ::read(master_, out.data(), out.size());
    out.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return out;
  }

 private:
  int master_ = -1;
  std::string slave_;
};

TEST(SerialRadioLink, SendsEveryRobotsPacket) {
  Pty pty;
  ASSERT_TRUE(pty.ok());
  SimClock clock;
  std::vector<LogRecord> logs;
  SerialRadioLink link({.device = pty.slave()}, clock, Logger::capture(&logs));
  ASSERT_TRUE(link.connected());
  TeamCommands cmds;
  cmds.robots = {sample_command(0), sample_command(5)};
  link.send(cmds, false);
  const auto bytes = pty.read_all();
  ASSERT_EQ(bytes.size(), 2 * kPacketSize);
  EXPECT_EQ(decode_packet(bytes)->command.id, 0);
  EXPECT_EQ(decode_packet(std::span(bytes).subspan(kPacketSize))->command.id, 5);
  EXPECT_EQ(link.stats().frames_sent, 1u);
}

TEST(SerialRadioLink, LostPortIsReportedAndReopened) {
  const auto dir = std::filesystem::temp_directory_path() / "playmaker_radio_test";
  std::filesystem::create_directories(dir);
  const auto device = dir / "radio";
  auto pty = std::make_unique<Pty>();
  ASSERT_TRUE(pty->ok());
  std::filesystem::remove(device);
  std::filesystem::create_symlink(pty->slave(), device);

  SimClock clock;
  std::vector<LogRecord> logs;
  SerialRadioLink link({.device = device.string(), .reopen_interval_s = 0.5}, clock,
                       Logger::capture(&logs));
  ASSERT_TRUE(link.connected());
  TeamCommands cmds;
  cmds.robots = {sample_command(1)};

  pty->close();  // the transmitter is unplugged
  std::filesystem::remove(device);
  link.send(cmds, false);
  EXPECT_FALSE(link.connected());
  EXPECT_EQ(link.stats().failures, 1u);
  for (int i = 0; i < 120; ++i) {  // 2 s of frames while it is away; each is dropped
    clock.advance(1.0 / 60);
    link.send(cmds, false);
  }
  EXPECT_FALSE(link.connected());
  int errors = 0;
  for (const auto& r : logs) errors += r.level == LogLevel::kError;
  EXPECT_EQ(errors, 2);  // the failure, then one "cannot open" however long it stays away

  pty = std::make_unique<Pty>();  // plugged back in
  ASSERT_TRUE(pty->ok());
  std::filesystem::create_symlink(pty->slave(), device);
  clock.advance(0.5);
  link.send(cmds, false);
  EXPECT_TRUE(link.connected());
  EXPECT_EQ(link.stats().reopens, 1u);
  EXPECT_EQ(pty->read_all().size(), kPacketSize);
  std::filesystem::remove(device);
}

TEST(SerialRadioLink, NeverTearsAPacketWhenThePortIsFull) {
  Pty pty;
  ASSERT_TRUE(pty.ok());
  SimClock clock;
  SerialRadioLink link({.device = pty.slave()}, clock, Logger::null());
  ASSERT_TRUE(link.connected());
  TeamCommands cmds;
  for (int id = 0; id < 5; ++id) cmds.robots.push_back(sample_command(id));
  // Nobody reads: the driver's buffer fills and a frame goes out in part.
  for (int i = 0; i < 20000 && link.stats().frames_partial == 0; ++i) link.send(cmds, false);
  ASSERT_GT(link.stats().frames_partial, 0u);
  // The transmitter reads again, a frame at a time, and the last frames are halts.
  std::vector<std::uint8_t> wire;
  for (int i = 0; i < 400; ++i) {
    for (auto b = pty.read_all(); !b.empty(); b = pty.read_all())
      wire.insert(wire.end(), b.begin(), b.end());
    link.send(cmds, i >= 390);
  }
  for (auto b = pty.read_all(); !b.empty(); b = pty.read_all())
    wire.insert(wire.end(), b.begin(), b.end());
  // Every byte on the wire belongs to a whole, valid packet, from the first to the last.
  ASSERT_EQ(wire.size() % kPacketSize, 0u);
  std::vector<DecodedPacket> packets;
  for (std::size_t i = 0; i < wire.size(); i += kPacketSize) {
    const auto p = decode_packet(std::span(wire).subspan(i, kPacketSize));
    ASSERT_TRUE(p) << "a torn or corrupt packet at byte " << i;
    packets.push_back(*p);
  }
  // The last frame, a halt, went out whole: one halt packet for each robot.
  ASSERT_GE(packets.size(), 5u);
  for (std::size_t k = packets.size() - 5; k < packets.size(); ++k) {
    EXPECT_TRUE(packets[k].halt);
    EXPECT_EQ(packets[k].command.id, static_cast<int>(k - (packets.size() - 5)));
  }
}

TEST(RadioPacket, NonFiniteOrHugeValuesNeverGoOutAsMotion) {
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    RobotCommand c = sample_command(3);
    c.vel_robot_mps.x() = bad;
    std::vector<std::uint8_t> bytes;
    encode_packet(c, 0, false, &bytes);
    const auto p = decode_packet(bytes);
    ASSERT_TRUE(p);
    EXPECT_TRUE(p->halt) << bad;
    EXPECT_EQ(p->command.vel_robot_mps.norm(), 0.0);
    bytes.clear();
    encode_cmdragons_packet(c, false, &bytes);
    const auto q = decode_cmdragons_packet(bytes);
    ASSERT_TRUE(q);
    EXPECT_TRUE(q->halt) << bad;
  }
  // Past the int16 range a value saturates with its sign (the gate clamps long before).
  RobotCommand c = sample_command(3);
  c.vel_robot_mps = {1e12, -1e12};
  std::vector<std::uint8_t> bytes;
  encode_packet(c, 0, false, &bytes);
  const auto p = decode_packet(bytes);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->command.vel_robot_mps.x(), 32.767, 1e-9);
  EXPECT_NEAR(p->command.vel_robot_mps.y(), -32.767, 1e-9);
}

// Also an invariant of tools/fuzz/fuzz_radio_packet: lround of a value beyond the range of long
// returns LONG_MIN, so a huge finite forward speed (or one whose millimetres overflow to infinity)
// went out as full reverse and a huge kick speed as no kick.
TEST(RadioPacket, HugeFiniteValuesSaturateTowardTheirSign) {
  for (const double v : {1e16, 1e300, std::numeric_limits<double>::max()}) {
    RobotCommand c;
    c.id = 2;
    c.vel_robot_mps = {v, -v};
    c.angular_radps = v;
    c.kick_speed_mps = v;
    c.dribbler = v;
    std::vector<std::uint8_t> bytes;
    encode_packet(c, 0, false, &bytes);
    const auto p = decode_packet(bytes);
    ASSERT_TRUE(p) << v;
    EXPECT_DOUBLE_EQ(p->command.vel_robot_mps.x(), 32.767) << v;
    EXPECT_DOUBLE_EQ(p->command.vel_robot_mps.y(), -32.767) << v;
    EXPECT_DOUBLE_EQ(p->command.angular_radps, 32.767) << v;
    EXPECT_DOUBLE_EQ(p->command.kick_speed_mps, 12.75) << v;
    EXPECT_DOUBLE_EQ(p->command.dribbler, 1.0) << v;
    bytes.clear();
    encode_cmdragons_packet(c, false, &bytes);
    const auto q = decode_cmdragons_packet(bytes);
    ASSERT_TRUE(q) << v;
    EXPECT_DOUBLE_EQ(q->command.vel_robot_mps.x(), 2.55) << v;
    EXPECT_DOUBLE_EQ(q->command.vel_robot_mps.y(), -2.55) << v;
  }
}

}  // namespace
}  // namespace playmaker::io
