#pragma once
// SSL-Vision over the network as a VisionSource: drains the multicast socket without blocking,
// decodes each SSL_WrapperPacket (vision/ssl_vision_codec.h: mm → m there), and hands out the
// detection frames and the latest geometry. Bad packets are counted and dropped.

#include <cstdint>
#include <optional>
#include <string>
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

// `network: {group, port, interface, allowed_sources, rejoin_after_s, ...}`, `max_packet_bytes`,
// `max_packets_per_poll`.
void read(config::Node& node, SslVisionSourceConfig& config);

// What the source refused beyond the decoder's own counts (SslVisionDecoderStats).
struct SslVisionSourceStats {
  std::uint64_t geometries_refused = 0;  // geometry packets whose field fails validate()
  std::uint64_t cameras_refused = 0;     // camera calibrations that fail validate(), left out

  bool operator==(const SslVisionSourceStats&) const = default;
};

// Owns the socket. Movable, not copyable. `clock` must outlive it.
class SslVisionSource {
 public:
  // Throws std::runtime_error when the socket cannot be set up. Warns loudly when the config
  // names no network interface. `field` is the field from the config, kept until SSL-Vision
  // sends a valid one.
  SslVisionSource(SslVisionSourceConfig config, const Clock& clock, FieldGeometry field = {},
                  Logger log = Logger::null());

  // Every detection frame that arrived since the last call, in arrival order; never blocks.
  // Times are restamped on `clock`: t_sent_s = now, t_capture_s = now − (SSL-Vision's own
  // t_sent − t_capture), the processing latency it reported (clamped to 0..1 s).
  [[nodiscard]] std::vector<DetectionFrame> poll();

  // The field of the newest accepted geometry packet since the last call. A geometry whose
  // field fails validate(const FieldGeometry&) (core/field.h, the rules a config file meets) is
  // refused: counted, logged once per distinct packet with the reason, and the last good field
  // stays.
  [[nodiscard]] std::optional<FieldGeometry> take_field_update();
  // The last accepted field (the constructor's until SSL-Vision sends a valid one).
  [[nodiscard]] const FieldGeometry& field() const { return field_; }
  // The cameras of the newest accepted geometry packet that pass validate(CameraCalibration).
  [[nodiscard]] const std::vector<CameraCalibration>& cameras() const { return cameras_; }
  [[nodiscard]] const vision::SslVisionDecoderStats& stats() const { return decoder_.stats(); }
  [[nodiscard]] const SslVisionSourceStats& source_stats() const { return source_stats_; }
  // Datagrams from senders not in network.allowed_sources, re-joins after silence.
  [[nodiscard]] const MulticastReceiverStats& network_stats() const { return receiver_.stats(); }
  [[nodiscard]] std::uint64_t truncated() const { return truncated_; }
  [[nodiscard]] std::uint64_t socket_errors() const { return receiver_.errors(); }

 private:
  SslVisionSourceConfig config_;
  const Clock* clock_;
  Logger log_;
  UdpMulticastReceiver receiver_;
  vision::SslVisionDecoder decoder_;
  std::vector<std::uint8_t> buffer_;
  void take_geometry(vision::SslVisionPacket& packet);
  void report_once(std::string message);

  std::optional<FieldGeometry> field_update_;
  FieldGeometry field_;
  std::vector<CameraCalibration> cameras_;
  SslVisionSourceStats source_stats_;
  std::vector<std::string> reported_;  // refusals already logged (bounded)
  std::uint64_t truncated_ = 0;
  std::uint64_t dropped_reported_ = 0;
};

}  // namespace playmaker::io
