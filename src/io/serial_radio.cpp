#include "playmaker/io/serial_radio.h"

#include "playmaker/core/invariant.h"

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

std::size_t SerialRadioLink::packet_size() const {
  return config_.protocol == RadioProtocol::kPlaymaker ? kPacketSize : kCmdragonsPacketSize;
}

void SerialRadioLink::lost_port(const std::string& error) {
  ++stats_.failures;
  log_.error("radio", "{}: {}; closing and reopening", config_.device, error);
  port_.close();
  // A new connection starts at a packet boundary: the rest of a torn packet went with the old.
  pending_.clear();
  torn_ = 0;
  reported_down_ = false;
  next_open_s_ = clock_.now_s() + config_.reopen_interval_s;
}

void SerialRadioLink::send(const TeamCommands& commands, bool halt) {
  if (!port_.is_open()) {
    if (clock_.now_s() >= next_open_s_) try_open();
    if (!port_.is_open()) {
      ++stats_.frames_dropped;
      return;
    }
  }
  // The rest of a packet the port cut last time goes first; the whole packets behind it are
  // stale and this frame replaces them.
  buffer_.clear();
  if (!pending_.empty()) {
    if (pending_.size() > torn_) ++stats_.frames_replaced;
    buffer_.insert(buffer_.end(), pending_.begin(),
                   pending_.begin() + static_cast<std::ptrdiff_t>(torn_));
  }
  const std::size_t head = buffer_.size();
  for (const RobotCommand& c : commands.robots) {
    // The command gate passes only our configured ids (0..15, checked at load): an id out of the
    // radio's range here is our bug, and its packet is not sent.
    if (!PLAYMAKER_INVARIANT(c.id >= 0 && c.id <= 15)) continue;
    if (config_.protocol == RadioProtocol::kPlaymaker) {
      encode_packet(c, sequence_[static_cast<std::size_t>(c.id)]++, halt, &buffer_);
    } else {
      encode_cmdragons_packet(c, halt, &buffer_);
    }
  }
  std::string error;
  std::size_t written = 0;
  const SerialPort::WriteStatus status = port_.write(buffer_, &written, &error);
  if (status == SerialPort::WriteStatus::kFailed) {
    lost_port(error);
    return;
  }
  pending_.assign(buffer_.begin() + static_cast<std::ptrdiff_t>(written), buffer_.end());
  if (written < head) {
    torn_ = head - written;  // still finishing the old packet
  } else {
    const std::size_t into_frame = (written - head) % packet_size();
    torn_ = into_frame == 0 || pending_.empty() ? 0 : packet_size() - into_frame;
  }
  if (pending_.empty())
    ++stats_.frames_sent;
  else
    ++stats_.frames_partial;
}

}  // namespace playmaker::io
