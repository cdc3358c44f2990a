// `playmaker report` (issue 15): the report of a recorded match agrees with the strategies that
// played it — every play's selections, outcomes and final weight as their own statistics have
// them, the score the simulator's — and writes its Markdown and plots.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "harness.h"
#include "log_report.h"
#include "playmaker/io/log_recorder.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

TEST(LogReport, AgreesWithTheStrategiesThatPlayedTheMatch) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("playmaker-report-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "match.log.gz";
  const app::AppConfig config = default_app_config();
  const play::Playbook book = playbook_from_file("plays/main.plb");
  std::vector<exec::PlayStats> blue_stats, yellow_stats;
  int score_blue = 0, score_yellow = 0;
  {
    app::Harness h(config, {.seed = 13});
    app::place_match_formation(h, 5);
    h.add_team(app::match_team(h, TeamColor::kBlue, 5), book);
    h.add_team(app::match_team(h, TeamColor::kYellow, 5), book);
    io::LogRecorder recorder(path);
    h.record_to(&recorder);
    h.run(90.0);
    recorder.sync();
    blue_stats = h.controller(TeamColor::kBlue).strategy().stats();
    yellow_stats = h.controller(TeamColor::kYellow).strategy().stats();
    score_blue = h.world(TeamColor::kBlue).game.our_score;
    score_yellow = h.world(TeamColor::kYellow).game.our_score;
  }
  const app::LogReport r = app::make_log_report(path);
  EXPECT_NEAR(r.duration_s, 90.0, 0.1);
  EXPECT_EQ(r.score_blue, score_blue);
  EXPECT_EQ(r.score_yellow, score_yellow);
  EXPECT_EQ(static_cast<int>(r.goals.size()), score_blue + score_yellow);
  int selected = 0;
  for (const auto& [team, stats] : {std::pair{&r.blue, &blue_stats}, {&r.yellow, &yellow_stats}}) {
    ASSERT_TRUE(team->ours);
    ASSERT_EQ(team->plays.size(), stats->size());
    double run_s = 0.0;
    int goals_for = 0;
    for (std::size_t i = 0; i < stats->size(); ++i) {
      const app::PlayReport& p = team->plays[i];
      const exec::PlayStats& s = (*stats)[i];
      EXPECT_EQ(p.name, s.name);
      EXPECT_EQ(p.selections, s.selections) << s.name;
      EXPECT_EQ(p.succeeded, s.succeeded) << s.name;
      EXPECT_EQ(p.completed, s.completed) << s.name;
      EXPECT_EQ(p.aborted, s.aborted) << s.name;
      EXPECT_EQ(p.failed, s.failed) << s.name;
      EXPECT_EQ(p.uncredited, s.uncredited) << s.name;
      EXPECT_DOUBLE_EQ(p.weight, s.weight) << s.name;
      if (p.selections == 0) {
        EXPECT_EQ(p.time_run_s, 0.0) << s.name;
      }
      selected += p.selections;
      run_s += p.time_run_s;
      goals_for += p.goals_for;
    }
    // Some play runs nearly all the time; never longer than the match.
    EXPECT_GT(run_s, 60.0);
    EXPECT_LE(run_s, 90.0);
    EXPECT_LE(goals_for, team->goals);
  }
  EXPECT_GT(selected, 4);

  const std::vector<std::string> plots = app::write_report_plots(r, dir);
  ASSERT_EQ(plots.size(), 4u);  // weights and outcomes, per team
  for (const std::string& p : plots) {
    const cv::Mat image = cv::imread((dir / p).string());
    EXPECT_FALSE(image.empty()) << p;
  }
  const std::string md = app::to_markdown(r, plots);
  EXPECT_NE(md.find("| play | selected |"), std::string::npos);
  EXPECT_NE(md.find("![blue-weights.png](blue-weights.png)"), std::string::npos);
  for (const exec::PlayStats& s : blue_stats)
    EXPECT_NE(md.find("| " + s.name + " |"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace playmaker::scenarios
