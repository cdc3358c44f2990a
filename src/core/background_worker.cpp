#include "playmaker/core/background_worker.h"

#include <chrono>

namespace playmaker {

BackgroundWorker::BackgroundWorker(std::size_t capacity)
    : capacity_(capacity == 0 ? 1 : capacity), thread_([this] { run(); }) {}

BackgroundWorker::~BackgroundWorker() {
  (void)drain(1.0);
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
    jobs_.clear();  // whatever did not run in time is given up
  }
  wake_.notify_all();
  // A job that is still running (a disk that does not answer) is waited for: a detached thread
  // would run on into freed memory.
  thread_.join();
}

bool BackgroundWorker::post(std::function<void()> job) {
  {
    const std::lock_guard lock(mutex_);
    if (stop_ || jobs_.size() >= capacity_) {
      ++refused_;
      return false;
    }
    jobs_.push_back(std::move(job));
  }
  wake_.notify_one();
  return true;
}

bool BackgroundWorker::drain(double budget_s) {
  std::unique_lock lock(mutex_);
  return idle_.wait_for(lock, std::chrono::duration<double>(budget_s),
                        [this] { return jobs_.empty() && !running_job_; });
}

std::uint64_t BackgroundWorker::refused() const {
  const std::lock_guard lock(mutex_);
  return refused_;
}

std::uint64_t BackgroundWorker::done() const {
  const std::lock_guard lock(mutex_);
  return done_;
}

bool BackgroundWorker::busy() const {
  const std::lock_guard lock(mutex_);
  return !jobs_.empty() || running_job_;
}

void BackgroundWorker::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
    if (stop_) return;
    std::function<void()> job = std::move(jobs_.front());
    jobs_.pop_front();
    running_job_ = true;
    lock.unlock();
    try {
      job();
    } catch (...) {
      // A job reports its own errors; one that throws must not take the thread down.
    }
    lock.lock();
    running_job_ = false;
    ++done_;
    if (jobs_.empty()) idle_.notify_all();
  }
}

}  // namespace playmaker
