#pragma once
// The seed paper's adaptation experiment (section 4, Figure 1) and a comparison past it: a
// playbook of K plays against a fixed opponent, each trial's outcome (a goal or not) drawn from
// the selected play's success probability in a table (the paper's Table 2, or ours from
// `playmaker experiment plays`), the selection probabilities adapted after every trial, all
// weights starting at 1. Averaged over many independent runs, the expected success rate (ESR) at
// trial t, sum_i Pr_t(i) * s_i, shows how fast adaptation finds the best play: it starts at the
// mean of s (random selection) and is bounded by max s (always the best play).
//
// Rules:
// - kNormalized: the paper's Figure 1 rule (w * 2/Pr on success, w * Pr/2 on failure), through
//   play::adapted_weight, the rule the Strategy applies in a game.
// - kMultiplicative: the RoboCup 2002 competition rule (x4 on success, x1/4 on failure), the same.
// - kExp3: Auer et al.'s adversarial bandit (exponential weights on importance-weighted rewards,
//   gamma-mixed with uniform; gamma = min(1, sqrt(K ln K / ((e - 1) T)))).
// - kThompson: Thompson sampling on Beta(1 + successes, 1 + failures) priors.
// The play module's weight range (a floor and a ceiling that keep a live game's weights bounded)
// would change the selection probabilities; here weights are instead divided by their sum after
// every trial, which keeps them finite and leaves the probabilities exactly as the rules make them.
//
// Selection probabilities are exact for the weight rules (w_i / sum w); for Thompson sampling they
// have no closed form and the one-hot choice stands in for them (its mean over runs is the mean
// probability), so its curves carry a little more sampling noise.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "experiment/plays_experiment.h"
#include "experiment/trial.h"

namespace playmaker::app::experiment {

enum class Rule { kNormalized, kMultiplicative, kExp3, kThompson };
inline constexpr std::array kRules{Rule::kNormalized, Rule::kMultiplicative, Rule::kExp3,
                                   Rule::kThompson};
[[nodiscard]] std::string_view name(Rule rule);  // "normalized", "multiplicative", "exp3", ...
[[nodiscard]] std::optional<Rule> rule_named(std::string_view name);

// Success probability per defender (kDefenders order) and play (kOffensePlays order).
struct SuccessTable {
  std::string source;  // "paper" or the file it was read from
  std::array<std::array<double, 4>, 3> rate{};
};
[[nodiscard]] SuccessTable paper_success_table();
[[nodiscard]] SuccessTable success_table(const PlaysResult& ours, std::string source);
// "paper", or a file `playmaker experiment plays` wrote: its .json or its .csv. Throws
// std::invalid_argument saying what is wrong, with the file's name (and line, for CSV).
[[nodiscard]] SuccessTable load_success_table(std::string_view what);

struct AdaptSettings {
  std::vector<double> success;  // the plays' success probabilities
  Rule rule = Rule::kNormalized;
  int runs = 50000;
  int trials = 100;
  std::uint64_t seed = 1;
};

struct AdaptCurve {
  std::vector<double> esr;                     // per trial (index 0: trial 1)
  std::vector<std::vector<double>> selection;  // per play, its mean selection probability per trial
  double random = 0.0;                         // mean of the success probabilities
  double best = 0.0;                           // their maximum
  int runs = 0;
  // sum over trials 1..t of (best - esr): the expected regret against always playing the best.
  [[nodiscard]] double regret(int t) const;
  bool operator==(const AdaptCurve&) const = default;
};

// Throws std::invalid_argument on bad settings (no plays, a probability outside [0, 1], ...).
[[nodiscard]] AdaptCurve run_adaptation(const AdaptSettings& settings);

// Online: every trial is a real simulated attack (TrialRunner), the play selected with
// play::select_play from the run's weights (the Strategy's own selection), the weights adapted
// with the rule (kNormalized or kMultiplicative) from its outcome. `runs` independent runs of
// `trials` trials run `jobs` at a time (0: the cores). The ESR at a trial is the fraction of
// runs whose attack scored; `selection` as above. `progress` as in run_plays_experiment.
struct OnlineSettings {
  Defender defender = Defender::kBlock;
  Rule rule = Rule::kNormalized;
  int runs = 32;
  int trials = 100;
  std::uint64_t seed = 1;
  int jobs = 0;
};
[[nodiscard]] AdaptCurve run_online_adaptation(const TrialRunner& runner,
                                               const OnlineSettings& settings,
                                               const Progress& progress = {});

// JSON: {"experiment": "adapt", "rule", "defender", "table", "runs", "trials", "esr": [T],
// "selection": {play: [T]}, "random", "best", "regret": {"10": .., ...}}. CSV: a row per trial
// (trial, esr, one column per play's selection probability, random, best).
struct AdaptReport {
  AdaptCurve curve;
  Rule rule = Rule::kNormalized;
  Defender defender = Defender::kBlock;
  std::string table;  // the table's source, or "online"
  std::uint64_t seed = 1;
};
[[nodiscard]] std::string to_json(const AdaptReport& r);
[[nodiscard]] std::string to_csv(const AdaptReport& r);

// The trials at which the comparison reports ESR and regret.
inline constexpr std::array kCheckpoints{10, 25, 50, 100};
// The rule comparison: a Markdown table with a row per (defender, rule): ESR at each checkpoint
// (those within `trials`), regret at the last trial. `curves` holds, per defender in
// `defenders`, one curve per rule in kRules order.
[[nodiscard]] std::string comparison_markdown(const SuccessTable& table,
                                              std::span<const Defender> defenders,
                                              const std::vector<std::vector<AdaptCurve>>& curves);

}  // namespace playmaker::app::experiment
