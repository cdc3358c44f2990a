#include "playmaker/io/udp_multicast.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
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
  n.get("allowed_sources", c.allowed_sources);
  n.get("rejoin_after_s", c.rejoin_after_s, 0.0, 3600.0);
  n.finish();
  in_addr a{};
  if (inet_pton(AF_INET, c.group.c_str(), &a) != 1 || (ntohl(a.s_addr) >> 28) != 0xE)
    throw n.error("group", fmt::format("'{}' is not an IPv4 multicast address", c.group));
  if (!c.interface_address.empty() && inet_pton(AF_INET, c.interface_address.c_str(), &a) != 1)
    throw n.error("interface", fmt::format("'{}' is not an IPv4 address", c.interface_address));
  for (const std::string& source : c.allowed_sources) {
    if (inet_pton(AF_INET, source.c_str(), &a) != 1)
      throw n.error("allowed_sources", fmt::format("'{}' is not an IPv4 address", source));
  }
}

void warn_if_default_interface(const MulticastConfig& c, const Logger& log,
                               std::string_view component, std::string_view what,
                               std::string_view key) {
  if (!c.interface_address.empty()) return;
  log.warn(component,
           "!!! {} {}:{}: no network interface is configured: the multicast group is joined on "
           "the kernel's default interface (the one of the default route), which at a "
           "competition is often not the field network, and then nothing arrives. Set {} to "
           "this machine's IPv4 address on the {} network (ip -4 addr shows it).",
           what, c.group, c.port, key, what);
}

std::string ipv4_text(std::uint32_t address) {
  in_addr a{};
  a.s_addr = htonl(address);
  char text[INET_ADDRSTRLEN] = {};
  if (inet_ntop(AF_INET, &a, text, sizeof text) == nullptr) return "?";
  return text;
}

namespace {

// How many distinct foreign senders are reported one by one; after that, one line says that
// more are not named (a flood from spoofed addresses must not flood the log).
constexpr std::size_t kMaxForeignReported = 32;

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

UdpMulticastReceiver::UdpMulticastReceiver(const MulticastConfig& config, const Clock* clock,
                                           Logger log, std::string component)
    : config_(config), clock_(clock), log_(std::move(log)), component_(std::move(component)) {
  const in_addr group = parse_addr(config_, config_.group, "group");
  const in_addr iface = parse_addr(config_, config_.interface_address, "interface");
  group_ipv4_ = group.s_addr;
  interface_ipv4_ = iface.s_addr;
  for (const std::string& source : config_.allowed_sources)
    allowed_ipv4_.push_back(ntohl(parse_addr(config_, source, "allowed source").s_addr));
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
  if (clock_) last_datagram_s_ = last_rejoin_s_ = clock_->now_s();
}

UdpMulticastReceiver::~UdpMulticastReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

UdpMulticastReceiver::UdpMulticastReceiver(UdpMulticastReceiver&& o) noexcept
    : config_(std::move(o.config_)),
      clock_(o.clock_),
      log_(std::move(o.log_)),
      component_(std::move(o.component_)),
      fd_(std::exchange(o.fd_, -1)),
      group_ipv4_(o.group_ipv4_),
      interface_ipv4_(o.interface_ipv4_),
      allowed_ipv4_(std::move(o.allowed_ipv4_)),
      foreign_seen_(std::move(o.foreign_seen_)),
      foreign_overflow_reported_(o.foreign_overflow_reported_),
      last_datagram_s_(o.last_datagram_s_),
      last_rejoin_s_(o.last_rejoin_s_),
      rejoins_in_silence_(o.rejoins_in_silence_),
      stats_(o.stats_) {}

UdpMulticastReceiver& UdpMulticastReceiver::operator=(UdpMulticastReceiver&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    config_ = std::move(o.config_);
    clock_ = o.clock_;
    log_ = std::move(o.log_);
    component_ = std::move(o.component_);
    fd_ = std::exchange(o.fd_, -1);
    group_ipv4_ = o.group_ipv4_;
    interface_ipv4_ = o.interface_ipv4_;
    allowed_ipv4_ = std::move(o.allowed_ipv4_);
    foreign_seen_ = std::move(o.foreign_seen_);
    foreign_overflow_reported_ = o.foreign_overflow_reported_;
    last_datagram_s_ = o.last_datagram_s_;
    last_rejoin_s_ = o.last_rejoin_s_;
    rejoins_in_silence_ = o.rejoins_in_silence_;
    stats_ = o.stats_;
  }
  return *this;
}

std::string UdpMulticastReceiver::where() const {
  return fmt::format("{}:{}", config_.group, config_.port);
}

bool UdpMulticastReceiver::allowed(std::uint32_t source_ipv4) const {
  return allowed_ipv4_.empty() ||
         std::find(allowed_ipv4_.begin(), allowed_ipv4_.end(), source_ipv4) != allowed_ipv4_.end();
}

void UdpMulticastReceiver::report_foreign(std::uint32_t source_ipv4) {
  if (std::find(foreign_seen_.begin(), foreign_seen_.end(), source_ipv4) != foreign_seen_.end())
    return;
  if (foreign_seen_.size() >= kMaxForeignReported) {
    if (!foreign_overflow_reported_)
      log_.warn(component_,
                "{}: more than {} senders not in allowed_sources; the rest are dropped and "
                "counted without naming them",
                where(), kMaxForeignReported);
    foreign_overflow_reported_ = true;
    return;
  }
  foreign_seen_.push_back(source_ipv4);
  log_.warn(component_,
            "{}: dropping datagrams from {}, which is not in allowed_sources (reported once per "
            "sender; counted)",
            where(), ipv4_text(source_ipv4));
}

void UdpMulticastReceiver::rejoin_if_silent() {
  if (clock_ == nullptr || !(config_.rejoin_after_s > 0.0) || fd_ < 0) return;
  const double now_s = clock_->now_s();
  if (now_s - last_datagram_s_ < config_.rejoin_after_s ||
      now_s - last_rejoin_s_ < config_.rejoin_after_s)
    return;
  last_rejoin_s_ = now_s;
  ip_mreq mreq{};
  mreq.imr_multiaddr.s_addr = group_ipv4_;
  mreq.imr_interface.s_addr = interface_ipv4_;
  // Leaving fails when the kernel already dropped the membership (the interface went away):
  // that is the case this is for, so only the join's result counts. Both are non-blocking.
  ::setsockopt(fd_, IPPROTO_IP, IP_DROP_MEMBERSHIP, &mreq, sizeof mreq);
  if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) != 0) {
    const int err = errno;
    ++stats_.rejoin_failures;
    if (stats_.rejoin_failures == 1 || stats_.rejoin_failures % 100 == 0)
      log_.warn(component_, "{}: re-joining after {:.1f} s of silence failed ({} so far): {}",
                where(), now_s - last_datagram_s_, stats_.rejoin_failures, std::strerror(err));
    return;
  }
  ++stats_.rejoins;
  ++rejoins_in_silence_;
  // The first re-join of a silence, then at 10, 100, ...: a source that is simply off (no
  // referee before the game) does not fill the log.
  std::uint64_t k = rejoins_in_silence_;
  while (k % 10 == 0) k /= 10;
  if (k == 1)
    log_.warn(component_,
              "{}: nothing received for {:.1f} s: left and re-joined the group ({} "
              "time(s) in this silence)",
              where(), now_s - last_datagram_s_, rejoins_in_silence_);
}

std::optional<ReceiveResult> UdpMulticastReceiver::receive(std::span<std::uint8_t> buffer) {
  if (fd_ < 0) return std::nullopt;
  sockaddr_in from{};
  socklen_t from_len = sizeof from;
  // MSG_TRUNC: the return value is the datagram's real length even when it did not fit.
  const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT | MSG_TRUNC,
                               reinterpret_cast<sockaddr*>(&from), &from_len);
  if (n < 0) {
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) ++stats_.errors;
    rejoin_if_silent();
    return std::nullopt;
  }
  ReceiveResult r;
  r.source_ipv4 = from.sin_family == AF_INET ? ntohl(from.sin_addr.s_addr) : 0;
  if (!allowed(r.source_ipv4)) {
    ++stats_.foreign;
    report_foreign(r.source_ipv4);
    r.foreign = true;
    return r;
  }
  if (clock_) {
    const double now_s = clock_->now_s();
    if (rejoins_in_silence_ > 0)
      log_.info(component_, "{}: datagrams again after {:.1f} s", where(),
                now_s - last_datagram_s_);
    last_datagram_s_ = now_s;
  }
  rejoins_in_silence_ = 0;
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
