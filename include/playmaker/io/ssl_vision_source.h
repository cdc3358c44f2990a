#pragma once
// SSL-Vision over the network as a VisionSource: drains the multicast socket without blocking,
// decodes each SSL_WrapperPacket (vision/ssl_vision_codec.h: mm → m there), and hands out the
// detection frames and the latest geometry. Bad packets are counted and dropped.

#include <cstdint>
#include <optional>
#include <vector>

#include "playmaker/core/camera_model.h"
#include "playmaker/core/clock.h"
#include "playmaker/core/config.h"
#include "playmaker/core/detection.h"
#include "playmaker/core/field.h"
#include "playmaker/core/log.h"
#include "playmaker/io/udp_multicast.h"
#include "playmaker/vision/ssl_vision_codec.h"

namespace playmaker::io {

struct SslVisionSourceConfig {
  MulticastConfig network;  // 224.5.23.2:10006 by default
  vision::SslVisionDecoderConfig decoder;
  int max_packets_per_poll = 512;  // bounds one poll's work when a burst is waiting

  bool operator==(const SslVisionSourceConfig&) const = default;
};

// `network: {group, port, interface, ...}`, `max_packet_bytes`, `max_packets_per_poll`.
void read(config::Node& node, SslVisionSourceConfig& config);

// Owns the socket. Movable, not copyable. `clock` must outlive it.
class SslVisionSource {
 public:
  // Throws std::runtime_error when the socket cannot be set up.
  SslVisionSource(SslVisionSourceConfig config, const Clock& clock, FieldGeometry field = {},
                  Logger log = Logger::null());

  // Every detection frame that arrived since the last call, in arrival order; never blocks.
  // Times are restamped on `clock`: t_sent_s = now, t_capture_s = now − (SSL-Vision's own
  // t_sent − t_capture), the processing latency it reported (clamped to 0..1 s).
  [[nodiscard]] std::vector<DetectionFrame> poll();

  // The field of the newest geometry packet since the last call.
  [[nodiscard]] std::optional<FieldGeometry> take_field_update();
  // The cameras of the newest geometry packet.
  [[nodiscard]] const std::vector<CameraCalibration>& cameras() const { return cameras_; }
  [[nodiscard]] const vision::SslVisionDecoderStats& stats() const { return decoder_.stats(); }
  [[nodiscard]] std::uint64_t truncated() const { return truncated_; }
  [[nodiscard]] std::uint64_t socket_errors() const { return receiver_.errors(); }

 private:
  SslVisionSourceConfig config_;
  const Clock* clock_;
  Logger log_;
  UdpMulticastReceiver receiver_;
  vision::SslVisionDecoder decoder_;
  std::vector<std::uint8_t> buffer_;
  std::optional<FieldGeometry> field_update_;
  std::vector<CameraCalibration> cameras_;
  std::uint64_t truncated_ = 0;
  std::uint64_t dropped_reported_ = 0;
};

}  // namespace playmaker::io
