// SSL-Vision over loopback multicast: encode, send, receive, decode, compare. Only the loopback
// interface is used (127.0.0.1), on a port derived from the process id so that parallel test runs
// do not hear each other.

#include "playmaker/io/ssl_vision_source.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <future>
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
  // A blocking poll would wait for a packet that never comes. Not a timing bound (those flake on
  // a loaded machine or under the sanitizers): 5 s is "never" for a non-blocking read.
  auto polled = std::async(std::launch::async, [&] { return source.poll().empty(); });
  ASSERT_EQ(polled.wait_for(std::chrono::seconds(5)), std::future_status::ready)
      << "poll() blocked with nothing waiting";
  EXPECT_TRUE(polled.get());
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

FieldGeometry div_b_field() {
  FieldGeometry f;
  f.length_m = 9.0;
  f.width_m = 6.0;
  f.goal_width_m = 1.0;
  f.boundary_width_m = 0.3;
  f.defense_depth_m = 1.0;
  f.defense_width_m = 2.0;
  f.center_circle_radius_m = 0.5;
  return f;
}

std::size_t count_containing(const std::vector<LogRecord>& records, const std::string& text) {
  std::size_t n = 0;
  for (const LogRecord& r : records) n += r.message.find(text) != std::string::npos;
  return n;
}

// Polls until `done()` or a second has passed.
template <typename Done>
void poll_until(SslVisionSource& source, Done done) {
  for (int i = 0; i < 200 && !done(); ++i) {
    (void)source.poll();
    if (!done()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

// A geometry packet mid-game meets the rules a field from the config meets (core/field.h
// validate()): a goal wider than the field is refused, said once with the reason although
// SSL-Vision repeats it, and the good field stays.
TEST(SslVisionSource, RefusesAnInvalidGeometryOnceWithTheReasonAndKeepsTheGoodField) {
  SimClock clock;
  SslVisionSourceConfig config;
  config.network = loopback_config();
  config.network.port += 3;
  std::vector<LogRecord> records;
  SslVisionSource source(config, clock, {}, Logger::capture(&records));
  UdpMulticastSender sender(config.network);

  ASSERT_TRUE(sender.send(vision::encode_ssl_geometry(div_b_field())));
  poll_until(source, [&] { return source.stats().geometries >= 1; });
  const auto good = source.take_field_update();
  ASSERT_TRUE(good.has_value());
  EXPECT_DOUBLE_EQ(good->width_m, 6.0);

  FieldGeometry bad = div_b_field();
  bad.width_m = 2.0;
  bad.goal_width_m = 2.5;
  bad.defense_width_m = 1.0;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(sender.send(vision::encode_ssl_geometry(bad)));
  poll_until(source, [&] { return source.source_stats().geometries_refused >= 3; });

  EXPECT_EQ(source.source_stats().geometries_refused, 3u);
  EXPECT_FALSE(source.take_field_update().has_value()) << "nothing new to apply";
  EXPECT_DOUBLE_EQ(source.field().width_m, 6.0);
  EXPECT_DOUBLE_EQ(source.field().goal_width_m, 1.0);
  const std::string expected =
      "refused an SSL-Vision geometry packet (9.000 x 2.000 m field): goal_width_m: the goal is "
      "wider than the field; keeping the 9.000 x 6.000 m field 'ssl-vision'";
  EXPECT_EQ(count_containing(records, expected), 1u) << "once per distinct packet";
  for (const LogRecord& r : records) {
    if (r.message == expected) {
      EXPECT_EQ(r.level, LogLevel::kError);
    }
  }

  // A different bad packet is a different line; a good one is applied again.
  bad.length_m = 45.0;
  ASSERT_TRUE(sender.send(vision::encode_ssl_geometry(bad)));
  FieldGeometry wider = div_b_field();
  wider.width_m = 7.0;
  ASSERT_TRUE(sender.send(vision::encode_ssl_geometry(wider)));
  poll_until(source, [&] { return source.field().width_m == 7.0; });
  EXPECT_EQ(count_containing(records, "length_m: 45 is out of range [1, 30]"), 1u);
  const auto update = source.take_field_update();
  ASSERT_TRUE(update.has_value());
  EXPECT_DOUBLE_EQ(update->width_m, 7.0);
}

TEST(SslVisionSource, LeavesOutACameraUnderTheFloorAndKeepsTheField) {
  SimClock clock;
  SslVisionSourceConfig config;
  config.network = loopback_config();
  config.network.port += 4;
  std::vector<LogRecord> records;
  SslVisionSource source(config, clock, {}, Logger::capture(&records));
  UdpMulticastSender sender(config.network);
  CameraCalibration above;
  above.camera_id = 0;
  CameraCalibration below;
  below.camera_id = 1;
  below.pose = CameraPose::look_at({1.0, 0.0, -4.0}, {1.0, 0.0, 0.0});
  ASSERT_TRUE(sender.send(vision::encode_ssl_geometry(div_b_field(), {above, below})));
  poll_until(source, [&] { return source.stats().geometries >= 1; });
  ASSERT_TRUE(source.take_field_update().has_value());
  ASSERT_EQ(source.cameras().size(), 1u);
  EXPECT_EQ(source.cameras()[0].camera_id, 0);
  EXPECT_EQ(source.source_stats().cameras_refused, 1u);
  EXPECT_EQ(count_containing(records,
                             "left out camera 1 of an SSL-Vision geometry packet: pose: "
                             "the camera is at height -4.000 m"),
            1u);
}

TEST(SslVisionSource, DropsAndCountsPacketsFromSendersNotAllowedAndNamesEachOnce) {
  SimClock clock;
  SslVisionSourceConfig config;
  config.network = loopback_config();
  config.network.port += 5;
  config.network.allowed_sources = {"10.0.0.5"};  // our sender is 127.0.0.1
  std::vector<LogRecord> records;
  SslVisionSource source(config, clock, {}, Logger::capture(&records));
  UdpMulticastSender sender(config.network);
  for (int i = 0; i < 3; ++i)
    ASSERT_TRUE(sender.send(vision::encode_ssl_detection(sample_frame())));
  std::size_t frames = 0;
  for (int i = 0; i < 200 && source.network_stats().foreign < 3; ++i) {
    frames += source.poll().size();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  frames += source.poll().size();
  EXPECT_EQ(frames, 0u);
  EXPECT_EQ(source.network_stats().foreign, 3u);
  EXPECT_EQ(source.stats().packets, 0u) << "not even decoded";
  EXPECT_EQ(count_containing(records,
                             "dropping datagrams from 127.0.0.1, which is not in "
                             "allowed_sources"),
            1u);

  // The same stream with the sender allowed arrives.
  config.network.port += 1;
  config.network.allowed_sources = {"10.0.0.5", "127.0.0.1"};
  SslVisionSource allowing(config, clock);
  UdpMulticastSender sender2(config.network);
  ASSERT_TRUE(sender2.send(vision::encode_ssl_detection(sample_frame())));
  EXPECT_EQ(poll_for(allowing, 1).size(), 1u);
  EXPECT_EQ(allowing.network_stats().foreign, 0u);
}

// A re-plugged cable: after rejoin_after_s without a packet the group is left and joined again,
// once per interval, on the source's clock (a SimClock here, no sleeping); packets still arrive
// afterwards, and one resets the silence.
TEST(SslVisionSource, RejoinsTheGroupAfterSilenceAtMostOncePerInterval) {
  SimClock clock(10.0);
  SslVisionSourceConfig config;
  config.network = loopback_config();
  config.network.port += 7;
  config.network.rejoin_after_s = 2.0;
  std::vector<LogRecord> records;
  SslVisionSource source(config, clock, {}, Logger::capture(&records));
  const auto rejoins = [&] { return source.network_stats().rejoins; };
  (void)source.poll();
  clock.advance(1.9);
  (void)source.poll();
  EXPECT_EQ(rejoins(), 0u);
  clock.advance(0.1);
  (void)source.poll();
  EXPECT_EQ(rejoins(), 1u);
  (void)source.poll();
  clock.advance(1.0);
  (void)source.poll();
  EXPECT_EQ(rejoins(), 1u) << "at most once per interval";
  clock.advance(1.0);
  (void)source.poll();
  EXPECT_EQ(rejoins(), 2u);
  EXPECT_EQ(source.network_stats().rejoin_failures, 0u);
  EXPECT_EQ(count_containing(records, "nothing received for 2.0 s: left and re-joined the group"),
            1u);
  EXPECT_EQ(count_containing(records, "re-joined the group"), 1u) << "the 2nd is not logged";

  UdpMulticastSender sender(config.network);
  ASSERT_TRUE(sender.send(vision::encode_ssl_detection(sample_frame())));
  EXPECT_EQ(poll_for(source, 1).size(), 1u) << "the group still delivers after re-joins";
  EXPECT_EQ(count_containing(records, "datagrams again after 4.0 s"), 1u);
  clock.advance(1.5);
  (void)source.poll();
  EXPECT_EQ(rejoins(), 2u) << "the packet reset the silence";
  clock.advance(0.5);
  (void)source.poll();
  EXPECT_EQ(rejoins(), 3u);
}

TEST(SslVisionSource, WarnsLoudlyWhenNoInterfaceIsConfigured) {
  SimClock clock;
  SslVisionSourceConfig config;
  config.network = loopback_config();
  config.network.port += 8;
  config.network.interface_address.clear();
  std::vector<LogRecord> records;
  try {
    SslVisionSource source(config, clock, {}, Logger::capture(&records));
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << "no default multicast route here: " << e.what();
  }
  ASSERT_EQ(count_containing(records, "no network interface is configured"), 1u);
  for (const LogRecord& r : records) {
    if (r.message.find("no network interface") == std::string::npos) continue;
    EXPECT_EQ(r.level, LogLevel::kWarn);
    EXPECT_NE(r.message.find("default interface"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("Set ssl_vision.network.interface"), std::string::npos) << r.message;
  }

  config.network.interface_address = "127.0.0.1";
  records.clear();
  SslVisionSource quiet(config, clock, {}, Logger::capture(&records));
  EXPECT_EQ(count_containing(records, "no network interface"), 0u);
}

TEST(MulticastConfig, ReadsAllowedSourcesAndRejoinInterval) {
  auto n = config::Node::load_string(
      "allowed_sources: [10.0.0.5, 192.168.1.2]\nrejoin_after_s: 0.5\n", "net.yaml");
  MulticastConfig c;
  read(n, c);
  EXPECT_EQ(c.allowed_sources, (std::vector<std::string>{"10.0.0.5", "192.168.1.2"}));
  EXPECT_DOUBLE_EQ(c.rejoin_after_s, 0.5);
  EXPECT_DOUBLE_EQ(MulticastConfig{}.rejoin_after_s, 2.0);
  EXPECT_TRUE(MulticastConfig{}.allowed_sources.empty());
}

TEST(MulticastConfig, BadNetworkSettingsAreLocatedErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"allowed_sources: [10.0.0.5, vision-pc]\n",
       "net.yaml:1:18: error: allowed_sources: 'vision-pc' is not an IPv4 address"},
      {"allowed_sources: 10.0.0.5\n", "net.yaml:1:18: error: allowed_sources: expected a list"},
      {"rejoin_after_s: .nan\n",
       "net.yaml:1:17: error: rejoin_after_s: expected a finite number, saw '.nan'"},
      {"rejoin_after_s: -1\n",
       "net.yaml:1:17: error: rejoin_after_s: -1 is out of range [0, 3600]"},
      {"interface: eth0\n", "net.yaml:1:12: error: interface: 'eth0' is not an IPv4 address"},
  };
  for (const auto& [text, expected] : cases) {
    auto n = config::Node::load_string(text, "net.yaml");
    MulticastConfig c;
    try {
      read(n, c);
      ADD_FAILURE() << "no error for " << text;
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
}

}  // namespace
}  // namespace playmaker::io
