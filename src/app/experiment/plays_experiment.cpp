#include "experiment/plays_experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "experiment/result_json.h"

#include "playmaker/core/random.h"

namespace playmaker::app::experiment {
namespace {

constexpr std::size_t kPairs = kDefenders.size() * kOffensePlays.size();

std::size_t pair_index(Defender d, OffensePlay p) {
  return static_cast<std::size_t>(d) * kOffensePlays.size() + static_cast<std::size_t>(p);
}

std::vector<PairCount> empty_pairs() {
  std::vector<PairCount> pairs;
  for (Defender d : kDefenders)
    for (OffensePlay p : kOffensePlays) pairs.push_back({.defender = d, .play = p});
  return pairs;
}

void check(const PlaysSettings& s) {
  if (s.trials_per_pair < 1) throw std::invalid_argument("trials per pair must be at least 1");
  if (s.jobs < 0) throw std::invalid_argument("jobs must be at least 1 (0: the machine's cores)");
  if (s.shard.count < 1 || s.shard.index < 1 || s.shard.index > s.shard.count) {
    throw std::invalid_argument(
        fmt::format("shard {}/{}: K/N needs 1 <= K <= N", s.shard.index, s.shard.count));
  }
}

double rate(const PairCount& c) {
  return c.trials > 0 ? static_cast<double>(c.successes) / c.trials : 0.0;
}

// The play with the highest success rate against `d` (the first of equals).
OffensePlay best_play(const PlaysResult& r, Defender d) {
  OffensePlay best = kOffensePlays[0];
  for (OffensePlay p : kOffensePlays)
    if (rate(r.pair(d, p)) > rate(r.pair(d, best))) best = p;
  return best;
}

}  // namespace

std::optional<Shard> parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  int k = 0, n = 0;
  try {
    std::size_t used_k = 0, used_n = 0;
    const std::string ks(text.substr(0, slash)), ns(text.substr(slash + 1));
    k = std::stoi(ks, &used_k);
    n = std::stoi(ns, &used_n);
    if (used_k != ks.size() || used_n != ns.size()) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (n < 1 || k < 1 || k > n) return std::nullopt;
  return Shard{.index = k, .count = n};
}

const PairCount& PlaysResult::pair(Defender d, OffensePlay p) const {
  return pairs.at(pair_index(d, p));
}

std::uint64_t trial_seed(std::uint64_t seed, std::uint64_t g) {
  // fork() mixes the stream through splitmix64: neighbouring trials get unrelated seeds.
  return Rng(seed).fork(g).next_u64();
}

PlaysResult run_plays_experiment(const TrialRunner& runner, const PlaysSettings& s,
                                 const Progress& progress) {
  check(s);
  const auto start = std::chrono::steady_clock::now();
  const auto per_pair = static_cast<std::size_t>(s.trials_per_pair);
  std::vector<std::size_t> mine;  // this shard's trial numbers g
  for (std::size_t g = 0; g < kPairs * per_pair; ++g) {
    if (g % static_cast<std::size_t>(s.shard.count) == static_cast<std::size_t>(s.shard.index - 1))
      mine.push_back(g);
  }
  std::vector<TrialResult> results(mine.size());
  run_in_parallel(
      mine.size(), s.jobs, mine.size(),
      [&](std::size_t i, const std::function<bool()>& unit_done) {
        const std::size_t g = mine[i];
        const std::size_t pair = g / per_pair;
        results[i] = runner.run(kOffensePlays[pair % kOffensePlays.size()],
                                kDefenders[pair / kOffensePlays.size()], trial_seed(s.seed, g));
        (void)unit_done();
      },
      progress);

  PlaysResult r;
  r.seed = s.seed;
  r.trials_per_pair = s.trials_per_pair;
  r.shards_in = {s.shard.index};
  r.shard_count = s.shard.count;
  r.pairs = empty_pairs();
  for (std::size_t i = 0; i < mine.size(); ++i) {
    PairCount& c = r.pairs[mine[i] / per_pair];
    ++c.trials;
    if (results[i].scored) {
      ++c.successes;
      c.goal_time_ms += std::llround(results[i].time_s * 1000.0);
    }
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

PlaysResult merge(std::span<const PlaysResult> shards) {
  if (shards.empty()) throw std::invalid_argument("nothing to merge");
  PlaysResult m = shards[0];
  m.shards_in.clear();
  m.pairs = empty_pairs();
  m.wall_s = 0.0;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const PlaysResult& s = shards[i];
    if (s.seed != m.seed || s.trials_per_pair != m.trials_per_pair ||
        s.shard_count != m.shard_count) {
      throw std::invalid_argument(fmt::format(
          "input {}: seed {}, {} trials per pair, {} shards; input 1 has seed {}, {}, {}", i + 1,
          s.seed, s.trials_per_pair, s.shard_count, m.seed, m.trials_per_pair, m.shard_count));
    }
    if (s.pairs.size() != kPairs) {
      throw std::invalid_argument(
          fmt::format("input {}: {} pairs, not {}", i + 1, s.pairs.size(), kPairs));
    }
    for (int k : s.shards_in) {
      if (std::find(m.shards_in.begin(), m.shards_in.end(), k) != m.shards_in.end())
        throw std::invalid_argument(fmt::format("input {}: shard {} is counted twice", i + 1, k));
      m.shards_in.push_back(k);
    }
    for (std::size_t p = 0; p < kPairs; ++p) {
      m.pairs[p].trials += s.pairs[p].trials;
      m.pairs[p].successes += s.pairs[p].successes;
      m.pairs[p].goal_time_ms += s.pairs[p].goal_time_ms;
    }
    m.wall_s += s.wall_s;
  }
  std::sort(m.shards_in.begin(), m.shards_in.end());
  return m;
}

Interval wilson95(int successes, int trials) {
  if (trials <= 0) return {0.0, 1.0};
  constexpr double z = 1.959963984540054;
  const double n = trials;
  const double p = successes / n;
  const double denom = 1.0 + z * z / n;
  const double centre = (p + z * z / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

const std::array<std::array<double, 4>, 3>& paper_table2() {
  static const std::array<std::array<double, 4>, 3> table{{
      {0.723, 0.667, 0.408, 0.492},  // block
      {0.497, 0.573, 0.590, 0.660},  // active_def
      {0.995, 0.431, 0.924, 0.720},  // brick
  }};
  return table;
}

std::string to_markdown(const PlaysResult& r) {
  std::string out = fmt::format(
      "Success rate (%) of each play against each defender: {} trials per pair{}, seed {}; 95 % "
      "Wilson interval in brackets, the best play per defender in bold.\n\n",
      r.trials_per_pair,
      r.complete()
          ? ""
          : fmt::format(" (shards {} of {} only)", fmt::join(r.shards_in, ","), r.shard_count),
      r.seed);
  std::string head = "| defender |", rule = "|---|";
  for (OffensePlay p : kOffensePlays) {
    head += fmt::format(" {} |", label(p));
    rule += "---|";
  }
  out += head + "\n" + rule + "\n";
  for (Defender d : kDefenders) {
    const OffensePlay best = best_play(r, d);
    out += fmt::format("| {} |", name(d));
    for (OffensePlay p : kOffensePlays) {
      const PairCount& c = r.pair(d, p);
      const Interval ci = wilson95(c.successes, c.trials);
      const std::string pct = fmt::format("{:.1f}", 100.0 * rate(c));
      out += fmt::format(" {} ({:.1f}–{:.1f}) |", p == best ? "**" + pct + "**" : pct,
                         100.0 * ci.lo, 100.0 * ci.hi);
    }
    out += "\n";
  }
  out += "\nThe paper's Table 2 (750 trials per pair in UberSim):\n\n" + head + "\n" + rule + "\n";
  for (Defender d : kDefenders) {
    const auto& row = paper_table2()[static_cast<std::size_t>(d)];
    const auto best = std::max_element(row.begin(), row.end()) - row.begin();
    out += fmt::format("| {} |", name(d));
    for (std::size_t i = 0; i < row.size(); ++i) {
      const std::string pct = fmt::format("{:.1f}", 100.0 * row[i]);
      out += fmt::format(" {} |", static_cast<std::ptrdiff_t>(i) == best ? "**" + pct + "**" : pct);
    }
    out += "\n";
  }
  return out;
}

std::string to_csv(const PlaysResult& r) {
  std::string out =
      "defender,play,trials,successes,rate,ci95_lo,ci95_hi,mean_goal_time_s,paper_rate\n";
  for (const PairCount& c : r.pairs) {
    const Interval ci = wilson95(c.successes, c.trials);
    const double mean_t =
        c.successes > 0 ? static_cast<double>(c.goal_time_ms) / 1000.0 / c.successes : 0.0;
    out += fmt::format(
        "{},{},{},{},{:.4f},{:.4f},{:.4f},{:.3f},{:.3f}\n", name(c.defender), name(c.play),
        c.trials, c.successes, rate(c), ci.lo, ci.hi, mean_t,
        paper_table2()[static_cast<std::size_t>(c.defender)][static_cast<std::size_t>(c.play)]);
  }
  return out;
}

std::string to_json(const PlaysResult& r) {
  nlohmann::ordered_json j;
  j["experiment"] = "plays";
  j["seed"] = r.seed;
  j["trials_per_pair"] = r.trials_per_pair;
  j["shard_count"] = r.shard_count;
  j["shards"] = r.shards_in;
  j["complete"] = r.complete();
  j["wall_s"] = r.wall_s;
  nlohmann::ordered_json defenders = nlohmann::ordered_json::object();
  for (Defender d : kDefenders) {
    nlohmann::ordered_json plays = nlohmann::ordered_json::object();
    for (OffensePlay p : kOffensePlays) {
      const PairCount& c = r.pair(d, p);
      const Interval ci = wilson95(c.successes, c.trials);
      plays[std::string(name(p))] = {{"trials", c.trials},
                                     {"successes", c.successes},
                                     {"rate", rate(c)},
                                     {"ci95", {ci.lo, ci.hi}},
                                     {"goal_time_ms", c.goal_time_ms}};
    }
    defenders[std::string(name(d))] = plays;
  }
  j["defenders"] = defenders;
  return j.dump(2);
}

PlaysResult plays_result_from_json(std::string_view text, std::string_view source) {
  const auto fail = [&](const std::string& what) {
    return std::invalid_argument(fmt::format("{}: {}", source, what));
  };
  const nlohmann::json j = parse_result_json(text, source, "plays", "playmaker experiment plays");
  try {
    PlaysResult r;
    r.seed = j.at("seed").get<std::uint64_t>();
    r.trials_per_pair = j.at("trials_per_pair").get<int>();
    r.shard_count = j.at("shard_count").get<int>();
    r.shards_in = j.at("shards").get<std::vector<int>>();
    r.wall_s = j.value("wall_s", 0.0);
    r.pairs = empty_pairs();
    const auto& defenders = j.at("defenders");
    for (PairCount& c : r.pairs) {
      const auto& cell = defenders.at(std::string(name(c.defender))).at(std::string(name(c.play)));
      c.trials = cell.at("trials").get<int>();
      c.successes = cell.at("successes").get<int>();
      c.goal_time_ms = cell.value("goal_time_ms", std::int64_t{0});
      if (c.trials < 0 || c.successes < 0 || c.successes > c.trials)
        throw fail(fmt::format("{} against {}: {} successes of {} trials", name(c.play),
                               name(c.defender), c.successes, c.trials));
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw fail(e.what());
  }
}

}  // namespace playmaker::app::experiment
