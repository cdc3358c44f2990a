#include "playmaker/io/frame_log.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace playmaker::io {

namespace {

using Json = nlohmann::ordered_json;  // keys in the order written: "t" first, as before
using SteadyClock = std::chrono::steady_clock;

constexpr int kFormatVersion = 1;
constexpr const char* kHeaderKey = "playmaker_frame_log";
constexpr std::size_t kMaxReportedLineErrors = 20;

SteadyClock::duration seconds(double s) {
  s = std::clamp(s, 0.0, 1e6);  // a budget of "forever" must not overflow the clock
  return std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(s));
}

// ---- writing ----

Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

bool pixel_known(const Vec2& pixel) {
  return pixel.x() != 0.0 || pixel.y() != 0.0;
}

Json robots_json(const std::vector<RobotDetection>& robots) {
  Json out = Json::array();
  for (const RobotDetection& r : robots) {
    Json a = {r.id, number(r.pos_m.x()), number(r.pos_m.y()), number(r.orientation_rad),
              number(r.confidence)};
    if (pixel_known(r.pixel)) {
      a.push_back(number(r.pixel.x()));
      a.push_back(number(r.pixel.y()));
    }
    out.push_back(std::move(a));
  }
  return out;
}

Json frame_json(const DetectionFrame& f) {
  Json balls = Json::array();
  for (const BallDetection& b : f.balls) {
    Json a = {number(b.pos_m.x()), number(b.pos_m.y()), number(b.confidence)};
    if (pixel_known(b.pixel)) {
      a.push_back(number(b.pixel.x()));
      a.push_back(number(b.pixel.y()));
    }
    balls.push_back(std::move(a));
  }
  Json j;
  j["camera"] = f.camera_id;
  j["frame"] = f.frame_number;
  j["t_capture"] = number(f.t_capture_s);
  j["t_sent"] = number(f.t_sent_s);
  j["balls"] = std::move(balls);
  j["blue"] = robots_json(f.robots_blue);
  j["yellow"] = robots_json(f.robots_yellow);
  return j;
}

Json referee_json(const RefereeMessage& m) {
  Json j;
  j["t"] = number(m.t_s);
  j["command"] = to_string(m.command);
  j["counter"] = m.command_counter;
  j["stage"] = to_string(m.stage);
  j["stage_time_left"] = number(m.stage_time_left_s);
  j["blue"] = m.score_blue;
  j["yellow"] = m.score_yellow;
  j["goalie_blue"] = m.goalie_blue;
  j["goalie_yellow"] = m.goalie_yellow;
  if (m.designated_position_m)
    j["placement"] = {number(m.designated_position_m->x()), number(m.designated_position_m->y())};
  if (m.blue_on_positive_half) j["blue_positive"] = *m.blue_on_positive_half;
  return j;
}

Json command_json(const RobotCommand& c) {
  Json a = {c.id,
            number(c.vel_robot_mps.x()),
            number(c.vel_robot_mps.y()),
            number(c.angular_radps),
            number(c.kick_speed_mps),
            c.chip ? 1 : 0,
            number(c.dribbler)};
  if (!c.wheel_speeds_radps.empty()) {
    Json wheels = Json::array();
    for (const double w : c.wheel_speeds_radps) wheels.push_back(number(w));
    a.push_back(std::move(wheels));
  }
  return a;
}

std::string dump(const Json& j) {
  // Invalid UTF-8 becomes U+FFFD instead of an exception on the writer thread.
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string utc_text(std::int64_t utc_time_s, const char* format) {
  const std::time_t t = static_cast<std::time_t>(utc_time_s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  const std::size_t n = std::strftime(buf, sizeof buf, format, &tm);
  return std::string(buf, n);
}

// ---- reading ----

// One line's error, caught per line by the reader: it names the key and what was wrong.
struct LineError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw LineError(where + ": " + what);
}

const Json& member(const Json& j, const std::string& where, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) fail(where, fmt::format("missing key \"{}\"", key));
  return *it;
}

double as_number(const Json& v, const std::string& where) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();  // written for non-finite
  if (!v.is_number()) fail(where, "expected a number, saw " + v.dump());
  return v.get<double>();
}

std::int64_t as_integer(const Json& v, const std::string& where, std::int64_t lo, std::int64_t hi) {
  if (!v.is_number_integer()) fail(where, "expected a whole number, saw " + v.dump());
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
    fail(where, fmt::format("{} is out of range {}..{}", v.dump(), lo, hi));
  const std::int64_t i = v.get<std::int64_t>();
  if (i < lo || i > hi) fail(where, fmt::format("{} is out of range {}..{}", i, lo, hi));
  return i;
}

int as_int(const Json& v, const std::string& where) {
  return static_cast<int>(
      as_integer(v, where, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

bool as_bool(const Json& v, const std::string& where) {
  if (!v.is_boolean()) fail(where, "expected true or false, saw " + v.dump());
  return v.get<bool>();
}

std::string as_string(const Json& v, const std::string& where) {
  if (!v.is_string()) fail(where, "expected a string, saw " + v.dump());
  return v.get<std::string>();
}

const Json& as_array(const Json& v, const std::string& where) {
  if (!v.is_array()) fail(where, "expected a list, saw " + v.dump());
  return v;
}

const Json& as_tuple(const Json& v, const std::string& where, std::size_t n, std::size_t n_alt,
                     const char* shape) {
  if (!v.is_array() || (v.size() != n && v.size() != n_alt))
    fail(where, fmt::format("expected {}, saw {}", shape, v.dump()));
  return v;
}

std::string at(const std::string& where, std::size_t i) {
  return fmt::format("{}[{}]", where, i);
}

std::vector<RobotDetection> read_robots(const Json& list, const std::string& where) {
  std::vector<RobotDetection> out;
  for (std::size_t i = 0; i < as_array(list, where).size(); ++i) {
    const std::string w = at(where, i);
    const Json& a = as_tuple(list[i], w, 5, 7, "[id, x, y, orientation, confidence(, px, py)]");
    RobotDetection r;
    r.id = as_int(a[0], w + ".id");
    r.pos_m = {as_number(a[1], w + ".x"), as_number(a[2], w + ".y")};
    r.orientation_rad = as_number(a[3], w + ".orientation");
    r.confidence = as_number(a[4], w + ".confidence");
    if (a.size() == 7) r.pixel = {as_number(a[5], w + ".px"), as_number(a[6], w + ".py")};
    out.push_back(r);
  }
  return out;
}

DetectionFrame read_frame(const Json& j, const std::string& w) {
  if (!j.is_object()) fail(w, "expected an object, saw " + j.dump());
  DetectionFrame f;
  f.camera_id = as_int(member(j, w, "camera"), w + ".camera");
  f.frame_number = static_cast<std::uint64_t>(
      as_integer(member(j, w, "frame"), w + ".frame", 0, std::numeric_limits<std::int64_t>::max()));
  f.t_capture_s = as_number(member(j, w, "t_capture"), w + ".t_capture");
  f.t_sent_s = as_number(member(j, w, "t_sent"), w + ".t_sent");
  const Json& balls = as_array(member(j, w, "balls"), w + ".balls");
  for (std::size_t i = 0; i < balls.size(); ++i) {
    const std::string wb = at(w + ".balls", i);
    const Json& a = as_tuple(balls[i], wb, 3, 5, "[x, y, confidence(, px, py)]");
    BallDetection b;
    b.pos_m = {as_number(a[0], wb + ".x"), as_number(a[1], wb + ".y")};
    b.confidence = as_number(a[2], wb + ".confidence");
    if (a.size() == 5) b.pixel = {as_number(a[3], wb + ".px"), as_number(a[4], wb + ".py")};
    f.balls.push_back(b);
  }
  f.robots_blue = read_robots(member(j, w, "blue"), w + ".blue");
  f.robots_yellow = read_robots(member(j, w, "yellow"), w + ".yellow");
  return f;
}

template <typename E>
E enum_by_name(const std::string& name, int count, const std::string& where) {
  for (int i = 0; i < count; ++i)
    if (to_string(static_cast<E>(i)) == name) return static_cast<E>(i);
  fail(where, "unknown name \"" + name + "\"");
}

RefereeMessage read_referee(const Json& j, const std::string& w) {
  if (!j.is_object()) fail(w, "expected an object, saw " + j.dump());
  RefereeMessage m;
  m.t_s = as_number(member(j, w, "t"), w + ".t");
  m.command = enum_by_name<RefereeCommand>(as_string(member(j, w, "command"), w + ".command"),
                                           kRefereeCommandCount, w + ".command");
  m.command_counter = static_cast<std::uint32_t>(
      as_integer(member(j, w, "counter"), w + ".counter", 0, 0xffffffffLL));
  m.stage = enum_by_name<RefereeStage>(as_string(member(j, w, "stage"), w + ".stage"),
                                       static_cast<int>(RefereeStage::kPostGame) + 1, w + ".stage");
  m.stage_time_left_s = as_number(member(j, w, "stage_time_left"), w + ".stage_time_left");
  m.score_blue = as_int(member(j, w, "blue"), w + ".blue");
  m.score_yellow = as_int(member(j, w, "yellow"), w + ".yellow");
  m.goalie_blue = as_int(member(j, w, "goalie_blue"), w + ".goalie_blue");
  m.goalie_yellow = as_int(member(j, w, "goalie_yellow"), w + ".goalie_yellow");
  if (const auto it = j.find("placement"); it != j.end()) {
    const Json& p = as_tuple(*it, w + ".placement", 2, 2, "[x, y]");
    m.designated_position_m =
        Vec2{as_number(p[0], w + ".placement.x"), as_number(p[1], w + ".placement.y")};
  }
  if (const auto it = j.find("blue_positive"); it != j.end())
    m.blue_on_positive_half = as_bool(*it, w + ".blue_positive");
  return m;
}

RobotCommand read_command(const Json& v, const std::string& w) {
  const Json& a =
      as_tuple(v, w, 7, 8, "[id, vx, vy, angular, kick_speed, chip, dribbler(, [wheels])]");
  RobotCommand c;
  c.id = as_int(a[0], w + ".id");
  c.vel_robot_mps = {as_number(a[1], w + ".vx"), as_number(a[2], w + ".vy")};
  c.angular_radps = as_number(a[3], w + ".angular");
  c.kick_speed_mps = as_number(a[4], w + ".kick_speed");
  c.chip = as_integer(a[5], w + ".chip", 0, 1) == 1;
  c.dribbler = as_number(a[6], w + ".dribbler");
  if (a.size() == 8) {
    const Json& wheels = as_array(a[7], w + ".wheels");
    for (std::size_t i = 0; i < wheels.size(); ++i)
      c.wheel_speeds_radps.push_back(as_number(wheels[i], at(w + ".wheels", i)));
  }
  return c;
}

FrameRecord read_record(const Json& j) {
  if (!j.is_object()) fail("record", "expected an object, saw " + j.dump().substr(0, 40));
  const std::string w = "record";
  FrameRecord r;
  r.t_s = as_number(member(j, w, "t"), "t");
  const Json& frames = as_array(member(j, w, "frames"), "frames");
  for (std::size_t i = 0; i < frames.size(); ++i)
    r.frames.push_back(read_frame(frames[i], at("frames", i)));
  const Json& referee = as_array(member(j, w, "referee"), "referee");
  for (std::size_t i = 0; i < referee.size(); ++i)
    r.referee.push_back(read_referee(referee[i], at("referee", i)));
  r.legacy_referee = as_string(member(j, w, "legacy"), "legacy");
  r.halt = as_bool(member(j, w, "halt"), "halt");
  r.stale = as_bool(member(j, w, "stale"), "stale");
  r.play = as_string(member(j, w, "play"), "play");
  r.play_step = as_int(member(j, w, "step"), "step");
  const Json& commands = as_array(member(j, w, "commands"), "commands");
  for (std::size_t i = 0; i < commands.size(); ++i)
    r.commands.push_back(read_command(commands[i], at("commands", i)));
  const Json& halted = as_array(member(j, w, "halted"), "halted");
  for (std::size_t i = 0; i < halted.size(); ++i)
    r.halted_ids.push_back(as_int(halted[i], at("halted", i)));
  // A command's halt bit is written once, as its id in "halted".
  for (RobotCommand& c : r.commands)
    c.halt = std::find(r.halted_ids.begin(), r.halted_ids.end(), c.id) != r.halted_ids.end();
  r.gate_corrections = as_int(member(j, w, "gate_corrections"), "gate_corrections");
  r.frame_time_s = as_number(member(j, w, "frame_time"), "frame_time");
  return r;
}

}  // namespace

std::string to_json_line(const FrameRecord& r) {
  Json j;
  j["t"] = number(r.t_s);
  Json frames = Json::array();
  for (const DetectionFrame& f : r.frames) frames.push_back(frame_json(f));
  j["frames"] = std::move(frames);
  Json referee = Json::array();
  for (const RefereeMessage& m : r.referee) referee.push_back(referee_json(m));
  j["referee"] = std::move(referee);
  j["legacy"] = r.legacy_referee;
  j["halt"] = r.halt;
  j["stale"] = r.stale;
  j["play"] = r.play;
  j["step"] = r.play_step;
  Json commands = Json::array();
  for (const RobotCommand& c : r.commands) commands.push_back(command_json(c));
  j["commands"] = std::move(commands);
  j["halted"] = r.halted_ids;
  j["gate_corrections"] = r.gate_corrections;
  j["frame_time"] = number(r.frame_time_s);
  return dump(j);
}

bool from_json_line(std::string_view line, FrameRecord* out, std::string* error) {
  try {
    *out = read_record(Json::parse(line.begin(), line.end()));
    return true;
  } catch (const Json::parse_error& e) {
    *error = fmt::format("not valid JSON at byte {}", e.byte);
  } catch (const LineError& e) {
    *error = e.what();
  } catch (const Json::exception& e) {
    *error = e.what();
  }
  return false;
}

void read(config::Node& n, FrameLogConfig& c) {
  std::string path;
  n.get("path", path);
  if (!path.empty()) {
    c.path = path;
    if (c.path.is_relative()) c.path = n.folder() / c.path;
  }
  int queue_records = static_cast<int>(c.queue_records);
  n.get("queue_records", queue_records, 1, 65536);
  c.queue_records = static_cast<std::size_t>(queue_records);
  n.get("sync_interval_s", c.sync_interval_s, 0.01, 60.0);
  if (!std::isfinite(c.sync_interval_s))
    throw n.error("sync_interval_s", "expected a finite number");
  double max_bytes = static_cast<double>(c.max_bytes);
  n.get("max_bytes", max_bytes, 4096.0, 1e13);
  if (!std::isfinite(max_bytes) || max_bytes != std::floor(max_bytes))
    throw n.error("max_bytes", fmt::format("expected a whole number of bytes, saw {}", max_bytes));
  c.max_bytes = static_cast<std::uint64_t>(max_bytes);
  n.finish();
}

std::filesystem::path timestamped_log_path(const std::filesystem::path& configured,
                                           std::int64_t utc_time_s, int suffix) {
  std::string name = configured.stem().string() + "-" + utc_text(utc_time_s, "%Y%m%d-%H%M%S");
  if (suffix > 0) name += "-" + std::to_string(suffix);
  name += configured.extension().string();
  return configured.parent_path() / name;
}

// ---- the writer ----

struct FrameLog::State {
  State(FrameLogConfig c, std::filesystem::path p, Logger l)
      : config(std::move(c)), path(std::move(p)), log(std::move(l)), ring(config.queue_records) {}

  const FrameLogConfig config;
  const std::filesystem::path path;
  const Logger log;
  int fd = -1;  // set before the writer starts, closed by it

  std::mutex mutex;
  std::condition_variable wake;   // the writer: a record, or close
  std::condition_variable done;   // close(): the writer finished
  std::vector<FrameRecord> ring;  // queue_records slots, allocated once
  std::size_t head = 0;
  std::size_t count = 0;
  bool closing = false;
  bool finished = false;
  std::atomic<bool> closing_flag{false};
  SteadyClock::time_point close_deadline{};  // set before closing_flag, read after it

  std::atomic<std::uint64_t> records_written{0};
  std::atomic<std::uint64_t> dropped_full{0};
  std::atomic<std::uint64_t> dropped_cap{0};
  std::atomic<std::uint64_t> dropped_error{0};
  std::atomic<std::uint64_t> dropped_closed{0};
  std::atomic<std::uint64_t> write_errors{0};
  std::atomic<std::uint64_t> bytes{0};

  // The writer's own.
  bool regular_file = true;
  bool dirty = false;  // written since the last fdatasync
  SteadyClock::time_point last_sync{};
  std::vector<int> reported_errnos;
  bool reported_cap = false;
  bool reported_full = false;
  std::uint64_t failures_since_success = 0;

  // Set by close() when it leaves a stuck writer behind: from then on the writer says nothing, as
  // the logger's sink may be gone with its owner.
  std::atomic<bool> abandoned{false};

  template <typename... Args>
  void say(LogLevel level, fmt::format_string<Args...> f, Args&&... args) const {
    if (abandoned.load(std::memory_order_acquire) || !log.enabled(level)) return;
    log.log(level, "frame_log", fmt::format(f, std::forward<Args>(args)...));
  }

  [[nodiscard]] bool past_close_deadline() const {
    return closing_flag.load(std::memory_order_acquire) && SteadyClock::now() >= close_deadline;
  }

  void report_error(const char* call, int error) {
    write_errors.fetch_add(1, std::memory_order_relaxed);
    ++failures_since_success;
    if (std::find(reported_errnos.begin(), reported_errnos.end(), error) != reported_errnos.end())
      return;
    reported_errnos.push_back(error);
    say(LogLevel::kError,
        "{}: {} failed: {}; frames are dropped (and counted) until writing works again",
        path.string(), call, std::strerror(error));
  }

  enum class WriteResult { kWritten, kFailed, kAbandoned };

  // All of `data`, or an error. A descriptor that is not a regular file (a FIFO, a terminal) is
  // polled first, so that close() can always stop the writer; a regular file on a disk that stops
  // answering blocks in the kernel, and close() leaves the writer behind.
  WriteResult write_all(const std::string& data) {
    std::size_t written = 0;
    while (written < data.size()) {
      if (!regular_file) {
        if (past_close_deadline()) return WriteResult::kAbandoned;
        pollfd p{fd, POLLOUT, 0};
        const int ready = ::poll(&p, 1, 20);
        if (ready < 0 && errno != EINTR) {
          report_error("poll", errno);
          return WriteResult::kFailed;
        }
        if (ready <= 0) continue;
      }
      const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
      if (n < 0) {
        if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
        const int error = errno;
        // A line cut short on a full disk would be a malformed line in the middle of the file:
        // cut it off again (O_APPEND writes the next one at the new end).
        if (written > 0 && regular_file) {
          const int cut =
              ::ftruncate(fd, static_cast<off_t>(bytes.load(std::memory_order_relaxed)));
          (void)cut;  // when even that fails, the reader skips the torn line
        }
        report_error("write", error);
        return WriteResult::kFailed;
      }
      written += static_cast<std::size_t>(n);
    }
    return WriteResult::kWritten;
  }

  // Writes one line; false when the writer must stop (close() ran out of time mid-line).
  bool write_line(const std::string& line, bool is_record) {
    if (is_record && bytes.load(std::memory_order_relaxed) + line.size() > config.max_bytes) {
      dropped_cap.fetch_add(1, std::memory_order_relaxed);
      if (!reported_cap) {
        reported_cap = true;
        say(LogLevel::kWarn, "{}: reached its cap of {} bytes; later frames are not logged",
            path.string(), config.max_bytes);
      }
      return true;
    }
    switch (write_all(line)) {
      case WriteResult::kWritten:
        bytes.fetch_add(line.size(), std::memory_order_relaxed);
        if (is_record) records_written.fetch_add(1, std::memory_order_relaxed);
        if (failures_since_success > 0) {
          say(LogLevel::kInfo, "{}: writing again after {} failed calls", path.string(),
              failures_since_success);
          failures_since_success = 0;
        }
        dirty = true;
        return true;
      case WriteResult::kFailed:
        if (is_record) dropped_error.fetch_add(1, std::memory_order_relaxed);
        return true;
      case WriteResult::kAbandoned:
        if (is_record) dropped_closed.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    return true;
  }

  void sync() {
    dirty = false;
    last_sync = SteadyClock::now();
    if (::fdatasync(fd) == 0) return;
    // A FIFO or a terminal has nothing to sync; only a real failure (EIO, ENOSPC) counts.
    if (errno == EINVAL || errno == EROFS) return;
    report_error("fdatasync", errno);
  }

  void run(std::int64_t started_utc_s) {
    // A reader of a FIFO that went away gives EPIPE here rather than a SIGPIPE that ends the
    // process.
    sigset_t pipe_signal;
    sigemptyset(&pipe_signal);
    sigaddset(&pipe_signal, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_signal, nullptr);
    last_sync = SteadyClock::now();

    bool go_on =
        write_line(dump(Json{{kHeaderKey, kFormatVersion},
                             {"started_utc", utc_text(started_utc_s, "%Y-%m-%dT%H:%M:%SZ")}}) +
                       "\n",
                   false);
    const SteadyClock::duration sync_interval = seconds(config.sync_interval_s);
    while (go_on) {
      FrameRecord record;
      {
        std::unique_lock lock(mutex);
        const auto ready = [&] { return count > 0 || closing; };
        if (dirty)
          wake.wait_until(lock, last_sync + sync_interval, ready);
        else
          wake.wait(lock, ready);
        if (count > 0) {
          record = std::move(ring[head]);
          head = (head + 1) % ring.size();
          --count;
        } else if (closing) {
          break;
        } else {
          lock.unlock();
          sync();  // the interval passed with nothing new
          continue;
        }
      }
      try {
        go_on = write_line(to_json_line(record) + "\n", true);
      } catch (const std::exception& e) {  // std::bad_alloc: this record is lost, not the log
        dropped_error.fetch_add(1, std::memory_order_relaxed);
        say(LogLevel::kError, "{}: a record could not be written: {}", path.string(), e.what());
      }
      if (!reported_full && dropped_full.load(std::memory_order_relaxed) > 0) {
        reported_full = true;
        say(LogLevel::kWarn,
            "{}: the queue of {} records was full; frames are dropped (and "
            "counted) while the disk is slower than the loop",
            path.string(), config.queue_records);
      }
      if (dirty && SteadyClock::now() - last_sync >= sync_interval) sync();
      if (past_close_deadline()) break;
    }
    {
      const std::lock_guard lock(mutex);
      dropped_closed.fetch_add(count, std::memory_order_relaxed);
      for (; count > 0; --count, head = (head + 1) % ring.size()) ring[head] = FrameRecord{};
    }
    if (dirty && !past_close_deadline()) sync();
    ::close(fd);
    const std::lock_guard lock(mutex);
    finished = true;
    done.notify_all();
  }
};

namespace {

void check(const FrameLogConfig& c) {
  if (c.queue_records == 0) throw std::invalid_argument("FrameLog: queue_records is 0");
  if (!std::isfinite(c.sync_interval_s) || c.sync_interval_s <= 0.0)
    throw std::invalid_argument(
        fmt::format("FrameLog: sync_interval_s {} is not positive", c.sync_interval_s));
}

}  // namespace

FrameLog::FrameLog(FrameLogConfig config, Logger log) {
  check(config);
  const std::filesystem::path configured = config.path;
  if (configured.empty()) {
    state_ = std::make_shared<State>(std::move(config), std::filesystem::path{}, std::move(log));
    return;
  }
  std::error_code ec;
  if (configured.has_parent_path())
    std::filesystem::create_directories(configured.parent_path(), ec);
  const std::int64_t now_s = static_cast<std::int64_t>(std::time(nullptr));
  int fd = -1;
  std::string error;
  for (int suffix = 0; suffix < 1000 && fd < 0; ++suffix) {
    const std::filesystem::path p = timestamped_log_path(configured, now_s, suffix);
    fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
    if (fd >= 0) {
      path_ = p;
    } else if (errno != EEXIST) {
      error = fmt::format("{}: {}", p.string(), std::strerror(errno));
      if (ec) error += fmt::format(" (creating its folder: {})", ec.message());
      break;
    }
  }
  if (fd < 0) {
    if (error.empty())
      error = fmt::format("{}: 1000 files of this second exist", configured.string());
    log.error("frame_log", "cannot open the frame log {}; frames are not logged", error);
    state_ = std::make_shared<State>(std::move(config), std::filesystem::path{}, std::move(log));
    return;
  }
  state_ = std::make_shared<State>(std::move(config), path_, std::move(log));
  start(fd);
  state_->log.info("frame_log", "frames are logged to {}", path_.string());
}

FrameLog::FrameLog(int fd, std::filesystem::path name, FrameLogConfig config, Logger log)
    : path_(std::move(name)) {
  check(config);
  state_ = std::make_shared<State>(std::move(config), path_, std::move(log));
  if (fd < 0) return;
  start(fd);
}

void FrameLog::start(int fd) {
  State& s = *state_;
  s.fd = fd;
  struct stat st {};
  s.regular_file = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
  // The descriptor is ours: non-blocking, so that a FIFO or terminal that polls writable takes a
  // line in part rather than holding the writer. (No effect on a regular file.)
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) (void)::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
  const std::int64_t now_s = static_cast<std::int64_t>(std::time(nullptr));
  writer_ = std::thread([state = state_, now_s] { state->run(now_s); });
}

FrameLog::~FrameLog() {
  close();
}

bool FrameLog::push(FrameRecord record) {
  State& s = *state_;
  if (s.fd < 0) {
    if (!s.config.path.empty() || !path_.empty())
      s.dropped_error.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  {
    const std::lock_guard lock(s.mutex);
    if (s.closing) {
      s.dropped_closed.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    if (s.count == s.ring.size()) {
      s.dropped_full.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    s.ring[(s.head + s.count) % s.ring.size()] = std::move(record);
    ++s.count;
  }
  s.wake.notify_one();
  return true;
}

void FrameLog::close(double budget_s) {
  if (!writer_.joinable()) return;
  State& s = *state_;
  const SteadyClock::time_point deadline = SteadyClock::now() + seconds(budget_s);
  {
    const std::lock_guard lock(s.mutex);
    s.close_deadline = deadline;
    s.closing = true;
    s.closing_flag.store(true, std::memory_order_release);
  }
  s.wake.notify_all();
  bool finished = false;
  {
    // The writer looks at the deadline between records and every 20 ms of a stalled FIFO.
    std::unique_lock lock(s.mutex);
    finished = s.done.wait_until(lock, deadline + std::chrono::milliseconds(50),
                                 [&] { return s.finished; });
  }
  if (finished) {
    writer_.join();
  } else {
    s.abandoned.store(true, std::memory_order_release);
    s.log.warn("frame_log",
               "{}: the disk did not take the last records within {:.2f} s; "
               "shutting down without them",
               path_.string(), budget_s);
    writer_.detach();
  }
}

bool FrameLog::is_open() const {
  const State& s = *state_;
  return s.fd >= 0 && writer_.joinable();
}

FrameLogStats FrameLog::stats() const {
  const State& s = *state_;
  const auto get = [](const std::atomic<std::uint64_t>& a) {
    return a.load(std::memory_order_relaxed);
  };
  return FrameLogStats{.records_written = get(s.records_written),
                       .dropped_full = get(s.dropped_full),
                       .dropped_cap = get(s.dropped_cap),
                       .dropped_error = get(s.dropped_error),
                       .dropped_closed = get(s.dropped_closed),
                       .write_errors = get(s.write_errors),
                       .bytes = get(s.bytes)};
}

// ---- the reader ----

FrameLogRead read_frame_log(const std::filesystem::path& path) {
  FrameLogRead out;
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    out.diagnostics.push_back(
        fmt::format("{}: error: cannot open: {}", name, std::strerror(errno)));
    return out;
  }
  std::string line;
  std::size_t line_number = 0;
  std::size_t line_errors = 0;
  while (std::getline(in, line)) {
    ++line_number;
    // getline stops at the end of the file without a newline only on the last line: the writer
    // ends every line with one, so a line without it was being written when the writer stopped.
    const bool torn = in.eof();
    if (line_number == 1) {
      const Json header = Json::parse(line, nullptr, false);
      if (header.is_object() && header.contains(kHeaderKey)) {
        const Json& v = header[kHeaderKey];
        if (!v.is_number_integer() || v.get<std::int64_t>() != kFormatVersion) {
          out.diagnostics.push_back(
              fmt::format("{}:1: error: frame log format {} is not the one this build reads ({})",
                          name, v.dump(), kFormatVersion));
          return out;
        }
        out.ok = true;
        continue;
      }
      if (torn) {
        out.ok = true;
        out.diagnostics.push_back(
            fmt::format("{}:1: note: torn header line (the writer stopped while starting)", name));
        ++out.skipped_lines;
        break;
      }
      out.diagnostics.push_back(fmt::format(
          "{}:1: error: not a Playmaker frame log (the first line has no \"{}\" header)", name,
          kHeaderKey));
      return out;
    }
    FrameRecord record;
    std::string error;
    if (from_json_line(line, &record, &error)) {
      out.records.push_back(std::move(record));
      continue;
    }
    ++out.skipped_lines;
    if (torn) {
      out.diagnostics.push_back(fmt::format(
          "{}:{}: note: torn last line (the writer stopped mid-line), skipped", name, line_number));
      break;
    }
    if (++line_errors <= kMaxReportedLineErrors)
      out.diagnostics.push_back(fmt::format("{}:{}: error: {}", name, line_number, error));
  }
  if (line_number == 0) {
    out.ok = true;  // opened, and nothing was written before the writer stopped
    out.diagnostics.push_back(fmt::format("{}: note: empty (no header line)", name));
  }
  if (line_errors > kMaxReportedLineErrors)
    out.diagnostics.push_back(fmt::format("{}: error: {} more malformed lines not listed", name,
                                          line_errors - kMaxReportedLineErrors));
  return out;
}

}  // namespace playmaker::io
