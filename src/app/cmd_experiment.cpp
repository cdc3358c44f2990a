// playmaker experiment plays [--trials N] [--seed S] [--jobs J] [--shard K/N] [--json] [--out DIR]
//   the seed paper's play comparison (Table 2): the four offensive plays against the three single
//   defenders, N simulated trials per pair; table2.md, .csv, .json and .png in DIR.
// playmaker experiment merge FILE.json... [--json] [--out DIR]
//   combines the JSONs of the shards of one `experiment plays` run into the whole run's table.
// playmaker experiment adapt [--table paper|FILE] [--defender D]... [--rule R] [--runs N]
//                            [--trials T] [--seed S] [--json] [--out DIR] [--online [--jobs J]]
//   the paper's adaptation experiment (Figure 1) on a success table, or --online on real
//   simulated trials; figure1*.csv, .json and .png (online*.* for --online) in DIR.
// playmaker experiment trial --play P --defender D [--seed S] [--every N]
//   one trial of the play comparison, the ball, the robots and the offense's play every N frames.
// playmaker experiment compare [--table paper|FILE] [--runs N] [--trials T] [--seed S] [--out DIR]
//   the paper's two rules beside Exp3 and Thompson sampling: compare.md, .csv, .json and .png.
//
// Text goes to stdout (the table, or one JSON object with --json), progress to stderr when it is
// a terminal; files go to --out (default: the current folder), which is made if missing.

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app_config.h"
#include "commands.h"
#include "experiment/adapt_experiment.h"
#include "experiment/figures.h"
#include "experiment/plays_experiment.h"
#include "experiment/progress.h"
#include "experiment/trial.h"

namespace playmaker::app {
namespace {

using namespace experiment;

struct ExperimentOptions {
  std::string config_path;
  std::string out = ".";
  bool json = false;
  std::uint64_t seed = 1;
  int jobs = 0;
  // plays
  int trials_per_pair = 750;
  std::string shard = "1/1";
  // merge
  std::vector<std::string> inputs;
  // adapt, compare
  std::string table = "paper";
  std::vector<std::string> defenders;
  std::string rule = "normalized";
  int runs = 0;    // 0: the default (50000; 8 online)
  int trials = 0;  // 0: the default (100)
  bool online = false;
  // trial
  std::string play = "shoot_aim_rebound";
  std::string defender = "block";
  int every = 30;
};

std::filesystem::path out_file(const ExperimentOptions& o, const std::string& file) {
  const std::filesystem::path dir(o.out);
  std::filesystem::create_directories(dir);
  return dir / file;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error(path.string() + ": cannot be written");
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TrialRunner make_runner(const ExperimentOptions& o) {
  return TrialRunner(load_app_config(o.config_path.empty() ? default_config_path()
                                                           : std::filesystem::path(o.config_path)));
}

// table2.* (or table2-shard-K-of-N.* for a shard) in --out, the table or JSON on stdout.
void write_plays_outputs(const ExperimentOptions& o, const PlaysResult& r) {
  const std::string stem = r.complete() ? "table2"
                                        : fmt::format("table2-shard-{}-of-{}",
                                                      fmt::join(r.shards_in, "-"), r.shard_count);
  write_text(out_file(o, stem + ".md"), to_markdown(r));
  write_text(out_file(o, stem + ".csv"), to_csv(r));
  write_text(out_file(o, stem + ".json"), to_json(r) + "\n");
  write_bar_chart(out_file(o, stem + ".png"), table2_chart(r));
  fmt::print("{}\n", o.json ? to_json(r) : to_markdown(r));
  fmt::print(stderr, "experiment: {:.1f} s; wrote {}.{{md,csv,json,png}} in {}\n", r.wall_s, stem,
             o.out);
}

int run_plays(const ExperimentOptions& o) {
  const auto shard = parse_shard(o.shard);
  if (!shard) {
    fmt::print(stderr,
               "playmaker experiment plays: --shard: expected K/N with 1 <= K <= N, saw "
               "'{}'\n",
               o.shard);
    return 2;
  }
  return guarded("experiment plays", [&] {
    const TrialRunner runner = make_runner(o);
    ProgressBar bar("trials");
    const PlaysResult r = run_plays_experiment(
        runner,
        {.trials_per_pair = o.trials_per_pair, .seed = o.seed, .jobs = o.jobs, .shard = *shard},
        [&](std::size_t done, std::size_t total) { bar.update(done, total); });
    write_plays_outputs(o, r);
    return 0;
  });
}

int run_merge(const ExperimentOptions& o) {
  return guarded("experiment merge", [&] {
    std::vector<PlaysResult> shards;
    for (const std::string& file : o.inputs)
      shards.push_back(plays_result_from_json(read_text(file), file));
    const PlaysResult r = merge(shards);
    if (!r.complete()) {
      fmt::print(stderr, "experiment merge: shards {} of {}: the table is not the whole run's\n",
                 fmt::join(r.shards_in, ","), r.shard_count);
    }
    write_plays_outputs(o, r);
    return 0;
  });
}

std::vector<Defender> chosen_defenders(const ExperimentOptions& o, std::vector<Defender> fallback) {
  if (o.defenders.empty()) return fallback;
  std::vector<Defender> out;
  for (const std::string& d : o.defenders) out.push_back(*defender_named(d));  // CLI-checked
  return out;
}

AdaptReport table_driven(const SuccessTable& table, Defender d, Rule rule, int runs, int trials,
                         std::uint64_t seed) {
  const auto& row = table.rate[static_cast<std::size_t>(d)];
  AdaptReport r;
  r.curve = run_adaptation({.success = std::vector<double>(row.begin(), row.end()),
                            .rule = rule,
                            .runs = runs,
                            .trials = trials,
                            .seed = seed});
  r.rule = rule;
  r.defender = d;
  r.table = table.source;
  r.seed = seed;
  return r;
}

std::string summary_line(const AdaptReport& r) {
  const auto& esr = r.curve.esr;
  return fmt::format(
      "{} ({} rule, table {}): ESR {:.3f} at trial 1 -> {:.3f} at trial {}; "
      "random {:.3f}, best play {:.3f}; regret {:.2f}",
      name(r.defender), name(r.rule), r.table, esr.front(), esr.back(), esr.size(), r.curve.random,
      r.curve.best, r.curve.regret(static_cast<int>(esr.size())));
}

int run_adapt(const ExperimentOptions& o) {
  return guarded("experiment adapt", [&] {
    const SuccessTable table = load_success_table(o.table);
    const Rule rule = *rule_named(o.rule);  // CLI-checked
    const int trials = o.trials > 0 ? o.trials : 100;
    if (o.online) {
      const TrialRunner runner = make_runner(o);
      const int runs = o.runs > 0 ? o.runs : 32;
      std::string json_all = "";
      for (Defender d : chosen_defenders(o, {Defender::kBlock})) {
        ProgressBar bar(fmt::format("online {}", name(d)));
        AdaptReport online;
        online.curve = run_online_adaptation(
            runner,
            {.defender = d,
             .rule = rule,
             .runs = runs,
             .trials = trials,
             .seed = o.seed,
             .jobs = o.jobs},
            [&](std::size_t done, std::size_t total) { bar.update(done, total); });
        const AdaptReport offline = table_driven(table, d, rule, 50000, trials, o.seed);
        online.curve.random = offline.curve.random;  // the bounds are the table's
        online.curve.best = offline.curve.best;
        online.rule = rule;
        online.defender = d;
        online.table = "online";
        online.seed = o.seed;
        const std::string stem = fmt::format("online-{}-{}", name(d), name(rule));
        write_text(out_file(o, stem + ".csv"), to_csv(online));
        write_text(out_file(o, stem + ".json"), to_json(online) + "\n");
        write_line_charts(out_file(o, stem + ".png"), online_panels(online, offline));
        if (o.json) {
          fmt::print("{}\n", to_json(online));
        } else {
          fmt::print("{}\n  table-driven: {}\n", summary_line(online), summary_line(offline));
        }
      }
      return 0;
    }
    const int runs = o.runs > 0 ? o.runs : 50000;
    std::vector<AdaptReport> reports;
    for (Defender d : chosen_defenders(o, {Defender::kBlock, Defender::kActiveDef}))
      reports.push_back(table_driven(table, d, rule, runs, trials, o.seed));
    for (const AdaptReport& r : reports) {
      const std::string stem = fmt::format("figure1-{}-{}", name(r.defender), name(rule));
      write_text(out_file(o, stem + ".csv"), to_csv(r));
      write_text(out_file(o, stem + ".json"), to_json(r) + "\n");
    }
    write_line_charts(out_file(o, fmt::format("figure1-{}.png", name(rule))),
                      figure1_panels(reports));
    if (o.json) {
      if (reports.size() == 1) {
        fmt::print("{}\n", to_json(reports[0]));
      } else {
        std::string all = "{\"experiment\": \"adapt\", \"curves\": [";
        for (std::size_t i = 0; i < reports.size(); ++i)
          all += (i > 0 ? ", " : "") + to_json(reports[i]);
        fmt::print("{}]}}\n", all);
      }
    } else {
      for (const AdaptReport& r : reports) fmt::print("{}\n", summary_line(r));
    }
    return 0;
  });
}

int run_trial(const ExperimentOptions& o) {
  return guarded("experiment trial", [&] {
    const TrialRunner runner = make_runner(o);
    int frame = 0;
    const TrialResult r = runner.run(
        *offense_play_named(o.play), *defender_named(o.defender), o.seed,  // CLI-checked
        [&](const sim::TruthState& truth, const Controller& offense) {
          if (frame++ % o.every != 0) return;
          std::string robots;
          for (const sim::RobotTruth& robot : truth.robots) {
            robots += fmt::format("  {}{} ({:+.2f}, {:+.2f}){}", to_string(robot.team).substr(0, 1),
                                  robot.id, robot.pose.pos_m.x(), robot.pose.pos_m.y(),
                                  robot.has_ball ? " ball" : "");
          }
          fmt::print("{:6.2f} s  ball ({:+.2f}, {:+.2f}) {:.2f} m/s{}  play {}\n", truth.t_s,
                     truth.ball.pos_m.x(), truth.ball.pos_m.y(), truth.ball.vel_mps.norm(), robots,
                     offense.strategy().current_play());
        });
    fmt::print("{} against {}, seed {}: {} after {:.2f} s\n", o.play, o.defender, o.seed,
               r.scored ? "scored" : "no goal", r.time_s);
    return 0;
  });
}

int run_compare(const ExperimentOptions& o) {
  return guarded("experiment compare", [&] {
    const SuccessTable table = load_success_table(o.table);
    const int runs = o.runs > 0 ? o.runs : 50000;
    const int trials = o.trials > 0 ? o.trials : 100;
    const std::vector<Defender> defenders =
        chosen_defenders(o, {kDefenders.begin(), kDefenders.end()});
    std::vector<std::vector<AdaptCurve>> curves;
    nlohmann::ordered_json j;
    j["experiment"] = "compare";
    j["table"] = table.source;
    j["runs"] = runs;
    j["trials"] = trials;
    std::string csv = "defender,rule,trial,esr\n";
    for (Defender d : defenders) {
      auto& row = curves.emplace_back();
      for (Rule rule : kRules) {
        AdaptReport r = table_driven(table, d, rule, runs, trials, o.seed);
        for (std::size_t t = 0; t < r.curve.esr.size(); ++t)
          csv += fmt::format("{},{},{},{:.6f}\n", name(d), name(rule), t + 1, r.curve.esr[t]);
        j["defenders"][std::string(name(d))][std::string(name(rule))] =
            nlohmann::ordered_json::parse(to_json(r));
        row.push_back(std::move(r.curve));
      }
    }
    const std::string stem = table.source == "paper" ? "compare-paper" : "compare-ours";
    const std::string md = comparison_markdown(table, defenders, curves);
    write_text(out_file(o, stem + ".md"), md);
    write_text(out_file(o, stem + ".csv"), csv);
    write_text(out_file(o, stem + ".json"), j.dump(2) + "\n");
    write_line_charts(out_file(o, stem + ".png"), comparison_panels(table, defenders, curves));
    fmt::print("{}\n", o.json ? j.dump(2) : md);
    return 0;
  });
}

void add_common(CLI::App* cmd, ExperimentOptions& o) {
  cmd->add_option("--seed", o.seed, "the experiment's seed (default 1)");
  cmd->add_flag("--json", o.json, "print one JSON object instead of the table");
  cmd->add_option("--out", o.out, "the folder the files go to (default: the current one)");
}

void add_table_options(CLI::App* cmd, ExperimentOptions& o) {
  cmd->add_option("--table", o.table,
                  "the success table: paper (the paper's Table 2, default) or a .json/.csv "
                  "that `experiment plays` wrote");
  cmd->add_option("--runs", o.runs, "independent runs averaged (default 50000; 32 with --online)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--trials", o.trials, "trials per run (default 100)")->check(CLI::PositiveNumber);
}

}  // namespace

void add_experiment_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "experiment", "Reproduce the seed paper's experiments: Table 2 (plays) and Figure 1 (adapt)");
  cmd->require_subcommand(1);
  auto o = std::make_shared<ExperimentOptions>();

  auto* plays = cmd->add_subcommand(
      "plays", "Each offensive play against each single defender, in the simulator (Table 2)");
  add_common(plays, *o);
  plays->add_option("--trials", o->trials_per_pair, "trials per play and defender (default 750)")
      ->check(CLI::PositiveNumber);
  plays->add_option("--jobs", o->jobs, "trials run at once (default: the cores)")
      ->check(CLI::NonNegativeNumber);
  plays->add_option("--shard", o->shard, "run the K-th of N disjoint slices of the trials (K/N)");
  plays->add_option("--config", o->config_path,
                    "the configuration (default config/playmaker.yaml)");
  plays->callback([o, exit_code] { *exit_code = run_plays(*o); });

  auto* merge_cmd = cmd->add_subcommand(
      "merge", "Combine the JSONs of `experiment plays --shard` runs into the whole table");
  merge_cmd->add_option("files", o->inputs, "the shards' JSON files")->required();
  merge_cmd->add_flag("--json", o->json, "print one JSON object instead of the table");
  merge_cmd->add_option("--out", o->out, "the folder the files go to (default: the current one)");
  merge_cmd->callback([o, exit_code] { *exit_code = run_merge(*o); });

  auto* adapt = cmd->add_subcommand(
      "adapt", "Play selection under adaptation against a fixed defender (Figure 1)");
  add_common(adapt, *o);
  add_table_options(adapt, *o);
  adapt
      ->add_option("--defender", o->defenders,
                   "block, active_def or brick; may repeat (default: block and active_def, as "
                   "the paper; block with --online)")
      ->check(CLI::IsMember({"block", "active_def", "brick"}));
  adapt
      ->add_option("--rule", o->rule,
                   "normalized (the paper's, default), multiplicative (RoboCup 2002), exp3, "
                   "thompson")
      ->check(CLI::IsMember({"normalized", "multiplicative", "exp3", "thompson"}));
  adapt->add_flag("--online", o->online,
                  "every trial a real simulated attack instead of a draw from the table");
  adapt->add_option("--jobs", o->jobs, "--online: runs at once (default: the cores)")
      ->check(CLI::NonNegativeNumber);
  adapt->add_option("--config", o->config_path,
                    "the configuration (default config/playmaker.yaml)");
  adapt->callback([o, exit_code] { *exit_code = run_adapt(*o); });

  auto* trial = cmd->add_subcommand("trial", "One trial of the play comparison, frame by frame");
  trial->add_option("--play", o->play, "the offensive play (default shoot_aim_rebound)")
      ->check(CLI::IsMember(
          {"shoot_aim_rebound", "shoot_noaim_rebound", "shoot_aim_screen", "shoot_noaim_screen"}));
  trial->add_option("--defender", o->defender, "block (default), active_def or brick")
      ->check(CLI::IsMember({"block", "active_def", "brick"}));
  trial->add_option("--seed", o->seed, "the simulator's seed (default 1)");
  trial->add_option("--every", o->every, "print every N frames (default 30: 0.5 s)")
      ->check(CLI::PositiveNumber);
  trial->add_option("--config", o->config_path,
                    "the configuration (default config/playmaker.yaml)");
  trial->callback([o, exit_code] { *exit_code = run_trial(*o); });

  auto* compare = cmd->add_subcommand(
      "compare", "The paper's two rules against Exp3 and Thompson sampling, on a table");
  add_common(compare, *o);
  add_table_options(compare, *o);
  compare
      ->add_option("--defender", o->defenders,
                   "block, active_def or brick; may repeat "
                   "(default: all three)")
      ->check(CLI::IsMember({"block", "active_def", "brick"}));
  compare->callback([o, exit_code] { *exit_code = run_compare(*o); });
}

}  // namespace playmaker::app
