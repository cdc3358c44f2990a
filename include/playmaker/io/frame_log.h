#pragma once
// The frame log: one JSON line per frame of `playmaker run` (what arrived, what was decided, what
// was sent), for replay and for finding out afterwards what the robots were told and why.
//
// Writing never touches the frame (DESIGN.md §6): push() moves the record into a bounded queue and
// returns; a writer thread serializes, writes and fdatasyncs. A full queue, a size cap reached, a
// failing disk: records are dropped and counted, each kind of trouble is logged once, and the
// writer keeps trying (a disk that frees up again is written again). One file per run:
// `logs/frame_log.jsonl` is opened as `logs/frame_log-20261216-231500.jsonl` (UTC, `-1`, `-2`
// appended when the name is taken), so a torn last line from a crash stays in its own file.
//
// The file: a header line {"playmaker_frame_log":1,"started_utc":"..."} and then one object per
// frame, keys in this order (times in s on the loop's clock, positions in m in the vision frame,
// commands in the robot frame):
//   {"t":12.5,
//    "frames":[{"camera":0,"frame":811,"t_capture":12.47,"t_sent":12.48,
//               "balls":[[x,y,confidence]...],            (+ [px,py] when the pixel is known)
//               "blue":[[id,x,y,orientation,confidence]...],  (+ [px,py] likewise)
//               "yellow":[...]}],
//    "referee":[{"t":..,"command":"STOP","counter":4,"stage":"NORMAL_FIRST_HALF",
//                "stage_time_left":..,"blue":0,"yellow":1,"goalie_blue":0,"goalie_yellow":0,
//                "placement":[x,y],"blue_positive":true}],  (the last two only when set)
//    "legacy":"S","halt":false,"stale":false,"play":"o_shoot","step":1,
//    "commands":[[id,vx,vy,angular,kick_speed,chip(0|1),dribbler]...],  (+ [wheels] if any)
//    "halted":[ids],"gate_corrections":0,"frame_time":0.0004}
// Strings are JSON strings (nlohmann::json): quotes, backslashes, control characters and UTF-8
// round-trip exactly. Numbers are written in the shortest form that reads back to the same double.
// Non-finite numbers are written as null and read back as NaN (so +inf and -inf read as NaN): JSON
// has no infinity, and a reader in any language takes null.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "playmaker/core/config.h"
#include "playmaker/core/detection.h"
#include "playmaker/core/log.h"
#include "playmaker/core/referee.h"
#include "playmaker/core/robot_command.h"

namespace playmaker::io {

// One frame of the loop. A plain value.
struct FrameRecord {
  double t_s = 0.0;                     // the loop time of the frame
  std::vector<DetectionFrame> frames;   // the detection frames that arrived this frame
  std::vector<RefereeMessage> referee;  // the referee messages that arrived
  std::string legacy_referee;           // the legacy serial referee's characters that arrived
  bool halt = false;                    // the team halt bit sent with the commands
  bool stale = false;                   // the vision watchdog stopped every robot
  std::string play;                     // the play running (empty: none)
  int play_step = 0;
  std::vector<RobotCommand> commands;  // what was sent, after the command gate
  std::vector<int> halted_ids;  // the robots sent a halt this frame (their commands' halt bit)
  int gate_corrections = 0;     // commands the gate corrected this frame
  double frame_time_s = 0.0;    // the frame's processing time, wall clock

  bool operator==(const FrameRecord&) const = default;
};

struct FrameLogConfig {
  // The configured name; the file opened is this with the start time (UTC) before the extension.
  // Empty: no frame log (the FrameLog stays closed and says nothing).
  std::filesystem::path path;
  std::size_t queue_records = 256;  // about 4 s at 60 frames/s before records are dropped
  double sync_interval_s = 1.0;     // fdatasync at most this often: a crash loses about this much
  // 1 GiB. Measured: a frame of one camera with 12 robots and 6 commands (with wheel speeds) is
  // ~2.5 KB, ~550 MB an hour at 60 frames/s; two cameras about twice that.
  std::uint64_t max_bytes = std::uint64_t{1} << 30;

  bool operator==(const FrameLogConfig&) const = default;
};

// Keys: path (relative to the config file's folder), queue_records (1..65536), sync_interval_s
// (0.01..60), max_bytes (4096..1e13, a whole number). Throws ConfigError naming the key.
void read(config::Node& node, FrameLogConfig& config);

struct FrameLogStats {
  std::uint64_t records_written = 0;
  std::uint64_t dropped_full = 0;    // push() found the queue full
  std::uint64_t dropped_cap = 0;     // the file had reached max_bytes
  std::uint64_t dropped_error = 0;   // lost to a failed write, or the file could not be opened
  std::uint64_t dropped_closed = 0;  // still queued when close() ran out of time, or pushed after
  std::uint64_t write_errors = 0;    // failed write() and fdatasync() calls
  std::uint64_t bytes = 0;           // bytes in the file (the header line included)

  bool operator==(const FrameLogStats&) const = default;
};

// The JSON line of one record, without its newline. Invalid UTF-8 in a string (a play name, the
// legacy referee's bytes) is written as U+FFFD rather than refused.
[[nodiscard]] std::string to_json_line(const FrameRecord& record);
// Parses one record line. False with `*error` saying which key is wrong and how.
bool from_json_line(std::string_view line, FrameRecord* out, std::string* error);

// Not copyable or movable (owns the writer thread). push() and stats() may be called from any
// thread; close() and is_open() from the owner's. The Logger is called from the writer thread: its
// sink must be thread-safe and must not block (an AsyncLogSink's logger is both).
class FrameLog {
 public:
  // Creates the folder and opens a new file for this run (see above), on the caller's thread: at
  // start-up, not in the frame. When that fails the error is logged, the log stays closed
  // (is_open() false) and every push() counts as dropped_error. An empty path: closed, silent.
  // Throws std::invalid_argument for queue_records 0 or a non-positive sync_interval_s.
  FrameLog(FrameLogConfig config, Logger log);
  // Writes to `fd` (taken over, closed at the end) under the name `name`, for tests: a FIFO that
  // nobody reads stalls the writer, /dev/full fails every write with ENOSPC.
  FrameLog(int fd, std::filesystem::path name, FrameLogConfig config, Logger log);
  FrameLog(const FrameLog&) = delete;
  FrameLog& operator=(const FrameLog&) = delete;
  // close() with its default budget.
  ~FrameLog();

  // Hands the record to the writer. Never blocks and never does I/O: a mutex held by the other
  // side for a move, one slot of a ring allocated up front. False when the record was dropped
  // (queue full, log closed or not open), counted in stats().
  bool push(FrameRecord record);

  // Writes what is queued for at most `budget_s`, then gives up on the rest (dropped_closed),
  // fdatasyncs and joins the writer. A writer stuck in the kernel past the budget (a disk that
  // does not answer) is left behind rather than waited for. Idempotent.
  void close(double budget_s = 0.5);

  // A file is open and the writer runs (false after close()).
  [[nodiscard]] bool is_open() const;
  // The file actually written (the timestamped name); empty when none could be opened.
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] FrameLogStats stats() const;

  struct State;  // shared with the writer thread (public for the .cpp only)

 private:
  void start(int fd);

  std::filesystem::path path_;
  // Shared, not owned: a writer thread stuck in write() past close()'s budget keeps it alive.
  std::shared_ptr<State> state_;
  std::thread writer_;
};

// The name a run's log gets: `configured` with "-YYYYMMDD-HHMMSS" (UTC, from `utc_time_s`, seconds
// since the epoch) before the extension, and "-N" after it when `suffix` > 0.
[[nodiscard]] std::filesystem::path timestamped_log_path(const std::filesystem::path& configured,
                                                         std::int64_t utc_time_s, int suffix);

struct FrameLogRead {
  bool ok = false;  // false: the file could not be read or is not a frame log
  std::vector<FrameRecord> records;
  // "file:line: error: ..." for a line that was skipped; "file:line: note: ..." for a torn last
  // line (a crash mid-write), which is expected and skipped.
  std::vector<std::string> diagnostics;
  std::size_t skipped_lines = 0;
};

// Reads a frame log. A torn last line is skipped with a note; a malformed line elsewhere is
// reported and skipped, the rest is read; a file without the header line is refused (ok false).
[[nodiscard]] FrameLogRead read_frame_log(const std::filesystem::path& path);

}  // namespace playmaker::io
