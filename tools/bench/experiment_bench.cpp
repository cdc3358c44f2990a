// The paper's experiments (issue 14).
// - BM_ExperimentTrial/<defender>: one whole two-against-one trial of `playmaker experiment plays`
//   (shoot with aim and rebound), the harness built, stepped until the goal or 20 s, seeds cycling
//   over 16 trials. Target: the default 9000-trial run under 5 minutes on two cores, so a trial's
//   mean under about 60 ms of one core.
// - BM_AdaptExperiment/<rule>: `playmaker experiment adapt`'s table-driven run for one defender,
//   5000 runs of 100 trials on the paper's Table 2 (block). Target: 50000 runs under 10 s on one
//   core, so this under 1 s.

#include <benchmark/benchmark.h>

#include <vector>

#include "app_config.h"
#include "experiment/adapt_experiment.h"
#include "experiment/plays_experiment.h"
#include "experiment/trial.h"

namespace playmaker::app::experiment {
namespace {

void BM_ExperimentTrial(benchmark::State& state, Defender defender) {
  const TrialRunner runner(load_app_config(default_config_path()));
  std::uint64_t g = 0;
  int scored = 0, trials = 0;
  for (auto _ : state) {
    const TrialResult r =
        runner.run(OffensePlay::kShootAimRebound, defender, trial_seed(1, g++ % 16));
    scored += r.scored ? 1 : 0;
    ++trials;
    benchmark::DoNotOptimize(r);
  }
  state.counters["success_rate"] = trials > 0 ? static_cast<double>(scored) / trials : 0.0;
}
BENCHMARK_CAPTURE(BM_ExperimentTrial, block, Defender::kBlock)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExperimentTrial, active_def, Defender::kActiveDef)
    ->Unit(benchmark::kMillisecond);

void BM_AdaptExperiment(benchmark::State& state, Rule rule) {
  const auto& row = paper_table2()[0];
  const AdaptSettings settings{.success = std::vector<double>(row.begin(), row.end()),
                               .rule = rule,
                               .runs = 5000,
                               .trials = 100,
                               .seed = 1};
  for (auto _ : state) benchmark::DoNotOptimize(run_adaptation(settings));
}
BENCHMARK_CAPTURE(BM_AdaptExperiment, normalized, Rule::kNormalized)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AdaptExperiment, thompson, Rule::kThompson)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace playmaker::app::experiment
