#include "playmaker/io/udp_multicast.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace playmaker::io {

void read(config::Node& n, MulticastConfig& c) {
  n.get("group", c.group);
  n.get("port", c.port, 1, 65535);
  n.get("interface", c.interface_address);
  n.get("loopback", c.loopback);
  n.get("ttl", c.ttl, 0, 255);
  n.finish();
  in_addr a{};
  if (inet_pton(AF_INET, c.group.c_str(), &a) != 1 || (ntohl(a.s_addr) >> 28) != 0xE)
    throw n.error("group", fmt::format("'{}' is not an IPv4 multicast address", c.group));
  if (!c.interface_address.empty() && inet_pton(AF_INET, c.interface_address.c_str(), &a) != 1)
    throw n.error("interface", fmt::format("'{}' is not an IPv4 address", c.interface_address));
}

namespace {

[[noreturn]] void fail(const MulticastConfig& c, const char* what, int err) {
  throw std::runtime_error(
      fmt::format("udp multicast {}:{}: {}: {}", c.group, c.port, what, std::strerror(err)));
}

in_addr parse_addr(const MulticastConfig& c, const std::string& text, const char* what) {
  in_addr a{};
  if (text.empty()) {
    a.s_addr = htonl(INADDR_ANY);
  } else if (inet_pton(AF_INET, text.c_str(), &a) != 1) {
    throw std::runtime_error(fmt::format("udp multicast {}:{}: {} '{}' is not an IPv4 address",
                                         c.group, c.port, what, text));
  }
  return a;
}

}  // namespace

UdpMulticastReceiver::UdpMulticastReceiver(const MulticastConfig& config) : config_(config) {
  const in_addr group = parse_addr(config_, config_.group, "group");
  const in_addr iface = parse_addr(config_, config_.interface_address, "interface");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail(config_, "socket", errno);
  const int one = 1;
  // Several listeners on one host (the controller, a log recorder, tests) share the port.
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
  const int rcvbuf = 1 << 20;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(config_.port));
  addr.sin_addr = group;  // bound to the group: only its datagrams arrive on this socket
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    const int err = errno;
    ::close(fd_);
    fail(config_, "bind", err);
  }
  ip_mreq mreq{};
  mreq.imr_multiaddr = group;
  mreq.imr_interface = iface;
  if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) != 0) {
    const int err = errno;
    ::close(fd_);
    fail(config_, "join", err);
  }
}

UdpMulticastReceiver::~UdpMulticastReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

UdpMulticastReceiver::UdpMulticastReceiver(UdpMulticastReceiver&& o) noexcept
    : config_(std::move(o.config_)), fd_(std::exchange(o.fd_, -1)), errors_(o.errors_) {}

UdpMulticastReceiver& UdpMulticastReceiver::operator=(UdpMulticastReceiver&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    config_ = std::move(o.config_);
    fd_ = std::exchange(o.fd_, -1);
    errors_ = o.errors_;
  }
  return *this;
}

std::optional<ReceiveResult> UdpMulticastReceiver::receive(std::span<std::uint8_t> buffer) {
  if (fd_ < 0) return std::nullopt;
  // MSG_TRUNC: the return value is the datagram's real length even when it did not fit.
  const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT | MSG_TRUNC);
  if (n < 0) {
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) ++errors_;
    return std::nullopt;
  }
  ReceiveResult r;
  r.size = static_cast<std::size_t>(n);
  r.truncated = r.size > buffer.size();
  return r;
}

UdpMulticastSender::UdpMulticastSender(const MulticastConfig& config) : config_(config) {
  parse_addr(config_, config_.group, "group");
  const in_addr iface = parse_addr(config_, config_.interface_address, "interface");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail(config_, "socket", errno);
  const unsigned char loop = config_.loopback ? 1 : 0;
  const unsigned char ttl = static_cast<unsigned char>(config_.ttl);
  ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
  if (!config_.interface_address.empty() &&
      ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &iface, sizeof iface) != 0) {
    const int err = errno;
    ::close(fd_);
    fail(config_, "multicast interface", err);
  }
}

UdpMulticastSender::~UdpMulticastSender() {
  if (fd_ >= 0) ::close(fd_);
}

UdpMulticastSender::UdpMulticastSender(UdpMulticastSender&& o) noexcept
    : config_(std::move(o.config_)), fd_(std::exchange(o.fd_, -1)) {}

UdpMulticastSender& UdpMulticastSender::operator=(UdpMulticastSender&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    config_ = std::move(o.config_);
    fd_ = std::exchange(o.fd_, -1);
  }
  return *this;
}

bool UdpMulticastSender::send(std::span<const std::uint8_t> bytes) {
  if (fd_ < 0) return false;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(config_.port));
  if (inet_pton(AF_INET, config_.group.c_str(), &addr.sin_addr) != 1) return false;
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT,
                             reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  return n == static_cast<ssize_t>(bytes.size());
}

}  // namespace playmaker::io
