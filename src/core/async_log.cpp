#include "playmaker/core/async_log.h"

#include <fmt/format.h>
#include <poll.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace playmaker {

namespace {

using SteadyClock = std::chrono::steady_clock;

SteadyClock::duration seconds(double s) {
  s = std::min(s, 1e6);  // a budget of "forever" must not overflow the clock
  return std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(s));
}

// The largest piece a descriptor that polls writable takes without blocking: a pipe with a free
// slot takes PIPE_BUF bytes at once; a terminal that polls writable has room for a few hundred
// characters (n_tty reports POLLOUT below 256 queued); a regular file always takes it all.
std::size_t safe_chunk_bytes(int fd) {
  struct stat st {};
  if (fstat(fd, &st) != 0) return 256;
  if (S_ISREG(st.st_mode)) return SIZE_MAX;
  if (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode)) return PIPE_BUF;
  return 256;
}

}  // namespace

struct AsyncLogSink::State {
  explicit State(AsyncLogConfig c) : config(c), ring(c.queue_lines) {}

  const AsyncLogConfig config;
  std::mutex mutex;
  std::condition_variable wake;   // the writer: a line arrived, or stop
  std::condition_variable idle;   // flush() and the destructor: drained, or finished
  std::vector<std::string> ring;  // queue_lines slots, allocated once
  std::size_t head = 0;
  std::size_t count = 0;
  std::uint64_t unreported_drops = 0;  // dropped since the last "lines dropped" line
  bool writing = false;                // the writer holds a line it has not finished
  bool finished = false;               // the writer has stopped; pushes are dropped
  std::atomic<bool> stopping{false};
  SteadyClock::time_point stop_deadline{};  // set before `stopping`, read after it
  std::atomic<std::uint64_t> dropped{0};
  std::atomic<std::uint64_t> written{0};

  void push(std::string line) {
    {
      const std::lock_guard lock(mutex);
      if (finished || count == ring.size()) {
        dropped.fetch_add(1, std::memory_order_relaxed);
        if (!finished) ++unreported_drops;
        return;
      }
      ring[(head + count) % ring.size()] = std::move(line);
      ++count;
    }
    wake.notify_one();
  }

  [[nodiscard]] bool past_stop_deadline() const {
    return stopping.load(std::memory_order_acquire) && SteadyClock::now() >= stop_deadline;
  }

  // Writes all of `line`, waiting in poll() for a descriptor that is not ready. False when the
  // descriptor failed (the line is lost) or the stop deadline passed first.
  bool write_line(const std::string& line, std::size_t chunk_bytes) {
    const int timeout_ms = std::max(1, static_cast<int>(std::lround(config.poll_timeout_s * 1e3)));
    std::size_t done = 0;
    while (done < line.size()) {
      if (past_stop_deadline()) return false;
      pollfd p{config.fd, POLLOUT, 0};
      const int ready = ::poll(&p, 1, timeout_ms);
      if (ready < 0 && errno != EINTR) return false;
      if (ready <= 0) continue;
      if ((p.revents & (POLLERR | POLLHUP | POLLNVAL)) != 0) return false;
      const std::size_t n = std::min(chunk_bytes, line.size() - done);
      const ssize_t w = ::write(config.fd, line.data() + done, n);
      if (w < 0) {
        if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
        return false;  // EPIPE, EIO, ...: nowhere to write; the line is dropped
      }
      done += static_cast<std::size_t>(w);
    }
    return true;
  }

  void run() {
    // A reader that went away gives EPIPE here rather than a SIGPIPE that ends the process.
    sigset_t pipe_signal;
    sigemptyset(&pipe_signal);
    sigaddset(&pipe_signal, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_signal, nullptr);
    const std::size_t chunk_bytes = safe_chunk_bytes(config.fd);

    std::string line;
    for (;;) {
      {
        std::unique_lock lock(mutex);
        writing = false;
        if (count == 0 && unreported_drops == 0) idle.notify_all();
        wake.wait(lock, [&] {
          return count > 0 || unreported_drops > 0 || stopping.load(std::memory_order_acquire);
        });
        if (count > 0) {
          line = std::move(ring[head]);
          head = (head + 1) % ring.size();
          --count;
        } else if (unreported_drops > 0) {
          line = fmt::format("[warn] log: {} lines dropped (stderr too slow)\n", unreported_drops);
          unreported_drops = 0;
        } else {
          break;  // stopping, and nothing left
        }
        writing = true;
      }
      if (write_line(line, chunk_bytes)) {
        written.fetch_add(1, std::memory_order_relaxed);
      } else {
        dropped.fetch_add(1, std::memory_order_relaxed);
        if (past_stop_deadline()) break;
      }
    }
    const std::lock_guard lock(mutex);
    dropped.fetch_add(count, std::memory_order_relaxed);
    for (; count > 0; --count, head = (head + 1) % ring.size()) ring[head].clear();
    writing = false;
    finished = true;
    idle.notify_all();
  }
};

AsyncLogSink::AsyncLogSink(AsyncLogConfig config) {
  if (config.queue_lines == 0) throw std::invalid_argument("AsyncLogSink: queue_lines is 0");
  if (config.fd < 0)
    throw std::invalid_argument(fmt::format("AsyncLogSink: fd {} is negative", config.fd));
  if (!std::isfinite(config.poll_timeout_s) || config.poll_timeout_s <= 0.0)
    throw std::invalid_argument(
        fmt::format("AsyncLogSink: poll_timeout_s {} is not positive", config.poll_timeout_s));
  if (!std::isfinite(config.shutdown_budget_s) || config.shutdown_budget_s < 0.0)
    throw std::invalid_argument(
        fmt::format("AsyncLogSink: shutdown_budget_s {} is negative", config.shutdown_budget_s));
  state_ = std::make_shared<State>(config);
  writer_ = std::thread([s = state_] { s->run(); });
}

AsyncLogSink::~AsyncLogSink() {
  State& s = *state_;
  const SteadyClock::time_point deadline = SteadyClock::now() + seconds(s.config.shutdown_budget_s);
  {
    const std::lock_guard lock(s.mutex);
    s.stop_deadline = deadline;
    s.stopping.store(true, std::memory_order_release);
  }
  s.wake.notify_all();
  bool finished = false;
  {
    // The writer looks at its deadline at least every poll timeout; the extra wait covers that.
    std::unique_lock lock(s.mutex);
    finished = s.idle.wait_until(
        lock, deadline + 2 * seconds(s.config.poll_timeout_s) + std::chrono::milliseconds(20),
        [&] { return s.finished; });
  }
  // A writer still inside write() after all that is stuck in the kernel (a descriptor that polled
  // writable and then blocked): it holds its own reference to the state and ends when write does.
  if (finished)
    writer_.join();
  else
    writer_.detach();
}

Logger AsyncLogSink::logger(LogLevel min_level) const {
  return Logger(
      [s = state_](const LogRecord& r) {
        s->push(fmt::format("[{}] {}: {}\n", to_string(r.level), r.component, r.message));
      },
      min_level);
}

bool AsyncLogSink::flush(double budget_s) {
  State& s = *state_;
  std::unique_lock lock(s.mutex);
  return s.idle.wait_until(lock, SteadyClock::now() + seconds(std::max(0.0, budget_s)), [&] {
    return s.finished || (s.count == 0 && s.unreported_drops == 0 && !s.writing);
  });
}

std::uint64_t AsyncLogSink::dropped() const {
  return state_->dropped.load(std::memory_order_relaxed);
}

std::uint64_t AsyncLogSink::written() const {
  return state_->written.load(std::memory_order_relaxed);
}

}  // namespace playmaker
