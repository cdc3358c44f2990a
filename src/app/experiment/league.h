#pragma once
// A round-robin league of playbooks (`playmaker league`): every unordered pair of teams plays N
// seeded full matches, and the results are tabled as a football league tables them (3 points a
// win, 1 a draw), with a 95 % interval on each team's mean goal difference per match.
//
// Matches are numbered pairing-major: pairing p (teams i < j in the order given: (0,1), (0,2),
// ..., (1,2), ...) owns matches p·N .. p·N + N - 1, and its m-th match is seeded seed + m, with
// team i blue when m is even and yellow when it is odd. A match's result depends on its number
// alone, so a league is the same for any number of threads and any sharding: shard K of N runs
// the matches g with g % N == K - 1, as `experiment plays` does (plays_experiment.h), and merging
// the shards gives exactly the whole league.
//
// The table arithmetic (standings, pairings, outputs) is pure and takes the match results as
// they are; running the matches is behind a MatchRunner, which the command fills with
// app::run_match and the tests with made-up scores.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "experiment/parallel.h"
#include "experiment/plays_experiment.h"

namespace playmaker::app::experiment {

// What a league is: everything a shard must share with the others to be merged with them.
struct LeagueSettings {
  std::vector<std::string> teams;  // the playbooks' names as the tables show them, in this order
  int matches_per_pairing = 10;
  std::uint64_t seed = 1;
  std::string division = "2002";
  double duration_s = 0.0;  // simulated seconds a match; 0: the referee's two halves
  // true: the simulator's realistic preset (config/sim_realistic.yaml: vision latency, missed
  // detections, two cameras, lost commands), as `playmaker sim --realism`.
  bool realism = false;
  bool operator==(const LeagueSettings&) const = default;
};

// One match as played.
struct LeagueMatch {
  int index = 0;  // the global match number g
  std::uint64_t seed = 1;
  std::string blue;
  std::string yellow;
  int score_blue = 0;
  int score_yellow = 0;
  double sim_s = 0.0;
  bool operator==(const LeagueMatch&) const = default;
};

// Match g of a league: its seed and which team is blue and which yellow (indices into teams).
struct ScheduledMatch {
  int index = 0;
  std::uint64_t seed = 1;
  int blue = 0;
  int yellow = 1;
  bool operator==(const ScheduledMatch&) const = default;
};
[[nodiscard]] int pairing_count(int teams);
[[nodiscard]] int match_count(const LeagueSettings& s);
// Throws std::invalid_argument when g is not a match of the league.
[[nodiscard]] ScheduledMatch scheduled_match(const LeagueSettings& s, int g);

struct LeagueResult {
  LeagueSettings settings;
  std::vector<int> shards_in{1};     // the 1-based indices of the shards counted here
  int shard_count = 1;               // N of the shards
  std::vector<LeagueMatch> matches;  // by index
  double wall_s = 0.0;               // time taken (summed over merged shards)

  [[nodiscard]] bool complete() const { return static_cast<int>(shards_in.size()) == shard_count; }
  bool operator==(const LeagueResult&) const = default;
};

// One team's line of the table.
struct Standing {
  std::string team;
  int played = 0;
  int won = 0;
  int drawn = 0;
  int lost = 0;
  int goals_for = 0;
  int goals_against = 0;
  int points = 0;  // 3 a win, 1 a draw
  // The goal difference per match: its mean and the half-width of its 95 % normal interval,
  // 1.96·s/√n with s the sample standard deviation over the team's n matches (nullopt for n < 2).
  double mean_goal_difference = 0.0;
  std::optional<double> ci95_half = std::nullopt;

  [[nodiscard]] int goal_difference() const { return goals_for - goals_against; }
  bool operator==(const Standing&) const = default;
};

// The table, best first: by points, then goal difference, then goals for, then the order of
// `teams`.
[[nodiscard]] std::vector<Standing> standings(std::span<const std::string> teams,
                                              std::span<const LeagueMatch> matches);

// Two teams' matches against each other, from a's side.
struct PairingRecord {
  std::string a;
  std::string b;
  int a_wins = 0;
  int draws = 0;
  int b_wins = 0;
  int goals_a = 0;
  int goals_b = 0;
  bool operator==(const PairingRecord&) const = default;
};
// One per pairing, in the pairings' order.
[[nodiscard]] std::vector<PairingRecord> pairings(std::span<const std::string> teams,
                                                  std::span<const LeagueMatch> matches);

// Plays one match: the playbooks' indices into settings.teams, the seed; called from the pool's
// threads at once, so it must not share what it changes.
using MatchRunner =
    std::function<LeagueMatch(const ScheduledMatch& match, const LeagueSettings& settings)>;

// Throws std::invalid_argument on bad settings (fewer than two teams, a team twice, no matches,
// a bad shard, jobs < 0).
void check_league_settings(const LeagueSettings& settings, const Shard& shard, int jobs);

// Runs this shard's matches on `jobs` threads (0: the machine's cores); `progress` counts them.
[[nodiscard]] LeagueResult run_league(const MatchRunner& runner, const LeagueSettings& settings,
                                      const Shard& shard, int jobs, const Progress& progress = {});

// Combines shards of one league (the same settings and shard count, no shard or match twice).
// Throws std::invalid_argument saying which input does not fit and how.
[[nodiscard]] LeagueResult merge_league(std::span<const LeagueResult> shards);

// Outputs. Text: the table and the pairings in aligned columns. Markdown: the same as two tables.
// CSV: a row per match (match, seed, blue, yellow, score_blue, score_yellow, sim_s). JSON: one
// object (settings, shards, standings, pairings and every match), which league_from_json reads.
[[nodiscard]] std::string league_text(const LeagueResult& r);
[[nodiscard]] std::string league_markdown(const LeagueResult& r);
[[nodiscard]] std::string league_csv(const LeagueResult& r);
[[nodiscard]] std::string league_json(const LeagueResult& r);
// Throws std::invalid_argument with what is wrong, `source` naming the input.
[[nodiscard]] LeagueResult league_from_json(std::string_view text, std::string_view source);

}  // namespace playmaker::app::experiment
