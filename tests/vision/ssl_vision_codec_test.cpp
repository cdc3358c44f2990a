#include "playmaker/vision/ssl_vision_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "ssl_vision_wrapper.pb.h"

namespace playmaker::vision {
namespace {

DetectionFrame sample() {
  DetectionFrame f;
  f.camera_id = 3;
  f.frame_number = 77;
  f.t_capture_s = 1.7e9;
  f.t_sent_s = 1.7e9 + 0.003;
  f.balls.push_back({{1.5, -0.25}, 0.8, {10.0, 20.0}});
  f.robots_yellow.push_back({9, {-2.0, 1.0}, -0.5, 0.9, {30.0, 40.0}});
  return f;
}

TEST(SslVisionCodec, DetectionRoundTripConvertsMillimetres) {
  SslVisionDecoder d;
  const std::string bytes = encode_ssl_detection(sample());
  ssl::SSL_WrapperPacket raw;
  ASSERT_TRUE(raw.ParseFromString(bytes));
  EXPECT_FLOAT_EQ(raw.detection().balls(0).x(), 1500.0f) << "millimetres on the wire";
  const auto p = d.decode(bytes);
  ASSERT_TRUE(p && p->detection);
  EXPECT_EQ(p->detection->camera_id, 3);
  EXPECT_EQ(p->detection->frame_number, 77u);
  EXPECT_NEAR(p->detection->balls[0].pos_m.x(), 1.5, 1e-6);
  EXPECT_EQ(p->detection->robots_yellow[0].id, 9);
  EXPECT_NEAR(p->detection->robots_yellow[0].pos_m.y(), 1.0, 1e-6);
  EXPECT_EQ(d.stats().detections, 1u);
}

TEST(SslVisionCodec, GeometryUpdatesTheFieldAndCameras) {
  FieldGeometry f;
  f.length_m = 12.0;
  f.width_m = 9.0;
  f.goal_width_m = 1.8;
  f.defense_depth_m = 1.8;
  f.defense_width_m = 3.6;
  CameraCalibration cam;
  cam.camera_id = 2;
  cam.pose = CameraPose::look_at({1.0, 2.0, 5.0}, {1.0, 2.5, 0.0}, 0.3);
  SslVisionDecoder d;
  const auto p = d.decode(encode_ssl_geometry(f, {cam}));
  ASSERT_TRUE(p && p->field);
  EXPECT_DOUBLE_EQ(p->field->length_m, 12.0);
  EXPECT_DOUBLE_EQ(p->field->defense_width_m, 3.6);
  EXPECT_EQ(d.field().length_m, 12.0);
  ASSERT_EQ(p->cameras.size(), 1u);
  EXPECT_EQ(p->cameras[0].camera_id, 2);
  EXPECT_LT((p->cameras[0].pose.position_m() - cam.pose.position_m()).norm(), 1e-3);
}

struct BadPacket {
  const char* what;
  std::string bytes;
  std::uint64_t SslVisionDecoderStats::*counter;
};

std::string with_detection(const std::function<void(ssl::SSL_DetectionFrame*)>& edit) {
  ssl::SSL_WrapperPacket w;
  w.ParseFromString(encode_ssl_detection(sample()));
  edit(w.mutable_detection());
  return w.SerializePartialAsString();
}

std::vector<BadPacket> bad_packets() {
  const std::string good = encode_ssl_detection(sample());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  using S = SslVisionDecoderStats;
  std::vector<BadPacket> t;
  t.push_back({"truncated by one byte", good.substr(0, good.size() - 1), &S::malformed});
  t.push_back({"truncated to half", good.substr(0, good.size() / 2), &S::malformed});
  t.push_back({"a lone tag byte", std::string("\x0a", 1), &S::malformed});
  t.push_back({"bad wire type", std::string("\x0f\x01", 2), &S::malformed});
  t.push_back({"length past the end", std::string("\x0a\x7f\x08\x01", 4), &S::malformed});
  t.push_back({"varint that never ends", std::string(12, '\xff'), &S::malformed});
  t.push_back({"missing required camera_id", with_detection([](auto* d) { d->clear_camera_id(); }),
               &S::malformed});
  t.push_back({"ball without x", with_detection([](auto* d) { d->mutable_balls(0)->clear_x(); }),
               &S::malformed});
  t.push_back({"empty wrapper", std::string(), &S::empty});
  t.push_back({"ball at NaN", with_detection([&](auto* d) { d->mutable_balls(0)->set_x(nan); }),
               &S::invalid});
  t.push_back({"robot at infinity",
               with_detection([&](auto* d) { d->mutable_robots_yellow(0)->set_y(inf); }),
               &S::invalid});
  t.push_back({"robot 1 km away",
               with_detection([&](auto* d) { d->mutable_robots_yellow(0)->set_x(1e6f); }),
               &S::invalid});
  t.push_back({"robot id 16",
               with_detection([&](auto* d) { d->mutable_robots_yellow(0)->set_robot_id(16); }),
               &S::invalid});
  // Also an invariant of tools/fuzz/fuzz_ssl_vision: ids of 2^31 and up were cast to int first and
  // read negative, passing the check for ids above 15 (and 2^32 - 1 passed for "no id").
  t.push_back({"blue robot id 2^31", with_detection([&](auto* d) {
                 d->add_robots_blue()->CopyFrom(d->robots_yellow(0));
                 d->mutable_robots_blue(0)->set_robot_id(1u << 31);
               }),
               &S::invalid});
  t.push_back({"yellow robot id 2^32 - 1", with_detection([&](auto* d) {
                 d->mutable_robots_yellow(0)->set_robot_id(0xFFFFFFFFu);
               }),
               &S::invalid});
  t.push_back({"NaN capture time", with_detection([&](auto* d) { d->set_t_capture(std::nan("")); }),
               &S::invalid});
  t.push_back({"oversized", good + std::string(70000, '\0'), &S::oversized});
  {
    ssl::SSL_WrapperPacket w;
    auto* f = w.mutable_geometry()->mutable_field();
    f->set_field_length(-9000);
    f->set_field_width(6000);
    f->set_goal_width(1000);
    f->set_goal_depth(180);
    f->set_boundary_width(300);
    t.push_back({"negative field length", w.SerializeAsString(), &S::invalid});
  }
  // Also an invariant of tools/fuzz/fuzz_ssl_vision: a camera's principal point and distortion were
  // not checked, and an image size of 2^31 and up read negative.
  const auto with_camera =
      [&](const std::function<void(ssl::SSL_GeometryCameraCalibration*)>& edit) {
        ssl::SSL_WrapperPacket w;
        w.ParseFromString(encode_ssl_geometry(FieldGeometry{}, {CameraCalibration{}}));
        edit(w.mutable_geometry()->mutable_calib(0));
        return w.SerializeAsString();
      };
  t.push_back({"camera principal point NaN",
               with_camera([&](auto* c) { c->set_principal_point_x(nan); }), &S::invalid});
  t.push_back({"camera principal point infinite",
               with_camera([&](auto* c) { c->set_principal_point_y(-inf); }), &S::invalid});
  t.push_back({"camera distortion NaN", with_camera([&](auto* c) { c->set_distortion(nan); }),
               &S::invalid});
  t.push_back({"camera image width 2^32 - 1",
               with_camera([&](auto* c) { c->set_pixel_image_width(0xFFFFFFFFu); }), &S::invalid});
  return t;
}

TEST(SslVisionCodec, MalformedPacketsAreCountedAndDropped) {
  for (const BadPacket& b : bad_packets()) {
    SslVisionDecoder d;
    EXPECT_FALSE(d.decode(b.bytes).has_value()) << b.what;
    EXPECT_EQ(d.stats().*b.counter, 1u) << b.what;
    EXPECT_EQ(d.stats().dropped(), 1u) << b.what;
    EXPECT_EQ(d.stats().packets, 1u) << b.what;
    // And the decoder still works afterwards.
    EXPECT_TRUE(d.decode(encode_ssl_detection(sample())).has_value()) << b.what;
  }
}

// Found by tools/fuzz/fuzz_ssl_vision: ParseFromArray wrote a line to stderr, outside our logger,
// for every packet that misses a required field (500 lines in 60 s of fuzzing).
TEST(SslVisionCodec, MalformedPacketsAreDroppedWithoutWritingToStderr) {
  ::testing::internal::CaptureStderr();
  for (const BadPacket& b : bad_packets()) {
    SslVisionDecoder d;
    EXPECT_FALSE(d.decode(b.bytes).has_value()) << b.what;
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(SslVisionCodec, UnknownFieldsAreSkipped) {
  // Field 4 of the wrapper (ssl-protocol-defs' SSL_VPConfig) is not ours: skipped, not an error.
  std::string bytes = encode_ssl_detection(sample());
  bytes += std::string("\x22\x02\x08\x01", 4);
  SslVisionDecoder d;
  EXPECT_TRUE(d.decode(bytes).has_value());
}

// A field line name that is not UTF-8 made protobuf write an error line to stderr, outside our
// logger, for every such packet (tools/fuzz/fuzz_referee found it for the referee's team names).
// Names are read as bytes.
TEST(SslVisionCodec, LineNameThatIsNotUtf8IsReadSilently) {
  ssl::SSL_WrapperPacket w;
  ASSERT_TRUE(w.ParseFromString(encode_ssl_geometry(FieldGeometry{})));
  auto* line = w.mutable_geometry()->mutable_field()->add_field_lines();
  line->set_name(std::string("\xff\xfe\xc3", 3));
  for (auto* p : {line->mutable_p1(), line->mutable_p2()}) {
    p->set_x(0.0f);
    p->set_y(0.0f);
  }
  line->set_thickness(10.0f);
  ::testing::internal::CaptureStderr();
  SslVisionDecoder d;
  const auto packet = d.decode(w.SerializeAsString());
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_TRUE(packet && packet->field);
}

}  // namespace
}  // namespace playmaker::vision

namespace playmaker::vision {
namespace {

// The simulated match gives its controllers round_as_sent frames so that a replay of its log
// reproduces them: it must be exactly what the packet reads back as.
TEST(SslVisionCodec, RoundAsSentIsWhatThePacketReadsBackAs) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-6.5, 6.5), angle(-4.0, 4.0), unit(0.0, 1.0),
      px(0.0, 780.0);
  for (int trial = 0; trial < 200; ++trial) {
    DetectionFrame f;
    f.camera_id = trial % 4;
    f.frame_number = (std::uint64_t{1} << 33) + static_cast<std::uint64_t>(trial);
    f.t_capture_s = 1000.0 + unit(rng);
    f.t_sent_s = f.t_capture_s + 0.004 * unit(rng);
    f.balls.push_back(
        {.pos_m = {pos(rng), pos(rng)}, .confidence = unit(rng), .pixel = {px(rng), px(rng)}});
    for (int i = 0; i < 6; ++i) {
      const RobotDetection r{.id = i == 5 ? -1 : i,
                             .pos_m = {pos(rng), pos(rng)},
                             .orientation_rad = angle(rng),
                             .confidence = unit(rng),
                             .pixel = {px(rng), px(rng)}};
      (i % 2 == 0 ? f.robots_blue : f.robots_yellow).push_back(r);
    }
    const auto packet = SslVisionDecoder().decode(encode_ssl_detection(f));
    ASSERT_TRUE(packet && packet->detection);
    round_as_sent(f);
    EXPECT_EQ(f.frame_number, packet->detection->frame_number);
    EXPECT_EQ(f.balls, packet->detection->balls) << trial;
    EXPECT_EQ(f.robots_blue, packet->detection->robots_blue) << trial;
    EXPECT_EQ(f.robots_yellow, packet->detection->robots_yellow) << trial;
    EXPECT_EQ(f, *packet->detection) << trial;
  }
}

}  // namespace
}  // namespace playmaker::vision
