#pragma once
// A log read as a game in time (for `playmaker render`, `playmaker report`): at any moment, what
// vision saw (every camera's latest frame merged), the field of the latest geometry packet, the
// latest referee message and each team's latest frame record of ours. Reads the file once, in
// order; only forward. Seeking far is cheap: records are decoded only when a moment is asked
// for, and only those it needs (the newest detections of each camera; a team's frame records
// from its latest key record on, frame_record.h).
//
//   LogPlayer p("match.log.gz");
//   for (double t = 0; p.advance_to(t); t += 1.0 / 30) draw(p.moment());

#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frame_record.h"
#include "playmaker/core/detection.h"
#include "playmaker/core/field.h"
#include "playmaker/core/referee.h"
#include "playmaker/io/ssl_log.h"
#include "playmaker/vision/ssl_vision_codec.h"

namespace playmaker::app {

struct SeenRobot {
  TeamColor team = TeamColor::kBlue;
  int id = -1;
  Vec2 pos_m{0.0, 0.0};  // vision frame
  double theta_rad = 0.0;
};

struct LogMoment {
  std::int64_t timestamp_ns = 0;  // of the last record read
  double t_s = 0.0;               // since the log's first record
  FieldGeometry field;            // the configuration's default until a geometry packet
  std::optional<Vec2> ball_m;     // vision frame: the most confident ball of the cameras
  std::vector<SeenRobot> robots;  // vision frame, sorted by team and id
  std::optional<RefereeMessage> referee;
  std::optional<RecordedFrame> blue;  // the latest frame records of ours
  std::optional<RecordedFrame> yellow;
  [[nodiscard]] const std::optional<RecordedFrame>& team(TeamColor c) const {
    return c == TeamColor::kBlue ? blue : yellow;
  }
};

class LogPlayer {
 public:
  // Throws io::LogFormatError when `path` is not a log.
  explicit LogPlayer(const std::filesystem::path& path, FieldGeometry field = {});

  // Reads every record stamped up to `t_s` after the first record. False when the log ended
  // before it (the moment is then the log's last).
  bool advance_to(double t_s);
  [[nodiscard]] const LogMoment& moment() const { return moment_; }
  // The records' count so far, and whether the log was cut short.
  [[nodiscard]] std::uint64_t records() const { return records_; }
  [[nodiscard]] bool truncated() const { return reader_.truncated(); }
  // Records of a type we could not decode (a broken packet in another team's log).
  [[nodiscard]] std::uint64_t undecodable() const { return undecodable_; }

  // A camera's frame older than this (log time) no longer counts: a camera that stopped sending.
  static constexpr double kCameraTimeoutS = 0.25;

 private:
  // May take `r`'s payload (swapping in a spare buffer).
  void take(io::LogRecord& r);
  void merge_cameras();
  void decode_unread();
  void decode_frames();
  // Whether an SSL_WrapperPacket's bytes hold a geometry (or may: when they do not parse).
  [[nodiscard]] static bool has_geometry(std::string_view wrapper);
  // The latest vision records not decoded yet: at most one per camera for as many cameras as
  // SSL-Vision runs (8), the older ones superseded.
  static constexpr std::size_t kUnreadPackets = 8;
  std::deque<io::LogRecord> unread_;
  // Each team's frame records not decoded yet: from its latest key record on (those before are
  // superseded), or, in a log without key records, at most kMaxUndecoded.
  struct Undecoded {
    std::vector<std::string> payloads;  // the first `count` are waiting; the rest are spare
    std::size_t count = 0;
  };
  static constexpr std::size_t kMaxUndecoded = 4096;
  Undecoded undecoded_[2];  // blue, yellow
  RecordedFrame scratch_;
  io::LogReader reader_;
  io::LogRecord pending_;  // read, stamped after the moment asked for (when has_pending_)
  bool has_pending_ = false;
  std::optional<std::int64_t> t0_ns_;
  bool ended_ = false;
  LogMoment moment_;
  vision::SslVisionDecoder vision_;
  FrameRecordDecoder frames_;
  struct Camera {
    DetectionFrame frame;
    std::int64_t received_ns = 0;
  };
  std::map<int, Camera> cameras_;
  std::uint64_t records_ = 0;
  std::uint64_t undecodable_ = 0;
};

}  // namespace playmaker::app
