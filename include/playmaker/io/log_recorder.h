#pragma once
// Records a game into an SSL log file off the frame (DESIGN.md §6: the frame never waits for the
// disk): record() moves the record into a queue, a thread of the recorder's own writes it and
// hands the file to the OS at least every flush period, so that a crash loses at most that much.
// The writer takes the queue in batches (batch_period_s), so recording a frame costs it a lock.
// When the queue holds more than its limit (the disk has stalled) new records are dropped and
// counted; a write error (a full disk) stops the recording, and error() says why. Not copyable or
// movable (owns the thread).
//
// Serialising is most of what a record costs, so a frame may hand over a copy of what it records
// instead (DeferredRecords) and leave the encoding to the writer thread: record(batch) queues it,
// the writer calls batch->make() in queue order and writes what it made, and then keeps the spent
// batch for reuse(), so that the frame refills warm buffers instead of allocating.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "playmaker/io/ssl_log.h"

namespace playmaker::io {

struct LogRecorderConfig {
  double flush_period_s = 0.5;
  std::size_t max_queued_bytes = 64u * 1024u * 1024u;
  // The writer takes what is queued this often (or once wake_bytes are waiting), not at every
  // record: record() then only locks and queues, and the frame pays no thread wake-up (a futex
  // call and a context switch, several µs, per record).
  double batch_period_s = 0.05;
  std::size_t wake_bytes = 1024u * 1024u;
};

// Records whose payloads are made on the writer thread, from what the frame copied into the batch.
class DeferredRecords {
 public:
  virtual ~DeferredRecords() = default;
  // Appends the batch's records to `out`, in order. Called once per record(), on the writer
  // thread; may throw (the recording then stops with the error, as for a write error).
  virtual void make(std::vector<LogRecord>& out) = 0;
  // About how many bytes make() will produce, for the queue's limits.
  [[nodiscard]] virtual std::size_t approx_bytes() const = 0;
};

class LogRecorder {
 public:
  // Opens the file at once (LogWriter: throws std::runtime_error naming it when it cannot).
  explicit LogRecorder(const std::filesystem::path& path, LogRecorderConfig config = {});
  // Writes what is queued, flushes and closes.
  ~LogRecorder();
  LogRecorder(const LogRecorder&) = delete;
  LogRecorder& operator=(const LogRecorder&) = delete;

  // Never blocks on the disk. False when the record was dropped (queue full, or stopped by an
  // error).
  bool record(LogRecord record);
  // The same for a batch made later on the writer thread (false: dropped, and kept for reuse).
  bool record(std::unique_ptr<DeferredRecords> batch);
  // A batch the writer has made and written, for the caller to refill (its buffers are warm);
  // nullptr when there is none. The caller knows which kinds it recorded.
  [[nodiscard]] std::unique_ptr<DeferredRecords> reuse();
  // Waits until everything recorded so far is written and flushed.
  void sync();

  [[nodiscard]] std::uint64_t written() const;
  [[nodiscard]] std::uint64_t dropped() const;
  // Empty while all is well; else why the recording stopped.
  [[nodiscard]] std::string error() const;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  struct Entry {
    LogRecord record;
    std::unique_ptr<DeferredRecords> batch;  // when set, `record` is unused
    std::size_t bytes = 0;
  };
  bool enqueue(Entry entry);
  void run();

  std::filesystem::path path_;
  LogRecorderConfig config_;
  std::unique_ptr<LogWriter> writer_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable synced_;
  std::deque<Entry> queue_;
  std::vector<std::unique_ptr<DeferredRecords>> spent_;  // made and written, for reuse()
  std::size_t queued_bytes_ = 0;
  std::uint64_t written_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t taken_ = 0;     // records the thread has taken from the queue
  std::uint64_t recorded_ = 0;  // records accepted
  bool flushed_ = true;         // everything taken has been written and flushed
  bool stop_ = false;
  bool sync_requested_ = false;
  std::string error_;
  std::thread thread_;  // last: started when everything above exists
};

}  // namespace playmaker::io
