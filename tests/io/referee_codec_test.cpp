#include "playmaker/io/referee_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ssl_gc_referee.pb.h"

namespace playmaker::io {
namespace {

RefereeMessage sample() {
  RefereeMessage m;
  m.t_s = 12.5;
  m.stage = RefereeStage::kNormalSecondHalf;
  m.stage_time_left_s = 123.25;
  m.command = RefereeCommand::kBallPlacementBlue;
  m.command_counter = 77;
  m.score_blue = 3;
  m.score_yellow = 1;
  m.goalie_blue = 4;
  m.goalie_yellow = 0;
  m.designated_position_m = Vec2(1.25, -0.5);
  m.blue_on_positive_half = true;
  return m;
}

TEST(RefereeCodec, RoundTripsInOurUnits) {
  const auto bytes = encode_referee(sample());
  std::string error;
  const auto m = decode_referee(bytes, 99.0, &error);
  ASSERT_TRUE(m) << error;
  RefereeMessage expected = sample();
  expected.t_s = 99.0;  // the arrival time, not the packet's timestamp
  EXPECT_EQ(m->command, expected.command);
  EXPECT_EQ(m->stage, expected.stage);
  EXPECT_NEAR(m->stage_time_left_s, 123.25, 1e-6);
  EXPECT_EQ(m->command_counter, 77u);
  EXPECT_EQ(m->score_blue, 3);
  EXPECT_EQ(m->score_yellow, 1);
  EXPECT_EQ(m->goalie_blue, 4);
  ASSERT_TRUE(m->designated_position_m);
  EXPECT_NEAR(m->designated_position_m->x(), 1.25, 1e-6);  // mm on the wire
  EXPECT_EQ(m->blue_on_positive_half, std::optional<bool>(true));
}

TEST(RefereeCodec, RejectsBrokenPackets) {
  const auto good = encode_referee(sample());
  std::string error;
  // A truncated packet is rejected, unless the cut falls just before optional trailing fields:
  // then it is a complete message without them, and what it has is right.
  int rejected = 0;
  for (std::size_t n = 0; n < good.size(); ++n) {
    const auto m = decode_referee(std::span(good).first(n), 0.0, &error);
    if (!m) {
      ++rejected;
      continue;
    }
    EXPECT_EQ(m->command, RefereeCommand::kBallPlacementBlue) << n << " bytes";
    EXPECT_EQ(m->score_blue, 3) << n << " bytes";
  }
  EXPECT_GE(rejected, static_cast<int>(good.size()) - 3);
  std::vector<std::uint8_t> garbage(good.size(), 0xFF);
  EXPECT_FALSE(decode_referee(garbage, 0.0, &error));
  EXPECT_FALSE(error.empty());
}

TEST(RefereeCodec, LegacyPacket) {
  const std::vector<std::uint8_t> bytes{'K', 5, 2, 1, 0x01, 0x2C};
  std::string error;
  const auto p = decode_legacy_referee(bytes, &error);
  ASSERT_TRUE(p);
  EXPECT_EQ(*p, (LegacyRefereePacket{'K', 5, 2, 1, 300}));
  EXPECT_FALSE(decode_legacy_referee(std::span(bytes).first(5), &error));
  EXPECT_EQ(error, "a legacy referee packet has 6 bytes, this one 5");
}

// Also an invariant of tools/fuzz/fuzz_referee: a NaN (or absurd) designated position became the
// placement target. The position is dropped and the command kept, so that a HALT still gets
// through.
TEST(RefereeCodec, DropsANonFiniteOrFarDesignatedPositionButKeepsTheCommand) {
  for (const double x_m : {std::nan(""), std::numeric_limits<double>::infinity(), 1e30, -20.5}) {
    RefereeMessage sent = sample();
    sent.designated_position_m = Vec2(x_m, 0.5);
    std::string error;
    const auto m = decode_referee(encode_referee(sent), 1.0, &error);
    ASSERT_TRUE(m) << x_m << ": " << error;
    EXPECT_EQ(m->command, RefereeCommand::kBallPlacementBlue) << x_m;
    EXPECT_FALSE(m->designated_position_m.has_value()) << x_m;
  }
  RefereeMessage sent = sample();
  sent.designated_position_m = Vec2(-19.5, 19.5);
  std::string error;
  const auto m = decode_referee(encode_referee(sent), 1.0, &error);
  ASSERT_TRUE(m && m->designated_position_m) << error;
  EXPECT_NEAR(m->designated_position_m->x(), -19.5, 1e-6);
}

// Found by tools/fuzz/fuzz_referee: a team name that is not UTF-8 made protobuf write an error
// line to stderr, outside our logger, for every such packet. Names are read as bytes.
TEST(RefereeCodec, TeamNameThatIsNotUtf8IsReadSilently) {
  ssl::Referee packet;
  ASSERT_TRUE(packet.ParseFromArray(encode_referee(sample()).data(),
                                    static_cast<int>(encode_referee(sample()).size())));
  packet.mutable_blue()->set_name(std::string("\xff\xfe\xc3", 3));
  const std::string bytes = packet.SerializeAsString();
  ::testing::internal::CaptureStderr();
  std::string error;
  const auto m = decode_referee(
      std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0.0, &error);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(m->command, RefereeCommand::kBallPlacementBlue);
}

// Found by tools/fuzz/fuzz_referee (UBSan): a stage_time_left of INT64_MAX us decodes to a double
// that rounds up to 2^63 us, and the encoder's cast back to int64 was undefined (on x86 it gave
// INT64_MIN, an hour-long stage becoming a negative one). The encoder saturates.
TEST(RefereeCodec, EncoderSaturatesTimesBeyondTheWireRange) {
  for (const double t_s : {9.3e12, 1e300, std::numeric_limits<double>::infinity()}) {
    RefereeMessage sent = sample();
    sent.stage_time_left_s = t_s;
    std::string error;
    auto m = decode_referee(encode_referee(sent), 0.0, &error);
    ASSERT_TRUE(m) << t_s << ": " << error;
    EXPECT_GT(m->stage_time_left_s, 9.2e12) << t_s;
    sent.stage_time_left_s = -t_s;
    m = decode_referee(encode_referee(sent), 0.0, &error);
    ASSERT_TRUE(m) << -t_s << ": " << error;
    EXPECT_LT(m->stage_time_left_s, -9.2e12) << -t_s;
  }
  ssl::Referee packet;
  RefereeMessage sent = sample();
  sent.t_s = 1e300;
  const auto bytes = encode_referee(sent);
  ASSERT_TRUE(packet.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_EQ(packet.packet_timestamp(), std::numeric_limits<std::uint64_t>::max());
  sent.t_s = -5.0;
  const auto negative = encode_referee(sent);
  ASSERT_TRUE(packet.ParseFromArray(negative.data(), static_cast<int>(negative.size())));
  EXPECT_EQ(packet.packet_timestamp(), 0u);
}

TEST(RefereeCodec, RoundTripsMaxAllowedBotsAndLeavesThemUnsetWhenAbsent) {
  RefereeMessage m = sample();
  m.max_allowed_blue = 5;
  m.max_allowed_yellow = 0;
  std::string error;
  const auto back = decode_referee(encode_referee(m), 1.0, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->max_allowed_blue, 5);
  EXPECT_EQ(back->max_allowed_yellow, 0);
  // Field 13 of TeamInfo, as the game controller sends it.
  const std::vector<std::uint8_t> wire = encode_referee(m);
  ssl::Referee packet;
  ASSERT_TRUE(packet.ParseFromArray(wire.data(), static_cast<int>(wire.size())));
  EXPECT_EQ(packet.blue().GetDescriptor()->FindFieldByName("max_allowed_bots")->number(), 13);
  EXPECT_EQ(packet.blue().max_allowed_bots(), 5u);
  const auto none = decode_referee(encode_referee(sample()), 1.0, &error);
  ASSERT_TRUE(none) << error;
  EXPECT_FALSE(none->max_allowed_blue);
  EXPECT_FALSE(none->max_allowed_yellow);
  // A count no team has is dropped, not trusted.
  packet.mutable_yellow()->set_max_allowed_bots(1000);
  const std::string bytes = packet.SerializeAsString();
  const auto bad =
      decode_referee(std::span<const std::uint8_t>(
                         reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
                     1.0, &error);
  ASSERT_TRUE(bad) << error;
  EXPECT_FALSE(bad->max_allowed_yellow);
}

}  // namespace
}  // namespace playmaker::io
