#include "playmaker/io/log_recorder.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <utility>
#include <vector>

namespace playmaker::io {

LogRecorder::LogRecorder(const std::filesystem::path& path, LogRecorderConfig config)
    : path_(path), config_(config), writer_(std::make_unique<LogWriter>(path)) {
  thread_ = std::thread([this] { run(); });
}

LogRecorder::~LogRecorder() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

namespace {
// Spent batches kept for reuse: a few batch periods' worth of frames.
constexpr std::size_t kMaxSpent = 1024;
}  // namespace

bool LogRecorder::record(LogRecord r) {
  const std::size_t bytes = r.payload.size() + kRecordHeaderBytes;
  return enqueue({.record = std::move(r), .batch = nullptr, .bytes = bytes});
}

bool LogRecorder::record(std::unique_ptr<DeferredRecords> batch) {
  if (batch == nullptr) return false;
  const std::size_t bytes = batch->approx_bytes();
  return enqueue({.record = {}, .batch = std::move(batch), .bytes = bytes});
}

std::unique_ptr<DeferredRecords> LogRecorder::reuse() {
  const std::lock_guard lock(mutex_);
  if (spent_.empty()) return nullptr;
  std::unique_ptr<DeferredRecords> batch = std::move(spent_.back());
  spent_.pop_back();
  return batch;
}

bool LogRecorder::enqueue(Entry entry) {
  bool wake = false;
  {
    const std::lock_guard lock(mutex_);
    const std::size_t bytes = entry.bytes;
    if (!error_.empty() || stop_ || queued_bytes_ + bytes > config_.max_queued_bytes) {
      ++dropped_;
      if (entry.batch && spent_.size() < kMaxSpent) spent_.push_back(std::move(entry.batch));
      return false;
    }
    // Only the record that fills the batch wakes the writer early.
    wake = queued_bytes_ < config_.wake_bytes && queued_bytes_ + bytes >= config_.wake_bytes;
    queued_bytes_ += bytes;
    queue_.push_back(std::move(entry));
    ++recorded_;
    flushed_ = false;
  }
  if (wake) wake_.notify_one();
  return true;
}

void LogRecorder::sync() {
  std::unique_lock lock(mutex_);
  const std::uint64_t target = recorded_;
  sync_requested_ = true;
  wake_.notify_one();
  synced_.wait(lock, [&] { return !error_.empty() || (taken_ >= target && flushed_); });
}

std::uint64_t LogRecorder::written() const {
  const std::lock_guard lock(mutex_);
  return written_;
}

std::uint64_t LogRecorder::dropped() const {
  const std::lock_guard lock(mutex_);
  return dropped_;
}

std::string LogRecorder::error() const {
  const std::lock_guard lock(mutex_);
  return error_;
}

void LogRecorder::run() {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(config_.flush_period_s));
  const auto batch_period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(config_.batch_period_s));
  auto last_flush = Clock::now();
  std::vector<Entry> batch;
  std::vector<LogRecord> made;
  for (;;) {
    bool stopping = false;
    bool sync_now = false;
    {
      std::unique_lock lock(mutex_);
      const auto batch_due = Clock::now() + batch_period;
      wake_.wait_until(lock, std::min(last_flush + period, batch_due), [&] {
        return stop_ || sync_requested_ || queued_bytes_ >= config_.wake_bytes;
      });
      stopping = stop_;
      sync_now = sync_requested_;
      sync_requested_ = false;
      batch.clear();
      while (!queue_.empty()) {
        queued_bytes_ -= queue_.front().bytes;
        batch.push_back(std::move(queue_.front()));
        queue_.pop_front();
      }
      taken_ += batch.size();
    }
    std::string failure;
    std::uint64_t n = 0;
    const bool flush_now = stopping || sync_now || Clock::now() - last_flush >= period;
    try {
      for (Entry& e : batch) {
        if (e.batch == nullptr) {
          writer_->write(e.record);
          ++n;
          continue;
        }
        made.clear();
        e.batch->make(made);
        for (const LogRecord& r : made) {
          writer_->write(r);
          ++n;
        }
      }
      if (flush_now) {
        writer_->flush();
        last_flush = Clock::now();
      }
    } catch (const std::exception& e) {
      failure = e.what();
      // Keep what was written before it (a batch that could not be made leaves the file sound;
      // a disk that failed fails again here, and that is all right).
      try {
        writer_->flush();
      } catch (const std::exception&) {
      }
    }
    {
      const std::lock_guard lock(mutex_);
      written_ += n;
      if (!failure.empty() && error_.empty()) error_ = failure;
      for (Entry& e : batch) {
        if (e.batch && spent_.size() < kMaxSpent) spent_.push_back(std::move(e.batch));
      }
      if (flush_now && queue_.empty()) flushed_ = true;
    }
    synced_.notify_all();
    if (stopping) return;
  }
}

}  // namespace playmaker::io
