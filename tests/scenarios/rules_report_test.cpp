// The SSL rules a simulated match breaks (sim/rules_monitor.h, issue 20), counted by the match
// runner's own harness and reported in `playmaker sim --json`. The team's tactics are being fixed
// elsewhere, so this prints the counts of a minute of the 2002 five-a-side match and checks only
// that they add up and that the same seed counts the same.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "match.h"
#include "playmaker/source_tree.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

app::MatchReport one_minute(std::uint64_t seed) {
  app::MatchSettings s;
  s.config = default_app_config();
  const auto main_plb = std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "plays" / "main.plb";
  s.blue.playbook = main_plb;
  s.yellow.playbook = main_plb;
  s.seed = seed;
  s.duration_s = 60.0;
  s.robots_per_team = 5;
  return app::run_match(s, Logger::null());
}

TEST(RulesReport, AMinuteOfTheFiveASideMatchIsCountedConsistentlyAndRepeatably) {
  const app::MatchReport r = one_minute(3);
  const sim::RulesReport& rules = r.rules;
  std::printf("%s", app::to_text(r).c_str());
  for (const auto& e : rules.first_episodes) std::printf("  %s\n", e.what.c_str());

  EXPECT_NEAR(static_cast<double>(rules.frames), 60.0 * 60.0, 2.0);
  EXPECT_EQ(rules.robot_frames, 10 * rules.frames);
  EXPECT_LE(rules.episodes(), rules.violations());
  for (const TeamColor c : {TeamColor::kBlue, TeamColor::kYellow}) {
    const sim::TeamRulesReport& t = rules.team(c);
    for (int i = 0; i < sim::kRuleCount; ++i) {
      const sim::RuleCount& n = t[static_cast<sim::Rule>(i)];
      EXPECT_LE(n.episodes, n.frames)
          << to_string(c) << " " << to_string(static_cast<sim::Rule>(i));
      EXPECT_LE(n.frames, rules.robot_frames);
    }
    // Five robots of a five-robot team, always.
    EXPECT_EQ(t[sim::Rule::kTooManyRobots].frames, 0u);
  }
  EXPECT_EQ(rules.first_episodes.size(),
            std::min<std::uint64_t>(rules.episodes(), sim::RulesMonitor::kKeptEpisodes));

  const nlohmann::json j = nlohmann::json::parse(app::to_json(r)).at("rules");
  EXPECT_EQ(j.at("episodes").get<std::uint64_t>(), rules.episodes());
  EXPECT_EQ(j.at("blue").at("own_defense_area").at("frames").get<std::uint64_t>(),
            rules.blue[sim::Rule::kOwnDefenseArea].frames);
  EXPECT_EQ(j.at("yellow").at("episodes").get<std::uint64_t>(), rules.yellow.episodes());

  const app::MatchReport again = one_minute(3);
  EXPECT_EQ(again.rules, rules);
  EXPECT_EQ(again.score_blue, r.score_blue);
  EXPECT_EQ(again.score_yellow, r.score_yellow);
}

}  // namespace
}  // namespace playmaker::scenarios
