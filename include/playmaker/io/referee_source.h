#pragma once
// The referee seam (DESIGN.md §3): sources polled once a frame, never blocking, each appending
// what arrived since the last poll. Outside input is untrusted: a bad packet or line is counted,
// reported, and dropped; the loop goes on.
//   GameControllerRefereeSource  the game controller's protobuf multicast (224.5.23.1:10003)
//   SerialRefereeSource          the legacy serial referee box: characters at 9600 baud 8N1,
//                                 a lost port reopened like the radio's
//   ConsoleRefereeSource          (console_referee.h) commands typed on stdin

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "playmaker/core/clock.h"
#include "playmaker/core/config.h"
#include "playmaker/core/log.h"
#include "playmaker/core/referee.h"
#include "playmaker/io/serial_port.h"
#include "playmaker/io/udp_multicast.h"

namespace playmaker::io {

// What the referee sources delivered for one frame.
struct RefereeInput {
  std::vector<RefereeMessage> messages;
  std::vector<char> legacy;  // legacy referee characters, in arrival order

  void clear() {
    messages.clear();
    legacy.clear();
  }
};

struct RefereeSourceStats {
  std::uint64_t received = 0;   // messages or characters delivered
  std::uint64_t malformed = 0;  // packets or lines dropped as bad
  std::uint64_t failures = 0;   // socket errors, a lost port
  std::uint64_t reopens = 0;    // successful re-opens after a failure
  // Network sources only:
  std::uint64_t foreign_senders = 0;  // datagrams from a sender not in allowed_sources, dropped
  std::uint64_t foreign_teams = 0;    // messages whose team names do not include ours, ignored
  std::uint64_t rejoins = 0;          // multicast group re-joined after silence
};

class RefereeSource {
 public:
  virtual ~RefereeSource() = default;
  // Appends what arrived since the last call to `*out`. Never blocks, never throws.
  virtual void poll(RefereeInput* out) = 0;
  [[nodiscard]] virtual const RefereeSourceStats& stats() const = 0;
  [[nodiscard]] virtual std::string_view name() const = 0;
};

// The game controller's referee multicast, 224.5.23.1:10003.
[[nodiscard]] inline MulticastConfig game_controller_network() {
  MulticastConfig c;
  c.group = "224.5.23.1";
  c.port = 10003;
  return c;
}

struct GameControllerConfig {
  MulticastConfig network = game_controller_network();
  int max_packets_per_poll = 64;  // the game controller sends a few per second
  // Our team's name as the game controller knows it (TeamInfo.name). A message that names
  // neither team so (another field's game controller on a shared network) is reported once per
  // pair of names and ignored. Compared ignoring case and surrounding blanks. Empty: any.
  std::string team_name;

  bool operator==(const GameControllerConfig&) const = default;
};

// `network: {group, port, interface, allowed_sources, rejoin_after_s, ...}`,
// `max_packets_per_poll`, `team_name`.
void read(config::Node& node, GameControllerConfig& config);

// True when `message` names `team_name` as blue or as yellow (ignoring case and surrounding
// blanks), or when `team_name` is empty.
[[nodiscard]] bool names_our_team(const RefereeMessage& message, std::string_view team_name);

// Owns the socket; not copyable. `clock` stamps the messages and must outlive the source.
class GameControllerRefereeSource final : public RefereeSource {
 public:
  // Throws std::runtime_error when the socket cannot be set up (a load-time error). Warns loudly
  // when the config names no network interface.
  GameControllerRefereeSource(GameControllerConfig config, const Clock& clock,
                              Logger log = Logger::null());

  void poll(RefereeInput* out) override;
  [[nodiscard]] const RefereeSourceStats& stats() const override { return stats_; }
  [[nodiscard]] std::string_view name() const override { return "game controller"; }

 private:
  GameControllerConfig config_;
  const Clock* clock_;
  Logger log_;
  UdpMulticastReceiver receiver_;
  void sync_network_stats();

  std::vector<std::uint8_t> buffer_;
  RefereeSourceStats stats_;
  std::uint64_t socket_errors_seen_ = 0;
  std::vector<std::pair<std::string, std::string>> foreign_teams_seen_;  // reported (bounded)
};

struct SerialRefereeConfig {
  std::string device;  // e.g. /dev/ttyS0; empty: no serial referee box
  int baud = 9600;     // the legacy box's rate (8N1, no flow control)
  double reopen_interval_s = 1.0;

  bool operator==(const SerialRefereeConfig&) const = default;
};

// `device`, `baud`, `reopen_interval_s`.
void read(config::Node& node, SerialRefereeConfig& config);

// Owns the port; not copyable. A port that fails is closed, reported once and tried again every
// reopen_interval_s (the first open is tried at the first poll, never in the constructor).
class SerialRefereeSource final : public RefereeSource {
 public:
  SerialRefereeSource(SerialRefereeConfig config, const Clock& clock, Logger log = Logger::null());

  void poll(RefereeInput* out) override;
  [[nodiscard]] const RefereeSourceStats& stats() const override { return stats_; }
  [[nodiscard]] std::string_view name() const override { return "serial referee"; }
  [[nodiscard]] bool connected() const { return port_.is_open(); }

 private:
  void try_open();

  SerialRefereeConfig config_;
  const Clock* clock_;
  Logger log_;
  SerialPort port_;
  double next_open_s_ = 0.0;
  bool reported_down_ = false;
  bool ever_opened_ = false;
  RefereeSourceStats stats_;
};

}  // namespace playmaker::io
