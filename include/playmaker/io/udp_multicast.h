#pragma once
// UDP multicast on IPv4: a non-blocking receiver that joins a group (SSL-Vision 224.5.23.2:10006,
// the game controller 224.5.23.1:10003) and a sender (tests, publishing). Linux sockets.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "playmaker/core/config.h"

namespace playmaker::io {

struct MulticastConfig {
  std::string group = "224.5.23.2";
  int port = 10006;
  // The local interface's IPv4 address to join on (and send from); empty: the kernel's choice.
  // Tests use "127.0.0.1" so that nothing leaves the machine.
  std::string interface_address;
  bool loopback = true;  // a sender's packets are also delivered to receivers on this host
  int ttl = 1;

  bool operator==(const MulticastConfig&) const = default;
};

// `group`, `port`, `interface`, `loopback`, `ttl`.
void read(config::Node& node, MulticastConfig& config);

struct ReceiveResult {
  std::size_t size = 0;    // bytes of the datagram (may exceed the buffer: see truncated)
  bool truncated = false;  // the datagram was longer than the buffer; the rest is lost
};

// Owns a socket. Movable, not copyable.
class UdpMulticastReceiver {
 public:
  // Throws std::runtime_error naming the group, port and the system's reason when the socket
  // cannot be opened, bound or joined (a load-time error).
  explicit UdpMulticastReceiver(const MulticastConfig& config);
  ~UdpMulticastReceiver();
  UdpMulticastReceiver(UdpMulticastReceiver&& other) noexcept;
  UdpMulticastReceiver& operator=(UdpMulticastReceiver&& other) noexcept;
  UdpMulticastReceiver(const UdpMulticastReceiver&) = delete;
  UdpMulticastReceiver& operator=(const UdpMulticastReceiver&) = delete;

  // The next waiting datagram into `buffer`, or nullopt at once when there is none (or on a
  // socket error, counted in errors()). Never blocks.
  [[nodiscard]] std::optional<ReceiveResult> receive(std::span<std::uint8_t> buffer);
  [[nodiscard]] std::uint64_t errors() const { return errors_; }
  [[nodiscard]] const MulticastConfig& config() const { return config_; }

 private:
  MulticastConfig config_;
  int fd_ = -1;
  std::uint64_t errors_ = 0;
};

class UdpMulticastSender {
 public:
  explicit UdpMulticastSender(const MulticastConfig& config);
  ~UdpMulticastSender();
  UdpMulticastSender(UdpMulticastSender&& other) noexcept;
  UdpMulticastSender& operator=(UdpMulticastSender&& other) noexcept;
  UdpMulticastSender(const UdpMulticastSender&) = delete;
  UdpMulticastSender& operator=(const UdpMulticastSender&) = delete;

  // False when the datagram was not sent (non-blocking; never throws).
  bool send(std::span<const std::uint8_t> bytes);
  bool send(std::string_view bytes) {
    return send(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  }

 private:
  MulticastConfig config_;
  int fd_ = -1;
};

}  // namespace playmaker::io
