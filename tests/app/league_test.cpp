// The league's arithmetic (issue 17), without the simulator: standings from hand-made results
// (points, goal difference, the interval, the tie-breaks), the schedule, shards and their merge,
// and the JSON's round trip.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/league.h"

namespace playmaker::app::experiment {
namespace {

LeagueMatch match(std::string blue, int score_blue, std::string yellow, int score_yellow) {
  return {.blue = std::move(blue),
          .yellow = std::move(yellow),
          .score_blue = score_blue,
          .score_yellow = score_yellow};
}

TEST(LeagueStandings, CountsPointsGoalsAndTheIntervalOnTheGoalDifferencePerMatch) {
  const std::vector<std::string> teams{"b", "a"};
  // a: won 3-1, drew 0-0, lost 1-2; goal differences +2, 0, -1.
  const std::vector<LeagueMatch> matches{match("a", 3, "b", 1), match("b", 0, "a", 0),
                                         match("a", 1, "b", 2)};
  const std::vector<Standing> table = standings(teams, matches);
  ASSERT_EQ(table.size(), 2u);
  // Level on 4 points; a is ahead on goal difference (+1 against -1) though b is given first.
  const Standing& a = table[0];
  EXPECT_EQ(a.team, "a");
  EXPECT_EQ(a.played, 3);
  EXPECT_EQ(a.won, 1);
  EXPECT_EQ(a.drawn, 1);
  EXPECT_EQ(a.lost, 1);
  EXPECT_EQ(a.goals_for, 4);
  EXPECT_EQ(a.goals_against, 3);
  EXPECT_EQ(a.goal_difference(), 1);
  EXPECT_EQ(a.points, 4);
  EXPECT_DOUBLE_EQ(a.mean_goal_difference, 1.0 / 3.0);
  // Sample variance ((5/3)² + (1/3)² + (4/3)²) / 2 = 7/3; half-width 1.96·√(7/3)/√3.
  ASSERT_TRUE(a.ci95_half.has_value());
  EXPECT_NEAR(*a.ci95_half, 1.959963984540054 * std::sqrt(7.0 / 3.0) / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(*a.ci95_half, 1.7286, 1e-4);
  const Standing& b = table[1];
  EXPECT_EQ(b.team, "b");
  EXPECT_EQ(b.points, 4);
  EXPECT_EQ(b.goals_for, 3);
  EXPECT_EQ(b.goals_against, 4);
  EXPECT_DOUBLE_EQ(b.mean_goal_difference, -1.0 / 3.0);
  EXPECT_NEAR(*b.ci95_half, *a.ci95_half, 1e-12);  // the same differences, negated
}

TEST(LeagueStandings, TeamsLevelOnPointsGoalDifferenceAndGoalsKeepTheGivenOrder) {
  const std::vector<std::string> teams{"c", "b", "a", "d"};
  const std::vector<LeagueMatch> matches{
      match("a", 2, "b", 2), match("c", 0, "a", 0), match("b", 0, "c", 0),
      match("d", 1, "a", 1), match("d", 1, "b", 1), match("c", 1, "d", 0),
  };
  const std::vector<Standing> table = standings(teams, matches);
  std::vector<std::string> order;
  for (const Standing& s : table) order.push_back(s.team);
  // c: a win and two draws, 5 points. a and b: three draws, 3 - 3 in goals: level on everything,
  // so b (given first) stays ahead. d: two draws and a loss, 2 points.
  EXPECT_EQ(order, (std::vector<std::string>{"c", "b", "a", "d"}));
  EXPECT_EQ(table[0].points, 5);
  EXPECT_EQ(table[1].points, 3);
  EXPECT_EQ(table[1].goals_for, 3);
  EXPECT_EQ(table[2].points, 3);
  EXPECT_EQ(table[2].goals_for, 3);
  EXPECT_EQ(table[3].points, 2);
  EXPECT_EQ(table[3].goal_difference(), -1);
}

TEST(LeagueStandings, GoalsForBreaksATieOfPointsAndGoalDifference) {
  const std::vector<std::string> teams{"c", "b", "a"};
  const std::vector<LeagueMatch> matches{match("a", 2, "b", 2), match("c", 0, "a", 0),
                                         match("b", 0, "c", 0)};
  const std::vector<Standing> table = standings(teams, matches);
  // All on 2 points and goal difference 0; c scored none and is last though given first; a and b
  // scored 2 each and keep the given order.
  ASSERT_EQ(table.size(), 3u);
  EXPECT_EQ(table[0].team, "b");
  EXPECT_EQ(table[1].team, "a");
  EXPECT_EQ(table[2].team, "c");
  EXPECT_EQ(table[2].goals_for, 0);
}

TEST(LeagueStandings, NoIntervalFromOneMatchAndNoneFromNone) {
  const std::vector<std::string> teams{"a", "b", "c"};
  const std::vector<Standing> table = standings(teams, std::vector{match("a", 1, "b", 0)});
  EXPECT_EQ(table[0].team, "a");
  EXPECT_FALSE(table[0].ci95_half.has_value());
  // c, without a match, is level with b on points and ahead of it on goal difference.
  EXPECT_EQ(table[1].team, "c");
  EXPECT_EQ(table[1].played, 0);
  EXPECT_FALSE(table[1].ci95_half.has_value());
  EXPECT_THROW((void)standings(teams, std::vector{match("a", 1, "z", 0)}), std::invalid_argument);
}

TEST(LeaguePairings, RecordsEachPairFromTheFirstTeamsSideWhateverItsColour) {
  const std::vector<std::string> teams{"a", "b", "c"};
  const std::vector<LeagueMatch> matches{match("a", 3, "b", 1), match("b", 2, "a", 0),
                                         match("b", 1, "a", 1), match("c", 0, "b", 4)};
  const std::vector<PairingRecord> p = pairings(teams, matches);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(
      p[0],
      (PairingRecord{
          .a = "a", .b = "b", .a_wins = 1, .draws = 1, .b_wins = 1, .goals_a = 4, .goals_b = 4}));
  EXPECT_EQ(p[1], (PairingRecord{.a = "a", .b = "c"}));
  EXPECT_EQ(p[2], (PairingRecord{.a = "b", .b = "c", .a_wins = 1, .goals_a = 4}));
}

TEST(LeagueSchedule, NumbersMatchesPairingMajorWithColoursAlternating) {
  const LeagueSettings s{.teams = {"a", "b", "c", "d"}, .matches_per_pairing = 3, .seed = 10};
  EXPECT_EQ(pairing_count(4), 6);
  EXPECT_EQ(match_count(s), 18);
  EXPECT_EQ(scheduled_match(s, 0),
            (ScheduledMatch{.index = 0, .seed = 10, .blue = 0, .yellow = 1}));
  EXPECT_EQ(scheduled_match(s, 4),
            (ScheduledMatch{.index = 4, .seed = 11, .blue = 2, .yellow = 0}));
  EXPECT_EQ(scheduled_match(s, 9),
            (ScheduledMatch{.index = 9, .seed = 10, .blue = 1, .yellow = 2}));
  EXPECT_EQ(scheduled_match(s, 17),
            (ScheduledMatch{.index = 17, .seed = 12, .blue = 2, .yellow = 3}));
  EXPECT_THROW((void)scheduled_match(s, 18), std::invalid_argument);
}

// Scores made up from the match alone, as a simulated match's are from its seed.
LeagueMatch fake_match(const ScheduledMatch& m, const LeagueSettings&) {
  return {.score_blue = static_cast<int>((m.seed * 7 + static_cast<std::uint64_t>(m.blue)) % 4),
          .score_yellow = static_cast<int>((m.seed * 3 + static_cast<std::uint64_t>(m.yellow)) % 3),
          .sim_s = 600.0 + m.index};
}

LeagueResult without_time(LeagueResult r) {
  r.wall_s = 0.0;
  return r;
}

TEST(League, TheResultIsTheSameForAnyJobsAndShardsMergeIntoTheWhole) {
  const LeagueSettings s{.teams = {"a", "b", "c"}, .matches_per_pairing = 4, .seed = 3};
  const LeagueResult whole = without_time(run_league(fake_match, s, {}, 1));
  ASSERT_EQ(whole.matches.size(), 12u);
  for (int g = 0; g < 12; ++g) EXPECT_EQ(whole.matches[static_cast<std::size_t>(g)].index, g);
  EXPECT_EQ(without_time(run_league(fake_match, s, {}, 3)), whole);

  std::vector<LeagueResult> shards;
  for (int k = 3; k >= 1; --k) shards.push_back(run_league(fake_match, s, {k, 3}, 2));
  EXPECT_EQ(shards[0].matches.size(), 4u);
  EXPECT_FALSE(shards[0].complete());
  LeagueResult merged = without_time(merge_league(shards));
  EXPECT_TRUE(merged.complete());
  EXPECT_EQ(merged.matches, whole.matches);
  EXPECT_EQ(league_markdown(merged), league_markdown(whole));

  std::vector<LeagueResult> twice{shards[1], shards[1]};
  EXPECT_THROW((void)merge_league(twice), std::invalid_argument);
  LeagueResult other =
      run_league(fake_match, {.teams = s.teams, .matches_per_pairing = 4, .seed = 4}, {1, 3}, 1);
  std::vector<LeagueResult> mismatched{shards[1], other};
  try {
    (void)merge_league(mismatched);
    ADD_FAILURE() << "shards of different seeds merged";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("seed 4"), std::string::npos) << e.what();
  }
  LeagueSettings shorter = s;
  shorter.duration_s = 20.0;
  std::vector<LeagueResult> durations{shards[1], run_league(fake_match, shorter, {1, 3}, 1)};
  EXPECT_THROW((void)merge_league(durations), std::invalid_argument);
}

TEST(League, RefusesBadSettings) {
  const auto fails = [](const LeagueSettings& s, const Shard& shard, int jobs) {
    EXPECT_THROW(check_league_settings(s, shard, jobs), std::invalid_argument);
  };
  fails({.teams = {"a"}}, {}, 0);
  fails({.teams = {"a", "a"}}, {}, 0);
  fails({.teams = {"a", "b"}, .matches_per_pairing = 0}, {}, 0);
  fails({.teams = {"a", "b"}}, {3, 2}, 0);
  fails({.teams = {"a", "b"}}, {}, -1);
  EXPECT_NO_THROW(check_league_settings({.teams = {"a", "b"}}, {2, 2}, 4));
}

TEST(League, TheJsonReadsBackAsTheSameResult) {
  const LeagueSettings s{.teams = {"a", "b", "c"},
                         .matches_per_pairing = 2,
                         .seed = 5,
                         .division = "b",
                         .duration_s = 20.0,
                         .realism = true};
  const LeagueResult r = run_league(fake_match, s, {2, 2}, 2);
  EXPECT_EQ(league_from_json(league_json(r), "r.json"), r);
  LeagueSettings ideal = s;
  ideal.realism = false;
  const LeagueResult i = run_league(fake_match, ideal, {2, 2}, 2);
  EXPECT_EQ(league_from_json(league_json(i), "i.json"), i);
  const std::string csv = league_csv(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "match,seed,blue,yellow,score_blue,score_yellow,sim_s");
  EXPECT_THROW((void)league_from_json("{\"experiment\": \"plays\"}", "x.json"),
               std::invalid_argument);
  EXPECT_THROW((void)league_from_json("not json", "x.json"), std::invalid_argument);
}

}  // namespace
}  // namespace playmaker::app::experiment
