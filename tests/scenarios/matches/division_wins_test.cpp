// Issue 20 acceptance, "a main playbook for each division": over seeded matches of 2 x 5
// simulated minutes of plays/divisions/main.plb against plays/divisions/naive.plb, in Division B
// (six a side on 9 x 6 m, config/div_b.yaml) and Division A (eleven a side on 12 x 9 m,
// config/div_a.yaml), ours scores more goals in total and loses no more than a quarter of the
// matches, and the robots keep to the defense-area rules and the robot model's limits every
// frame. Ours plays blue in even matches and yellow in odd ones. The numbers of each run are in
// plays/divisions/main.plb's comment.
//
// Its own executable and CTest label (`ctest -L divisions`). PLAYMAKER_MATCHES sets how many
// matches each division plays (default: DivisionB 20, DivisionA 10 in the default suite: an
// eleven-a-side match costs about three of the 2002 ones); PLAYMAKER_MATCH_PLAYBOOK tries another
// playbook against the same opponent.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "app_config.h"
#include "support/checked_match.h"

namespace playmaker::scenarios {
namespace {

struct Tally {
  int ours = 0, theirs = 0, won = 0, lost = 0, area_frames = 0;
  std::uint64_t safety_violations = 0;
};

Tally play_division(const char* division, int default_matches) {
  const app::AppConfig config = app::load_app_config(*app::division_config_path(division));
  const char* book_env = std::getenv("PLAYMAKER_MATCH_PLAYBOOK");
  const std::string ours_book = book_env ? book_env : "plays/divisions/main.plb";
  const std::string naive_book = "plays/divisions/naive.plb";
  const char* n_env = std::getenv("PLAYMAKER_MATCHES");
  const int matches = n_env ? std::max(1, std::atoi(n_env)) : default_matches;
  std::vector<CheckedMatch> results(static_cast<std::size_t>(matches));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < matches; i = next++) {
      const bool ours_blue = i % 2 == 0;
      results[static_cast<std::size_t>(i)] =
          run_checked_match(config, ours_blue ? ours_book : naive_book,
                            ours_blue ? naive_book : ours_book, static_cast<std::uint64_t>(i + 1));
    }
  };
  std::thread second(worker);
  worker();
  second.join();
  Tally t;
  for (int i = 0; i < matches; ++i) {
    const CheckedMatch& m = results[static_cast<std::size_t>(i)];
    const bool ours_blue = i % 2 == 0;
    const int ours = ours_blue ? m.score_blue : m.score_yellow;
    const int theirs = ours_blue ? m.score_yellow : m.score_blue;
    t.ours += ours;
    t.theirs += theirs;
    t.lost += ours < theirs ? 1 : 0;
    t.won += ours > theirs ? 1 : 0;
    t.area_frames += m.field_in_own_area_frames_blue + m.field_in_own_area_frames_yellow;
    t.safety_violations += m.safety.violations();
    std::printf("division %s match %2d (seed %2d, ours %s): main %d - %d naive  [%.0f s]%s%s%s%s\n",
                division, i + 1, i + 1, ours_blue ? "blue" : "yellow", ours, theirs, m.sim_seconds,
                m.first_violation.empty() ? "" : "  first defense-area violation: ",
                m.first_violation.c_str(),
                m.safety.first_violation.empty() ? "" : "  first safety violation: ",
                m.safety.first_violation.c_str());
  }
  std::printf(
      "division %s total: main %d - %d naive; won %d, lost %d of %d; %d defense-area frames, "
      "%llu safety violations\n",
      division, t.ours, t.theirs, t.won, t.lost, matches, t.area_frames,
      static_cast<unsigned long long>(t.safety_violations));
  EXPECT_GT(t.ours, t.theirs) << "division " << division;
  EXPECT_LE(t.lost * 4, matches) << "division " << division;
  EXPECT_EQ(t.area_frames, 0) << "division " << division;
  EXPECT_EQ(t.safety_violations, 0u) << "division " << division;
  return t;
}

TEST(DivisionWins, DivisionBMainBeatsNaive) {
  (void)play_division("b", 20);
}
TEST(DivisionWins, DivisionAMainBeatsNaive) {
  (void)play_division("a", 10);
}

}  // namespace
}  // namespace playmaker::scenarios
