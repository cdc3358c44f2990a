#include "playmaker/io/frame_log.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <mutex>
#include <new>
#include <sstream>
#include <thread>

// Allocations made by this thread (the frame thread of the tests), as Drake's LimitMalloc counts
// them: push() must not allocate. Counts per thread, so the writer thread's work is not counted.
namespace {
thread_local std::uint64_t t_allocations = 0;
}  // namespace

void* operator new(std::size_t n) {
  ++t_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
// GCC cannot see that these frees pair with the mallocs above, and says so.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#pragma GCC diagnostic pop

namespace playmaker::io {
namespace {

namespace fs = std::filesystem;
using SteadyClock = std::chrono::steady_clock;

double seconds_since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

// A logger the writer thread may call: records under a mutex.
class SharedCapture {
 public:
  Logger logger() {
    return Logger(
        [this](const LogRecord& r) {
          const std::lock_guard lock(mutex_);
          records_.push_back(r);
        },
        LogLevel::kDebug);
  }
  std::vector<LogRecord> records() {
    const std::lock_guard lock(mutex_);
    return records_;
  }
  std::size_t count(LogLevel level) {
    std::size_t n = 0;
    for (const LogRecord& r : records()) n += r.level == level ? 1 : 0;
    return n;
  }

 private:
  std::mutex mutex_;
  std::vector<LogRecord> records_;
};

class FrameLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("playmaker_frame_log_{}_{}", ::getpid(),
                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  FrameLogConfig config() const {
    FrameLogConfig c;
    c.path = dir_ / "logs" / "frame_log.jsonl";
    return c;
  }

  fs::path dir_;
};

// A frame with every field set to something that is not its default.
FrameRecord full_record(int i, std::string play) {
  FrameRecord r;
  r.t_s = 12.5 + i / 60.0;
  DetectionFrame f;
  f.camera_id = 1;
  f.frame_number = 811 + static_cast<std::uint64_t>(i);
  f.t_capture_s = r.t_s - 0.035;
  f.t_sent_s = r.t_s - 0.031;
  f.balls = {BallDetection{{0.1234567890123, -1.5}, 0.93, {0.0, 0.0}},
             BallDetection{{2.0, 1.0 / 3.0}, 0.5, {640.25, 480.75}}};
  f.robots_blue = {RobotDetection{3, {-1.0, 0.25}, M_PI / 7, 0.99, {12.0, 14.5}},
                   RobotDetection{-1, {4.5, -3.0}, -3.0, 0.1, {0.0, 0.0}}};
  f.robots_yellow = {RobotDetection{15, {1e-9, 2.5e3}, 0.0, 1.0, {0.0, 0.0}}};
  r.frames = {f, DetectionFrame{}};
  RefereeMessage m;
  m.t_s = r.t_s - 0.01;
  m.stage = RefereeStage::kNormalSecondHalf;
  m.stage_time_left_s = 123.4;
  m.command = RefereeCommand::kBallPlacementYellow;
  m.command_counter = 4000000000U;
  m.score_blue = 2;
  m.score_yellow = 1;
  m.goalie_blue = 0;
  m.goalie_yellow = 7;
  m.designated_position_m = Vec2{1.5, -0.75};
  m.blue_on_positive_half = false;
  r.referee = {m, RefereeMessage{}};
  r.legacy_referee = "Sz H";
  r.halt = i % 2 == 0;
  r.stale = i % 3 == 0;
  r.play = std::move(play);
  r.play_step = 2;
  RobotCommand c;
  c.id = 3;
  c.vel_robot_mps = {1.25, -0.5};
  c.angular_radps = -2.0;
  c.kick_speed_mps = 6.5;
  c.chip = true;
  c.dribbler = 0.75;
  c.wheel_speeds_radps = {1.0, -2.0, 3.5, -4.25};
  RobotCommand stopped;
  stopped.id = 4;
  stopped.halt = true;  // written as its id in "halted"
  r.commands = {c, stopped};
  r.halted_ids = {4};
  r.gate_corrections = 3;
  r.frame_time_s = 0.00042;
  return r;
}

TEST_F(FrameLogTest, RoundTripsEveryFieldAndAwkwardPlayNames) {
  const std::vector<std::string> plays = {
      "o_shoot",
      "",
      "say \"hi\"",
      "back\\slash\\",
      std::string("nul\0inside", 10),
      "tab\tnewline\ncarriage\rbell\x07 esc\x1b del\x7f",
      "UTF-8: \xc3\xa9quipe \xe2\x9a\xbd \xf0\x9f\xa4\x96",
      "{\"not\": \"json\"}, ]",
  };
  std::vector<FrameRecord> written;
  fs::path file;
  {
    SharedCapture capture;
    FrameLog log(config(), capture.logger());
    ASSERT_TRUE(log.is_open());
    file = log.path();
    for (std::size_t i = 0; i < plays.size(); ++i) {
      written.push_back(full_record(static_cast<int>(i), plays[i]));
      EXPECT_TRUE(log.push(written.back()));
    }
    log.close();
    const FrameLogStats s = log.stats();
    EXPECT_EQ(s.records_written, plays.size());
    EXPECT_EQ(s.dropped_full + s.dropped_cap + s.dropped_error + s.dropped_closed, 0U);
    EXPECT_EQ(s.write_errors, 0U);
    EXPECT_EQ(s.bytes, fs::file_size(file));
    EXPECT_EQ(capture.count(LogLevel::kError) + capture.count(LogLevel::kWarn), 0U);
  }
  const FrameLogRead read = read_frame_log(file);
  EXPECT_TRUE(read.ok);
  EXPECT_TRUE(read.diagnostics.empty()) << read.diagnostics.front();
  EXPECT_EQ(read.skipped_lines, 0U);
  ASSERT_EQ(read.records.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) EXPECT_EQ(read.records[i], written[i]) << i;

  // The old log's readers looked for these: "t" first, commands as lists.
  std::ifstream in(file);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header.rfind("{\"playmaker_frame_log\":1,\"started_utc\":\"", 0), 0U) << header;
  EXPECT_EQ(first.rfind("{\"t\":12.5,", 0), 0U) << first;
  EXPECT_NE(first.find("\"commands\":[[3,1.25,-0.5,-2.0,6.5,1,0.75,[1.0,-2.0,3.5,-4.25]]"),
            std::string::npos)
      << first;
}

TEST(FrameLogLine, NonFiniteNumbersAreWrittenAsNullAndReadBackAsNaN) {
  FrameRecord r;
  r.t_s = std::numeric_limits<double>::quiet_NaN();
  RobotCommand c;
  c.id = 1;
  c.vel_robot_mps = {std::numeric_limits<double>::infinity(), 0.0};
  c.angular_radps = -std::numeric_limits<double>::infinity();
  r.commands = {c};
  const std::string line = to_json_line(r);
  EXPECT_NE(line.find("\"t\":null"), std::string::npos) << line;
  EXPECT_NE(line.find("[1,null,0.0,null,"), std::string::npos) << line;
  FrameRecord back;
  std::string error;
  ASSERT_TRUE(from_json_line(line, &back, &error)) << error;
  EXPECT_TRUE(std::isnan(back.t_s));
  ASSERT_EQ(back.commands.size(), 1U);
  EXPECT_TRUE(std::isnan(back.commands[0].vel_robot_mps.x()));
  EXPECT_TRUE(std::isnan(back.commands[0].angular_radps));
  EXPECT_EQ(back.commands[0].vel_robot_mps.y(), 0.0);
}

TEST(FrameLogLine, InvalidUtf8IsWrittenAsReplacementCharacters) {
  FrameRecord r;
  r.play = "bad \xff\xfe byte";
  r.legacy_referee = "\x80";
  const std::string line = to_json_line(r);
  FrameRecord back;
  std::string error;
  ASSERT_TRUE(from_json_line(line, &back, &error)) << error;
  EXPECT_EQ(back.play, "bad \xef\xbf\xbd\xef\xbf\xbd byte");
  EXPECT_EQ(back.legacy_referee, "\xef\xbf\xbd");
}

TEST(FrameLogLine, BadLinesSayWhichKeyIsWrong) {
  const std::string good = to_json_line(full_record(0, "p"));
  struct Case {
    std::string line;
    std::string error;
  };
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  const std::vector<Case> cases = {
      {"", "not valid JSON at byte 1"},
      {"{\"t\":1.0,", "not valid JSON"},
      {"[1,2]", "record: expected an object"},
      {replace("\"halt\":true", "\"halt\":1"), "halt: expected true or false, saw 1"},
      {replace("\"play\":\"p\"", "\"plays\":\"p\""), "record: missing key \"play\""},
      {replace("\"camera\":1", "\"camera\":1.5"), "frames[0].camera: expected a whole number"},
      {replace("[3,1.25,-0.5,-2.0,6.5,1,", "[3,1.25,-0.5,-2.0,6.5,2,"),
       "commands[0].chip: 2 is out of range 0..1"},
      {replace("\"BALL_PLACEMENT_YELLOW\"", "\"PLACE\""),
       "referee[0].command: unknown name \"PLACE\""},
      {replace("[0.1234567890123,-1.5,0.93]", "[0.1,-1.5]"),
       "frames[0].balls[0]: expected [x, y, confidence(, px, py)]"},
      {replace("\"frame\":811", "\"frame\":-1"), "frames[0].frame: -1 is out of range"},
  };
  for (const Case& c : cases) {
    FrameRecord out;
    std::string error;
    EXPECT_FALSE(from_json_line(c.line, &out, &error)) << c.line;
    EXPECT_NE(error.find(c.error), std::string::npos) << "saw: " << error << "\nwant: " << c.error;
  }
}

TEST_F(FrameLogTest, TornLastLineIsSkippedAndTheNextRunHasItsOwnFile) {
  fs::path first;
  {
    FrameLog log(config(), Logger::null());
    first = log.path();
    for (int i = 0; i < 3; ++i) log.push(full_record(i, "o_shoot"));
  }
  // A crash in the middle of the fourth line.
  const std::string fourth = to_json_line(full_record(3, "o_shoot"));
  {
    std::ofstream out(first, std::ios::app | std::ios::binary);
    out << fourth.substr(0, fourth.size() / 2);
  }
  fs::path second;
  {
    FrameLog log(config(), Logger::null());
    second = log.path();
    log.push(full_record(9, "d_wall"));
  }
  EXPECT_NE(first, second);
  EXPECT_EQ(first.parent_path(), dir_ / "logs");
  EXPECT_EQ(second.parent_path(), dir_ / "logs");

  const FrameLogRead a = read_frame_log(first);
  EXPECT_TRUE(a.ok);
  ASSERT_EQ(a.records.size(), 3U);
  EXPECT_EQ(a.records[2], full_record(2, "o_shoot"));
  EXPECT_EQ(a.skipped_lines, 1U);
  ASSERT_EQ(a.diagnostics.size(), 1U);
  EXPECT_EQ(a.diagnostics[0],
            first.string() + ":5: note: torn last line (the writer stopped mid-line), skipped");

  const FrameLogRead b = read_frame_log(second);
  EXPECT_TRUE(b.ok);
  EXPECT_TRUE(b.diagnostics.empty());
  ASSERT_EQ(b.records.size(), 1U);
  EXPECT_EQ(b.records[0].play, "d_wall");
}

TEST(FrameLogPath, TakesTheStartTimeInUtcAndASuffixWhenTaken) {
  // 2026-12-16 23:15:00 UTC.
  const std::int64_t t = 1797462900;
  EXPECT_EQ(timestamped_log_path("logs/frame_log.jsonl", t, 0),
            fs::path("logs/frame_log-20261216-231500.jsonl"));
  EXPECT_EQ(timestamped_log_path("logs/frame_log.jsonl", t, 2),
            fs::path("logs/frame_log-20261216-231500-2.jsonl"));
  EXPECT_EQ(timestamped_log_path("frames", t, 0), fs::path("frames-20261216-231500"));
}

TEST_F(FrameLogTest, MalformedLinesInTheMiddleAreReportedWithTheirLineAndSkipped) {
  const fs::path file = dir_ / "edited.jsonl";
  fs::create_directories(dir_);
  {
    std::ofstream out(file);
    out << "{\"playmaker_frame_log\":1,\"started_utc\":\"2026-12-16T23:15:00Z\"}\n"
        << to_json_line(full_record(0, "a")) << "\n"
        << "{\"t\": oops}\n"
        << to_json_line(full_record(1, "b")) << "\n"
        << "\n"
        << to_json_line(full_record(2, "c")) << "\n";
  }
  const FrameLogRead read = read_frame_log(file);
  EXPECT_TRUE(read.ok);
  ASSERT_EQ(read.records.size(), 3U);
  EXPECT_EQ(read.records[2].play, "c");
  EXPECT_EQ(read.skipped_lines, 2U);
  ASSERT_EQ(read.diagnostics.size(), 2U);
  EXPECT_EQ(read.diagnostics[0].rfind(file.string() + ":3: error: not valid JSON", 0), 0U)
      << read.diagnostics[0];
  EXPECT_EQ(read.diagnostics[1].rfind(file.string() + ":5: error: not valid JSON", 0), 0U)
      << read.diagnostics[1];
}

TEST_F(FrameLogTest, AFileThatIsNotAFrameLogIsRefused) {
  fs::create_directories(dir_);
  const fs::path yaml = dir_ / "competition.yaml";
  std::ofstream(yaml) << "frame_log: ../logs/frame_log.jsonl\n";
  const FrameLogRead a = read_frame_log(yaml);
  EXPECT_FALSE(a.ok);
  EXPECT_TRUE(a.records.empty());
  ASSERT_EQ(a.diagnostics.size(), 1U);
  EXPECT_EQ(a.diagnostics[0], yaml.string() +
                                  ":1: error: not a Playmaker frame log (the first line has no "
                                  "\"playmaker_frame_log\" header)");

  // The old, headerless log of the hand-written writer is refused the same way.
  const fs::path old = dir_ / "old.jsonl";
  std::ofstream(old) << "{\"t\":1.0000,\"frames\":[],\"commands\":[]}\n";
  EXPECT_FALSE(read_frame_log(old).ok);

  const fs::path future = dir_ / "future.jsonl";
  std::ofstream(future) << "{\"playmaker_frame_log\":2}\n";
  const FrameLogRead f = read_frame_log(future);
  EXPECT_FALSE(f.ok);
  EXPECT_NE(f.diagnostics.at(0).find("format 2 is not the one this build reads (1)"),
            std::string::npos);

  const FrameLogRead missing = read_frame_log(dir_ / "nothing.jsonl");
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(missing.diagnostics.at(0).find("error: cannot open"), std::string::npos);
}

TEST_F(FrameLogTest, SizeCapDropsCountsAndSaysSoOnce) {
  FrameLogConfig c = config();
  c.max_bytes = 8192;
  SharedCapture capture;
  fs::path file;
  FrameLogStats s;
  {
    FrameLog log(c, capture.logger());
    file = log.path();
    for (int i = 0; i < 100; ++i) {
      log.push(full_record(i, "o_shoot"));
      // Slower than the writer, so that the queue never fills: this is about the cap.
      if (i % 16 == 15) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    log.close(5.0);
    s = log.stats();
  }
  EXPECT_GT(s.records_written, 0U);
  EXPECT_GT(s.dropped_cap, 0U);
  EXPECT_EQ(s.dropped_full, 0U);
  EXPECT_EQ(s.records_written + s.dropped_cap, 100U);
  EXPECT_LE(s.bytes, c.max_bytes);
  EXPECT_EQ(s.bytes, fs::file_size(file));
  EXPECT_EQ(capture.count(LogLevel::kWarn), 1U);
  const FrameLogRead read = read_frame_log(file);
  EXPECT_TRUE(read.diagnostics.empty());
  EXPECT_EQ(read.records.size(), s.records_written);
}

// A FIFO nobody reads, filled: the writer can write nothing more. Opened O_RDWR so that open()
// does not wait for a reader.
int stalled_fifo(const fs::path& path) {
  fs::create_directories(path.parent_path());
  EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0);
  const int fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK);
  EXPECT_GE(fd, 0);
  const std::string block(4096, 'x');
  while (::write(fd, block.data(), block.size()) > 0) {
  }
  while (::write(fd, "x", 1) > 0) {
  }
  return fd;
}

TEST_F(FrameLogTest, AFullQueueDropsAndCountsWithoutBlocking) {
  FrameLogConfig c = config();
  c.queue_records = 8;
  const fs::path fifo = dir_ / "fifo";
  SharedCapture capture;
  FrameLog log(stalled_fifo(fifo), fifo, c, capture.logger());
  std::vector<FrameRecord> records;
  for (int i = 0; i < 1000; ++i) records.push_back(full_record(i, "o_shoot"));
  double worst_s = 0.0;
  std::size_t accepted = 0;
  const SteadyClock::time_point t0 = SteadyClock::now();
  for (FrameRecord& r : records) {
    const SteadyClock::time_point t = SteadyClock::now();
    accepted += log.push(std::move(r)) ? 1u : 0u;
    worst_s = std::max(worst_s, seconds_since(t));
  }
  const double total_s = seconds_since(t0);
  // 8 queued, and at most one more held by the stalled writer.
  EXPECT_GE(accepted, 8U);
  EXPECT_LE(accepted, 9U);
  const FrameLogStats s = log.stats();
  EXPECT_EQ(s.dropped_full, 1000U - accepted);
  EXPECT_EQ(s.records_written, 0U);
  EXPECT_LT(worst_s, 0.05);
  EXPECT_LT(total_s, 0.5);
  RecordProperty("push_total_us", std::to_string(total_s * 1e6));
  RecordProperty("push_worst_us", std::to_string(worst_s * 1e6));

  // The reader comes back: what was queued is written, and the drops are reported once.
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  char buf[65536];
  const SteadyClock::time_point t1 = SteadyClock::now();
  while (log.stats().records_written < accepted && seconds_since(t1) < 5.0) {
    while (::read(reader, buf, sizeof buf) > 0) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(log.stats().records_written, accepted);
  log.close(1.0);
  ::close(reader);
  ASSERT_EQ(capture.count(LogLevel::kWarn), 1U);
  EXPECT_NE(capture.records()[0].message.find("the queue of 8 records was full"), std::string::npos)
      << capture.records()[0].message;
}

TEST_F(FrameLogTest, CloseReturnsWithinItsBudgetWhenTheWriterIsStalled) {
  FrameLogConfig c = config();
  c.queue_records = 32;
  const fs::path fifo = dir_ / "fifo";
  FrameLog log(stalled_fifo(fifo), fifo, c, Logger::null());
  for (int i = 0; i < 20; ++i) log.push(full_record(i, "o_shoot"));
  const SteadyClock::time_point t0 = SteadyClock::now();
  log.close(0.2);
  const double close_s = seconds_since(t0);
  EXPECT_GE(close_s, 0.15);  // it did try for its budget
  EXPECT_LT(close_s, 0.4);
  const FrameLogStats s = log.stats();
  EXPECT_EQ(s.records_written, 0U);
  EXPECT_EQ(s.dropped_closed, 20U);
  EXPECT_FALSE(log.push(full_record(0, "late")));
  EXPECT_EQ(log.stats().dropped_closed, 21U);
  RecordProperty("close_ms", std::to_string(close_s * 1e3));
}

TEST_F(FrameLogTest, WriteErrorsAreCountedAndReportedOncePerKind) {
  // /dev/full fails every write with ENOSPC, as a full disk does.
  const int fd = ::open("/dev/full", O_WRONLY);
  ASSERT_GE(fd, 0);
  SharedCapture capture;
  FrameLog log(fd, "/dev/full", config(), capture.logger());
  for (int i = 0; i < 50; ++i) EXPECT_TRUE(log.push(full_record(i, "o_shoot")));
  log.close(5.0);
  const FrameLogStats s = log.stats();
  EXPECT_EQ(s.records_written, 0U);
  EXPECT_EQ(s.dropped_error, 50U);
  EXPECT_GE(s.write_errors, 51U);  // the header and every record
  EXPECT_EQ(s.bytes, 0U);
  ASSERT_EQ(capture.count(LogLevel::kError), 1U);
  const std::vector<LogRecord> records = capture.records();
  EXPECT_NE(records[0].message.find("/dev/full: write failed: No space left on device"),
            std::string::npos)
      << records[0].message;
}

TEST_F(FrameLogTest, WritesAgainWhenTheDiskTakesDataAgainWithoutATornLine) {
  // A file size limit stands in for a disk that fills up and is then cleared: writes past it fail
  // (EFBIG), the first of them in the middle of a line.
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  SharedCapture capture;
  FrameLog log(config(), capture.logger());
  const auto processed = [&](std::uint64_t n) {
    const SteadyClock::time_point t0 = SteadyClock::now();
    while (seconds_since(t0) < 5.0) {
      const FrameLogStats s = log.stats();
      if (s.records_written + s.dropped_error >= n) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
  };
  log.push(full_record(0, "before"));
  ASSERT_TRUE(processed(1));
  const std::uint64_t before_bytes = log.stats().bytes;
  rlimit limited = saved;
  limited.rlim_cur = before_bytes + 100;  // less than a line
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  for (int i = 0; i < 5; ++i) log.push(full_record(i, "lost"));
  const bool lost_processed = processed(6);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &saved), 0);
  ASSERT_TRUE(lost_processed);
  log.push(full_record(9, "after"));
  log.close(5.0);
  const FrameLogStats s = log.stats();
  EXPECT_EQ(s.records_written, 2U);
  EXPECT_EQ(s.dropped_error, 5U);
  EXPECT_GE(s.write_errors, 5U);
  EXPECT_EQ(capture.count(LogLevel::kError), 1U);
  bool said_again = false;
  for (const LogRecord& r : capture.records())
    said_again |= r.message.find("writing again after") != std::string::npos;
  EXPECT_TRUE(said_again);
  const FrameLogRead read = read_frame_log(log.path());
  EXPECT_TRUE(read.diagnostics.empty()) << read.diagnostics.front();
  ASSERT_EQ(read.records.size(), 2U);
  EXPECT_EQ(read.records[0].play, "before");
  EXPECT_EQ(read.records[1].play, "after");
  EXPECT_EQ(s.bytes, fs::file_size(log.path()));
}

TEST_F(FrameLogTest, AFolderThatCannotBeMadeIsReportedAndFramesAreCountedAsDropped) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "file") << "in the way\n";
  FrameLogConfig c;
  c.path = dir_ / "file" / "frame_log.jsonl";
  SharedCapture capture;
  FrameLog log(c, capture.logger());
  EXPECT_FALSE(log.is_open());
  EXPECT_FALSE(log.push(full_record(0, "o_shoot")));
  EXPECT_EQ(log.stats().dropped_error, 1U);
  EXPECT_EQ(capture.count(LogLevel::kError), 1U);
}

TEST_F(FrameLogTest, PushDoesNotAllocate) {
  FrameLogConfig c = config();
  c.queue_records = 2048;
  FrameLog log(c, Logger::null());
  std::vector<FrameRecord> records;
  for (int i = 0; i < 1000; ++i) records.push_back(full_record(i, "a play name past SSO size"));
  const std::uint64_t before = t_allocations;
  for (FrameRecord& r : records) log.push(std::move(r));
  const std::uint64_t allocations = t_allocations - before;
  EXPECT_EQ(allocations, 0U);
  log.close(5.0);
  EXPECT_EQ(log.stats().records_written, 1000U);
  RecordProperty("bytes_per_record", std::to_string(log.stats().bytes / 1000));
}

TEST(FrameLogConfig, ReadsItsKeysAndRefusesBadValues) {
  config::Node n = config::Node::load_string(
      "path: logs/frames.jsonl\nqueue_records: 64\nsync_interval_s: 0.5\nmax_bytes: 2.0e9\n",
      "config/competition.yaml");
  FrameLogConfig c;
  read(n, c);
  EXPECT_EQ(c.path, fs::path("config/logs/frames.jsonl"));
  EXPECT_EQ(c.queue_records, 64U);
  EXPECT_EQ(c.sync_interval_s, 0.5);
  EXPECT_EQ(c.max_bytes, 2000000000U);

  const std::vector<std::pair<std::string, std::string>> bad = {
      {"queue_records: 0", "queue_records"},
      {"sync_interval_s: .nan", "sync_interval_s"},
      {"sync_interval_s: 0", "sync_interval_s"},
      {"max_bytes: 10", "max_bytes"},
      {"max_bytes: 5000.5", "max_bytes"},
      {"max_bytes: .inf", "max_bytes"},
      {"fsync: true", "fsync"},
  };
  for (const auto& [text, key] : bad) {
    config::Node b = config::Node::load_string(text, "f.yaml");
    FrameLogConfig out;
    try {
      read(b, out);
      ADD_FAILURE() << text << " was accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace playmaker::io
