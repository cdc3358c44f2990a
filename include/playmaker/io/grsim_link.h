#pragma once
// grSim as a RobotLink (DESIGN.md §3): each frame's commands become one grSim_Packet
// (ssl-protocols.md §3, proto/grsim_packet.proto) sent by UDP to grSim's command port (20011).
// Robot-frame velocities go out as veltangent/velnormal/velangular, the kick speed as
// kickspeedx (a chip splits it at 45°), the dribbler as the spinner. grSim's vision comes back
// through SslVisionSource on 224.5.23.2:10020. Owns a socket: not copyable.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "playmaker/core/config.h"
#include "playmaker/core/log.h"
#include "playmaker/io/robot_link.h"

namespace playmaker::io {

struct GrSimConfig {
  std::string address = "127.0.0.1";  // where grSim runs (IPv4)
  int port = 20011;                   // grSim's command port
  bool team_yellow = false;           // which team the commands drive

  bool operator==(const GrSimConfig&) const = default;
};

// `address`, `port`, `team_yellow`.
void read(config::Node& node, GrSimConfig& config);

// One frame's grSim_Packet. `halt`: every robot gets zero velocity, no kick, no spinner.
[[nodiscard]] std::string encode_grsim_commands(const TeamCommands& commands, bool team_yellow,
                                                bool halt);
// The inverse (tests, a bench): nullopt, with why in `*error`, when it is not a grSim_Packet with
// commands. The team colour goes to `*team_yellow` when given.
[[nodiscard]] std::optional<TeamCommands> decode_grsim_commands(std::span<const std::uint8_t> bytes,
                                                                bool* team_yellow,
                                                                std::string* error);

struct GrSimStats {
  std::uint64_t packets_sent = 0;
  std::uint64_t send_failures = 0;
};

class GrSimLink final : public RobotLink {
 public:
  // Throws std::runtime_error when the address is not IPv4 or the socket cannot be made.
  GrSimLink(GrSimConfig config, Logger log = Logger::null());
  ~GrSimLink() override;
  GrSimLink(const GrSimLink&) = delete;
  GrSimLink& operator=(const GrSimLink&) = delete;

  void send(const TeamCommands& commands, bool halt) override;
  [[nodiscard]] const GrSimStats& stats() const { return stats_; }

 private:
  GrSimConfig config_;
  Logger log_;
  int fd_ = -1;
  GrSimStats stats_;
  bool reported_failure_ = false;
};

}  // namespace playmaker::io
