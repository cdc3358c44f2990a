// playmaker league [--teams PLB...] [--matches N] [--seed S] [--jobs J] [--duration S]
//                  [--division a|b|2002] [--realism] [--shard K/N] [--json] [--out DIR]
//                  [--log-level LEVEL]
//   a round robin of playbooks (experiment/league.h): every pair of teams plays N full simulated
//   matches (seeds S..S+N-1, each team blue in every other one), and the table by points with
//   goals and a 95 % interval on the goal difference per match, and each pairing's record.
//   Default teams: plays/main.plb, extended.plb and naive.plb, and every .plb in plays/opponents/
//   if there is one. A team named FILE:fixed is that playbook at fixed uniform weights with
//   adaptation off (the control for what adaptation is worth). --realism plays every match under
//   the simulator's realistic preset, as `sim --realism`. Files: league.md, league.csv (a row per
//   match) and league.json in --out.
// playmaker league merge DIR|FILE.json... [--json] [--out DIR]
//   combines the league.json of the shards of one `league --shard K/N` run into the whole table.
//
// Text goes to stdout (the table, or one JSON object with --json), progress to stderr when it is
// a terminal. A playbook that does not load, or a bad --shard or --division, exits 2 before any
// match is played.

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app_config.h"
#include "commands.h"
#include "experiment/league.h"
#include "experiment/plays_experiment.h"
#include "experiment/progress.h"
#include "match.h"
#include "playmaker/core/log.h"
#include "playmaker/play/parser.h"
#include "playmaker/sim/sim_config.h"
#include "playmaker/source_tree.h"

namespace playmaker::app {
namespace {

using namespace experiment;

struct LeagueOptions {
  std::vector<std::string> teams;  // empty: the default teams
  int matches = 10;
  std::uint64_t seed = 1;
  int jobs = 0;
  double duration_s = 0.0;
  std::string division = "2002";
  bool realism = false;
  std::string shard = "1/1";
  bool json = false;
  std::string out;  // empty: no files (a shard needs one)
  std::string log_level = "error";
  std::vector<std::string> inputs;  // merge
};

// A team: the name the tables show and what it plays (the name parsed: FILE or FILE:fixed).
struct Team {
  std::string name;
  TeamSpec spec;
};

// plays/main.plb, extended.plb and naive.plb of the source tree, and plays/opponents/*.plb (in
// name order), named as from the source tree's root.
std::vector<Team> default_teams() {
  const std::filesystem::path root(PLAYMAKER_SOURCE_DIR);
  std::vector<Team> teams;
  for (const char* name : {"plays/main.plb", "plays/extended.plb", "plays/naive.plb"})
    teams.push_back({name, {.playbook = root / name}});
  const std::filesystem::path opponents = root / "plays" / "opponents";
  std::vector<std::string> extra;
  if (std::filesystem::is_directory(opponents)) {
    for (const auto& entry : std::filesystem::directory_iterator(opponents))
      if (entry.path().extension() == ".plb") extra.push_back(entry.path().filename().string());
  }
  std::sort(extra.begin(), extra.end());
  for (const std::string& file : extra)
    teams.push_back({"plays/opponents/" + file, {.playbook = opponents / file}});
  return teams;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error(path.string() + ": cannot be written");
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_outputs(const LeagueOptions& o, const LeagueResult& r) {
  if (!o.out.empty()) {
    const std::filesystem::path dir(o.out);
    std::filesystem::create_directories(dir);
    write_text(dir / "league.md", league_markdown(r));
    write_text(dir / "league.csv", league_csv(r));
    write_text(dir / "league.json", league_json(r) + "\n");
  }
  fmt::print("{}\n", o.json ? league_json(r) : league_text(r));
  fmt::print(stderr, "league: {} matches, {:.1f} s{}\n", r.matches.size(), r.wall_s,
             o.out.empty() ? "" : fmt::format("; wrote league.{{md,csv,json}} in {}", o.out));
}

// Every playbook read before any match, so that a broken one stops the league at once; false
// (after saying which file and why on stderr) when one does not load cleanly.
bool playbooks_load(const std::vector<Team>& teams) {
  bool ok = true;
  for (const Team& t : teams) {
    const auto result = play::load_playbook(t.spec.playbook);
    for (const auto& d : result.diagnostics) fmt::print(stderr, "{}\n", d.to_string());
    if (!result.ok() || result.value->entries.empty()) {
      fmt::print(stderr, "playmaker league: {}: the playbook does not load{}\n",
                 t.spec.playbook.string(),
                 result.diagnostics.empty() ? " (no plays)" : " (errors above)");
      ok = false;
    }
  }
  return ok;
}

int run_league_command(const LeagueOptions& o) {
  LogLevel level = LogLevel::kError;
  if (!parse_log_level_option("league", o.log_level, &level)) return 2;
  const auto shard = parse_shard(o.shard);
  if (!shard) {
    fmt::print(stderr, "playmaker league: --shard: expected K/N with 1 <= K <= N, saw '{}'\n",
               o.shard);
    return 2;
  }
  if (shard->count > 1 && o.out.empty()) {
    fmt::print(stderr, "playmaker league: --shard needs --out, where its part is written\n");
    return 2;
  }
  const auto config_path = division_config_path(o.division);
  if (!config_path) {
    fmt::print(stderr, "playmaker league: --division: expected a, b or 2002, saw '{}'\n",
               o.division);
    return 2;
  }
  std::vector<Team> teams;
  if (o.teams.empty()) {
    teams = default_teams();
  } else {
    for (const std::string& t : o.teams) {
      teams.push_back({t, parse_team_spec(t)});
    }
  }
  LeagueSettings settings{.matches_per_pairing = o.matches,
                          .seed = o.seed,
                          .division = o.division,
                          .duration_s = o.duration_s,
                          .realism = o.realism};
  for (const Team& t : teams) settings.teams.push_back(t.name);
  try {
    check_league_settings(settings, *shard, o.jobs);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "playmaker league: {}\n", e.what());
    return 2;
  }
  if (!playbooks_load(teams)) return 2;
  const Logger log(level);
  return guarded("league", [&] {
    AppConfig config = load_app_config(*config_path);
    if (o.realism) config.sim = sim::load_sim_config(realistic_sim_config_path(), config.sim);
    const MatchRunner runner = [&](const ScheduledMatch& m, const LeagueSettings& s) {
      MatchSettings ms;
      ms.config = config;
      ms.blue = teams[static_cast<std::size_t>(m.blue)].spec;
      ms.yellow = teams[static_cast<std::size_t>(m.yellow)].spec;
      ms.seed = m.seed;
      ms.duration_s = s.duration_s;
      const MatchReport report = run_match(ms, log);
      return LeagueMatch{.score_blue = report.score_blue,
                         .score_yellow = report.score_yellow,
                         .sim_s = report.sim_seconds};
    };
    const LeagueResult r = [&] {
      ProgressBar bar("matches");  // its line ended before the table is printed
      return run_league(runner, settings, *shard, o.jobs,
                        [&](std::size_t done, std::size_t total) { bar.update(done, total); });
    }();
    write_outputs(o, r);
    return 0;
  });
}

int run_merge_command(const LeagueOptions& o) {
  return guarded("league merge", [&] {
    std::vector<LeagueResult> shards;
    for (const std::string& input : o.inputs) {
      std::filesystem::path file(input);
      if (std::filesystem::is_directory(file)) file /= "league.json";
      shards.push_back(league_from_json(read_text(file), file.string()));
    }
    const LeagueResult r = merge_league(shards);
    if (!r.complete()) {
      fmt::print(stderr, "league merge: shards {} of {}: the table is not the whole league's\n",
                 fmt::join(r.shards_in, ","), r.shard_count);
    }
    write_outputs(o, r);
    return 0;
  });
}

}  // namespace

void add_league_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "league", "A round robin of playbooks in full simulated matches: points, goals, pairings");
  auto o = std::make_shared<LeagueOptions>();
  cmd->add_option("--teams", o->teams,
                  "the playbooks (default: plays/main.plb, extended.plb, naive.plb and "
                  "plays/opponents/*.plb); FILE:fixed plays FILE at fixed uniform weights");
  cmd->add_option("--matches", o->matches, "matches a pairing (default 10)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->seed, "the first match's seed (default 1)");
  cmd->add_option("--jobs", o->jobs, "matches run at once (default: the cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration", o->duration_s,
                  "simulated seconds a match (default: two halves, as the referee says)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--division", o->division,
                  "a, b or 2002 (default): the configuration the matches are played in");
  cmd->add_flag("--realism", o->realism,
                "the simulator's realistic preset (config/sim_realistic.yaml) in every match");
  cmd->add_option("--shard", o->shard, "run the K-th of N disjoint slices of the matches (K/N)");
  cmd->add_flag("--json", o->json, "print one JSON object instead of the table");
  cmd->add_option("--out", o->out, "write league.md, league.csv and league.json here");
  add_log_level_option(cmd, &o->log_level);

  auto* merge = cmd->add_subcommand(
      "merge", "Combine the league.json of `league --shard` runs into the whole table");
  merge->add_option("inputs", o->inputs, "the shards' folders or league.json files")->required();
  merge->add_flag("--json", o->json, "print one JSON object instead of the table");
  merge->add_option("--out", o->out, "write league.md, league.csv and league.json here");
  merge->callback([o, exit_code] { *exit_code = run_merge_command(*o); });

  cmd->callback([o, exit_code, merge] {
    if (merge->parsed()) return;  // the merge's own callback ran
    *exit_code = run_league_command(*o);
  });
}

}  // namespace playmaker::app
