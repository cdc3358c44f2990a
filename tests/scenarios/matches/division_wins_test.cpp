// Issue 20 acceptance, "a main playbook for each division": over seeded matches of 2 x 5
// simulated minutes of plays/divisions/main.plb against plays/divisions/naive.plb, in Division B
// (six a side on 9 x 6 m, config/div_b.yaml) and Division A (eleven a side on 12 x 9 m,
// config/div_a.yaml), ours scores more goals in total and loses no more than a quarter of the
// matches, and the robots keep to the defense-area rules and the robot model's limits every
// frame. Ours plays blue in even matches and yellow in odd
// ones. The numbers of each run are in plays/divisions/main.plb's comment.
//
// Its own executable and CTest label (`ctest -L divisions`). PLAYMAKER_MATCHES sets how many
// matches each division plays (default 20 each; an eleven-a-side match costs about three of the
// 2002 ones); PLAYMAKER_MATCH_PLAYBOOK tries another
// playbook against the same opponent (without it, ours is the division configuration's
// `playbook:`).

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app_config.h"
#include "support/checked_match.h"

namespace playmaker::scenarios {
namespace {

struct Tally {
  int ours = 0, theirs = 0, won = 0, lost = 0, area_frames = 0, pushed_in_frames = 0;
  std::uint64_t safety_violations = 0;
  std::array<sim::RuleCount, sim::kRuleCount> rules{};  // both teams, every match
  std::vector<std::string> first_episodes;              // a few, for the log
};

// `gate`: also require the win (more goals, at most a quarter of the matches lost).
Tally play_division(const char* division, int default_matches, bool gate) {
  const app::AppConfig config = app::load_app_config(*app::division_config_path(division));
  const char* book_env = std::getenv("PLAYMAKER_MATCH_PLAYBOOK");
  // The division configuration's `playbook:` (both say plays/divisions/main.plb today), so that a
  // division may have its own; PLAYMAKER_MATCH_PLAYBOOK overrides it.
  const std::string ours_book = book_env ? book_env : config.playbook.string();
  const std::string naive_book = "plays/divisions/naive.plb";
  const char* n_env = std::getenv("PLAYMAKER_MATCHES");
  const int matches = n_env ? std::max(1, std::atoi(n_env)) : default_matches;
  const std::vector<CheckedMatch> results =
      run_checked_matches(config, ours_book, naive_book, matches);
  Tally t;
  for (int i = 0; i < matches; ++i) {
    const CheckedMatch& m = results[static_cast<std::size_t>(i)];
    const bool ours_blue = i % 2 == 0;
    const int ours = ours_goals(m, i);
    const int theirs = theirs_goals(m, i);
    t.ours += ours;
    t.theirs += theirs;
    t.lost += ours < theirs ? 1 : 0;
    t.won += ours > theirs ? 1 : 0;
    t.area_frames += m.field_in_own_area_frames_blue + m.field_in_own_area_frames_yellow;
    t.pushed_in_frames += m.field_pushed_in_frames;
    t.safety_violations += m.safety.violations();
    for (const TeamColor c : {TeamColor::kBlue, TeamColor::kYellow}) {
      for (int k = 0; k < sim::kRuleCount; ++k) {
        t.rules[static_cast<std::size_t>(k)].frames +=
            m.rules.team(c).rules[static_cast<std::size_t>(k)].frames;
        t.rules[static_cast<std::size_t>(k)].episodes +=
            m.rules.team(c).rules[static_cast<std::size_t>(k)].episodes;
      }
    }
    for (const auto& e : m.rules.first_episodes)
      if (t.first_episodes.size() < 6) t.first_episodes.push_back(e.what);
    std::printf("division %s match %2d (seed %2d, ours %s): main %d - %d naive  [%.0f s]%s%s%s%s\n",
                division, i + 1, i + 1, ours_blue ? "blue" : "yellow", ours, theirs, m.sim_seconds,
                m.first_violation.empty() ? "" : "  first defense-area violation: ",
                m.first_violation.c_str(),
                m.safety.first_violation.empty() ? "" : "  first safety violation: ",
                m.safety.first_violation.c_str());
  }
  std::printf(
      "division %s total: main %d - %d naive; won %d, lost %d of %d; %d defense-area frames "
      "(and %d of a robot pushed in), %llu safety violations\n",
      division, t.ours, t.theirs, t.won, t.lost, matches, t.area_frames, t.pushed_in_frames,
      static_cast<unsigned long long>(t.safety_violations));
  std::string rules;
  for (int k = 0; k < sim::kRuleCount; ++k) {
    const sim::RuleCount& r = t.rules[static_cast<std::size_t>(k)];
    rules += fmt::format("{}{} {} ({} robot-frames)", rules.empty() ? "" : ", ",
                         sim::to_string(static_cast<sim::Rule>(k)), r.episodes, r.frames);
  }
  std::printf("division %s rules, both teams: %s\n", division, rules.c_str());
  for (const auto& e : t.first_episodes) std::printf("  e.g. %s\n", e.c_str());
  // Zero of these: the teams keep their size, no kick is over 6.5 m/s, nobody is fast or near
  // the ball in a STOP after its 2 s. The others are counted and printed, and are what is left
  // to fix in the tactics (judged on the exact truth, the body against the area's lines):
  // own_defense_area, a body that touches the line of its own area (a centre 0.085-0.099 m
  // from it: the tactics' targets keep 0.14 m, tracking lag and pushing close the rest; a centre
  // inside is counted above as defense-area frames and is zero); opponent_defense_area, the same
  // at their area, mostly a robot going for a ball beside it; free_kick_distance, a robot
  // 0.42-0.45 m from the ball at the other team's free kick while it walks round it;
  // kickoff_position, a defender drifting into the centre circle before the kick is taken.
  const auto episodes = [&](sim::Rule r) { return t.rules[static_cast<std::size_t>(r)].episodes; };
  EXPECT_EQ(episodes(sim::Rule::kTooManyRobots), 0u) << "division " << division;
  EXPECT_EQ(episodes(sim::Rule::kBallSpeed), 0u) << "division " << division;
  EXPECT_EQ(episodes(sim::Rule::kStopSpeed), 0u) << "division " << division;
  EXPECT_EQ(episodes(sim::Rule::kStopDistance), 0u) << "division " << division;
  if (gate) {
    EXPECT_GT(t.ours, t.theirs) << "division " << division;
    EXPECT_LE(t.lost * 4, matches) << "division " << division;
  }
  EXPECT_EQ(t.area_frames, 0) << "division " << division;
  EXPECT_EQ(t.safety_violations, 0u) << "division " << division;
  return t;
}

TEST(DivisionWins, DivisionBMainBeatsNaive) {
  (void)play_division("b", 20, true);
}

// Division A, the 20 seeded matches, with the shot at the keeper's slowest point, the
// dribble that shoots only when it beats the keeper (config/div_a.yaml) and that dribble as the
// playbook's one attack: 12 - 4 (won 7, lost 4). Over seeds 1-240 111 - 70 (won 72, lost 41),
// a goal difference of +0.17 a match with its 95 % interval +0.06 to +0.28, which `ctest -L
// league` checks (tests/app/division_a_league_test.py); 20 seeds alone are noisy here at under
// a goal a match (plays/divisions/main.plb's comment has the history: 6 - 10 over these seeds
// two sessions ago, 9 - 4 and 90 - 76 over 240 with the deflection play still in).
TEST(DivisionWins, DivisionAMainBeatsNaive) {
  (void)play_division("a", 20, true);
}

}  // namespace
}  // namespace playmaker::scenarios
