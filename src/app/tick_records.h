#pragma once
// One tick's records for an SSL log, copied on the frame and serialised on the log recorder's
// writer thread (io::DeferredRecords): the field's geometry when it is due, the camera frames and
// referee messages as the controllers got them (standard vision and referee records), and each
// controller's frame record (frame_record.h). Copying a tick into a warm batch costs the frame a
// fraction of what serialising it would (BM_Tick/5v5/recording against BM_Tick/5v5).
//
//   TickLogger logger(recorder);                 // per log; one encoder per team slot
//   TickRecords& t = logger.begin(timestamp_ns);
//   t.set_input(frames, referee);                // before the ticks, or after: it is a copy
//   t.add_frame(0, controller, commands, now_s, tick_s, referee);
//   logger.commit();                             // queued; made and written by the writer

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "controller.h"
#include "frame_record.h"
#include "playmaker/core/detection.h"
#include "playmaker/core/field.h"
#include "playmaker/core/referee.h"
#include "playmaker/io/log_recorder.h"

namespace playmaker::app {

class TickRecords final : public io::DeferredRecords {
 public:
  // Empties the batch for a new tick stamped `timestamp_ns` (its buffers are kept).
  void reset(std::int64_t timestamp_ns);
  // The field's geometry packet, recorded first.
  void set_geometry(const FieldGeometry& field) { geometry_ = field; }
  void set_input(std::span<const DetectionFrame> frames, std::span<const RefereeMessage> referee);
  // Team slot `slot`'s frame record, made with `encoder` (which the batch keeps alive): the
  // records of a slot must all go through one encoder, in order.
  void add_frame(std::shared_ptr<FrameRecordEncoder> encoder, const Controller& controller,
                 const TeamCommands& commands, double now_s, double tick_s,
                 std::span<const RefereeMessage> referee);

  void make(std::vector<io::LogRecord>& out) override;
  [[nodiscard]] std::size_t approx_bytes() const override;

 private:
  struct Team {
    std::shared_ptr<FrameRecordEncoder> encoder;
    FrameSnapshot snapshot;
  };
  std::int64_t timestamp_ns_ = 0;
  std::optional<FieldGeometry> geometry_;
  std::vector<DetectionFrame> frames_;
  std::size_t frame_count_ = 0;  // frames_ beyond it are spare, kept warm
  std::vector<RefereeMessage> referee_;
  std::vector<Team> teams_;
  std::size_t team_count_ = 0;
};

// Hands ticks to a LogRecorder as TickRecords, reusing the batches its writer is done with, and
// keeps each team slot's frame encoder. The recorder outlives the logger.
class TickLogger {
 public:
  explicit TickLogger(io::LogRecorder& recorder) : recorder_(&recorder) {}

  // A batch for a new tick (the one in the making is dropped if not committed).
  TickRecords& begin(std::int64_t timestamp_ns);
  // Adds team slot `slot`'s frame record to the tick in the making.
  void add_frame(std::size_t slot, const Controller& controller, const TeamCommands& commands,
                 double now_s, double tick_s, std::span<const RefereeMessage> referee);
  // Queues the tick; false when the recorder dropped it.
  bool commit();

  [[nodiscard]] io::LogRecorder& recorder() const { return *recorder_; }

 private:
  io::LogRecorder* recorder_;
  std::unique_ptr<TickRecords> tick_;
  std::vector<std::shared_ptr<FrameRecordEncoder>> encoders_;  // by team slot
};

}  // namespace playmaker::app
