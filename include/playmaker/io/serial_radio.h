#pragma once
// The radio link over a serial transmitter. A port that fails or vanishes (a USB transmitter
// pulled out) is closed, reported once, and reopened every `reopen_interval_s` until it is back;
// the loop never waits for it. Not copyable (owns the port).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "playmaker/core/clock.h"
#include "playmaker/core/config.h"
#include "playmaker/core/log.h"
#include "playmaker/io/radio_packet.h"
#include "playmaker/io/robot_link.h"
#include "playmaker/io/serial_port.h"

namespace playmaker::io {

struct RadioConfig {
  std::string device = "/dev/ttyUSB0";
  int baud = 115200;  // 12-byte packets x 5 robots take 5.2 ms at this rate
  RadioProtocol protocol = RadioProtocol::kPlaymaker;
  double reopen_interval_s = 0.5;  // how often a lost port is tried again

  bool operator==(const RadioConfig&) const = default;
};

void read(config::Node& node, RadioConfig& radio);

struct RadioStats {
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_dropped = 0;  // port busy or closed
  std::uint64_t failures = 0;        // the port failed (and was closed)
  std::uint64_t reopens = 0;         // successful re-opens after a failure
};

class SerialRadioLink final : public RobotLink {
 public:
  SerialRadioLink(RadioConfig config, const Clock& clock, Logger log);
  SerialRadioLink(const SerialRadioLink&) = delete;
  SerialRadioLink& operator=(const SerialRadioLink&) = delete;

  void send(const TeamCommands& commands, bool halt) override;

  [[nodiscard]] bool connected() const { return port_.is_open(); }
  [[nodiscard]] const RadioStats& stats() const { return stats_; }

 private:
  void try_open();

  RadioConfig config_;
  const Clock& clock_;
  Logger log_;
  SerialPort port_;
  double next_open_s_ = 0.0;
  bool reported_down_ = false;
  bool ever_opened_ = false;
  std::array<std::uint8_t, 16> sequence_{};
  std::vector<std::uint8_t> buffer_;
  RadioStats stats_;
};

}  // namespace playmaker::io
