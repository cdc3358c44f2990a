#include "experiment/parallel.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace playmaker::app::experiment {

void run_in_parallel(
    std::size_t tasks, int jobs, std::size_t total_units,
    const std::function<void(std::size_t task, const std::function<bool()>& unit_done)>& task,
    const Progress& progress) {
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const std::function<bool()> unit_done = [&] {
    ++done;
    return !stop;
  };
  auto work = [&] {
    for (std::size_t i = next++; i < tasks && !stop; i = next++) {
      try {
        task(i, unit_done);
      } catch (...) {
        const std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
      }
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads =
      std::min<std::size_t>(jobs > 0 ? static_cast<std::size_t>(jobs) : cores, tasks);
  {
    std::vector<std::jthread> workers;
    for (std::size_t j = 0; j < threads; ++j) workers.emplace_back(work);
    while (done < total_units && !stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      if (progress) progress(done, total_units);
    }
  }  // joins
  if (failure) std::rethrow_exception(failure);
  if (progress) progress(total_units, total_units);
}

}  // namespace playmaker::app::experiment
