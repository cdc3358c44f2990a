#pragma once
// One thread that runs jobs handed to it from the frame, so that the frame never waits for the
// disk (DESIGN.md §6: weight saves, playbook reloads). post() never blocks: the queue is bounded
// and a job that does not fit is refused and counted. Jobs run one at a time in the order posted.
// Not copyable or movable (owns the thread).

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace playmaker {

class BackgroundWorker {
 public:
  explicit BackgroundWorker(std::size_t capacity = 8);
  // Waits for the jobs still queued (see drain) for at most a second, then stops the thread.
  ~BackgroundWorker();
  BackgroundWorker(const BackgroundWorker&) = delete;
  BackgroundWorker& operator=(const BackgroundWorker&) = delete;

  // Queues `job`; false (and counted in refused()) when the queue is full. Never blocks.
  bool post(std::function<void()> job);
  // Waits until every job posted so far has run, for at most `budget_s`; false when time ran out.
  bool drain(double budget_s);

  [[nodiscard]] std::uint64_t refused() const;
  [[nodiscard]] std::uint64_t done() const;
  // Whether a job is queued or running.
  [[nodiscard]] bool busy() const;

 private:
  void run();

  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  std::deque<std::function<void()>> jobs_;
  bool running_job_ = false;
  bool stop_ = false;
  std::uint64_t refused_ = 0;
  std::uint64_t done_ = 0;
  std::thread thread_;  // last: started when everything above exists
};

}  // namespace playmaker
