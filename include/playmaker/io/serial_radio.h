#pragma once
// The radio link over a serial transmitter. A port that fails or vanishes (a USB transmitter
// pulled out) is closed, reported once, and reopened every `reopen_interval_s` until it is back;
// the loop never waits for it. Not copyable (owns the port).
//
// The wire never carries a torn packet: when the driver's buffer takes only part of a frame, the
// rest of the packet it cut is kept and written first next frame, before that frame's packets.
// The whole packets that did not go out are replaced by the next frame's (fresher) ones, never
// left to pile up; the newest frame, a halt frame included, always goes out once the port takes
// bytes again.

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
  std::uint64_t frames_sent = 0;      // every byte of the frame written at once
  std::uint64_t frames_partial = 0;   // the driver took part of the frame; the rest follows
  std::uint64_t frames_replaced = 0;  // whole packets left over from a busy frame, replaced
  std::uint64_t frames_dropped = 0;   // the port was closed (unplugged): nothing to send on
  std::uint64_t failures = 0;         // the port failed (and was closed)
  std::uint64_t reopens = 0;          // successful re-opens after a failure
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
  [[nodiscard]] std::size_t packet_size() const;
  void lost_port(const std::string& error);

  std::vector<std::uint8_t> buffer_;   // this frame's bytes (the last torn packet's rest first)
  std::vector<std::uint8_t> pending_;  // what the port did not take yet
  std::size_t torn_ = 0;  // bytes at the front of pending_ that finish a packet already started
  RadioStats stats_;
};

}  // namespace playmaker::io
