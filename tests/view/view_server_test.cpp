// The live view's server (src/app/view/view_server.h) from outside, over real sockets on
// loopback: the page and the snapshot over HTTP, snapshots pushed over the WebSocket with frames
// dropped for a client that cannot keep up, and a server that keeps serving through a client
// that never reads, hundreds of connects and disconnects, and malformed requests.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "view/snapshot.h"
#include "view/view_server.h"

namespace playmaker::app::view {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

// A TCP connection to the server on loopback; closed by the destructor.
class Socket {
 public:
  explicit Socket(int port, int receive_buffer_bytes = 0) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    if (fd_ < 0) throw std::runtime_error("socket");
    if (receive_buffer_bytes > 0) {
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof receive_buffer_bytes);
    }
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
      ::close(fd_);
      throw std::runtime_error("connect");
    }
  }
  ~Socket() { ::close(fd_); }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;

  void send(const std::string& text) const {
    std::size_t at = 0;
    while (at < text.size()) {
      const ssize_t n = ::send(fd_, text.data() + at, text.size() - at, MSG_NOSIGNAL);
      if (n <= 0) return;  // the server closed: what it does with garbage is its business
      at += static_cast<std::size_t>(n);
    }
  }

  // Up to `n` bytes, waiting at most `timeout`; empty when the peer closed or nothing came.
  [[nodiscard]] std::string receive_some(std::size_t n, milliseconds timeout) const {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return {};
    std::string buf(n, '\0');
    const ssize_t got = ::recv(fd_, buf.data(), n, 0);
    buf.resize(got > 0 ? static_cast<std::size_t>(got) : 0);
    return buf;
  }

  // Exactly `n` bytes, or nullopt when they do not all come within `timeout`.
  [[nodiscard]] std::optional<std::string> receive_exactly(std::size_t n,
                                                           milliseconds timeout) const {
    std::string out;
    const auto until = Clock::now() + timeout;
    while (out.size() < n) {
      const auto left = std::chrono::duration_cast<milliseconds>(until - Clock::now());
      if (left.count() <= 0) return std::nullopt;
      const std::string part = receive_some(n - out.size(), left);
      if (part.empty()) return std::nullopt;
      out += part;
    }
    return out;
  }

  // Everything until the peer closes (or `timeout` passes).
  [[nodiscard]] std::string receive_all(milliseconds timeout) const {
    std::string out;
    const auto until = Clock::now() + timeout;
    while (Clock::now() < until) {
      const std::string part =
          receive_some(65536, std::chrono::duration_cast<milliseconds>(until - Clock::now()));
      if (part.empty()) break;
      out += part;
    }
    return out;
  }

  // The response head (through the blank line).
  [[nodiscard]] std::string receive_head(milliseconds timeout) const {
    std::string out;
    while (out.find("\r\n\r\n") == std::string::npos) {
      const std::optional<std::string> c = receive_exactly(1, timeout);
      if (!c) break;
      out += *c;
    }
    return out;
  }

 private:
  int fd_;
};

std::string http_get(int port, const std::string& path) {
  const Socket s(port);
  s.send("GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
  return s.receive_all(milliseconds(3000));
}

// The body of a 200 response; empty otherwise.
std::string http_body(int port, const std::string& path) {
  const std::string r = http_get(port, path);
  if (r.rfind("HTTP/1.1 200", 0) != 0) return {};
  const std::size_t at = r.find("\r\n\r\n");
  return at == std::string::npos ? std::string() : r.substr(at + 4);
}

// A WebSocket client: the handshake, then text messages as the server sends them (unmasked).
class WsClient {
 public:
  explicit WsClient(int port, int receive_buffer_bytes = 0) : socket_(port, receive_buffer_bytes) {
    socket_.send(
        "GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n");
    head_ = socket_.receive_head(milliseconds(3000));
  }
  [[nodiscard]] bool upgraded() const { return head_.rfind("HTTP/1.1 101", 0) == 0; }
  void send_raw(const std::string& bytes) const { socket_.send(bytes); }

  // The next text message, or nullopt when none comes within `timeout` (what has come of it
  // stays buffered for the next call).
  [[nodiscard]] std::optional<std::string> next(milliseconds timeout) {
    const auto until = Clock::now() + timeout;
    while (true) {
      if (auto m = take_frame()) {
        if (m->first == 0x1) return std::move(m->second);
        if (m->first == 0x8) return std::nullopt;  // closed
        continue;                                  // a ping (or anything else): not a snapshot
      }
      const auto left = std::chrono::duration_cast<milliseconds>(until - Clock::now());
      const std::string part = socket_.receive_some(65536, std::max(left, milliseconds(0)));
      if (part.empty()) return std::nullopt;
      buffer_ += part;
    }
  }

  // The newest of the messages that arrive within `window`.
  [[nodiscard]] std::optional<std::string> drain(milliseconds window, int* count = nullptr) {
    std::optional<std::string> last;
    const auto until = Clock::now() + window;
    while (Clock::now() < until) {
      auto m = next(std::chrono::duration_cast<milliseconds>(until - Clock::now()));
      if (!m) break;
      last = std::move(m);
      if (count != nullptr) ++*count;
    }
    return last;
  }

 private:
  // One whole frame (opcode, payload) off the front of the buffer, if it holds one.
  std::optional<std::pair<unsigned, std::string>> take_frame() {
    if (buffer_.size() < 2) return std::nullopt;
    const unsigned opcode = static_cast<unsigned char>(buffer_[0]) & 0x0fu;
    std::uint64_t len = static_cast<unsigned char>(buffer_[1]) & 0x7fu;
    std::size_t at = 2;
    if (len >= 126) {
      const std::size_t bytes = len == 126 ? 2 : 8;
      if (buffer_.size() < at + bytes) return std::nullopt;
      len = 0;
      for (std::size_t i = 0; i < bytes; ++i) {
        len = (len << 8) | static_cast<unsigned char>(buffer_[at + i]);
      }
      at += bytes;
    }
    if (buffer_.size() < at + len) return std::nullopt;
    std::pair<unsigned, std::string> out{opcode, buffer_.substr(at, static_cast<std::size_t>(len))};
    buffer_.erase(0, at + static_cast<std::size_t>(len));
    return out;
  }

  Socket socket_;
  std::string head_;
  std::string buffer_;  // received, not yet taken
};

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
  for (int frame = 0; frame < 120; ++frame) {
    server.publish(s);
    if (reader.next(milliseconds(0))) ++received;
    std::this_thread::sleep_for(milliseconds(16));
    if (auto m = reader.drain(milliseconds(1))) ++received;
  }
  EXPECT_EQ(server.published(), 120u);
  EXPECT_GT(received, 10);
  const auto last = reader.drain(milliseconds(500));
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(frame_of(*last), 120u);
  EXPECT_FALSE(http_body(server.port(), "/snapshot.json").empty());
}

TEST(ViewServer, SurvivesManyConnectsAndDisconnects) {
  ViewServer server(test_settings());
  ViewSnapshot s = sample_snapshot();
  server.publish(s);
  for (int i = 0; i < 200; ++i) {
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
  // Every client civetweb still holds goes within its timeouts; the server serves on.
  EXPECT_FALSE(http_body(server.port(), "/snapshot.json").empty());
  WsClient after(server.port());
  ASSERT_TRUE(after.upgraded());
  server.publish(s);
  const auto m = after.drain(milliseconds(500));
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(frame_of(*m), 2u);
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
  EXPECT_EQ(frame_of(*m), 2u);
}

}  // namespace
}  // namespace playmaker::app::view
