#pragma once
// UDP multicast on IPv4: a non-blocking receiver that joins a group (SSL-Vision 224.5.23.2:10006,
// the game controller 224.5.23.1:10003) and a sender (tests, publishing). Linux sockets.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "playmaker/core/clock.h"
#include "playmaker/core/config.h"
#include "playmaker/core/log.h"

namespace playmaker::io {

struct MulticastConfig {
  std::string group = "224.5.23.2";
  int port = 10006;
  // The local interface's IPv4 address to join on (and send from); empty: the kernel's choice.
  // Tests use "127.0.0.1" so that nothing leaves the machine.
  std::string interface_address;
  bool loopback = true;  // a sender's packets are also delivered to receivers on this host
  int ttl = 1;
  // Receivers only. The IPv4 addresses of the senders whose datagrams are taken (the SSL-Vision
  // or game-controller host); empty: any sender. A datagram from another sender is dropped,
  // counted and reported once per sender: on a shared field network a team's test tool or a
  // second vision server must not steer our robots.
  std::vector<std::string> allowed_sources;
  // Receivers only. After this long without a datagram the group is left and joined again (a
  // re-plugged cable, a switch that forgot the membership), at most once per this interval, from
  // within receive(), never blocking. 0: never. Seconds on the receiver's clock.
  double rejoin_after_s = 2.0;

  bool operator==(const MulticastConfig&) const = default;
};

// `group`, `port`, `interface`, `loopback`, `ttl`, `allowed_sources`, `rejoin_after_s`.
void read(config::Node& node, MulticastConfig& config);

// Logs a loud warning when `config` names no interface: multicast is then joined on the kernel's
// default interface (the default route's), which at a competition is often not the field network,
// and nothing arrives. `what` names the stream ("SSL-Vision"), `key` the setting to fill in
// ("ssl_vision.network.interface"). Called by the io sources' constructors.
void warn_if_default_interface(const MulticastConfig& config, const Logger& log,
                               std::string_view component, std::string_view what,
                               std::string_view key);

// "a.b.c.d" of an IPv4 address in host byte order.
[[nodiscard]] std::string ipv4_text(std::uint32_t address);

struct ReceiveResult {
  std::size_t size = 0;           // bytes of the datagram (may exceed the buffer: see truncated)
  bool truncated = false;         // the datagram was longer than the buffer; the rest is lost
  std::uint32_t source_ipv4 = 0;  // the sender's address, host byte order
  // The sender is not in allowed_sources: the datagram was counted (foreign()) and reported by
  // the receiver, and its bytes must be ignored (size is 0).
  bool foreign = false;
};

struct MulticastReceiverStats {
  std::uint64_t errors = 0;           // socket errors on receive
  std::uint64_t foreign = 0;          // datagrams dropped: their sender is not allowed
  std::uint64_t rejoins = 0;          // the group left and joined again after silence
  std::uint64_t rejoin_failures = 0;  // a re-join the system refused (tried again later)

  bool operator==(const MulticastReceiverStats&) const = default;
};

// Owns a socket. Movable, not copyable. `clock`, when given, must outlive it.
class UdpMulticastReceiver {
 public:
  // Throws std::runtime_error naming the group, port and the system's reason when the socket
  // cannot be opened, bound or joined (a load-time error). `clock` times the silence after which
  // the group is re-joined (nullptr: never re-join); `log` reports foreign senders and re-joins
  // under `component`.
  explicit UdpMulticastReceiver(const MulticastConfig& config, const Clock* clock = nullptr,
                                Logger log = Logger::null(),
                                std::string component = "io.multicast");
  ~UdpMulticastReceiver();
  UdpMulticastReceiver(UdpMulticastReceiver&& other) noexcept;
  UdpMulticastReceiver& operator=(UdpMulticastReceiver&& other) noexcept;
  UdpMulticastReceiver(const UdpMulticastReceiver&) = delete;
  UdpMulticastReceiver& operator=(const UdpMulticastReceiver&) = delete;

  // The next waiting datagram into `buffer`, or nullopt at once when there is none (or on a
  // socket error, counted in errors()). A datagram from a sender that is not allowed comes back
  // with `foreign` set and must be skipped. When nothing is waiting and the group has been
  // silent for rejoin_after_s, it is re-joined first. Never blocks.
  [[nodiscard]] std::optional<ReceiveResult> receive(std::span<std::uint8_t> buffer);
  [[nodiscard]] std::uint64_t errors() const { return stats_.errors; }
  [[nodiscard]] const MulticastReceiverStats& stats() const { return stats_; }
  [[nodiscard]] const MulticastConfig& config() const { return config_; }

 private:
  [[nodiscard]] bool allowed(std::uint32_t source_ipv4) const;
  void report_foreign(std::uint32_t source_ipv4);
  void rejoin_if_silent();
  [[nodiscard]] std::string where() const;

  MulticastConfig config_;
  const Clock* clock_ = nullptr;
  Logger log_;
  std::string component_;
  int fd_ = -1;
  std::uint32_t group_ipv4_ = 0;             // network byte order, as the socket options take it
  std::uint32_t interface_ipv4_ = 0;         // network byte order; INADDR_ANY: the kernel's choice
  std::vector<std::uint32_t> allowed_ipv4_;  // host byte order
  std::vector<std::uint32_t> foreign_seen_;  // senders already reported (bounded)
  bool foreign_overflow_reported_ = false;
  double last_datagram_s_ = 0.0;
  double last_rejoin_s_ = 0.0;
  std::uint64_t rejoins_in_silence_ = 0;
  MulticastReceiverStats stats_;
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
