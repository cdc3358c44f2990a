#pragma once
// The experiments' thread pool: independent tasks spread over the cores, progress reported from
// the calling thread, the first failure stopping the rest.

#include <cstddef>
#include <functional>

namespace playmaker::app::experiment {

// Called from the thread that runs the experiment, with the work done so far and the total, about
// every 0.2 s and once at the end.
using Progress = std::function<void(std::size_t done, std::size_t total)>;

// Runs task(i, unit_done) once for every i in [0, tasks) on `jobs` threads (0: the machine's
// cores). A task calls unit_done() after each of its units of work (`total_units` in all, for the
// progress); false means another task failed and it should return. The first exception a task
// throws stops the others and is rethrown here once every thread has finished.
void run_in_parallel(
    std::size_t tasks, int jobs, std::size_t total_units,
    const std::function<void(std::size_t task, const std::function<bool()>& unit_done)>& task,
    const Progress& progress);

}  // namespace playmaker::app::experiment
