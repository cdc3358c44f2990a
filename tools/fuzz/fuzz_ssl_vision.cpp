// libFuzzer target for the SSL-Vision packet decoder, two ways on every input:
//   - the bytes as a packet from the network: a value or nullopt, never a crash, a hang or
//     undefined behaviour, every packet counted; what is returned is sane (pattern ids 0..15 or -1
//     for both colours, finite positions within the limit, a field with positive sizes, cameras
//     with finite intrinsics, distortion and pose);
//   - the bytes as the description of a detection frame (blue and yellow robots with any ids,
//     negative ones included, and any float coordinates, NaN and huge ones included) and of a
//     geometry packet (any field sizes in millimetres, cameras with any values), which are encoded
//     with our encoder and decoded: decode accepts exactly the frames whose every value is valid,
//     and gives back the ids (a negative id is sent without id and reads -1) and counts.
// Seeds: tools/fuzz/seeds/ssl_vision/. Run by `tools/test --fuzz`.

#include <fuzzer/FuzzedDataProvider.h>
#include <google/protobuf/stubs/logging.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "playmaker/vision/ssl_vision_codec.h"

namespace {

using playmaker::DetectionFrame;
using playmaker::RobotDetection;
using playmaker::vision::SslVisionDecoder;

void check(bool ok) {
  if (!ok) std::abort();
}

constexpr double kLimitM = playmaker::vision::SslVisionDecoderConfig{}.max_abs_coordinate_m;

void check_robots(const std::vector<RobotDetection>& robots) {
  for (const auto& r : robots) {
    check(r.id >= -1 && r.id <= 15);
    check(r.pos_m.allFinite() && r.pos_m.cwiseAbs().maxCoeff() <= kLimitM);
    check(std::isfinite(r.orientation_rad) && std::abs(r.orientation_rad) <= M_PI + 1e-9);
    check(r.confidence >= 0.0 && r.confidence <= 1.0);
  }
}

void check_packet(const playmaker::vision::SslVisionPacket& p) {
  if (p.detection) {
    check_robots(p.detection->robots_blue);
    check_robots(p.detection->robots_yellow);
    for (const auto& b : p.detection->balls)
      check(b.pos_m.allFinite() && b.pos_m.cwiseAbs().maxCoeff() <= kLimitM);
    check(std::isfinite(p.detection->t_capture_s) && p.detection->camera_id >= 0);
  }
  if (p.field) {
    const auto& f = *p.field;
    check(std::isfinite(f.length_m) && f.length_m > 0.0 && f.length_m <= 2 * kLimitM);
    check(std::isfinite(f.width_m) && f.width_m > 0.0 && f.width_m <= 2 * kLimitM);
    check(f.goal_width_m > 0.0 && f.goal_depth_m >= 0.0 && f.boundary_width_m >= 0.0);
  }
  for (const auto& c : p.cameras) {
    const auto& k = c.intrinsics;
    check(std::isfinite(k.fx_px) && k.fx_px > 0.0 && std::isfinite(k.fy_px) &&
          std::isfinite(k.cx_px) && std::isfinite(k.cy_px));
    check(std::isfinite(c.distortion.k1) && std::isfinite(c.distortion.k2) &&
          std::isfinite(c.distortion.p1) && std::isfinite(c.distortion.p2) &&
          std::isfinite(c.distortion.k3));
    check(c.pose.rotation.allFinite() && c.pose.translation_m.allFinite());
    check((c.pose.rotation * c.pose.rotation.transpose() - Eigen::Matrix3d::Identity())
              .cwiseAbs()
              .maxCoeff() < 1e-6);
    check(c.camera_id >= 0 && c.image_width_px >= 0 && c.image_height_px >= 0);
  }
}

void decode_raw(std::span<const std::uint8_t> bytes) {
  static SslVisionDecoder decoder;
  const auto before = decoder.stats();
  const auto packet = decoder.decode(bytes);
  const auto& after = decoder.stats();
  check(after.packets == before.packets + 1);
  check(packet.has_value() != (after.dropped() != before.dropped()));
  if (packet) check_packet(*packet);
}

// A float from the input: mostly in a field's range, sometimes any bit pattern.
float any_float(FuzzedDataProvider& in, float range) {
  if (in.ConsumeIntegralInRange(0, 7) == 0) {
    const auto bits = in.ConsumeIntegral<std::uint32_t>();
    float v = 0.0f;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  return in.ConsumeFloatingPointInRange(-range, range);
}

bool within(float mm) {
  return std::isfinite(mm) && std::abs(static_cast<double>(mm) * 1e-3) <= kLimitM;
}

// Robots whose positions are whole floats in millimetres (what the wire carries), so that the
// encoder's conversion back to millimetres is exact and the expected verdict is known.
bool make_robots(FuzzedDataProvider& in, std::vector<RobotDetection>* robots) {
  bool valid = true;
  const int n = in.ConsumeIntegralInRange(0, 12);
  for (int i = 0; i < n; ++i) {
    RobotDetection r;
    r.id = in.ConsumeIntegralInRange(-4, 20);
    const float x_mm = any_float(in, 110000.0f), y_mm = any_float(in, 110000.0f);
    const float orientation = any_float(in, 10.0f);
    r.pos_m = {x_mm * 1e-3, y_mm * 1e-3};
    r.orientation_rad = orientation;
    r.confidence = in.ConsumeFloatingPointInRange(-1.0f, 2.0f);
    valid = valid && within(x_mm) && within(y_mm) && std::isfinite(orientation) && r.id <= 15;
    robots->push_back(r);
  }
  return valid;
}

void check_ids(const std::vector<RobotDetection>& sent, const std::vector<RobotDetection>& got) {
  check(sent.size() == got.size());
  for (std::size_t i = 0; i < sent.size(); ++i)
    check(got[i].id == (sent[i].id < 0 ? -1 : sent[i].id));
}

void round_trip_detection(FuzzedDataProvider& in) {
  DetectionFrame frame;
  frame.camera_id = in.ConsumeIntegralInRange(0, 7);
  frame.frame_number = in.ConsumeIntegral<std::uint32_t>();
  frame.t_capture_s = in.ConsumeFloatingPointInRange(0.0, 2e9);
  frame.t_sent_s = frame.t_capture_s;
  bool valid = make_robots(in, &frame.robots_blue);
  valid = make_robots(in, &frame.robots_yellow) && valid;
  const int balls = in.ConsumeIntegralInRange(0, 3);
  for (int i = 0; i < balls; ++i) {
    const float x_mm = any_float(in, 110000.0f), y_mm = any_float(in, 110000.0f);
    frame.balls.push_back({{x_mm * 1e-3, y_mm * 1e-3}, 0.9, {0.0, 0.0}});
    valid = valid && within(x_mm) && within(y_mm);
  }
  SslVisionDecoder decoder;
  const auto packet = decoder.decode(playmaker::vision::encode_ssl_detection(frame));
  check(packet.has_value() == valid);
  if (!packet) return;
  check(packet->detection.has_value() && !packet->field);
  check_packet(*packet);
  check_ids(frame.robots_blue, packet->detection->robots_blue);
  check_ids(frame.robots_yellow, packet->detection->robots_yellow);
  check(packet->detection->balls.size() == frame.balls.size());
}

void round_trip_geometry(FuzzedDataProvider& in) {
  playmaker::FieldGeometry field;
  const auto mm = [&] { return in.ConsumeIntegralInRange(-1000, 250000) * 1e-3; };
  field.length_m = mm();
  field.width_m = mm();
  field.goal_width_m = mm();
  field.goal_depth_m = mm();
  field.boundary_width_m = mm();
  field.defense_depth_m = mm();
  const bool sizes_ok = field.length_m > 0 && field.width_m > 0 && field.goal_width_m > 0 &&
                        field.goal_depth_m >= 0 && field.boundary_width_m >= 0 &&
                        field.length_m <= 2 * kLimitM && field.width_m <= 2 * kLimitM;
  std::vector<playmaker::CameraCalibration> cameras(in.ConsumeIntegralInRange(0, 3));
  for (auto& c : cameras) {
    c.camera_id = in.ConsumeIntegralInRange(0, 7);
    c.intrinsics.fx_px = c.intrinsics.fy_px = any_float(in, 3000.0f);
    c.intrinsics.cx_px = any_float(in, 3000.0f);
    c.intrinsics.cy_px = any_float(in, 3000.0f);
    c.distortion.k1 = any_float(in, 1.0f);
    c.pose.translation_m = {any_float(in, 10.0f), any_float(in, 10.0f), any_float(in, 10.0f)};
  }
  SslVisionDecoder decoder;
  const auto packet = decoder.decode(playmaker::vision::encode_ssl_geometry(field, cameras));
  if (!sizes_ok) check(!packet.has_value());
  if (!packet) return;
  check(packet->field.has_value() && !packet->detection);
  check_packet(*packet);
  check(packet->cameras.size() == cameras.size());
  check(std::abs(packet->field->length_m - field.length_m) < 1e-9);
}

// protobuf's own log lines go to stderr, outside our logger and its bounded sink: a packet that
// makes protobuf log (a missing required field, a string that is not UTF-8) is a finding.
void abort_on_protobuf_log(google::protobuf::LogLevel, const char* file, int line,
                           const std::string& message) {
  std::fprintf(stderr, "protobuf logged at %s:%d: %s\n", file, line, message.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  google::protobuf::SetLogHandler(abort_on_protobuf_log);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  decode_raw(std::span<const std::uint8_t>(data, size));
  FuzzedDataProvider in(data, size);
  if (in.ConsumeBool()) {
    round_trip_detection(in);
  } else {
    round_trip_geometry(in);
  }
  return 0;
}
