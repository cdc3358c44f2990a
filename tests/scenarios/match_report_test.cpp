// The simulated match's report (`playmaker sim --json`): its safety section counts both teams'
// commands, the radio's losses and the controllers' tick times, under the realistic preset.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "match.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

TEST(MatchReport, SafetySectionCountsEveryCommandLossesAndTickTimes) {
  app::MatchSettings s;
  s.config = realistic_app_config();
  s.seed = 5;
  s.duration_s = 10.0;
  const app::MatchReport r = app::run_match(s, Logger::null());
  const auto frames =
      static_cast<std::uint64_t>(std::llround(10.0 / s.config.sim.physics.frame_dt_s));
  // Two teams of five, every frame (the controllers command every robot they track).
  EXPECT_NEAR(static_cast<double>(r.safety.commands), 10.0 * static_cast<double>(frames),
              0.01 * 10.0 * static_cast<double>(frames));
  EXPECT_EQ(r.safety.robot_frames, 10 * frames);
  EXPECT_EQ(r.safety.violations(), 0u) << r.safety.first_violation;
  EXPECT_GT(r.safety.max_command_speed_mps, 0.0);
  // 3 % of about 6000 commands.
  EXPECT_GT(r.lost_commands, 100u);
  EXPECT_LT(r.lost_commands, 300u);
  EXPECT_GT(r.tick_p99_s, 0.0);
  EXPECT_GE(r.tick_max_s, r.tick_p99_s);

  const nlohmann::json j = nlohmann::json::parse(app::to_json(r));
  const nlohmann::json& safety = j.at("safety");
  EXPECT_EQ(safety.at("violations").get<std::uint64_t>(), 0u);
  EXPECT_EQ(safety.at("commands").get<std::uint64_t>(), r.safety.commands);
  EXPECT_EQ(safety.at("lost_commands").get<std::uint64_t>(), r.lost_commands);
  EXPECT_EQ(safety.at("speed_limit_mps").get<double>(), s.config.robot.max_speed_mps);
  EXPECT_DOUBLE_EQ(safety.at("tick_max_ms").get<double>(), 1e3 * r.tick_max_s);
  for (const char* key :
       {"non_finite_commands", "over_speed_commands", "over_angular_commands", "over_kick_commands",
        "bad_dribbler_commands", "non_finite_robots", "over_speed_robots"})
    EXPECT_EQ(safety.at(key).get<std::uint64_t>(), 0u) << key;
}

}  // namespace
}  // namespace playmaker::scenarios
