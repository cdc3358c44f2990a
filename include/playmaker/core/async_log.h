#pragma once
// A log sink that never blocks the thread that logs (DESIGN.md §6: the frame never waits). The
// caller formats its line ("[level] component: message\n", as Logger's stderr sink does) and puts
// it in a bounded queue; a writer thread writes the queue to a file descriptor (stderr by default).
// A stalled terminal or a pipe nobody reads fills the queue, and then lines are dropped and
// counted; once the queue drains the writer says how many were lost:
//   [warn] log: 17 lines dropped (stderr too slow)
//
// The writer polls the descriptor with a timeout before each write, in pieces small enough that a
// descriptor which polls writable takes them without blocking, so it can always be stopped. The
// descriptor's flags are left alone: fd 2 is shared with the parent shell, and O_NONBLOCK on it
// would change the shell's stderr too.
//
// Not copyable or movable (owns the writer thread). Loggers made by logger() may be copied freely
// and may outlive the sink: after its destruction they drop what they get.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <thread>

#include "playmaker/core/log.h"

namespace playmaker {

struct AsyncLogConfig {
  int fd = 2;                      // where lines go; not closed by the sink
  std::size_t queue_lines = 4096;  // at ~100 bytes a line, about 400 KiB held at most
  // How long the writer waits in poll() before it looks at its stop flag again.
  double poll_timeout_s = 0.02;
  // What the destructor waits for the queue to drain before it stops the writer anyway.
  double shutdown_budget_s = 0.2;

  bool operator==(const AsyncLogConfig&) const = default;
};

class AsyncLogSink {
 public:
  // Starts the writer thread. Throws std::invalid_argument for a queue of 0 lines, a negative fd,
  // or a non-positive or non-finite timeout.
  explicit AsyncLogSink(AsyncLogConfig config = {});
  AsyncLogSink(const AsyncLogSink&) = delete;
  AsyncLogSink& operator=(const AsyncLogSink&) = delete;
  // Flushes for at most `shutdown_budget_s`, then stops the writer even if the descriptor is
  // still stalled (what was not written is counted as dropped).
  ~AsyncLogSink();

  // A logger whose records at or above `min_level` go through this sink. Thread-safe: any number
  // of threads may log at once; each call formats, takes a mutex for a few moves, and returns.
  [[nodiscard]] Logger logger(LogLevel min_level) const;

  // Waits until every line queued so far is written, at most `budget_s`. True when it was.
  bool flush(double budget_s);

  // Lines dropped because the queue was full (or the sink was stopping), since the start.
  [[nodiscard]] std::uint64_t dropped() const;
  // Lines written to the descriptor, since the start (the sink's own drop reports included).
  [[nodiscard]] std::uint64_t written() const;

  struct State;  // shared with the writer thread and with the loggers (public for the .cpp only)

 private:
  // Shared, not owned: the loggers and, when the descriptor stalls in the kernel past the
  // shutdown budget, a detached writer thread may outlive this object.
  std::shared_ptr<State> state_;
  std::thread writer_;
};

}  // namespace playmaker
