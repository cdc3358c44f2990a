#pragma once
// The seed paper's play comparison (section 4.1, Table 2) as a reproducible experiment: every
// offensive play against every single defender, N trials per pair (750 by default: 9000 trials),
// each trial the success or not of one simulated two-against-one attack (experiment/trial.h).
//
// Trials are numbered pair-major (defender, then play, as the paper's table reads), and trial g
// runs from a seed derived from the experiment's seed and g alone, so a result is the same for
// any number of threads and any sharding: shard K of N runs the trials g with g % N == K - 1, and
// merging the N shards' results gives exactly the whole run's counts.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "experiment/parallel.h"
#include "experiment/trial.h"

namespace playmaker::app::experiment {

// One of N disjoint slices of the trials (1-based index; 1/1: all of them).
struct Shard {
  int index = 1;
  int count = 1;
  bool operator==(const Shard&) const = default;
};
// "K/N" with 1 <= K <= N; nullopt otherwise.
[[nodiscard]] std::optional<Shard> parse_shard(std::string_view text);

struct PlaysSettings {
  int trials_per_pair = 750;
  std::uint64_t seed = 1;
  int jobs = 0;  // threads; 0: the machine's cores
  Shard shard{};
};

// The successes of one play against one defender.
struct PairCount {
  Defender defender = Defender::kBlock;
  OffensePlay play = OffensePlay::kShootAimRebound;
  int trials = 0;
  int successes = 0;
  std::int64_t goal_time_ms = 0;  // summed over the successes (whole ms: merges add exactly)
  bool operator==(const PairCount&) const = default;
};

struct PlaysResult {
  std::uint64_t seed = 1;
  int trials_per_pair = 0;        // of the whole run (every shard together)
  std::vector<int> shards_in{1};  // the 1-based indices of the shards counted here
  int shard_count = 1;            // N of the shards
  std::vector<PairCount> pairs;   // 12, defender-major, in kDefenders x kOffensePlays order
  double wall_s = 0.0;            // time taken (summed over merged shards)

  [[nodiscard]] bool complete() const { return static_cast<int>(shards_in.size()) == shard_count; }
  [[nodiscard]] const PairCount& pair(Defender d, OffensePlay p) const;
  bool operator==(const PlaysResult&) const = default;
};

// The seed of trial `g` of an experiment seeded `seed`.
[[nodiscard]] std::uint64_t trial_seed(std::uint64_t seed, std::uint64_t g);

// `progress` (experiment/parallel.h) counts the shard's trials.

// Runs this shard's trials on settings.jobs threads. Throws std::invalid_argument on bad settings.
[[nodiscard]] PlaysResult run_plays_experiment(const TrialRunner& runner,
                                               const PlaysSettings& settings,
                                               const Progress& progress = {});

// Combines shards of one run (the same seed, trials per pair and shard count, no shard twice).
// Throws std::invalid_argument saying which input does not fit.
[[nodiscard]] PlaysResult merge(std::span<const PlaysResult> shards);

// The success rate's 95 % Wilson score interval.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};
[[nodiscard]] Interval wilson95(int successes, int trials);

// The paper's Table 2 (success rate per defender and play, in the enums' order), for the
// comparison beside ours.
[[nodiscard]] const std::array<std::array<double, 4>, 3>& paper_table2();

// Outputs. Markdown: the paper's layout (a row per defender, a column per play), each cell the
// success percentage and its 95 % interval, the best play per defender in bold. CSV: a row per
// pair. JSON: one object (settings, shards, and per defender and play trials, successes, rate,
// ci95), which from_json reads back.
[[nodiscard]] std::string to_markdown(const PlaysResult& r);
[[nodiscard]] std::string to_csv(const PlaysResult& r);
[[nodiscard]] std::string to_json(const PlaysResult& r);
// Throws std::invalid_argument with what is wrong, `source` naming the input.
[[nodiscard]] PlaysResult plays_result_from_json(std::string_view text, std::string_view source);

}  // namespace playmaker::app::experiment
