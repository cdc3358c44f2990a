#pragma once
// A test's side of the live view's server, over real sockets on loopback: a TCP connection, HTTP
// GET, and a WebSocket client (the handshake, then the server's text frames). Shared by the
// server's tests (view_server_test.cpp) and the black-box test of `playmaker run --view`
// (tests/safety/competition_view_test.cpp). Header-only: no library of the controller.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace playmaker::testing_ws {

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

inline std::string http_get(int port, const std::string& path) {
  const Socket s(port);
  s.send("GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
  return s.receive_all(milliseconds(3000));
}

// The body of a 200 response; empty otherwise.
inline std::string http_body(int port, const std::string& path) {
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

// A client's text frame, masked as the protocol asks of clients (the mask is zero: the payload
// goes as it is).
inline std::string masked_text(const std::string& text) {
  std::string frame = "\x81";
  frame += static_cast<char>(0x80 | text.size());  // short messages only (< 126 bytes)
  frame += std::string(4, '\0');
  return frame + text;
}

}  // namespace playmaker::testing_ws
