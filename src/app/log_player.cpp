#include "log_player.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <tuple>

#include "playmaker/io/referee_codec.h"

namespace playmaker::app {

LogPlayer::LogPlayer(const std::filesystem::path& path, FieldGeometry field) : reader_(path) {
  moment_.field = std::move(field);
}

bool LogPlayer::advance_to(double t_s) {
  for (;;) {
    if (!has_pending_) {
      if (ended_) break;
      if (!reader_.next(pending_)) {
        ended_ = true;
        break;
      }
      has_pending_ = true;
      if (!t0_ns_ && pending_.type != static_cast<std::int32_t>(io::LogMessageType::kIndex2021))
        t0_ns_ = pending_.timestamp_ns;
    }
    const double record_t_s =
        t0_ns_ ? 1e-9 * static_cast<double>(pending_.timestamp_ns - *t0_ns_) : 0.0;
    if (record_t_s > t_s + 1e-9) break;
    take(pending_);
    has_pending_ = false;
  }
  decode_frames();
  merge_cameras();  // also when nothing came: a camera that stopped times out
  if (!ended_) moment_.t_s = std::max(moment_.t_s, t_s);
  return !ended_ || has_pending_;
}

void LogPlayer::take(io::LogRecord& r) {
  ++records_;
  moment_.timestamp_ns = r.timestamp_ns;
  if (t0_ns_) moment_.t_s = 1e-9 * static_cast<double>(r.timestamp_ns - *t0_ns_);
  switch (static_cast<io::LogMessageType>(r.type)) {
    case io::LogMessageType::kVision2010:
    case io::LogMessageType::kVision2014: {
      // Detections are decoded when a moment needs them: seeking far into a log skips the
      // thousands superseded on the way. A geometry packet changes the field: decoded now.
      if (!has_geometry(r.payload)) {
        // The oldest's buffer is reused for this one.
        if (unread_.size() == kUnreadPackets) {
          unread_.push_back(std::move(unread_.front()));
          unread_.pop_front();
        } else {
          unread_.emplace_back();
        }
        unread_.back().timestamp_ns = r.timestamp_ns;
        unread_.back().type = r.type;
        std::swap(unread_.back().payload, r.payload);
        return;
      }
      auto packet = vision_.decode(r.payload);
      if (!packet) {
        ++undecodable_;
        return;
      }
      if (packet->field) moment_.field = *packet->field;
      if (packet->detection) {
        const int camera = packet->detection->camera_id;
        cameras_[camera] = {std::move(*packet->detection), r.timestamp_ns};
      }
      return;
    }
    case io::LogMessageType::kRefbox2013: {
      std::string error;
      const auto bytes =
          std::span(reinterpret_cast<const std::uint8_t*>(r.payload.data()), r.payload.size());
      if (auto m = io::decode_referee(bytes, moment_.t_s, &error))
        moment_.referee = std::move(*m);
      else
        ++undecodable_;
      return;
    }
    case io::LogMessageType::kPlaymakerFrame: {
      const std::optional<FrameRecordKind> kind = frame_record_kind(r.payload);
      if (!kind) {
        ++undecodable_;
        return;
      }
      Undecoded& u = undecoded_[kind->team == TeamColor::kBlue ? 0 : 1];
      if (kind->key) u.count = 0;  // everything before it is superseded
      if (u.count == kMaxUndecoded) decode_frames();
      if (u.payloads.size() <= u.count) u.payloads.emplace_back();
      std::swap(u.payloads[u.count++], r.payload);
      return;
    }
    default:
      return;  // other teams' types, the index: not ours to show
  }
}

bool LogPlayer::has_geometry(std::string_view wrapper) {
  // The SSL_WrapperPacket's top-level fields on the wire: detection = 1, geometry = 2, both
  // length-delimited, and others skipped by their wire type (source = 3, a varint, which
  // SSL-Vision and we send). Anything that does not parse goes to the decoder, which counts it.
  std::size_t i = 0;
  const auto varint = [&](std::uint64_t& v) {
    v = 0;
    for (int shift = 0; i < wrapper.size() && shift < 64; shift += 7) {
      const auto b = static_cast<std::uint8_t>(wrapper[i++]);
      v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      if ((b & 0x80) == 0) return true;
    }
    return false;
  };
  while (i < wrapper.size()) {
    std::uint64_t tag = 0, length = 0;
    if (!varint(tag)) return true;
    switch (tag & 7) {
      case 0:  // varint
        if (!varint(length)) return true;
        continue;
      case 1:  // 64 bits
        length = 8;
        break;
      case 5:  // 32 bits
        length = 4;
        break;
      case 2:
        if (!varint(length)) return true;
        if ((tag >> 3) == 2) return true;
        break;
      default:
        return true;
    }
    if (length > wrapper.size() - i) return true;
    i += static_cast<std::size_t>(length);
  }
  return false;
}

void LogPlayer::decode_frames() {
  for (int team = 0; team < 2; ++team) {
    Undecoded& u = undecoded_[team];
    std::optional<RecordedFrame>& out = team == 0 ? moment_.blue : moment_.yellow;
    for (std::size_t i = 0; i < u.count; ++i) {
      if (!frames_.decode(u.payloads[i], scratch_)) {
        ++undecodable_;
        continue;
      }
      if (!out) out.emplace();
      std::swap(*out, scratch_);
    }
    u.count = 0;
  }
}

void LogPlayer::decode_unread() {
  for (const io::LogRecord& r : unread_) {
    auto packet = vision_.decode(r.payload);
    if (!packet) {
      ++undecodable_;
      continue;
    }
    if (packet->detection) {
      const int camera = packet->detection->camera_id;
      cameras_[camera] = {std::move(*packet->detection), r.timestamp_ns};
    }
  }
  unread_.clear();
}

void LogPlayer::merge_cameras() {
  decode_unread();
  const auto timeout_ns = static_cast<std::int64_t>(kCameraTimeoutS * 1e9);
  moment_.ball_m.reset();
  moment_.robots.clear();
  double ball_confidence = -1.0;
  // The most confident sighting of each robot over the cameras that still send.
  std::map<std::pair<int, int>, std::pair<double, SeenRobot>> robots;
  for (const auto& [id, camera] : cameras_) {
    if (moment_.timestamp_ns - camera.received_ns > timeout_ns) continue;
    for (const BallDetection& b : camera.frame.balls) {
      if (b.confidence > ball_confidence) {
        ball_confidence = b.confidence;
        moment_.ball_m = b.pos_m;
      }
    }
    for (const TeamColor team : {TeamColor::kBlue, TeamColor::kYellow}) {
      const auto& list =
          team == TeamColor::kBlue ? camera.frame.robots_blue : camera.frame.robots_yellow;
      for (const RobotDetection& d : list) {
        if (d.id < 0) continue;
        auto& best = robots[{static_cast<int>(team), d.id}];
        if (best.second.id < 0 || d.confidence > best.first)
          best = {d.confidence, {team, d.id, d.pos_m, d.orientation_rad}};
      }
    }
  }
  for (const auto& [key, r] : robots) moment_.robots.push_back(r.second);
}

}  // namespace playmaker::app
