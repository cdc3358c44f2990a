#include "playmaker/io/serial_radio.h"

namespace playmaker::io {

void read(config::Node& n, RadioConfig& r) {
  n.get("device", r.device);
  n.get("baud", r.baud);
  n.get_enum(
      "protocol", r.protocol,
      {{"playmaker", RadioProtocol::kPlaymaker}, {"cmdragons2002", RadioProtocol::kCmdragons2002}});
  n.get("reopen_interval_s", r.reopen_interval_s, 0.01, 60.0);
  n.finish();
  if (!is_supported_baud(r.baud)) throw n.error("baud", "not a standard serial baud rate");
}

SerialRadioLink::SerialRadioLink(RadioConfig config, const Clock& clock, Logger log)
    : config_(std::move(config)), clock_(clock), log_(std::move(log)) {
  buffer_.reserve(16 * kPacketSize);
  try_open();
}

void SerialRadioLink::try_open() {
  next_open_s_ = clock_.now_s() + config_.reopen_interval_s;
  std::string error;
  if (port_.open(config_.device, config_.baud, &error)) {
    if (ever_opened_) {
      ++stats_.reopens;
      log_.warn("radio", "{} is back", config_.device);
    } else {
      log_.info("radio", "{} open at {} baud", config_.device, config_.baud);
    }
    ever_opened_ = true;
    reported_down_ = false;
    return;
  }
  // Report a lost port once, not every half second while it stays away.
  if (!reported_down_)
    log_.error("radio", "cannot open {}; retrying every {} s", error, config_.reopen_interval_s);
  reported_down_ = true;
}

void SerialRadioLink::send(const TeamCommands& commands, bool halt) {
  if (!port_.is_open()) {
    if (clock_.now_s() >= next_open_s_) try_open();
    if (!port_.is_open()) {
      ++stats_.frames_dropped;
      return;
    }
  }
  buffer_.clear();
  for (const RobotCommand& c : commands.robots) {
    if (c.id < 0 || c.id > 15) continue;
    if (config_.protocol == RadioProtocol::kPlaymaker) {
      encode_packet(c, sequence_[c.id]++, halt, &buffer_);
    } else {
      encode_cmdragons_packet(c, halt, &buffer_);
    }
  }
  std::string error;
  switch (port_.write(buffer_, &error)) {
    case SerialPort::WriteStatus::kOk:
      ++stats_.frames_sent;
      break;
    case SerialPort::WriteStatus::kBusy:
      ++stats_.frames_dropped;
      break;
    case SerialPort::WriteStatus::kFailed:
      ++stats_.failures;
      ++stats_.frames_dropped;
      log_.error("radio", "{}: {}; closing and reopening", config_.device, error);
      port_.close();
      reported_down_ = false;
      next_open_s_ = clock_.now_s() + config_.reopen_interval_s;
      break;
  }
}

}  // namespace playmaker::io
