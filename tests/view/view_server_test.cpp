// The live view's server (src/app/view/view_server.h) from outside, over real sockets on
// loopback: the page and the snapshot over HTTP, snapshots pushed over the WebSocket with frames
// dropped for a client that cannot keep up, and a server that keeps serving through a client
// that never reads, a thousand connects and disconnects (the loop's publishing never waits), and
// malformed requests.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "view/snapshot.h"
#include "view/view_server.h"
#include "ws_test_client.h"

namespace playmaker::app::view {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;
using testing_ws::http_body;
using testing_ws::http_get;
using testing_ws::masked_text;
using testing_ws::Socket;
using testing_ws::WsClient;

std::uint64_t frame_of(const std::string& json) {
  return nlohmann::json::parse(json).at("frame").get<std::uint64_t>();
}

ViewSnapshot sample_snapshot() {
  ViewSnapshot s;
  s.t_s = 12.5;
  s.ball_valid = true;
  s.ball_m = {0.25, -0.5};
  s.robots.push_back({.team = TeamColor::kBlue, .id = 3, .pose = {{-1.0, 0.5}, 0.25}});
  s.robots.push_back({.team = TeamColor::kYellow, .id = 1, .pose = {{1.0, -0.5}, 3.0}});
  ViewTeam t;
  t.color = TeamColor::kBlue;
  t.play = "o_sample_play";
  t.step = 2;
  t.phase = "running";
  ViewPlan p;
  p.id = 3;
  p.tactic = "position_for_pass";
  p.role_index = 1;
  p.target_m = Vec2{0.0, 0.75};
  p.path_m = {{-0.9, 0.5}, {-0.5, 0.6}, {0.0, 0.75}};
  t.robots.push_back(p);
  s.teams.push_back(t);
  s.score_blue = 2;
  s.score_yellow = 1;
  s.command = RefereeCommand::kForceStart;
  s.recent_tick_s = {0.001, 0.002, 0.003};
  return s;
}

// A snapshot whose JSON is large (about 60 kB: many long paths), to fill a socket's buffers fast.
ViewSnapshot large_snapshot() {
  ViewSnapshot s = sample_snapshot();
  for (int r = 0; r < 12; ++r) {
    ViewPlan p = s.teams[0].robots[0];
    p.id = r;
    p.path_m.clear();
    for (int i = 0; i < 300; ++i) p.path_m.emplace_back(0.001 * i - 1.234, 0.002 * i + 0.567);
    s.teams[0].robots.push_back(p);
  }
  return s;
}

ViewServerSettings test_settings() {
  return {.address = "127.0.0.1", .port = 0, .write_timeout_ms = 500};
}

TEST(ViewServer, ServesThePageAndTheNewestSnapshot) {
  ViewServer server(test_settings());
  ASSERT_GT(server.port(), 0);
  EXPECT_EQ(server.url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/");
  ViewSnapshot s = sample_snapshot();
  server.publish(s);
  const std::string page = http_body(server.port(), "/");
  EXPECT_NE(page.find("view.js"), std::string::npos) << page;
  EXPECT_FALSE(http_body(server.port(), "/view.js").empty());
  EXPECT_NE(http_get(server.port(), "/no-such-file.js").find(" 404 "), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(http_body(server.port(), "/snapshot.json"));
  EXPECT_EQ(j.at("frame").get<std::uint64_t>(), 1u);
  EXPECT_EQ(j.at("teams").at(0).at("play"), "o_sample_play");
  EXPECT_EQ(j.at("score").at("blue"), 2);
  EXPECT_EQ(j.at("score").at("yellow"), 1);
  EXPECT_EQ(server.published(), 1u);
  // The match ends: the same state again, marked final.
  server.end_match();
  const nlohmann::json end = nlohmann::json::parse(http_body(server.port(), "/snapshot.json"));
  // The serialiser may not have made the new JSON yet: wait a display frame or two for it.
  nlohmann::json final_j = end;
  for (int i = 0; i < 50 && !final_j.at("match_over").get<bool>(); ++i) {
    std::this_thread::sleep_for(milliseconds(20));
    final_j = nlohmann::json::parse(http_body(server.port(), "/snapshot.json"));
  }
  EXPECT_TRUE(final_j.at("match_over").get<bool>());
  EXPECT_EQ(final_j.at("teams").at(0).at("play"), "o_sample_play");
}

TEST(ViewServer, RefusesAPortInUseAndAMissingPageFolder) {
  const ViewServer first(test_settings());
  ViewServerSettings same = test_settings();
  same.port = first.port();
  EXPECT_THROW(ViewServer{same}, std::runtime_error);
  ViewServerSettings no_page = test_settings();
  no_page.web_root = "/nonexistent/web/view";
  EXPECT_THROW(ViewServer{no_page}, std::runtime_error);
}

TEST(ViewServer, PushesTheNewestSnapshotAndDropsFramesAClientCannotTake) {
  ViewServer server(test_settings());
  WsClient client(server.port());
  ASSERT_TRUE(client.upgraded());
  // 600 frames as fast as the loop can publish them: far more than 30 a second.
  ViewSnapshot s = sample_snapshot();
  for (int i = 0; i < 600; ++i) server.publish(s);
  // The client sees the newest frame within a few display frames, and not every frame.
  int count = 0;
  std::optional<std::string> last;
  for (int i = 0; i < 40 && !(last && frame_of(*last) == 600u); ++i) {
    last = client.drain(milliseconds(100), &count);
  }
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(frame_of(*last), 600u);
  EXPECT_LT(count, 100);
  EXPECT_EQ(server.clients(), 1u);
}

TEST(ViewServer, KeepsServingWhileAClientNeverReads) {
  ViewServer server(test_settings());
  // A small receive buffer: the server's writes to it block soon.
  WsClient stuck(server.port(), 4096);
  ASSERT_TRUE(stuck.upgraded());
  WsClient reader(server.port());
  ASSERT_TRUE(reader.upgraded());
  ViewSnapshot s = large_snapshot();
  // Two seconds of a 60 Hz loop, publishing ~60 kB snapshots; the reader keeps getting them.
  int received = 0;
  std::uint64_t newest = 0;  // the newest frame the reader has had
  const auto take = [&](std::optional<std::string> m) {
    if (!m) return;
    ++received;
    newest = frame_of(*m);
  };
  for (int frame = 0; frame < 120; ++frame) {
    server.publish(s);
    take(reader.next(milliseconds(0)));
    std::this_thread::sleep_for(milliseconds(16));
    take(reader.drain(milliseconds(1)));
  }
  EXPECT_EQ(server.published(), 120u);
  EXPECT_GT(received, 10);
  // The last frame reaches the reader (it may have come already, within the loop).
  for (int i = 0; i < 10 && newest != 120u; ++i) take(reader.drain(milliseconds(100)));
  EXPECT_EQ(newest, 120u);
  EXPECT_FALSE(http_body(server.port(), "/snapshot.json").empty());
}

TEST(ViewServer, SurvivesManyConnectsAndDisconnects) {
  ViewServer server(test_settings());
  ViewSnapshot s = sample_snapshot();
  server.publish(s);
  // The loop goes on publishing at 60 Hz through the storm; the longest publish shows whether it
  // ever waited on the server (a blocked loop would show seconds; the bound is that loose on
  // purpose: the frame's cost itself is BM_Tick/5v5/view's).
  std::atomic<bool> storm{true};
  std::atomic<long long> longest_publish_us{0};
  std::atomic<int> published{0};
  std::thread loop([&] {
    ViewSnapshot frame = sample_snapshot();
    while (storm) {
      const auto t0 = Clock::now();
      server.publish(frame);
      const auto us =
          std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - t0).count();
      longest_publish_us = std::max<long long>(longest_publish_us, us);
      ++published;
      std::this_thread::sleep_for(milliseconds(16));
    }
  });
  for (int i = 0; i < 1000; ++i) {
    if (i % 3 == 0) {
      const Socket bare(server.port());  // connects, says nothing, goes
    } else if (i % 3 == 1) {
      WsClient ws(server.port());
      EXPECT_TRUE(ws.upgraded()) << i;
    } else {
      const Socket half(server.port());
      half.send("GET /snapshot.json HTTP/1.1\r\nHost: 127.0.0.1\r\n");  // and goes mid-request
    }
  }
  storm = false;
  loop.join();
  EXPECT_GT(published.load(), 0);
  EXPECT_LT(longest_publish_us.load(), 100000) << "the loop waited on the server";
  // Every client civetweb still holds goes within its timeouts; the server serves on.
  EXPECT_FALSE(http_body(server.port(), "/snapshot.json").empty());
  WsClient after(server.port());
  ASSERT_TRUE(after.upgraded());
  server.publish(s);
  const auto m = after.drain(milliseconds(500));
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(frame_of(*m), server.published());
  for (int i = 0; i < 100 && server.clients() > 1; ++i)
    std::this_thread::sleep_for(milliseconds(50));
  EXPECT_EQ(server.clients(), 1u);
}

TEST(ViewServer, SurvivesMalformedRequests) {
  ViewServer server(test_settings());
  ViewSnapshot s = sample_snapshot();
  server.publish(s);
  const std::vector<std::string> requests = {
      "GARBAGE\r\n\r\n",
      "GET\r\n\r\n",
      "GET / HTTP/9.9\r\n\r\n",
      "GET /../../../../etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n",
      "GET / HTTP/1.1\r\nContent-Length: -5\r\n\r\n",
      "POST /snapshot.json HTTP/1.1\r\nContent-Length: 100000000\r\n\r\nabc",
      "GET / HTTP/1.1\r\nX-Long: " + std::string(200000, 'a') + "\r\n\r\n",
      std::string("\x00\x01\x02\xff\xfe\r\n\r\n", 9),
      // An upgrade with a bad version and without a key.
      "GET /ws HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Version: 99\r\n\r\n",
  };
  for (const std::string& r : requests) {
    const Socket sock(server.port());
    sock.send(r);
    const std::string answer = sock.receive_all(milliseconds(1000));
    EXPECT_EQ(answer.find("root:"), std::string::npos) << "served a file outside the page's folder";
  }
  // A WebSocket client that sends garbage frames is dropped; the server serves on.
  {
    WsClient ws(server.port());
    ASSERT_TRUE(ws.upgraded());
    // Unmasked (a client's frames must be masked), a reserved opcode, a length beyond the data.
    ws.send_raw(std::string("\x81\x05hello\x8f\x80\x01\x02\x03\x04\x82\xff", 14));
    ws.send_raw(std::string(64, '\xff'));
  }
  const nlohmann::json j = nlohmann::json::parse(http_body(server.port(), "/snapshot.json"));
  EXPECT_EQ(j.at("frame").get<std::uint64_t>(), 1u);
  WsClient after(server.port());
  ASSERT_TRUE(after.upgraded());
  server.publish(s);
  const auto m = after.drain(milliseconds(500));
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(frame_of(*m), server.published());
}

// Text messages until one that says "reply", within `timeout`.
std::optional<nlohmann::json> next_reply(WsClient& client, milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  while (Clock::now() < until) {
    const auto m = client.next(std::chrono::duration_cast<milliseconds>(until - Clock::now()));
    if (!m) return std::nullopt;
    nlohmann::json j = nlohmann::json::parse(*m);
    if (j.contains("reply")) return j;
  }
  return std::nullopt;
}

TEST(ViewServer, RepliesToTheClientThatSentAMessage) {
  ViewServer server(test_settings());
  WsClient sender(server.port());
  WsClient other(server.port());
  ASSERT_TRUE(sender.upgraded());
  ASSERT_TRUE(other.upgraded());
  sender.send_raw(masked_text(R"({"cmd":"nonsense"})"));
  std::vector<ViewMessage> messages;
  for (int i = 0; i < 100 && messages.empty(); ++i) {
    messages = server.take_messages();
    std::this_thread::sleep_for(milliseconds(10));
  }
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(messages[0].text, R"({"cmd":"nonsense"})");
  server.reply(messages[0].client, error_reply(messages[0].text, "unknown cmd 'nonsense'"));
  ViewSnapshot s = sample_snapshot();
  server.publish(s);
  const auto reply = next_reply(sender, milliseconds(2000));
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->at("reply"), "error");
  EXPECT_EQ(reply->at("message"), R"({"cmd":"nonsense"})");
  EXPECT_EQ(reply->at("error"), "unknown cmd 'nonsense'");
  EXPECT_FALSE(next_reply(other, milliseconds(300)).has_value());
  // A client that has gone gets nothing, and nothing breaks.
  server.reply(987654, error_reply("x", "y"));
  EXPECT_EQ(server.clients(), 2u);
}

// civetweb's mg_stop alone took 2 s (its master thread looks at the stop flag between 2 s polls
// of the listening socket); the server knocks on its own port, and tells pages to close.
TEST(ViewServer, StopsPromptly) {
  {
    auto server = std::make_unique<ViewServer>(test_settings());
    ViewSnapshot s = sample_snapshot();
    server->publish(s);
    (void)http_body(server->port(), "/snapshot.json");
    const auto start = Clock::now();
    server.reset();
    EXPECT_LT(Clock::now() - start, milliseconds(1000));
  }
  // With a page connected that closes when the server asks it to, as a browser does.
  auto server = std::make_unique<ViewServer>(test_settings());
  auto page = std::make_unique<WsClient>(server->port());
  ASSERT_TRUE(page->upgraded());
  ViewSnapshot s = sample_snapshot();
  server->publish(s);
  ASSERT_TRUE(page->next(milliseconds(2000)).has_value());
  const auto start = Clock::now();
  std::thread stopper([&server] { server.reset(); });
  // next() is nullopt at the close frame (the snapshots before it are read through).
  while (page->next(milliseconds(1500)).has_value()) {
  }
  page.reset();
  stopper.join();
  EXPECT_LT(Clock::now() - start, milliseconds(1000));
}

}  // namespace
}  // namespace playmaker::app::view
