// SSL-Vision over loopback multicast: encode, send, receive, decode, compare. Only the loopback
// interface is used (127.0.0.1), on a port derived from the process id so that parallel test runs
// do not hear each other.

#include "playmaker/io/ssl_vision_source.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "playmaker/io/udp_multicast.h"
#include "playmaker/vision/ssl_vision_codec.h"

namespace playmaker::io {
namespace {

MulticastConfig loopback_config() {
  MulticastConfig c;
  c.group = "224.5.23.2";
  c.port = 20000 + static_cast<int>(::getpid() % 20000);
  c.interface_address = "127.0.0.1";
  c.loopback = true;
  c.ttl = 0;
  return c;
}

DetectionFrame sample_frame() {
  DetectionFrame f;
  f.camera_id = 1;
  f.frame_number = 1234;
  f.t_capture_s = 1000.0;
  f.t_sent_s = 1000.004;
  f.balls.push_back({{0.5, -0.25}, 0.9, {100.5, 200.25}});
  f.robots_blue.push_back({3, {-1.0, 0.75}, 1.5, 0.95, {50.0, 60.0}});
  f.robots_blue.push_back({-1, {0.125, 0.5}, -2.0, 0.5, {70.0, 80.0}});
  f.robots_yellow.push_back({15, {1.25, -1.0}, 0.25, 1.0, {300.0, 400.0}});
  return f;
}

// Polls until `n` frames have arrived or a second has passed (loopback delivery is immediate,
// but the kernel may take a moment).
std::vector<DetectionFrame> poll_for(SslVisionSource& source, std::size_t n) {
  std::vector<DetectionFrame> all;
  for (int i = 0; i < 200 && all.size() < n; ++i) {
    for (auto& f : source.poll()) all.push_back(std::move(f));
    if (all.size() < n) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return all;
}

void expect_near(const DetectionFrame& got, const DetectionFrame& want) {
  EXPECT_EQ(got.camera_id, want.camera_id);
  EXPECT_EQ(got.frame_number, want.frame_number);
  ASSERT_EQ(got.balls.size(), want.balls.size());
  for (std::size_t i = 0; i < got.balls.size(); ++i) {
    EXPECT_LT((got.balls[i].pos_m - want.balls[i].pos_m).norm(), 1e-6);
    EXPECT_NEAR(got.balls[i].confidence, want.balls[i].confidence, 1e-6);
  }
  auto robots = [](const std::vector<RobotDetection>& a, const std::vector<RobotDetection>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].id, b[i].id);
      EXPECT_LT((a[i].pos_m - b[i].pos_m).norm(), 1e-6);
      EXPECT_NEAR(a[i].orientation_rad, b[i].orientation_rad, 1e-6);
      EXPECT_NEAR(a[i].confidence, b[i].confidence, 1e-6);
      EXPECT_LT((a[i].pixel - b[i].pixel).norm(), 1e-3);
    }
  };
  robots(got.robots_blue, want.robots_blue);
  robots(got.robots_yellow, want.robots_yellow);
}

TEST(SslVisionSource, DetectionAndGeometryPacketsRoundTripOverLoopbackMulticast) {
  SimClock clock(50.0);
  SslVisionSourceConfig config;
  config.network = loopback_config();
  SslVisionSource source(config, clock);
  UdpMulticastSender sender(config.network);

  const DetectionFrame want = sample_frame();
  ASSERT_TRUE(sender.send(vision::encode_ssl_detection(want)));
  FieldGeometry div_b;
  div_b.length_m = 9.0;
  div_b.width_m = 6.0;
  div_b.goal_width_m = 1.0;
  div_b.boundary_width_m = 0.3;
  div_b.defense_depth_m = 1.0;
  div_b.defense_width_m = 2.0;
  div_b.center_circle_radius_m = 0.5;
  CameraCalibration cam;
  cam.camera_id = 1;
  ASSERT_TRUE(sender.send(vision::encode_ssl_geometry(div_b, {cam})));
  ASSERT_TRUE(sender.send(vision::encode_ssl_detection(want)));

  const auto frames = poll_for(source, 2);
  ASSERT_EQ(frames.size(), 2u);
  expect_near(frames[0], want);
  // Restamped on our clock, keeping SSL-Vision's 4 ms processing latency.
  EXPECT_DOUBLE_EQ(frames[0].t_sent_s, 50.0);
  EXPECT_NEAR(frames[0].t_capture_s, 50.0 - 0.004, 1e-9);

  const auto field = source.take_field_update();
  ASSERT_TRUE(field.has_value());
  EXPECT_DOUBLE_EQ(field->length_m, 9.0);
  EXPECT_DOUBLE_EQ(field->width_m, 6.0);
  EXPECT_DOUBLE_EQ(field->defense_width_m, 2.0);
  EXPECT_DOUBLE_EQ(field->boundary_width_m, 0.3);
  EXPECT_FALSE(source.take_field_update().has_value()) << "taken once";
  ASSERT_EQ(source.cameras().size(), 1u);
  EXPECT_LT((source.cameras()[0].pose.position_m() - cam.pose.position_m()).norm(), 1e-3);
  EXPECT_EQ(source.stats().dropped(), 0u);
}

TEST(SslVisionSource, BadPacketsOnTheWireAreCountedAndDroppedAndTheGoodOnesStillArrive) {
  SimClock clock;
  SslVisionSourceConfig config;
  config.network = loopback_config();
  config.network.port += 1;
  config.decoder.max_packet_bytes = 2000;
  std::vector<LogRecord> records;
  SslVisionSource source(config, clock, {}, Logger::capture(&records));
  UdpMulticastSender sender(config.network);
  const std::string good = vision::encode_ssl_detection(sample_frame());
  ASSERT_TRUE(sender.send(good.substr(0, good.size() / 2)));     // truncated
  ASSERT_TRUE(sender.send(std::string(3000, '\x08')));           // oversized
  ASSERT_TRUE(sender.send(std::string("\xff\xff\xff\xff", 4)));  // garbage
  ASSERT_TRUE(sender.send(good));
  const auto frames = poll_for(source, 1);
  ASSERT_EQ(frames.size(), 1u);
  expect_near(frames[0], sample_frame());
  for (int i = 0; i < 10 && source.stats().packets < 4; ++i) (void)source.poll();
  EXPECT_EQ(source.stats().packets, 4u);
  EXPECT_EQ(source.stats().oversized, 1u);
  EXPECT_EQ(source.stats().malformed, 2u);
  EXPECT_EQ(source.truncated(), 1u);
  ASSERT_FALSE(records.empty());
  EXPECT_NE(records.back().message.find("dropped"), std::string::npos);
}

TEST(SslVisionSource, NothingWaitingReturnsAtOnce) {
  SimClock clock;
  SslVisionSourceConfig config;
  config.network = loopback_config();
  config.network.port += 2;
  SslVisionSource source(config, clock);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(source.poll().empty());
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(50));
}

TEST(MulticastConfig, BadAddressesAreLocatedErrors) {
  auto n = config::Node::load_string("group: 10.0.0.1\n", "net.yaml");
  MulticastConfig c;
  try {
    read(n, c);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "net.yaml:1:8: error: group: '10.0.0.1' is not an IPv4 multicast address");
  }
}

}  // namespace
}  // namespace playmaker::io
