// A log played back for the live view (src/app/view/replay.h): recorded from a simulated match
// here, then sought forwards and back, stepped, paused and sped up as the page asks; each
// moment shows the play the match's controllers were running then.

#include "view/replay.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness.h"
#include "match.h"
#include "playmaker/core/log.h"

namespace playmaker::app::view {
namespace {

namespace fs = std::filesystem;

// The plays of both teams after every step of the recorded match.
struct PlayAt {
  double t_s = 0.0;
  std::string blue;
  std::string yellow;
};

class ReplayOfAMatch : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("playmaker_replay_test_" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
    MatchSettings s;
    s.config = load_app_config(default_config_path());
    s.seed = 2;
    s.duration_s = 20.0;
    s.log_path = *dir_ / "match.log.gz";
    plays_ = new std::vector<PlayAt>();
    s.on_step = [](const Harness& h) {
      plays_->push_back({h.sim().time_s(), h.controller(TeamColor::kBlue).trace().play,
                         h.controller(TeamColor::kYellow).trace().play});
    };
    (void)run_match(s, Logger::null());
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete plays_;
  }

  // A time in the match, near `around_s`, at which blue's play was the same for a second
  // around it (so that a frame's difference between the log's clock and the match's does not
  // matter), and that play.
  static std::pair<double, std::string> steady_blue_play(double around_s) {
    for (double t = around_s; t < around_s + 8.0; t += 0.25) {
      std::string play;
      bool steady = true;
      for (const PlayAt& p : *plays_) {
        if (std::abs(p.t_s - t) > 0.5) continue;
        if (play.empty()) play = p.blue;
        steady = steady && p.blue == play && !play.empty();
      }
      if (steady && !play.empty()) return {t, play};
    }
    return {around_s, ""};
  }

  static fs::path log_path() { return *dir_ / "match.log.gz"; }

  static fs::path* dir_;
  static std::vector<PlayAt>* plays_;
};

fs::path* ReplayOfAMatch::dir_ = nullptr;
std::vector<PlayAt>* ReplayOfAMatch::plays_ = nullptr;

std::string blue_play(const LogMoment& m) {
  return m.blue ? m.blue->play : std::string("(no blue record)");
}

TEST_F(ReplayOfAMatch, SeeksForwardAndBackToThePlayOfThatTime) {
  Replay r(log_path());
  EXPECT_NEAR(r.duration_s(), 20.0, 0.1);
  EXPECT_TRUE(r.playing());
  EXPECT_EQ(r.t_s(), 0.0);
  const auto [late_s, late_play] = steady_blue_play(12.0);
  const auto [early_s, early_play] = steady_blue_play(3.0);
  ASSERT_FALSE(late_play.empty());
  ASSERT_FALSE(early_play.empty());
  ASSERT_TRUE(r.handle(R"({"cmd":"seek","t_s":)" + std::to_string(late_s) + "}"));
  EXPECT_DOUBLE_EQ(r.t_s(), late_s);
  EXPECT_EQ(blue_play(r.moment()), late_play) << "at " << late_s;
  EXPECT_NEAR(r.moment().t_s, late_s, 0.02);
  // Back: the log is read again from its start.
  ASSERT_TRUE(r.handle(R"({"cmd":"seek","t_s":)" + std::to_string(early_s) + "}"));
  EXPECT_EQ(blue_play(r.moment()), early_play) << "at " << early_s;
  EXPECT_NEAR(r.moment().t_s, early_s, 0.02);
  // The snapshot of that moment says the same, in the page's terms.
  ViewSnapshot s;
  fill_snapshot(r.moment(), s);
  r.describe(s.replay);
  ASSERT_EQ(s.teams.size(), 2u);
  EXPECT_EQ(s.teams[0].color, TeamColor::kBlue);
  EXPECT_EQ(s.teams[0].play, early_play);
  EXPECT_EQ(s.robots.size(), 10u);
  const nlohmann::json j = nlohmann::json::parse(to_json(s));
  EXPECT_NEAR(j.at("replay").at("duration_s").get<double>(), r.duration_s(), 1e-9);
  EXPECT_EQ(j.at("teams").at(0).at("play"), early_play);
  // Out of range: clamped to the log.
  ASSERT_TRUE(r.handle(R"({"cmd":"seek","t_s":-5})"));
  EXPECT_EQ(r.t_s(), 0.0);
  ASSERT_TRUE(r.handle(R"({"cmd":"seek","t_s":1e9})"));
  EXPECT_EQ(r.t_s(), r.duration_s());
}

TEST_F(ReplayOfAMatch, PlaysPausesStepsAndChangesSpeed) {
  Replay r(log_path());
  r.advance(0.5);
  EXPECT_DOUBLE_EQ(r.t_s(), 0.5);
  ASSERT_TRUE(r.handle(R"({"cmd":"speed","x":4})"));
  r.advance(0.5);
  EXPECT_DOUBLE_EQ(r.t_s(), 2.5);
  ASSERT_TRUE(r.handle(R"({"cmd":"pause"})"));
  r.advance(1.0);
  EXPECT_DOUBLE_EQ(r.t_s(), 2.5);
  ASSERT_TRUE(r.handle(R"({"cmd":"toggle"})"));
  EXPECT_TRUE(r.playing());
  // A step pauses and moves a frame at a time, either way.
  ASSERT_TRUE(r.handle(R"({"cmd":"step","frames":3})"));
  EXPECT_FALSE(r.playing());
  EXPECT_NEAR(r.t_s(), 2.5 + 3.0 / 60.0, 1e-9);
  ASSERT_TRUE(r.handle(R"({"cmd":"step","frames":-1})"));
  EXPECT_NEAR(r.t_s(), 2.5 + 2.0 / 60.0, 1e-9);
  const double before_s = r.moment().t_s;
  ASSERT_TRUE(r.handle(R"({"cmd":"step","frames":-1})"));
  EXPECT_LT(r.moment().t_s, before_s);
  // Played to the end, it stops there; play again starts over.
  ASSERT_TRUE(r.handle(R"({"cmd":"play"})"));
  r.advance(100.0);
  EXPECT_EQ(r.t_s(), r.duration_s());
  EXPECT_FALSE(r.playing());
  ASSERT_TRUE(r.handle(R"({"cmd":"play"})"));
  EXPECT_EQ(r.t_s(), 0.0);
  EXPECT_TRUE(r.playing());
  ViewReplay d;
  r.describe(d);
  EXPECT_TRUE(d.active);
  EXPECT_EQ(d.speed_x, 4.0);
}

TEST_F(ReplayOfAMatch, RefusesWhatItDoesNotKnow) {
  Replay r(log_path());
  for (const char* m : {"", "not json", "[]", R"({"cmd":"rewind"})", R"({"cmd":"seek"})",
                        R"({"cmd":"seek","t_s":"3"})", R"({"cmd":"speed","x":0})",
                        R"({"cmd":"speed","x":-2})", R"({"cmd":5})", R"({"t_s":3})"}) {
    EXPECT_FALSE(r.handle(m)) << m;
  }
  EXPECT_EQ(r.t_s(), 0.0);
  EXPECT_TRUE(r.playing());
  EXPECT_EQ(r.speed_x(), 1.0);
}

TEST_F(ReplayOfAMatch, TimelineMarksEachTeamsPlayChanges) {
  const Replay r(log_path());
  // The match's own play changes, blue's.
  std::vector<std::string> changes;
  for (const PlayAt& p : *plays_) {
    if (!p.blue.empty() && (changes.empty() || changes.back() != p.blue)) changes.push_back(p.blue);
  }
  std::vector<std::string> marked;
  for (const TimelineMark& m : r.timeline()) {
    if (m.team == TeamColor::kBlue && !m.play.empty()) marked.push_back(m.play);
  }
  ASSERT_FALSE(changes.empty());
  ASSERT_FALSE(marked.empty());
  EXPECT_EQ(marked.front(), changes.front());
  // Sampled every 50 ms, a play that ran for less than that can be missed, never invented.
  EXPECT_LE(marked.size(), changes.size());
  const nlohmann::json j = nlohmann::json::parse(r.timeline_json());
  EXPECT_EQ(j.at("marks").size(), r.timeline().size());
  EXPECT_NEAR(j.at("duration_s").get<double>(), r.duration_s(), 1e-9);
}

}  // namespace
}  // namespace playmaker::app::view
