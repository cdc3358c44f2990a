#include "experiment/league.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "experiment/result_json.h"

namespace playmaker::app::experiment {
namespace {

// The normal distribution's two-sided 95 % quantile.
constexpr double kZ95 = 1.959963984540054;

std::size_t team_index(std::span<const std::string> teams, const std::string& name) {
  return static_cast<std::size_t>(std::find(teams.begin(), teams.end(), name) - teams.begin());
}

std::string signed_int(int v) {
  return v > 0 ? fmt::format("+{}", v) : fmt::format("{}", v);
}

std::string interval(const Standing& s) {
  if (!s.ci95_half) return fmt::format("{:+.2f}", s.mean_goal_difference);
  return fmt::format("{:+.2f} ± {:.2f}", s.mean_goal_difference, *s.ci95_half);
}

std::string settings_line(const LeagueResult& r) {
  const LeagueSettings& s = r.settings;
  return fmt::format(
      "{} teams, {} matches a pairing ({} in all), seeds {}..{}, division {}, {}{}{}",
      s.teams.size(), s.matches_per_pairing, match_count(s), s.seed,
      s.seed + static_cast<std::uint64_t>(s.matches_per_pairing) - 1, s.division,
      s.duration_s > 0.0 ? fmt::format("{:g} s a match", s.duration_s) : "full matches",
      s.realism ? ", realistic simulation" : "",
      r.complete()
          ? ""
          : fmt::format(" (shards {} of {} only)", fmt::join(r.shards_in, ","), r.shard_count));
}

}  // namespace

int pairing_count(int teams) {
  return teams * (teams - 1) / 2;
}

int match_count(const LeagueSettings& s) {
  return pairing_count(static_cast<int>(s.teams.size())) * s.matches_per_pairing;
}

ScheduledMatch scheduled_match(const LeagueSettings& s, int g) {
  if (g < 0 || g >= match_count(s)) {
    throw std::invalid_argument(
        fmt::format("match {}: the league has matches 0..{}", g, match_count(s) - 1));
  }
  const int pairing = g / s.matches_per_pairing;
  const int m = g % s.matches_per_pairing;
  const int n = static_cast<int>(s.teams.size());
  int i = 0, first = 0;  // pairing `first` is (i, i + 1)
  while (pairing >= first + (n - 1 - i)) first += n - 1 - i++;
  const int j = i + 1 + (pairing - first);
  return {.index = g,
          .seed = s.seed + static_cast<std::uint64_t>(m),
          .blue = m % 2 == 0 ? i : j,
          .yellow = m % 2 == 0 ? j : i};
}

std::vector<Standing> standings(std::span<const std::string> teams,
                                std::span<const LeagueMatch> matches) {
  std::vector<Standing> table(teams.size());
  std::vector<std::vector<int>> differences(teams.size());
  for (std::size_t t = 0; t < teams.size(); ++t) table[t].team = teams[t];
  const auto add = [&](const std::string& team, int scored, int conceded) {
    const std::size_t t = team_index(teams, team);
    if (t >= teams.size()) throw std::invalid_argument(team + ": not a team of the league");
    Standing& s = table[t];
    ++s.played;
    s.goals_for += scored;
    s.goals_against += conceded;
    if (scored > conceded) {
      ++s.won;
      s.points += 3;
    } else if (scored == conceded) {
      ++s.drawn;
      s.points += 1;
    } else {
      ++s.lost;
    }
    differences[t].push_back(scored - conceded);
  };
  for (const LeagueMatch& m : matches) {
    add(m.blue, m.score_blue, m.score_yellow);
    add(m.yellow, m.score_yellow, m.score_blue);
  }
  for (std::size_t t = 0; t < teams.size(); ++t) {
    const std::vector<int>& d = differences[t];
    const double n = static_cast<double>(d.size());
    if (d.empty()) continue;
    double sum = 0.0;
    for (int x : d) sum += x;
    const double mean = sum / n;
    table[t].mean_goal_difference = mean;
    if (d.size() < 2) continue;
    double squares = 0.0;
    for (int x : d) squares += (x - mean) * (x - mean);
    table[t].ci95_half = kZ95 * std::sqrt(squares / (n - 1.0)) / std::sqrt(n);
  }
  std::stable_sort(table.begin(), table.end(), [](const Standing& a, const Standing& b) {
    if (a.points != b.points) return a.points > b.points;
    if (a.goal_difference() != b.goal_difference())
      return a.goal_difference() > b.goal_difference();
    return a.goals_for > b.goals_for;
  });
  return table;
}

std::vector<PairingRecord> pairings(std::span<const std::string> teams,
                                    std::span<const LeagueMatch> matches) {
  std::vector<PairingRecord> out;
  for (std::size_t i = 0; i < teams.size(); ++i)
    for (std::size_t j = i + 1; j < teams.size(); ++j)
      out.push_back({.a = teams[i], .b = teams[j]});
  for (const LeagueMatch& m : matches) {
    for (PairingRecord& p : out) {
      const bool a_blue = p.a == m.blue && p.b == m.yellow;
      if (!a_blue && !(p.a == m.yellow && p.b == m.blue)) continue;
      const int ga = a_blue ? m.score_blue : m.score_yellow;
      const int gb = a_blue ? m.score_yellow : m.score_blue;
      p.goals_a += ga;
      p.goals_b += gb;
      if (ga > gb)
        ++p.a_wins;
      else if (ga == gb)
        ++p.draws;
      else
        ++p.b_wins;
    }
  }
  return out;
}

void check_league_settings(const LeagueSettings& s, const Shard& shard, int jobs) {
  if (s.teams.size() < 2) {
    throw std::invalid_argument(
        fmt::format("a league needs at least two teams, saw {}", s.teams.size()));
  }
  for (std::size_t i = 0; i < s.teams.size(); ++i)
    for (std::size_t j = i + 1; j < s.teams.size(); ++j)
      if (s.teams[i] == s.teams[j])
        throw std::invalid_argument(fmt::format("{} is given twice", s.teams[i]));
  if (s.matches_per_pairing < 1)
    throw std::invalid_argument("matches per pairing must be at least 1");
  if (s.duration_s < 0.0) throw std::invalid_argument("a match's duration must not be negative");
  if (jobs < 0) throw std::invalid_argument("jobs must be at least 1 (0: the machine's cores)");
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    throw std::invalid_argument(
        fmt::format("shard {}/{}: K/N needs 1 <= K <= N", shard.index, shard.count));
  }
}

LeagueResult run_league(const MatchRunner& runner, const LeagueSettings& s, const Shard& shard,
                        int jobs, const Progress& progress) {
  check_league_settings(s, shard, jobs);
  const auto start = std::chrono::steady_clock::now();
  std::vector<int> mine;  // this shard's match numbers g
  for (int g = 0; g < match_count(s); ++g)
    if (g % shard.count == shard.index - 1) mine.push_back(g);
  LeagueResult r;
  r.settings = s;
  r.shards_in = {shard.index};
  r.shard_count = shard.count;
  r.matches.resize(mine.size());
  run_in_parallel(
      mine.size(), jobs, mine.size(),
      [&](std::size_t i, const std::function<bool()>& unit_done) {
        const ScheduledMatch match = scheduled_match(s, mine[i]);
        LeagueMatch played = runner(match, s);
        played.index = match.index;
        played.seed = match.seed;
        played.blue = s.teams[static_cast<std::size_t>(match.blue)];
        played.yellow = s.teams[static_cast<std::size_t>(match.yellow)];
        r.matches[i] = std::move(played);  // by index: the same for any number of threads
        (void)unit_done();
      },
      progress);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

LeagueResult merge_league(std::span<const LeagueResult> shards) {
  if (shards.empty()) throw std::invalid_argument("nothing to merge");
  LeagueResult m;
  m.settings = shards[0].settings;
  m.shard_count = shards[0].shard_count;
  m.shards_in.clear();
  const LeagueSettings& first = m.settings;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const LeagueResult& r = shards[i];
    const LeagueSettings& s = r.settings;
    const auto differs = [&](std::string_view what, const std::string& theirs,
                             const std::string& ours) {
      return std::invalid_argument(
          fmt::format("input {}: {} {}; input 1 has {}: not shards of "
                      "one league",
                      i + 1, what, theirs, ours));
    };
    if (s.teams != first.teams) {
      throw differs("teams", fmt::format("{}", fmt::join(s.teams, ", ")),
                    fmt::format("{}", fmt::join(first.teams, ", ")));
    }
    if (s.matches_per_pairing != first.matches_per_pairing) {
      throw differs("matches a pairing", std::to_string(s.matches_per_pairing),
                    std::to_string(first.matches_per_pairing));
    }
    if (s.seed != first.seed)
      throw differs("seed", std::to_string(s.seed), std::to_string(first.seed));
    if (s.division != first.division) throw differs("division", s.division, first.division);
    if (s.duration_s != first.duration_s) {
      throw differs("duration", fmt::format("{:g} s", s.duration_s),
                    fmt::format("{:g} s", first.duration_s));
    }
    if (s.realism != first.realism) {
      const auto name = [](bool realism) { return realism ? "realistic" : "ideal"; };
      throw differs("simulation", name(s.realism), name(first.realism));
    }
    if (r.shard_count != m.shard_count) {
      throw differs("shard count", std::to_string(r.shard_count), std::to_string(m.shard_count));
    }
    for (int k : r.shards_in) {
      if (std::find(m.shards_in.begin(), m.shards_in.end(), k) != m.shards_in.end())
        throw std::invalid_argument(fmt::format("input {}: shard {} is counted twice", i + 1, k));
      m.shards_in.push_back(k);
    }
    for (const LeagueMatch& match : r.matches) {
      const auto same = [&](const LeagueMatch& x) { return x.index == match.index; };
      if (std::any_of(m.matches.begin(), m.matches.end(), same))
        throw std::invalid_argument(
            fmt::format("input {}: match {} is counted twice", i + 1, match.index));
      m.matches.push_back(match);
    }
    m.wall_s += r.wall_s;
  }
  std::sort(m.shards_in.begin(), m.shards_in.end());
  std::sort(m.matches.begin(), m.matches.end(),
            [](const LeagueMatch& a, const LeagueMatch& b) { return a.index < b.index; });
  return m;
}

std::string league_text(const LeagueResult& r) {
  const std::vector<Standing> table = standings(r.settings.teams, r.matches);
  std::size_t width = 4;
  for (const std::string& t : r.settings.teams) width = std::max(width, t.size());
  std::string out = fmt::format("League: {}\n\n", settings_line(r));
  out += fmt::format("{:<{}}  {:>3} {:>3} {:>3} {:>3} {:>4} {:>4} {:>5} {:>4}  {}\n", "team", width,
                     "P", "W", "D", "L", "GF", "GA", "GD", "Pts", "GD/match (95 %)");
  for (const Standing& s : table) {
    out += fmt::format("{:<{}}  {:>3} {:>3} {:>3} {:>3} {:>4} {:>4} {:>5} {:>4}  {}\n", s.team,
                       width, s.played, s.won, s.drawn, s.lost, s.goals_for, s.goals_against,
                       signed_int(s.goal_difference()), s.points, interval(s));
  }
  out += "\nPairings (wins-draws-losses of the first, goals):\n";
  for (const PairingRecord& p : pairings(r.settings.teams, r.matches)) {
    out += fmt::format("  {} vs {}: {}-{}-{}, goals {}-{}\n", p.a, p.b, p.a_wins, p.draws, p.b_wins,
                       p.goals_a, p.goals_b);
  }
  return out;
}

std::string league_markdown(const LeagueResult& r) {
  std::string out = fmt::format(
      "League: {}. 3 points a win, 1 a draw; ties broken by goal difference, then goals for. "
      "GD/match: the mean goal difference per match and its 95 % interval (1.96·s/√n).\n\n",
      settings_line(r));
  out += "| # | team | P | W | D | L | GF | GA | GD | Pts | GD/match (95 %) |\n";
  out += "|---|---|---|---|---|---|---|---|---|---|---|\n";
  int rank = 0;
  for (const Standing& s : standings(r.settings.teams, r.matches)) {
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", ++rank, s.team,
                       s.played, s.won, s.drawn, s.lost, s.goals_for, s.goals_against,
                       signed_int(s.goal_difference()), s.points, interval(s));
  }
  out += "\n| pairing | W-D-L of the first | goals |\n|---|---|---|\n";
  for (const PairingRecord& p : pairings(r.settings.teams, r.matches)) {
    out += fmt::format("| {} vs {} | {}-{}-{} | {}-{} |\n", p.a, p.b, p.a_wins, p.draws, p.b_wins,
                       p.goals_a, p.goals_b);
  }
  return out;
}

std::string league_csv(const LeagueResult& r) {
  std::string out = "match,seed,blue,yellow,score_blue,score_yellow,sim_s\n";
  for (const LeagueMatch& m : r.matches) {
    out += fmt::format("{},{},{},{},{},{},{:.3f}\n", m.index, m.seed, m.blue, m.yellow,
                       m.score_blue, m.score_yellow, m.sim_s);
  }
  return out;
}

std::string league_json(const LeagueResult& r) {
  nlohmann::ordered_json j;
  j["experiment"] = "league";
  j["teams"] = r.settings.teams;
  j["matches_per_pairing"] = r.settings.matches_per_pairing;
  j["seed"] = r.settings.seed;
  j["division"] = r.settings.division;
  j["duration_s"] = r.settings.duration_s;
  j["realism"] = r.settings.realism;
  j["shard_count"] = r.shard_count;
  j["shards"] = r.shards_in;
  j["complete"] = r.complete();
  j["wall_s"] = r.wall_s;
  j["standings"] = nlohmann::ordered_json::array();
  for (const Standing& s : standings(r.settings.teams, r.matches)) {
    nlohmann::ordered_json row = {{"team", s.team},
                                  {"played", s.played},
                                  {"won", s.won},
                                  {"drawn", s.drawn},
                                  {"lost", s.lost},
                                  {"goals_for", s.goals_for},
                                  {"goals_against", s.goals_against},
                                  {"goal_difference", s.goal_difference()},
                                  {"points", s.points},
                                  {"mean_goal_difference", s.mean_goal_difference}};
    row["ci95"] = s.ci95_half ? nlohmann::ordered_json{s.mean_goal_difference - *s.ci95_half,
                                                       s.mean_goal_difference + *s.ci95_half}
                              : nlohmann::ordered_json(nullptr);
    j["standings"].push_back(row);
  }
  j["pairings"] = nlohmann::ordered_json::array();
  for (const PairingRecord& p : pairings(r.settings.teams, r.matches)) {
    j["pairings"].push_back({{"a", p.a},
                             {"b", p.b},
                             {"a_wins", p.a_wins},
                             {"draws", p.draws},
                             {"b_wins", p.b_wins},
                             {"goals_a", p.goals_a},
                             {"goals_b", p.goals_b}});
  }
  j["matches"] = nlohmann::ordered_json::array();
  for (const LeagueMatch& m : r.matches) {
    j["matches"].push_back({{"match", m.index},
                            {"seed", m.seed},
                            {"blue", m.blue},
                            {"yellow", m.yellow},
                            {"score_blue", m.score_blue},
                            {"score_yellow", m.score_yellow},
                            {"sim_s", m.sim_s}});
  }
  return j.dump(2);
}

LeagueResult league_from_json(std::string_view text, std::string_view source) {
  const auto fail = [&](const std::string& what) {
    return std::invalid_argument(fmt::format("{}: {}", source, what));
  };
  const nlohmann::json j = parse_result_json(text, source, "league", "playmaker league");
  try {
    LeagueResult r;
    r.settings.teams = j.at("teams").get<std::vector<std::string>>();
    r.settings.matches_per_pairing = j.at("matches_per_pairing").get<int>();
    r.settings.seed = j.at("seed").get<std::uint64_t>();
    r.settings.division = j.at("division").get<std::string>();
    r.settings.duration_s = j.at("duration_s").get<double>();
    // Absent in a league.json written before the option: those were all ideal.
    r.settings.realism = j.value("realism", false);
    r.shard_count = j.at("shard_count").get<int>();
    r.shards_in = j.at("shards").get<std::vector<int>>();
    r.wall_s = j.value("wall_s", 0.0);
    try {
      check_league_settings(r.settings, {.index = 1, .count = std::max(1, r.shard_count)}, 0);
    } catch (const std::invalid_argument& e) {
      throw fail(e.what());
    }
    for (const auto& m : j.at("matches")) {
      LeagueMatch match{.index = m.at("match").get<int>(),
                        .seed = m.at("seed").get<std::uint64_t>(),
                        .blue = m.at("blue").get<std::string>(),
                        .yellow = m.at("yellow").get<std::string>(),
                        .score_blue = m.at("score_blue").get<int>(),
                        .score_yellow = m.at("score_yellow").get<int>(),
                        .sim_s = m.at("sim_s").get<double>()};
      const ScheduledMatch expected = [&] {
        try {
          return scheduled_match(r.settings, match.index);
        } catch (const std::invalid_argument& e) {
          throw fail(e.what());
        }
      }();
      if (match.seed != expected.seed ||
          match.blue != r.settings.teams[static_cast<std::size_t>(expected.blue)] ||
          match.yellow != r.settings.teams[static_cast<std::size_t>(expected.yellow)]) {
        throw fail(fmt::format("match {}: {} against {} seeded {} is not the league's match {}",
                               match.index, match.blue, match.yellow, match.seed, match.index));
      }
      if (match.score_blue < 0 || match.score_yellow < 0)
        throw fail(fmt::format("match {}: a negative score", match.index));
      r.matches.push_back(std::move(match));
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw fail(e.what());
  }
}

}  // namespace playmaker::app::experiment
