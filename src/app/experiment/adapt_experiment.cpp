#include "experiment/adapt_experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "playmaker/core/random.h"
#include "playmaker/play/adaptation.h"
#include "playmaker/play/selection.h"

namespace playmaker::app::experiment {
namespace {

// One adaptation rule's state over one run: choose a play, learn from its outcome.
class Learner {
 public:
  virtual ~Learner() = default;
  // The play to run; `p` gets every play's selection probability for this trial.
  virtual std::size_t choose(Rng& rng, std::span<double> p) = 0;
  virtual void learn(std::size_t chosen, bool success) = 0;
};

// The play module's rules: play::select_play and play::adapted_weight, as in a game.
class WeightLearner final : public Learner {
 public:
  WeightLearner(std::size_t plays, play::AdaptationRule rule)
      : weights_(plays, 1.0), applicable_(plays, 1) {
    config_.rule = rule;
  }
  std::size_t choose(Rng& rng, std::span<double> p) override {
    const play::Selection s = play::select_play(weights_, applicable_, rng);
    std::fill(p.begin(), p.end(), 0.0);
    for (const auto& c : s.candidates) p[c.entry] = c.probability;
    probability_ = s.probability;
    return s.chosen.value_or(0);
  }
  void learn(std::size_t chosen, bool success) override {
    weights_[chosen] =
        play::adapted_weight(config_, weights_[chosen], probability_,
                             success ? play::Outcome::kSucceeded : play::Outcome::kFailed);
    // Divide by the sum (see the header): the probabilities stay as the rule made them.
    const double sum = std::accumulate(weights_.begin(), weights_.end(), 0.0);
    if (sum > 0.0 && std::isfinite(sum))
      for (double& w : weights_) w /= sum;
  }

 private:
  play::AdaptationConfig config_;
  std::vector<double> weights_;
  std::vector<std::uint8_t> applicable_;
  double probability_ = 1.0;
};

// Exp3 (Auer, Cesa-Bianchi, Freund, Schapire 2002), with log-weights.
class Exp3Learner final : public Learner {
 public:
  Exp3Learner(std::size_t plays, int horizon) : log_w_(plays, 0.0), p_(plays, 0.0) {
    const double k = static_cast<double>(plays);
    gamma_ = std::min(1.0, std::sqrt(k * std::log(k) / ((std::exp(1.0) - 1.0) * horizon)));
    if (!(gamma_ > 0.0)) gamma_ = 1.0;  // one play: nothing to learn
  }
  std::size_t choose(Rng& rng, std::span<double> p) override {
    const double top = *std::max_element(log_w_.begin(), log_w_.end());
    double sum = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i) sum += p_[i] = std::exp(log_w_[i] - top);
    const double k = static_cast<double>(p_.size());
    for (double& x : p_) x = (1.0 - gamma_) * x / sum + gamma_ / k;
    std::copy(p_.begin(), p_.end(), p.begin());
    double u = rng.uniform();
    for (std::size_t i = 0; i < p_.size(); ++i) {
      if (u < p_[i]) return chosen_ = i;
      u -= p_[i];
    }
    return chosen_ = p_.size() - 1;
  }
  void learn(std::size_t chosen, bool success) override {
    if (!success) return;  // reward 0: no change
    log_w_[chosen] += gamma_ * (1.0 / p_[chosen]) / static_cast<double>(p_.size());
  }

 private:
  std::vector<double> log_w_;
  std::vector<double> p_;
  double gamma_ = 1.0;
  std::size_t chosen_ = 0;
};

// A Gamma(shape >= 1) draw (Marsaglia and Tsang 2000).
double gamma_draw(Rng& rng, double shape) {
  const double d = shape - 1.0 / 3.0;
  const double c = 1.0 / std::sqrt(9.0 * d);
  for (;;) {
    const double x = rng.gaussian();
    double v = 1.0 + c * x;
    if (v <= 0.0) continue;
    v = v * v * v;
    const double u = rng.uniform();
    if (u < 1.0 - 0.0331 * x * x * x * x) return d * v;
    if (std::log(u) < 0.5 * x * x + d * (1.0 - v + std::log(v))) return d * v;
  }
}

// Thompson sampling on Beta(1 + successes, 1 + failures).
class ThompsonLearner final : public Learner {
 public:
  explicit ThompsonLearner(std::size_t plays) : wins_(plays, 0.0), losses_(plays, 0.0) {}
  std::size_t choose(Rng& rng, std::span<double> p) override {
    std::size_t best = 0;
    double best_theta = -1.0;
    for (std::size_t i = 0; i < wins_.size(); ++i) {
      const double a = gamma_draw(rng, 1.0 + wins_[i]);
      const double b = gamma_draw(rng, 1.0 + losses_[i]);
      const double theta = a / (a + b);
      if (theta > best_theta) best_theta = theta, best = i;
    }
    std::fill(p.begin(), p.end(), 0.0);
    p[best] = 1.0;  // the choice stands in for its probability (see the header)
    return best;
  }
  void learn(std::size_t chosen, bool success) override {
    (success ? wins_ : losses_)[chosen] += 1.0;
  }

 private:
  std::vector<double> wins_;
  std::vector<double> losses_;
};

std::unique_ptr<Learner> make_learner(Rule rule, std::size_t plays, int horizon) {
  switch (rule) {
    case Rule::kNormalized:
      return std::make_unique<WeightLearner>(plays, play::AdaptationRule::kNormalized);
    case Rule::kMultiplicative:
      return std::make_unique<WeightLearner>(plays, play::AdaptationRule::kCompetition);
    case Rule::kExp3:
      return std::make_unique<Exp3Learner>(plays, horizon);
    case Rule::kThompson:
      return std::make_unique<ThompsonLearner>(plays);
  }
  throw std::invalid_argument("unknown rule");
}

// The curve's sums, before dividing by the runs.
struct Sums {
  std::vector<double> esr;
  std::vector<std::vector<double>> selection;
  Sums(std::size_t plays, std::size_t trials)
      : esr(trials, 0.0), selection(plays, std::vector<double>(trials, 0.0)) {}
};

AdaptCurve finish(Sums sums, std::span<const double> bounds_from, int runs) {
  AdaptCurve c;
  c.runs = runs;
  for (double& x : sums.esr) x /= runs;
  for (auto& row : sums.selection)
    for (double& x : row) x /= runs;
  c.esr = std::move(sums.esr);
  c.selection = std::move(sums.selection);
  if (!bounds_from.empty()) {
    c.random = std::accumulate(bounds_from.begin(), bounds_from.end(), 0.0) /
               static_cast<double>(bounds_from.size());
    c.best = *std::max_element(bounds_from.begin(), bounds_from.end());
  }
  return c;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A CSV `playmaker experiment plays` wrote: its header, then defender,play,trials,successes,...
SuccessTable table_from_csv(const std::string& text, const std::string& path) {
  SuccessTable t;
  t.source = path;
  std::array<std::array<bool, 4>, 3> seen{};
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line.rfind("defender,play,trials,successes", 0) != 0)
        throw std::invalid_argument(
            fmt::format("{}:1: error: not a CSV of `playmaker experiment plays` (its header starts "
                        "\"defender,play,trials,successes\")",
                        path));
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    const auto bad = [&](const std::string& what) {
      return std::invalid_argument(fmt::format("{}:{}: error: {}", path, number, what));
    };
    if (cells.size() < 4) throw bad("fewer than 4 columns");
    const auto d = defender_named(cells[0]);
    const auto p = offense_play_named(cells[1]);
    if (!d) throw bad("unknown defender '" + cells[0] + "'");
    if (!p) throw bad("unknown play '" + cells[1] + "'");
    int trials = 0, successes = 0;
    try {
      trials = std::stoi(cells[2]);
      successes = std::stoi(cells[3]);
    } catch (const std::exception&) {
      throw bad("trials and successes must be whole numbers");
    }
    if (trials < 1 || successes < 0 || successes > trials)
      throw bad(fmt::format("{} successes of {} trials", successes, trials));
    t.rate[static_cast<std::size_t>(*d)][static_cast<std::size_t>(*p)] =
        static_cast<double>(successes) / trials;
    seen[static_cast<std::size_t>(*d)][static_cast<std::size_t>(*p)] = true;
  }
  for (Defender d : kDefenders)
    for (OffensePlay p : kOffensePlays)
      if (!seen[static_cast<std::size_t>(d)][static_cast<std::size_t>(p)])
        throw std::invalid_argument(
            fmt::format("{}: error: no row for {} against {}", path, name(p), name(d)));
  return t;
}

void check(const std::vector<double>& success, int runs, int trials) {
  if (success.empty()) throw std::invalid_argument("no plays to adapt over");
  for (double s : success)
    if (!(s >= 0.0 && s <= 1.0))
      throw std::invalid_argument(fmt::format("success probability {} is not in [0, 1]", s));
  if (runs < 1) throw std::invalid_argument("runs must be at least 1");
  if (trials < 1) throw std::invalid_argument("trials must be at least 1");
}

}  // namespace

std::string_view name(Rule rule) {
  switch (rule) {
    case Rule::kNormalized:
      return "normalized";
    case Rule::kMultiplicative:
      return "multiplicative";
    case Rule::kExp3:
      return "exp3";
    case Rule::kThompson:
      return "thompson";
  }
  return "?";
}

std::optional<Rule> rule_named(std::string_view n) {
  for (Rule r : kRules)
    if (name(r) == n) return r;
  return std::nullopt;
}

SuccessTable paper_success_table() {
  return {.source = "paper", .rate = paper_table2()};
}

SuccessTable success_table(const PlaysResult& ours, std::string source) {
  SuccessTable t;
  t.source = std::move(source);
  for (const PairCount& c : ours.pairs) {
    if (c.trials < 1)
      throw std::invalid_argument(
          fmt::format("{}: no trials of {} against {}", t.source, name(c.play), name(c.defender)));
    t.rate[static_cast<std::size_t>(c.defender)][static_cast<std::size_t>(c.play)] =
        static_cast<double>(c.successes) / c.trials;
  }
  return t;
}

SuccessTable load_success_table(std::string_view what) {
  if (what == "paper") return paper_success_table();
  const std::string path(what);
  const std::string text = read_file(path);
  if (path.ends_with(".json")) return success_table(plays_result_from_json(text, path), path);
  if (path.ends_with(".csv")) return table_from_csv(text, path);
  throw std::invalid_argument(path +
                              ": a table is `paper`, or a .json or .csv file of "
                              "`playmaker experiment plays`");
}

double AdaptCurve::regret(int t) const {
  double r = 0.0;
  for (int i = 0; i < t && i < static_cast<int>(esr.size()); ++i)
    r += best - esr[static_cast<std::size_t>(i)];
  return r;
}

AdaptCurve run_adaptation(const AdaptSettings& s) {
  check(s.success, s.runs, s.trials);
  const std::size_t plays = s.success.size();
  const auto trials = static_cast<std::size_t>(s.trials);
  Sums sums(plays, trials);
  std::vector<double> p(plays, 0.0);
  const Rng master(s.seed);
  for (int run = 0; run < s.runs; ++run) {
    Rng rng = master.fork(static_cast<std::uint64_t>(run));
    const auto learner = make_learner(s.rule, plays, s.trials);
    for (std::size_t t = 0; t < trials; ++t) {
      const std::size_t chosen = learner->choose(rng, p);
      double esr = 0.0;
      for (std::size_t i = 0; i < plays; ++i) {
        esr += p[i] * s.success[i];
        sums.selection[i][t] += p[i];
      }
      sums.esr[t] += esr;
      learner->learn(chosen, rng.bernoulli(s.success[chosen]));
    }
  }
  return finish(std::move(sums), s.success, s.runs);
}

AdaptCurve run_online_adaptation(const TrialRunner& runner, const OnlineSettings& s,
                                 const Progress& progress) {
  check({0.5}, s.runs, s.trials);
  if (s.jobs < 0) throw std::invalid_argument("jobs must be at least 1 (0: the machine's cores)");
  const std::size_t plays = kOffensePlays.size();
  const auto trials = static_cast<std::size_t>(s.trials);
  const auto runs = static_cast<std::size_t>(s.runs);
  // Per run: its selection probabilities and outcomes, each written by the run's one thread.
  std::vector<Sums> per_run(runs, Sums(plays, trials));
  const Rng master(s.seed);
  run_in_parallel(
      runs, s.jobs, runs * trials,
      [&](std::size_t run, const std::function<bool()>& unit_done) {
        Rng rng = master.fork(run);
        const auto learner = make_learner(s.rule, plays, s.trials);
        std::vector<double> p(plays, 0.0);
        for (std::size_t t = 0; t < trials; ++t) {
          const std::size_t chosen = learner->choose(rng, p);
          for (std::size_t i = 0; i < plays; ++i) per_run[run].selection[i][t] = p[i];
          const TrialResult r =
              runner.run(kOffensePlays[chosen], s.defender, trial_seed(s.seed, run * trials + t));
          per_run[run].esr[t] = r.scored ? 1.0 : 0.0;
          learner->learn(chosen, r.scored);
          if (!unit_done()) return;
        }
      },
      progress);
  Sums sums(plays, trials);
  for (const Sums& r : per_run) {
    for (std::size_t t = 0; t < trials; ++t) {
      sums.esr[t] += r.esr[t];
      for (std::size_t i = 0; i < plays; ++i) sums.selection[i][t] += r.selection[i][t];
    }
  }
  return finish(std::move(sums), {}, s.runs);
}

std::string to_json(const AdaptReport& r) {
  nlohmann::ordered_json j;
  j["experiment"] = "adapt";
  j["rule"] = name(r.rule);
  j["defender"] = name(r.defender);
  j["table"] = r.table;
  j["seed"] = r.seed;
  j["runs"] = r.curve.runs;
  j["trials"] = r.curve.esr.size();
  j["esr"] = r.curve.esr;
  nlohmann::ordered_json selection = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < r.curve.selection.size() && i < kOffensePlays.size(); ++i)
    selection[std::string(name(kOffensePlays[i]))] = r.curve.selection[i];
  j["selection"] = selection;
  j["random"] = r.curve.random;
  j["best"] = r.curve.best;
  nlohmann::ordered_json regret = nlohmann::ordered_json::object();
  for (int t : kCheckpoints)
    if (t <= static_cast<int>(r.curve.esr.size())) regret[std::to_string(t)] = r.curve.regret(t);
  j["regret"] = regret;
  return j.dump(2);
}

std::string to_csv(const AdaptReport& r) {
  std::string out = "trial,esr";
  for (std::size_t i = 0; i < r.curve.selection.size() && i < kOffensePlays.size(); ++i)
    out += fmt::format(",p_{}", name(kOffensePlays[i]));
  out += ",random,best\n";
  for (std::size_t t = 0; t < r.curve.esr.size(); ++t) {
    out += fmt::format("{},{:.6f}", t + 1, r.curve.esr[t]);
    for (const auto& row : r.curve.selection) out += fmt::format(",{:.6f}", row[t]);
    out += fmt::format(",{:.6f},{:.6f}\n", r.curve.random, r.curve.best);
  }
  return out;
}

std::string comparison_markdown(const SuccessTable& table, std::span<const Defender> defenders,
                                const std::vector<std::vector<AdaptCurve>>& curves) {
  const int trials =
      curves.empty() || curves[0].empty() ? 0 : static_cast<int>(curves[0][0].esr.size());
  std::string out = fmt::format(
      "Expected success rate (ESR) of play selection by rule, table `{}`, {} runs of {} trials; "
      "regret: the expected goals lost against always playing the best play, over all {} "
      "trials.\n\n| defender | rule |",
      table.source, curves.empty() || curves[0].empty() ? 0 : curves[0][0].runs, trials, trials);
  std::string rule = "|---|---|";
  for (int t : kCheckpoints) {
    if (t > trials) continue;
    out += fmt::format(" ESR@{} |", t);
    rule += "---|";
  }
  out += fmt::format(" regret@{} |\n{}---|\n", trials, rule);
  for (std::size_t d = 0; d < defenders.size() && d < curves.size(); ++d) {
    for (std::size_t k = 0; k < kRules.size() && k < curves[d].size(); ++k) {
      const AdaptCurve& c = curves[d][k];
      out += fmt::format("| {} | {} |", name(defenders[d]), name(kRules[k]));
      for (int t : kCheckpoints)
        if (t <= trials) out += fmt::format(" {:.3f} |", c.esr[static_cast<std::size_t>(t - 1)]);
      out += fmt::format(" {:.2f} |\n", c.regret(trials));
    }
    const AdaptCurve& c = curves[d][0];
    out +=
        fmt::format("| {} | (random {:.3f}, best {:.3f}) |", name(defenders[d]), c.random, c.best);
    for (int t : kCheckpoints)
      if (t <= trials) out += " |";
    out += " |\n";
  }
  return out;
}

}  // namespace playmaker::app::experiment
