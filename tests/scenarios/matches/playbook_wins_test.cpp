// Issue 7 acceptance, "our playbook wins": over 20 seeded matches of 2 x 5 simulated minutes
// (the referee's default halves) of plays/main.plb against plays/naive.plb, ours scores more
// goals in total and loses no more than a quarter of the matches. Every frame of every match is
// also checked against the defense-area rules. The matches are independent and deterministic by
// seed, so they run on two threads. Its own executable (CTest label `matches`): ~20 x 600 s
// simulated.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "support/checked_match.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

// main.plb against naive.plb, the teams changing ends at half time: these 20 matches 166-90,
// 16 won, 2 lost, 0 defense-area frames, with issue 17's main.plb (two dribbling attacks, one
// with a screen, and the high press with its low block) and the kick at the area's edge (115-53,
// 16 won, 1 lost before it); the earlier main.plb (o_shoot_support,
// o_dribble_shoot, d_block_three) 104-40, 15 won, 2 lost with issue 17's goalie clear through
// the widest gap, the ball got out of a corner on the dribbler and the credit of shots on target
// (plays/README.md "Outcomes"); before them 74-41, 15 won, 4 lost, and 40 seeds
// (PLAYMAKER_MATCHES=40) 166-80, 33 won, 6 lost.
// Since issue 15 the controllers get the detections as they read back from their SSL-Vision
// packets (float millimetres, vision::round_as_sent), as at a competition, so that a match's log
// replays exactly: that change of a ten-thousandth of a millimetre alone took these 20 from
// 109-35 (17 won, none lost; 40 seeds 205-72, 32 won, 5 lost), seeds 21-40 hardly moving (96-37
// to 92-39). The edge is main.plb's patient attack (o_dribble_shoot): without it these 20 went
// 48-39 with 7 lost (98-87 and 16 lost over 40), and naive.plb against itself went 75-76 over
// 40. The matches are chaotic: the same build gives the same scores, but any change reshuffles
// them, and a 20-match goal difference is noisy by about +-10. 1-2 minutes on two threads;
// PLAYMAKER_MATCH_PLAYBOOK / PLAYMAKER_MATCHES try another playbook or more seeds;
// PLAYMAKER_MATCH_REALISM=1 plays them under the realistic simulation preset
// (config/sim_realistic.yaml, as `playmaker sim --realism`): there these 20 went 107-49, 16 won,
// 3 lost, 0 defense-area frames. Not a gate (realism_safety_test.cpp checks what must hold
// there).
TEST(PlaybookWins, MainBeatsNaiveOverTwentySeededMatches) {
  const char* realism_env = std::getenv("PLAYMAKER_MATCH_REALISM");
  const bool realism = realism_env != nullptr && std::string(realism_env) == "1";
  const app::AppConfig config = realism ? realistic_app_config() : default_app_config();
  // For trying a playbook against naive.plb over the same matches: PLAYMAKER_MATCH_PLAYBOOK
  // (relative to the source tree), PLAYMAKER_MATCHES (more matches, seeds 1..N).
  const char* book_env = std::getenv("PLAYMAKER_MATCH_PLAYBOOK");
  const std::string ours_book = book_env ? book_env : "plays/main.plb";
  const char* n_env = std::getenv("PLAYMAKER_MATCHES");
  const int kMatches = n_env ? std::max(1, std::atoi(n_env)) : 20;
  const std::vector<CheckedMatch> results =
      run_checked_matches(config, ours_book, "plays/naive.plb", kMatches);

  int ours_total = 0, theirs_total = 0, lost = 0, won = 0, area_frames = 0, goalie_frames = 0,
      pushed_in_frames = 0;
  std::uint64_t safety_violations = 0;
  for (int i = 0; i < kMatches; ++i) {
    const CheckedMatch& m = results[static_cast<std::size_t>(i)];
    const bool ours_blue = i % 2 == 0;
    const int ours = ours_goals(m, i);
    const int theirs = theirs_goals(m, i);
    ours_total += ours;
    theirs_total += theirs;
    lost += ours < theirs ? 1 : 0;
    won += ours > theirs ? 1 : 0;
    area_frames += m.field_in_own_area_frames_blue + m.field_in_own_area_frames_yellow;
    pushed_in_frames += m.field_pushed_in_frames;
    goalie_frames += m.goalie_outside_frames_blue + m.goalie_outside_frames_yellow;
    safety_violations += m.safety.violations();
    std::printf("match %2d (seed %2d, ours %s): main %d - %d naive  [%.0f s]%s%s%s%s\n", i + 1,
                i + 1, ours_blue ? "blue" : "yellow", ours, theirs, m.sim_seconds,
                m.first_violation.empty() ? "" : "  first defense-area violation: ",
                m.first_violation.c_str(),
                m.safety.first_violation.empty() ? "" : "  first safety violation: ",
                m.safety.first_violation.c_str());
  }
  std::printf(
      "total%s: main %d - %d naive; won %d, lost %d of %d; %d defense-area frames (and %d of a "
      "robot pushed in), %d goalie-outside frames, %llu safety violations\n",
      realism ? " (realistic preset)" : "", ours_total, theirs_total, won, lost, kMatches,
      area_frames, pushed_in_frames, goalie_frames,
      static_cast<unsigned long long>(safety_violations));
  RecordProperty("main_goals", ours_total);
  RecordProperty("naive_goals", theirs_total);
  RecordProperty("lost", lost);
  EXPECT_GT(ours_total, theirs_total);
  EXPECT_LE(lost * 4, kMatches);
  EXPECT_EQ(area_frames, 0);
  EXPECT_EQ(goalie_frames, 0);
  EXPECT_EQ(safety_violations, 0u);
}

}  // namespace
}  // namespace playmaker::scenarios
