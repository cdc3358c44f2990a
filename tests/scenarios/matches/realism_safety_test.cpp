// Issue 13, "measured, not assumed": under the realistic simulation preset
// (config/sim_realistic.yaml: 35 ms latency, 5 % missed balls, 3 % missed robots, two cameras with
// an overlap, 3 % lost commands, kick-speed spread) the match suite's safety invariants hold in
// whole seeded matches of main.plb against naive.plb: no command outside the robot model's limits
// or non-finite, no robot moving past its limits, no field robot in its own defense area and the
// goalie never outside it (but for a goalie pushed less than 1 cm over its line, its target inside,
// counted apart: seed 102 with issue 17's main.plb, 6 frames of the goalie 1 mm out at its area's
// corner in a crowd of four robots fighting for the ball by the wall). The score is not checked
// here (PLAYMAKER_MATCH_REALISM=1 runs the 20-match comparison). Its own executable (CTest label
// `realism`): 4 matches of 2 x 5 simulated minutes on two threads, about 50 s of CPU.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <thread>
#include <vector>

#include "support/checked_match.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

TEST(RealismSafety, InvariantsHoldInSeededMatchesUnderTheRealisticPreset) {
  const app::AppConfig config = realistic_app_config();
  ASSERT_EQ(config.sim.camera.count, 2);
  ASSERT_GT(config.sim.radio.command_loss_probability, 0.0);
  constexpr int kMatches = 4;
  std::vector<CheckedMatch> results(static_cast<std::size_t>(kMatches));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < kMatches; i = next++) {
      const bool main_blue = i % 2 == 0;
      results[static_cast<std::size_t>(i)] = run_checked_match(
          config, main_blue ? "plays/main.plb" : "plays/naive.plb",
          main_blue ? "plays/naive.plb" : "plays/main.plb", static_cast<std::uint64_t>(101 + i));
    }
  };
  std::thread second(worker);
  worker();
  second.join();

  for (int i = 0; i < kMatches; ++i) {
    const CheckedMatch& m = results[static_cast<std::size_t>(i)];
    const sim::SafetyReport& s = m.safety;
    std::printf(
        "seed %d: blue %d - %d yellow [%.0f s]; %llu commands, %llu lost; fastest command "
        "%.3f m/s, fastest robot %.3f m/s; area frames %d/%d, goalie outside %d/%d (pushed "
        "under %.0f mm past the line %d)\n",
        101 + i, m.score_blue, m.score_yellow, m.sim_seconds,
        static_cast<unsigned long long>(s.commands),
        static_cast<unsigned long long>(m.lost_commands), s.max_command_speed_mps,
        s.max_robot_speed_mps, m.field_in_own_area_frames_blue, m.field_in_own_area_frames_yellow,
        m.goalie_outside_frames_blue, m.goalie_outside_frames_yellow, kGoaliePushedM * 1000.0,
        m.goalie_pushed_frames);
    // The preset is on: the radio lost about 3 % of the commands.
    EXPECT_GT(m.lost_commands * 50, s.commands) << "seed " << 101 + i;
    EXPECT_GT(m.sim_seconds, 2.0 * config.sim.referee.half_length_s - 1.0);
    EXPECT_EQ(s.violations(), 0u) << "seed " << 101 + i << ": " << s.first_violation;
    EXPECT_EQ(m.field_in_own_area_frames_blue + m.field_in_own_area_frames_yellow, 0)
        << "seed " << 101 + i << ": " << m.first_violation;
    EXPECT_EQ(m.goalie_outside_frames_blue + m.goalie_outside_frames_yellow, 0)
        << "seed " << 101 + i << ": " << m.first_violation;
  }
}

}  // namespace
}  // namespace playmaker::scenarios
