// grSim commands: encode, send over loopback UDP (127.0.0.1 only), receive, decode, compare.

#include "playmaker/io/grsim_link.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <thread>

namespace playmaker::io {
namespace {

RobotCommand command(int id, Vec2 vel_robot_mps, double angular_radps, double kick_speed_mps = 0.0,
                     bool chip = false, double dribbler = 0.0) {
  RobotCommand c;
  c.id = id;
  c.vel_robot_mps = vel_robot_mps;
  c.angular_radps = angular_radps;
  c.kick_speed_mps = kick_speed_mps;
  c.chip = chip;
  c.dribbler = dribbler;
  return c;
}

TeamCommands sample_commands() {
  TeamCommands t;
  t.team = TeamColor::kYellow;
  t.t_s = 12.5;
  t.robots.push_back(command(0, {1.25, -0.5}, 2.0));
  t.robots.push_back(command(3, {0.5, 0.25}, 0.0, 4.0, false, 0.7));
  t.robots.push_back(command(7, {0.0, 0.0}, 0.0, 2.0, true));
  return t;
}

std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(GrSimLink, EncodesRobotFrameVelocitiesKickAndDribbler) {
  const std::string wire = encode_grsim_commands(sample_commands(), true, false);
  bool yellow = false;
  std::string error;
  const auto got = decode_grsim_commands(bytes_of(wire), &yellow, &error);
  ASSERT_TRUE(got) << error;
  EXPECT_TRUE(yellow);
  EXPECT_DOUBLE_EQ(got->t_s, 12.5);
  ASSERT_EQ(got->robots.size(), 3U);
  EXPECT_EQ(got->robots[0].id, 0);
  EXPECT_NEAR(got->robots[0].vel_robot_mps.x(), 1.25, 1e-6);
  EXPECT_NEAR(got->robots[0].vel_robot_mps.y(), -0.5, 1e-6);
  EXPECT_NEAR(got->robots[0].angular_radps, 2.0, 1e-6);
  EXPECT_EQ(got->robots[0].kick_speed_mps, 0.0);
  EXPECT_NEAR(got->robots[1].kick_speed_mps, 4.0, 1e-6);
  EXPECT_FALSE(got->robots[1].chip);
  EXPECT_EQ(got->robots[1].dribbler, 1.0);
  EXPECT_TRUE(got->robots[2].chip);
  EXPECT_NEAR(got->robots[2].kick_speed_mps, 2.0, 1e-5);
}

TEST(GrSimLink, HaltSendsZeroForEveryRobot) {
  const std::string wire = encode_grsim_commands(sample_commands(), false, true);
  const auto got = decode_grsim_commands(bytes_of(wire), nullptr, nullptr);
  ASSERT_TRUE(got);
  ASSERT_EQ(got->robots.size(), 3U);
  for (const RobotCommand& c : got->robots) {
    EXPECT_EQ(c.vel_robot_mps, Vec2(0.0, 0.0));
    EXPECT_EQ(c.angular_radps, 0.0);
    EXPECT_EQ(c.kick_speed_mps, 0.0);
    EXPECT_EQ(c.dribbler, 0.0);
  }
}

TEST(GrSimLink, NonFiniteVelocitiesAreSentAsStop) {
  TeamCommands t;
  t.robots.push_back(command(1, {std::nan(""), 0.0}, 0.0));
  const auto got =
      decode_grsim_commands(bytes_of(encode_grsim_commands(t, false, false)), nullptr, nullptr);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->robots.at(0).vel_robot_mps, Vec2(0.0, 0.0));
}

TEST(GrSimLink, DecodeRejectsGarbageAndEmptyPackets) {
  const std::array<std::uint8_t, 4> garbage{0xFF, 0xFF, 0xFF, 0xFF};
  std::string error;
  EXPECT_FALSE(decode_grsim_commands(garbage, nullptr, &error));
  EXPECT_FALSE(error.empty());
  error.clear();
  EXPECT_FALSE(decode_grsim_commands({}, nullptr, &error));  // a packet with no commands
  EXPECT_FALSE(error.empty());
}

// A UDP socket on 127.0.0.1 at a port the kernel picks, standing in for grSim.
class LoopbackReceiver {
 public:
  LoopbackReceiver() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~LoopbackReceiver() { ::close(fd_); }
  [[nodiscard]] int port() const { return port_; }
  // Waits up to a second for one datagram.
  std::optional<std::vector<std::uint8_t>> receive() {
    std::vector<std::uint8_t> buf(65536);
    for (int i = 0; i < 200; ++i) {
      const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
      if (n >= 0) {
        buf.resize(static_cast<std::size_t>(n));
        return buf;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return std::nullopt;
  }

 private:
  int fd_ = -1;
  int port_ = 0;
};

TEST(GrSimLink, SendsOnePacketPerFrameOverLoopback) {
  LoopbackReceiver grsim;
  GrSimLink link(GrSimConfig{.address = "127.0.0.1", .port = grsim.port(), .team_yellow = true});
  link.send(sample_commands(), false);
  const auto bytes = grsim.receive();
  ASSERT_TRUE(bytes);
  bool yellow = false;
  const auto got = decode_grsim_commands(*bytes, &yellow, nullptr);
  ASSERT_TRUE(got);
  EXPECT_TRUE(yellow);
  EXPECT_EQ(got->robots.size(), 3U);
  EXPECT_EQ(link.stats().packets_sent, 1U);
}

TEST(GrSimLink, NobodyListeningIsCountedNotThrown) {
  int port = 0;
  {
    LoopbackReceiver gone;  // a port that was free a moment ago
    port = gone.port();
  }
  GrSimLink link(GrSimConfig{.address = "127.0.0.1", .port = port, .team_yellow = false});
  for (int i = 0; i < 3; ++i) {
    link.send(sample_commands(), false);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(link.stats().packets_sent + link.stats().send_failures, 3U);
}

TEST(GrSimLink, RejectsANonIpv4Address) {
  GrSimConfig config;
  config.address = "grsim.local";
  EXPECT_THROW(GrSimLink{config}, std::runtime_error);
}

}  // namespace
}  // namespace playmaker::io
