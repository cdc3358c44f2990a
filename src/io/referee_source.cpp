#include "playmaker/io/referee_source.h"

#include <algorithm>
#include <array>
#include <cctype>

#include "playmaker/io/referee_codec.h"

namespace playmaker::io {

void read(config::Node& n, GameControllerConfig& c) {
  if (auto net = n.child("network")) read(*net, c.network);
  n.get("max_packets_per_poll", c.max_packets_per_poll, 1, 10000);
  n.get("team_name", c.team_name);
  n.finish();
}

namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool same_name(std::string_view a, std::string_view b) {
  a = trimmed(a);
  b = trimmed(b);
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace

bool names_our_team(const RefereeMessage& m, std::string_view team_name) {
  if (trimmed(team_name).empty()) return true;
  return same_name(m.blue_team_name, team_name) || same_name(m.yellow_team_name, team_name);
}

GameControllerRefereeSource::GameControllerRefereeSource(GameControllerConfig config,
                                                         const Clock& clock, Logger log)
    : config_(std::move(config)),
      clock_(&clock),
      log_(std::move(log)),
      receiver_(config_.network, &clock, log_, "io.referee"),
      // A Referee message is a few hundred bytes; game events make it longer, never 64 KiB.
      buffer_(65536) {
  warn_if_default_interface(config_.network, log_, "io.referee", "game controller",
                            "referee.game_controller.network.interface");
  if (trimmed(config_.team_name).empty())
    log_.warn("io.referee",
              "referee.game_controller.team_name is empty: referee messages for any teams are "
              "obeyed, also those of another field's game controller on the same network");
}

void GameControllerRefereeSource::sync_network_stats() {
  const MulticastReceiverStats& net = receiver_.stats();
  if (net.errors != socket_errors_seen_) {
    stats_.failures += net.errors - socket_errors_seen_;
    socket_errors_seen_ = net.errors;
  }
  stats_.foreign_senders = net.foreign;
  stats_.rejoins = net.rejoins;
}

void GameControllerRefereeSource::poll(RefereeInput* out) {
  for (int i = 0; i < config_.max_packets_per_poll; ++i) {
    const std::optional<ReceiveResult> r = receiver_.receive(buffer_);
    if (!r) break;
    if (r->foreign) continue;  // counted and reported by the receiver
    std::string error;
    std::optional<RefereeMessage> m;
    if (r->truncated) {
      error = "datagram longer than the buffer";
    } else {
      m = decode_referee(std::span(buffer_.data(), r->size), clock_->now_s(), &error);
    }
    if (!m) {
      ++stats_.malformed;
      // The first few are worth reading; a flood is not.
      if (stats_.malformed <= 5 || stats_.malformed % 100 == 0)
        log_.warn("io.referee", "{}:{}: dropped a bad referee packet ({} so far): {}",
                  config_.network.group, config_.network.port, stats_.malformed, error);
      continue;
    }
    if (!names_our_team(*m, config_.team_name)) {
      // Another field's game controller on a shared network, or a mistyped team_name: either
      // way its commands are not for us. One line per pair of names.
      ++stats_.foreign_teams;
      std::pair<std::string, std::string> names{m->blue_team_name, m->yellow_team_name};
      if (std::find(foreign_teams_seen_.begin(), foreign_teams_seen_.end(), names) ==
              foreign_teams_seen_.end() &&
          foreign_teams_seen_.size() < 32) {
        log_.error("io.referee",
                   "{}:{}: ignoring referee messages for blue '{}' and yellow '{}': neither is "
                   "our team_name '{}' (reported once per pair of names; counted)",
                   config_.network.group, config_.network.port, names.first, names.second,
                   config_.team_name);
        foreign_teams_seen_.push_back(std::move(names));
      }
      continue;
    }
    ++stats_.received;
    out->messages.push_back(std::move(*m));
  }
  sync_network_stats();
}

void read(config::Node& n, SerialRefereeConfig& c) {
  n.get("device", c.device);
  n.get("baud", c.baud);
  n.get("reopen_interval_s", c.reopen_interval_s, 0.01, 60.0);
  n.finish();
  if (!is_supported_baud(c.baud)) throw n.error("baud", "not a standard serial baud rate");
}

SerialRefereeSource::SerialRefereeSource(SerialRefereeConfig config, const Clock& clock, Logger log)
    : config_(std::move(config)), clock_(&clock), log_(std::move(log)) {}

void SerialRefereeSource::try_open() {
  next_open_s_ = clock_->now_s() + config_.reopen_interval_s;
  std::string error;
  if (port_.open(config_.device, config_.baud, &error)) {
    if (ever_opened_) {
      ++stats_.reopens;
      log_.warn("io.referee", "serial referee {} is back", config_.device);
    } else {
      log_.info("io.referee", "serial referee {} open at {} baud", config_.device, config_.baud);
    }
    ever_opened_ = true;
    reported_down_ = false;
    return;
  }
  if (!reported_down_)
    log_.error("io.referee", "cannot open serial referee {}; retrying every {} s", error,
               config_.reopen_interval_s);
  reported_down_ = true;
}

void SerialRefereeSource::poll(RefereeInput* out) {
  if (config_.device.empty()) return;
  if (!port_.is_open()) {
    if (clock_->now_s() < next_open_s_) return;
    try_open();
    if (!port_.is_open()) return;
  }
  // 9600 baud is under 1000 characters a second: a few reads drain a frame's worth.
  std::array<std::uint8_t, 256> chunk{};
  for (int i = 0; i < 16; ++i) {
    std::string error;
    const long n = port_.read(chunk, &error);
    if (n < 0) {
      ++stats_.failures;
      log_.error("io.referee", "serial referee lost: {}", error);
      port_.close();
      reported_down_ = false;
      next_open_s_ = clock_->now_s() + config_.reopen_interval_s;
      return;
    }
    if (n == 0) return;
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k)
      out->legacy.push_back(static_cast<char>(chunk[k]));
    stats_.received += static_cast<std::uint64_t>(n);
    if (n < static_cast<long>(chunk.size())) return;
  }
}

}  // namespace playmaker::io
