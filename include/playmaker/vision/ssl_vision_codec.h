#pragma once
// SSL-Vision packets (SSL_WrapperPacket, ssl-protocols.md §1) ↔ our types. This is the one place
// where SSL-Vision's millimetres become metres. Packets come from the network: whatever they hold,
// decode() returns nullopt or a value and counts what it dropped; it never throws.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "playmaker/core/camera_model.h"
#include "playmaker/core/detection.h"
#include "playmaker/core/field.h"

namespace playmaker::vision {

struct SslVisionPacket {
  // Times are SSL-Vision's (unix seconds); a VisionSource restamps them on the loop's clock.
  std::optional<DetectionFrame> detection;
  // The field from a geometry packet: the decoder's last field with what the packet gives.
  std::optional<FieldGeometry> field;
  // Cameras of a geometry packet. SSL-Vision's single distortion coefficient becomes k1; the
  // rotation is the quaternion (q0, q1, q2 vector part, q3 scalar).
  std::vector<CameraCalibration> cameras;

  bool operator==(const SslVisionPacket&) const = default;
};

struct SslVisionDecoderStats {
  std::uint64_t packets = 0;     // every call of decode()
  std::uint64_t detections = 0;  // detection frames returned
  std::uint64_t geometries = 0;  // geometry updates returned
  std::uint64_t oversized = 0;   // longer than max_packet_bytes
  std::uint64_t malformed = 0;   // not a valid SSL_WrapperPacket (truncated, bad wire data,
                                 // missing required fields)
  std::uint64_t invalid = 0;     // parsed, but with values no field can have (NaN, far off)
  std::uint64_t empty = 0;       // neither detection nor geometry

  [[nodiscard]] std::uint64_t dropped() const { return oversized + malformed + invalid + empty; }
  bool operator==(const SslVisionDecoderStats&) const = default;
};

struct SslVisionDecoderConfig {
  std::size_t max_packet_bytes = 65507;  // the largest UDP payload over IPv4
  double max_abs_coordinate_m = 100.0;   // positions beyond this are nonsense, not a big field
  int max_robots_per_team = 64;
  int max_balls = 64;

  bool operator==(const SslVisionDecoderConfig&) const = default;
};

// Keeps the last field (geometry packets may change only part of it) and the counters. Copyable.
class SslVisionDecoder {
 public:
  explicit SslVisionDecoder(FieldGeometry field = {}, SslVisionDecoderConfig config = {})
      : field_(std::move(field)), config_(config) {}

  [[nodiscard]] std::optional<SslVisionPacket> decode(std::span<const std::uint8_t> bytes);
  [[nodiscard]] std::optional<SslVisionPacket> decode(std::string_view bytes) {
    return decode(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  }

  [[nodiscard]] const SslVisionDecoderStats& stats() const { return stats_; }
  [[nodiscard]] const FieldGeometry& field() const { return field_; }

 private:
  FieldGeometry field_;
  SslVisionDecoderConfig config_;
  SslVisionDecoderStats stats_;
};

// `frame` as it reads back from its SSL-Vision packet: encode_ssl_detection then decode, without
// the bytes (floats for millimetres, angles, confidences and pixels; a 32-bit frame number). The
// simulated match gives its controllers this, so that what they saw is what its log holds and a
// replay of the log reproduces them exactly. Allocates nothing. Values must be finite (a packet
// with others is dropped by the decoder).
void round_as_sent(DetectionFrame& frame);

// Encoders (for tests, the fuzzer's seeds, and anything that publishes SSL-Vision packets).
// `robot_height_m` is written into each robot's height. A robot with id -1 is sent without id.
[[nodiscard]] std::string encode_ssl_detection(const DetectionFrame& frame,
                                               double robot_height_m = 0.15);
[[nodiscard]] std::string encode_ssl_geometry(const FieldGeometry& field,
                                              const std::vector<CameraCalibration>& cameras = {});

}  // namespace playmaker::vision
