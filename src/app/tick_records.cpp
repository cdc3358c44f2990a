#include "tick_records.h"

#include <string>
#include <utility>

#include "playmaker/io/referee_codec.h"
#include "playmaker/io/ssl_log.h"
#include "playmaker/vision/ssl_vision_codec.h"

namespace playmaker::app {

void TickRecords::reset(std::int64_t timestamp_ns) {
  timestamp_ns_ = timestamp_ns;
  geometry_.reset();
  frame_count_ = 0;
  referee_.clear();
  team_count_ = 0;
}

void TickRecords::set_input(std::span<const DetectionFrame> frames,
                            std::span<const RefereeMessage> referee) {
  // Assigned into the spare frames, so that their robot lists keep their storage.
  if (frames_.size() < frames.size()) frames_.resize(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) frames_[i] = frames[i];
  frame_count_ = frames.size();
  referee_.assign(referee.begin(), referee.end());
}

void TickRecords::add_frame(std::shared_ptr<FrameRecordEncoder> encoder,
                            const Controller& controller, const TeamCommands& commands,
                            double now_s, double tick_s, std::span<const RefereeMessage> referee) {
  if (teams_.size() <= team_count_) teams_.resize(team_count_ + 1);
  Team& t = teams_[team_count_++];
  t.encoder = std::move(encoder);
  t.snapshot.take(controller, commands, now_s, tick_s, referee);
}

void TickRecords::make(std::vector<io::LogRecord>& out) {
  const auto add = [&](io::LogMessageType type, std::string payload) {
    out.push_back({.timestamp_ns = timestamp_ns_,
                   .type = static_cast<std::int32_t>(type),
                   .payload = std::move(payload)});
  };
  if (geometry_) add(io::LogMessageType::kVision2014, vision::encode_ssl_geometry(*geometry_));
  for (std::size_t i = 0; i < frame_count_; ++i)
    add(io::LogMessageType::kVision2014, vision::encode_ssl_detection(frames_[i]));
  for (const RefereeMessage& m : referee_) {
    const std::vector<std::uint8_t> bytes = io::encode_referee(m);
    add(io::LogMessageType::kRefbox2013, std::string(bytes.begin(), bytes.end()));
  }
  for (std::size_t i = 0; i < team_count_; ++i)
    add(io::LogMessageType::kPlaymakerFrame, teams_[i].encoder->encode(teams_[i].snapshot));
}

std::size_t TickRecords::approx_bytes() const {
  // Typical encoded sizes (a detection ~20 bytes an object, a frame record ~40 a robot), with
  // the records' headers; only the recorder's queue limits use it.
  std::size_t bytes = geometry_ ? 1024 : 0;
  for (std::size_t i = 0; i < frame_count_; ++i) {
    const DetectionFrame& f = frames_[i];
    bytes += io::kRecordHeaderBytes + 48 +
             24 * (f.balls.size() + f.robots_blue.size() + f.robots_yellow.size());
  }
  bytes += (io::kRecordHeaderBytes + 96) * referee_.size();
  for (std::size_t i = 0; i < team_count_; ++i) {
    const FrameSnapshot& s = teams_[i].snapshot;
    bytes += io::kRecordHeaderBytes + 64 + 48 * (s.world.us.size() + s.world.them.size());
  }
  return bytes;
}

TickRecords& TickLogger::begin(std::int64_t timestamp_ns) {
  if (!tick_) {
    std::unique_ptr<io::DeferredRecords> spent = recorder_->reuse();
    if (auto* mine = dynamic_cast<TickRecords*>(spent.get())) {
      (void)spent.release();
      tick_.reset(mine);
    } else {
      tick_ = std::make_unique<TickRecords>();
    }
  }
  tick_->reset(timestamp_ns);
  return *tick_;
}

void TickLogger::add_frame(std::size_t slot, const Controller& controller,
                           const TeamCommands& commands, double now_s, double tick_s,
                           std::span<const RefereeMessage> referee) {
  if (!tick_) return;
  if (encoders_.size() <= slot) encoders_.resize(slot + 1);
  if (!encoders_[slot]) encoders_[slot] = std::make_shared<FrameRecordEncoder>();
  tick_->add_frame(encoders_[slot], controller, commands, now_s, tick_s, referee);
}

bool TickLogger::commit() {
  if (!tick_) return false;
  return recorder_->record(std::move(tick_));
}

}  // namespace playmaker::app
