#include "playmaker/io/ssl_vision_source.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace playmaker::io {

void read(config::Node& n, SslVisionSourceConfig& c) {
  if (auto net = n.child("network")) read(*net, c.network);
  int max_bytes = static_cast<int>(c.decoder.max_packet_bytes);
  n.get("max_packet_bytes", max_bytes, 64, 65507);
  c.decoder.max_packet_bytes = static_cast<std::size_t>(max_bytes);
  n.get("max_packets_per_poll", c.max_packets_per_poll, 1, 100000);
  n.finish();
}

SslVisionSource::SslVisionSource(SslVisionSourceConfig config, const Clock& clock,
                                 FieldGeometry field, Logger log)
    : config_(std::move(config)),
      clock_(&clock),
      log_(std::move(log)),
      receiver_(config_.network, &clock, log_, "io.ssl_vision"),
      decoder_(field, config_.decoder),
      // One byte more than the largest packet we accept: a longer datagram shows as truncated.
      buffer_(config_.decoder.max_packet_bytes + 1),
      field_(std::move(field)) {
  warn_if_default_interface(config_.network, log_, "io.ssl_vision", "SSL-Vision",
                            "ssl_vision.network.interface");
}

void SslVisionSource::report_once(std::string message) {
  // SSL-Vision repeats its geometry every few seconds: one line per distinct refusal. The memory
  // is bounded; past it, a refusal may be logged again, which is harmless.
  if (std::find(reported_.begin(), reported_.end(), message) != reported_.end()) return;
  if (reported_.size() >= 32) reported_.clear();
  log_.error("io.ssl_vision", "{}", message);
  reported_.push_back(std::move(message));
}

void SslVisionSource::take_geometry(vision::SslVisionPacket& packet) {
  const FieldGeometry& f = *packet.field;
  if (const auto problem = validate(f)) {
    ++source_stats_.geometries_refused;
    report_once(fmt::format(
        "refused an SSL-Vision geometry packet ({:.3f} x {:.3f} m field): {}; keeping the "
        "{:.3f} x {:.3f} m field '{}'",
        f.length_m, f.width_m, problem->to_string(), field_.length_m, field_.width_m, field_.name));
    return;
  }
  std::vector<CameraCalibration> cameras;
  for (CameraCalibration& c : packet.cameras) {
    if (const auto problem = validate(c)) {
      ++source_stats_.cameras_refused;
      report_once(fmt::format("left out camera {} of an SSL-Vision geometry packet: {}",
                              c.camera_id, problem->to_string()));
      continue;
    }
    cameras.push_back(std::move(c));
  }
  field_ = f;
  field_update_ = f;
  cameras_ = std::move(cameras);
}

std::vector<DetectionFrame> SslVisionSource::poll() {
  std::vector<DetectionFrame> frames;
  for (int i = 0; i < config_.max_packets_per_poll; ++i) {
    const auto r = receiver_.receive(buffer_);
    if (!r) break;
    if (r->foreign) continue;  // counted and reported by the receiver
    std::optional<vision::SslVisionPacket> packet;
    if (r->truncated || r->size > config_.decoder.max_packet_bytes) {
      ++truncated_;
      // Counted as oversized by the decoder without reading the (lost) rest.
      packet = decoder_.decode(std::span<const std::uint8_t>(buffer_.data(), buffer_.size()));
    } else {
      packet = decoder_.decode(std::span<const std::uint8_t>(buffer_.data(), r->size));
    }
    if (!packet) continue;
    if (packet->detection) {
      DetectionFrame f = std::move(*packet->detection);
      const double now = clock_->now_s();
      double latency = f.t_sent_s - f.t_capture_s;
      if (!std::isfinite(latency)) latency = 0.0;
      latency = std::clamp(latency, 0.0, 1.0);
      f.t_sent_s = now;
      f.t_capture_s = now - latency;
      frames.push_back(std::move(f));
    }
    if (packet->field) take_geometry(*packet);
  }
  const auto dropped = decoder_.stats().dropped();
  if (dropped != dropped_reported_) {
    log_.warn("io.ssl_vision",
              "dropped {} bad packets ({} so far: {} oversized, {} malformed, {} "
              "invalid, {} empty)",
              dropped - dropped_reported_, dropped, decoder_.stats().oversized,
              decoder_.stats().malformed, decoder_.stats().invalid, decoder_.stats().empty);
    dropped_reported_ = dropped;
  }
  return frames;
}

std::optional<FieldGeometry> SslVisionSource::take_field_update() {
  return std::exchange(field_update_, std::nullopt);
}

}  // namespace playmaker::io
