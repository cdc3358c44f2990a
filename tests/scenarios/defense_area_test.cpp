// Issue 7 acceptance, through the real stack: no field robot enters its own defense area and the
// goalie stays in it, checked on the simulator's truth every frame of whole matches (both teams
// are Playmaker controllers: ours with plays/main.plb, the naive opponent). The 20-match
// acceptance run (tests/scenarios/matches/) checks the same over its matches.

#include <gtest/gtest.h>

#include <cstdio>
#include <thread>

#include "support/checked_match.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

// Over two seeded main-vs-naive matches no frame has a field robot's centre inside its own area
// or the goalie's outside (session 1: 350-740 and 200-1300 frames a team; before the motion
// layer's regions: 90-430 and 0-320). Field robots drove in at up to 1.5 m/s round the area's
// corner or across it on an escape segment, or were pushed in by a team mate arriving at speed;
// the goalie was walked out after goals. The motion layer now never commands a velocity that
// cannot brake before a defense area (field robots), the edge of the goalie's own area, or
// another robot (motion::limit_to_regions).
TEST(StackDefenseArea, NoFieldRobotEntersItsOwnDefenseAreaAndTheGoalieStaysInIt) {
  const app::AppConfig config = default_app_config();
  // Two whole matches (2 x 5 simulated minutes), one per thread.
  CheckedMatch results[2];
  std::thread other(
      [&] { results[1] = run_checked_match(config, "plays/main.plb", "plays/naive.plb", 1002); });
  results[0] = run_checked_match(config, "plays/naive.plb", "plays/main.plb", 1001);
  other.join();
  for (const CheckedMatch& m : results) {
    std::printf(
        "%.0f s, %d-%d: field robots in own area blue %d / yellow %d frames, goalie outside "
        "blue %d / yellow %d frames\n",
        m.sim_seconds, m.score_blue, m.score_yellow, m.field_in_own_area_frames_blue,
        m.field_in_own_area_frames_yellow, m.goalie_outside_frames_blue,
        m.goalie_outside_frames_yellow);
    EXPECT_EQ(m.field_in_own_area_frames_blue + m.field_in_own_area_frames_yellow, 0)
        << m.first_violation;
    EXPECT_EQ(m.goalie_outside_frames_blue + m.goalie_outside_frames_yellow, 0)
        << m.first_violation;
  }
}

}  // namespace
}  // namespace playmaker::scenarios
