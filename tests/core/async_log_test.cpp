#include "playmaker/core/async_log.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>

namespace playmaker {
namespace {

using SteadyClock = std::chrono::steady_clock;

double seconds_since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

// A pipe whose ends are closed at the end of the test. The write end stays blocking, as fd 2 is.
struct Pipe {
  Pipe() { EXPECT_EQ(::pipe(fds), 0); }
  ~Pipe() {
    for (const int fd : fds)
      if (fd >= 0) ::close(fd);
  }
  int read_fd() const { return fds[0]; }
  int write_fd() const { return fds[1]; }

  // Fills the pipe until a write would block: a reader that has stopped reading.
  void fill() {
    const int flags = ::fcntl(write_fd(), F_GETFL);
    ASSERT_EQ(::fcntl(write_fd(), F_SETFL, flags | O_NONBLOCK), 0);
    const std::string block(4096, 'x');
    while (::write(write_fd(), block.data(), block.size()) > 0) {
    }
    // Single bytes fill the last partial page.
    while (::write(write_fd(), "x", 1) > 0) {
    }
    ASSERT_EQ(::fcntl(write_fd(), F_SETFL, flags), 0);
  }

  // Reads everything there is now, without waiting.
  std::string drain() {
    const int flags = ::fcntl(read_fd(), F_GETFL);
    ::fcntl(read_fd(), F_SETFL, flags | O_NONBLOCK);
    std::string out;
    char buf[65536];
    for (ssize_t n; (n = ::read(read_fd(), buf, sizeof buf)) > 0;)
      out.append(buf, static_cast<std::size_t>(n));
    ::fcntl(read_fd(), F_SETFL, flags);
    return out;
  }

  int fds[2] = {-1, -1};
};

TEST(AsyncLogSink, WritesLinesInOrderInTheLoggerFormat) {
  Pipe pipe;
  std::string received;
  {
    AsyncLogSink sink(AsyncLogConfig{.fd = pipe.write_fd(), .queue_lines = 64});
    const Logger log = sink.logger(LogLevel::kInfo);
    log.debug("hidden", "below the level");
    // More lines than the queue holds and the pipe buffers: the test reads while they arrive.
    std::thread reader([&] {
      char buf[4096];
      for (;;) {
        const ssize_t n = ::read(pipe.read_fd(), buf, sizeof buf);
        if (n <= 0) break;
        received.append(buf, static_cast<std::size_t>(n));
        if (received.find("line 1999\n") != std::string::npos) break;
      }
    });
    for (int i = 0; i < 2000; ++i) {
      log.info("test", "line {}", i);
      // A slow producer, so that nothing is dropped: this test is about order and format.
      if (i % 32 == 31) {
        EXPECT_TRUE(sink.flush(5.0));
      }
    }
    EXPECT_TRUE(sink.flush(5.0));
    reader.join();
    EXPECT_EQ(sink.dropped(), 0U);
    EXPECT_EQ(sink.written(), 2000U);
  }
  std::string expected;
  for (int i = 0; i < 2000; ++i) expected += "[info] test: line " + std::to_string(i) + "\n";
  // Not EXPECT_EQ: a diff of 2000 lines says less than the first place they differ.
  std::size_t first_difference = 0;
  while (first_difference < std::min(received.size(), expected.size()) &&
         received[first_difference] == expected[first_difference])
    ++first_difference;
  EXPECT_EQ(received.size(), expected.size());
  EXPECT_EQ(first_difference, expected.size()) << "from: " << received.substr(first_difference, 80);
}

TEST(AsyncLogSink, LoggingIntoAStalledPipeReturnsAtOnceAndCountsDrops) {
  Pipe pipe;
  pipe.fill();
  AsyncLogSink sink(AsyncLogConfig{.fd = pipe.write_fd(), .queue_lines = 1024});
  const Logger log = sink.logger(LogLevel::kInfo);
  double worst_call_s = 0.0;
  const SteadyClock::time_point t0 = SteadyClock::now();
  for (int i = 0; i < 100000; ++i) {
    const SteadyClock::time_point t = SteadyClock::now();
    log.warn("frame", "robot {} unseen for {:.3f} s", i % 16, 0.25);
    worst_call_s = std::max(worst_call_s, seconds_since(t));
  }
  const double total_s = seconds_since(t0);
  // A blocking write would hang this loop for good; a slow one would take seconds.
  EXPECT_LT(total_s, 2.0);
  EXPECT_LT(worst_call_s, 0.1);
  // The queue holds 1024 lines and the writer takes at most one more: the rest were dropped.
  EXPECT_GE(sink.dropped(), 100000U - 1025U);
  EXPECT_EQ(sink.written(), 0U);
  EXPECT_FALSE(sink.flush(0.05));
  RecordProperty("total_ms", std::to_string(total_s * 1e3));
  RecordProperty("worst_call_us", std::to_string(worst_call_s * 1e6));
}

TEST(AsyncLogSink, ReportsDroppedLinesOnceTheReaderCatchesUp) {
  Pipe pipe;
  pipe.fill();
  AsyncLogSink sink(AsyncLogConfig{.fd = pipe.write_fd(), .queue_lines = 8});
  const Logger log = sink.logger(LogLevel::kInfo);
  for (int i = 0; i < 20; ++i) log.info("test", "line {}", i);
  const std::uint64_t dropped = sink.dropped();
  // 8 queued, at most one held by the writer.
  EXPECT_GE(dropped, 11U);
  EXPECT_LE(dropped, 12U);
  // The reader catches up: the queued lines, then the count of the lost ones.
  std::string received;
  const SteadyClock::time_point t0 = SteadyClock::now();
  while (received.find("dropped") == std::string::npos && seconds_since(t0) < 5.0) {
    received += pipe.drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(sink.flush(5.0));
  received += pipe.drain();
  const std::string report =
      "[warn] log: " + std::to_string(dropped) + " lines dropped (stderr too slow)\n";
  ASSERT_GE(received.size(), report.size());
  EXPECT_EQ(received.substr(received.size() - report.size()), report);
  // A full queue keeps what it holds and drops what comes: the first lines survive.
  EXPECT_NE(received.find("[info] test: line 7\n"), std::string::npos) << "a line queued";
  EXPECT_EQ(received.find("[info] test: line 19\n"), std::string::npos) << "a dropped line";
}

TEST(AsyncLogSink, DestructionWithAStalledPipeReturnsWithinItsBudget) {
  Pipe pipe;
  pipe.fill();
  auto sink = std::make_unique<AsyncLogSink>(
      AsyncLogConfig{.fd = pipe.write_fd(), .queue_lines = 64, .shutdown_budget_s = 0.2});
  const Logger log = sink->logger(LogLevel::kInfo);
  for (int i = 0; i < 100; ++i) log.error("test", "line {}", i);
  const SteadyClock::time_point t0 = SteadyClock::now();
  sink.reset();
  const double destroy_s = seconds_since(t0);
  EXPECT_GE(destroy_s, 0.15);  // it did try to flush for its budget
  EXPECT_LT(destroy_s, 0.5);
  // A logger that outlives its sink drops what it gets, quietly.
  log.error("test", "after the sink");
}

TEST(AsyncLogSink, DestructionFlushesWhatIsQueued) {
  Pipe pipe;
  {
    AsyncLogSink sink(AsyncLogConfig{.fd = pipe.write_fd()});
    const Logger log = sink.logger(LogLevel::kInfo);
    for (int i = 0; i < 100; ++i) log.info("test", "line {}", i);
  }
  const std::string received = pipe.drain();
  EXPECT_NE(received.find("[info] test: line 0\n"), std::string::npos);
  EXPECT_NE(received.find("[info] test: line 99\n"), std::string::npos);
}

TEST(AsyncLogSink, RejectsABadConfig) {
  EXPECT_THROW(AsyncLogSink(AsyncLogConfig{.queue_lines = 0}), std::invalid_argument);
  EXPECT_THROW(AsyncLogSink(AsyncLogConfig{.fd = -1}), std::invalid_argument);
  EXPECT_THROW(AsyncLogSink(AsyncLogConfig{.poll_timeout_s = std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace playmaker
