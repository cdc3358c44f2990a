#include "playmaker/exec/strategy.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "playmaker/source_tree.h"
#include "test_support.h"

// Playbook entries are written with designated initializers; their spans stay default.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace playmaker::exec {
namespace {

using testing::parse;
using testing::running_world;

play::PlaybookEntry entry(const std::string& name, const std::string& text, double weight = 1.0) {
  return play::PlaybookEntry{.name = name, .weight = weight, .play = parse(text)};
}

// A: offense, ends (aborted) when we defend. B: defense. Both plays of `stop`s.
play::Playbook two_plays() {
  play::Playbook pb;
  pb.file = "test.plb";
  pb.entries.push_back(entry("a",
                             "PLAY A\nAPPLICABLE offense\nDONE aborted defense\nROLE 1\nstop\n"
                             "ROLE 2\nstop\n"));
  pb.entries.push_back(entry("b", "PLAY B\nAPPLICABLE defense\nROLE 1\nstop\nROLE 2\nstop\n"));
  return pb;
}

StrategyConfig config() {
  StrategyConfig cfg;
  cfg.executor.opportunism = false;
  return cfg;
}

void frames(Strategy& s, world::World& w, int n, double dt_s = 0.1) {
  for (int i = 0; i < n; ++i) {
    w.t_s += dt_s;
    (void)s.update(w);
  }
}

double weight(const Strategy& s, const std::string& name) {
  for (const auto& st : s.stats())
    if (st.name == name) return st.weight;
  return -1.0;
}
PlayStats stats(const Strategy& s, const std::string& name) {
  for (const auto& st : s.stats())
    if (st.name == name) return st;
  return {};
}

bool logged(const std::vector<LogRecord>& records, const std::string& text) {
  for (const auto& r : records)
    if (r.message.find(text) != std::string::npos) return true;
  return false;
}

TEST(Strategy, SelectsAnApplicablePlayAndLogsTheCandidatesWeightsAndProbabilities) {
  play::Playbook pb = two_plays();
  pb.entries.push_back(entry("c", "PLAY C\nAPPLICABLE offense\nROLE 1\nstop\n", 3.0));
  std::vector<LogRecord> records;
  tactics::TacticsConfig tcfg;
  Strategy s(config(), pb, tcfg, Logger::capture(&records), 1);
  world::World w = running_world();
  const StrategyOutput out = s.update(w);
  EXPECT_TRUE(out.play == "a" || out.play == "c") << out.play;
  EXPECT_EQ(out.robots.size(), w.us.size());
  EXPECT_TRUE(logged(records, "a w=1 p=0.250, c w=3 p=0.750]")) << records.at(0).message;
  EXPECT_FALSE(logged(records, "b w="));
}

TEST(Strategy, TheSameSeedSelectsTheSameSequence) {
  const auto sequence = [](std::uint64_t seed) {
    play::Playbook pb;
    for (int i = 0; i < 5; ++i)
      pb.entries.push_back(entry("p" + std::to_string(i), "PLAY P\nTIMEOUT 0.5\nROLE 1\nstop\n"));
    tactics::TacticsConfig tcfg;
    Strategy s(config(), pb, tcfg, Logger::null(), seed);
    world::World w = running_world();
    std::string seq;
    for (int i = 0; i < 100; ++i) {
      w.t_s += 0.1;
      seq += s.update(w).play;
    }
    return seq;
  };
  EXPECT_EQ(sequence(5), sequence(5));
  EXPECT_NE(sequence(5), sequence(6));
}

TEST(Strategy, AGoalForUsCreditsTheCurrentPlayWithSuccess) {
  std::vector<LogRecord> records;
  tactics::TacticsConfig tcfg;
  Strategy s(config(), two_plays(), tcfg, Logger::capture(&records), 1);
  world::World w = running_world();
  frames(s, w, 30);
  EXPECT_EQ(s.current_play(), "a");
  w.game.phase = world::GamePhase::kStop;
  w.game.our_score = 1;
  frames(s, w, 1);
  EXPECT_DOUBLE_EQ(weight(s, "a"), 4.0);
  EXPECT_EQ(stats(s, "a").succeeded, 1);
  EXPECT_TRUE(logged(records, "a: succeeded (goal for us)"));
}

TEST(Strategy, AGoalSoonAfterASwitchIsTheLastPlaysDoing) {
  tactics::TacticsConfig tcfg;
  Strategy s(config(), two_plays(), tcfg, Logger::null(), 1);
  world::World w = running_world();
  frames(s, w, 30);
  EXPECT_EQ(s.current_play(), "a");
  w.high_level.situation = world::Situation::kDefense;  // A's DONE aborted defense
  frames(s, w, 1);
  EXPECT_EQ(s.current_play(), "b");
  EXPECT_DOUBLE_EQ(weight(s, "a"), 0.75);
  frames(s, w, 10);  // B runs 1 s: less than the 2 s that make it responsible
  w.game.phase = world::GamePhase::kStop;
  w.game.their_score = 1;
  frames(s, w, 1);
  EXPECT_DOUBLE_EQ(weight(s, "a"), 0.75 * 0.25);
  EXPECT_DOUBLE_EQ(weight(s, "b"), 1.0);
  EXPECT_EQ(stats(s, "a").failed, 1);
}

TEST(Strategy, ResponsibilityIsJudgedAtTheStoppageNotAtTheGoalFrame) {
  tactics::TacticsConfig tcfg;
  Strategy s(config(), two_plays(), tcfg, Logger::null(), 1);
  world::World w = running_world();
  frames(s, w, 30);
  w.high_level.situation = world::Situation::kDefense;
  frames(s, w, 1);
  // B is current but ran under 2 s when the game stopped; A had just ended. The goal comes
  // 4.5 s later, past the 4 s window, yet A is responsible: the stoppage is what counts.
  w.game.phase = world::GamePhase::kStop;  // the game stopped 0.05 s after the switch
  frames(s, w, 45);
  w.game.their_score = 1;
  frames(s, w, 1);
  EXPECT_DOUBLE_EQ(weight(s, "a"), 0.75 * 0.25) << "the stoppage, not the goal's frame, counts";

  Strategy late(config(), two_plays(), tcfg, Logger::null(), 1);
  world::World w2 = running_world();
  frames(late, w2, 30);
  w2.high_level.situation = world::Situation::kDefense;
  frames(late, w2, 1);
  frames(late, w2, 15);  // B runs 1.5 s, A ended 1.5 s before
  w2.high_level.situation = world::Situation::kOffense;
  // B has no DONE; it runs on. Let 3 more seconds pass: B is now responsible.
  frames(late, w2, 30);
  w2.game.phase = world::GamePhase::kStop;
  w2.game.their_score = 1;
  frames(late, w2, 1);
  EXPECT_DOUBLE_EQ(weight(late, "b"), 0.25);
  EXPECT_DOUBLE_EQ(weight(late, "a"), 0.75);
}

TEST(Strategy, ARunShorterThanTheCreditMinimumChangesNoWeight) {
  std::vector<LogRecord> records;
  tactics::TacticsConfig tcfg;
  Strategy s(config(), two_plays(), tcfg, Logger::capture(&records), 1);
  world::World w = running_world();
  frames(s, w, 5);  // 0.5 s
  w.high_level.situation = world::Situation::kDefense;
  frames(s, w, 1);
  EXPECT_EQ(s.current_play(), "b");
  EXPECT_DOUBLE_EQ(weight(s, "a"), 1.0);
  EXPECT_EQ(stats(s, "a").uncredited, 1);
  EXPECT_TRUE(logged(records, "no credit (under 1 s)"));
}

TEST(Strategy, RefereeRestartsCreditTheResponsiblePlay) {
  struct Case {
    world::GamePhase phase;
    world::Side owner;
    double weight;
  };
  for (const Case& c : {Case{world::GamePhase::kFreeKick, world::Side::kUs, 4.0 / 3.0},
                        Case{world::GamePhase::kFreeKick, world::Side::kThem, 0.75},
                        Case{world::GamePhase::kKickoff, world::Side::kUs, 4.0 / 3.0},
                        Case{world::GamePhase::kPenalty, world::Side::kUs, 4.0},
                        Case{world::GamePhase::kPenalty, world::Side::kThem, 0.25}}) {
    tactics::TacticsConfig tcfg;
    Strategy s(config(), two_plays(), tcfg, Logger::null(), 1);
    world::World w = running_world();
    frames(s, w, 30);
    w.game.phase = world::GamePhase::kStop;
    frames(s, w, 20);
    w.game.phase = c.phase;
    w.game.restart_owner = c.owner;
    frames(s, w, 1);
    EXPECT_DOUBLE_EQ(weight(s, "a"), c.weight)
        << static_cast<int>(c.phase) << " " << static_cast<int>(c.owner);
    // Placement and the free kick after it are one stoppage: credited once.
    w.game.phase = world::GamePhase::kBallPlacement;
    frames(s, w, 5);
    w.game.phase = world::GamePhase::kFreeKick;
    frames(s, w, 1);
    EXPECT_DOUBLE_EQ(weight(s, "a"), c.weight);
  }
}

// Our robot 0 at the ball, then the ball rolling free at their goal at `vel`: a shot, on target
// unless aimed wide.
void shoot(Strategy& s, world::World& w, Vec2 vel_mps = {4.0, 0.0}) {
  w.ball.pos_m = {0.6, 0.0};
  testing::find(w, 0)->pose.pos_m = {0.5, 0.0};
  frames(s, w, 1);
  w.ball.pos_m = {0.75, 0.0};
  w.ball.vel_mps = vel_mps;
  frames(s, w, 1);
  w.ball.vel_mps = {0.0, 0.0};
}

TEST(Strategy, AnAttackThatShotOnTargetBeforeLosingTheBallIsCreditedCompleted) {
  for (const bool shots_count : {true, false}) {
    StrategyConfig cfg = config();
    cfg.credit.shot_on_target_completes = shots_count;
    std::vector<LogRecord> records;
    tactics::TacticsConfig tcfg;
    Strategy s(cfg, two_plays(), tcfg, Logger::capture(&records), 1);
    world::World w = running_world();
    frames(s, w, 20);
    ASSERT_EQ(s.current_play(), "a");
    shoot(s, w);
    EXPECT_EQ(stats(s, "a").shots_on_target, 1);
    frames(s, w, 10);
    w.high_level.situation = world::Situation::kDefense;  // A's DONE aborted defense
    frames(s, w, 1);
    EXPECT_EQ(s.current_play(), "b");
    if (shots_count) {
      EXPECT_DOUBLE_EQ(weight(s, "a"), 4.0 / 3.0);
      EXPECT_EQ(stats(s, "a").completed, 1);
      EXPECT_TRUE(logged(records, "after a shot on target: credited as completed"));
    } else {
      EXPECT_DOUBLE_EQ(weight(s, "a"), 0.75) << "2002: every lost ball aborts";
    }
  }
}

TEST(Strategy, AnAttackWithoutAShotOnTargetStillAbortsAndAShotWideIsNone) {
  tactics::TacticsConfig tcfg;
  Strategy s(config(), two_plays(), tcfg, Logger::null(), 1);
  world::World w = running_world();
  frames(s, w, 20);
  shoot(s, w, {4.0, 4.0});  // wide of the posts
  frames(s, w, 10);
  w.high_level.situation = world::Situation::kDefense;
  frames(s, w, 1);
  EXPECT_DOUBLE_EQ(weight(s, "a"), 0.75);
  EXPECT_EQ(stats(s, "a").shots_on_target, 0);
}

TEST(Strategy, AShotOnTargetTurnsTheirRestartIntoACompletionButNotTheirGoal) {
  tactics::TacticsConfig tcfg;
  Strategy restart(config(), two_plays(), tcfg, Logger::null(), 1);
  world::World w = running_world();
  frames(restart, w, 20);
  shoot(restart, w);
  w.game.phase = world::GamePhase::kStop;  // the goalie put it out: their goal kick
  frames(restart, w, 5);
  w.game.phase = world::GamePhase::kFreeKick;
  w.game.restart_owner = world::Side::kThem;
  frames(restart, w, 1);
  EXPECT_DOUBLE_EQ(weight(restart, "a"), 4.0 / 3.0);

  Strategy goal(config(), two_plays(), tcfg, Logger::null(), 1);
  world::World w2 = running_world();
  frames(goal, w2, 20);
  shoot(goal, w2);
  w2.game.phase = world::GamePhase::kStop;
  w2.game.their_score = 1;
  frames(goal, w2, 1);
  EXPECT_DOUBLE_EQ(weight(goal, "a"), 0.25);
}

TEST(Strategy, AGoalAndTheKickoffAfterItAreCreditedOnce) {
  tactics::TacticsConfig tcfg;
  Strategy s(config(), two_plays(), tcfg, Logger::null(), 1);
  world::World w = running_world();
  frames(s, w, 30);
  w.game.phase = world::GamePhase::kStop;
  w.game.our_score = 1;
  frames(s, w, 10);
  w.game.phase = world::GamePhase::kKickoff;
  w.game.restart_owner = world::Side::kThem;
  frames(s, w, 10);
  EXPECT_DOUBLE_EQ(weight(s, "a"), 4.0);
}

TEST(Strategy, APlayThatEndsByItselfIsCreditedAndReplaced) {
  play::Playbook pb;
  pb.entries.push_back(entry("t", "PLAY T\nTIMEOUT 2\nROLE 1\ncomplete\n"));
  tactics::TacticsConfig tcfg;
  Strategy s(config(), pb, tcfg, Logger::null(), 1);
  world::World w = running_world();
  frames(s, w, 21);
  EXPECT_EQ(stats(s, "t").completed, 1);  // TIMEOUT after the sequence completed
  EXPECT_EQ(stats(s, "t").selections, 2);
  EXPECT_DOUBLE_EQ(weight(s, "t"), 4.0 / 3.0);
}

TEST(Strategy, AnEndedPlayKeepsRunningThroughStopAndIsReplacedAfter) {
  tactics::TacticsConfig tcfg;
  Strategy s(config(), two_plays(), tcfg, Logger::null(), 1);
  world::World w = running_world();
  frames(s, w, 30);
  w.game.phase = world::GamePhase::kStop;
  w.high_level.situation = world::Situation::kDefense;
  frames(s, w, 10);
  EXPECT_EQ(s.current_play(), "a");
  EXPECT_EQ(stats(s, "a").selections, 1);
  w.game.phase = world::GamePhase::kRunning;
  frames(s, w, 1);
  EXPECT_EQ(s.current_play(), "b");
}

TEST(Strategy, TheNormalisedRuleDividesBySelectionProbability) {
  StrategyConfig cfg = config();
  cfg.adaptation.rule = play::AdaptationRule::kNormalized;
  play::Playbook pb = two_plays();
  pb.entries.push_back(entry("c", "PLAY C\nAPPLICABLE offense\nROLE 1\nstop\n", 3.0));
  tactics::TacticsConfig tcfg;
  Strategy s(cfg, pb, tcfg, Logger::null(), 1);
  world::World w = running_world();
  frames(s, w, 30);
  const std::string played = s.current_play();
  const double p = played == "a" ? 0.25 : 0.75;
  const double w0 = played == "a" ? 1.0 : 3.0;
  w.game.phase = world::GamePhase::kStop;
  w.game.our_score = 1;
  frames(s, w, 1);
  EXPECT_DOUBLE_EQ(weight(s, played), w0 * 2.0 / p);
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("playmaker_exec_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Strategy, LearnedWeightsSurviveARestartExactly) {
  const auto dir = temp_dir("persist");
  StrategyConfig cfg = config();
  cfg.weights_path = (dir / "running.plb").string();
  tactics::TacticsConfig tcfg;
  std::vector<double> learned;
  {
    Strategy s(cfg, two_plays(), tcfg, Logger::null(), 1);
    world::World w = running_world();
    frames(s, w, 30);
    w.high_level.situation = world::Situation::kDefense;
    frames(s, w, 30);                        // A aborted, B runs 3 s
    w.game.phase = world::GamePhase::kStop;  // entering Stop saves
    w.game.our_score = 1;                    // B succeeded
    frames(s, w, 1);
    learned = s.weights();
    EXPECT_TRUE(std::filesystem::exists(cfg.weights_path));
    w.game.phase = world::GamePhase::kFreeKick;
    w.game.restart_owner = world::Side::kThem;
    frames(s, w, 1);
    learned = s.weights();  // the destructor saves these
  }
  EXPECT_EQ(learned, (std::vector<double>{0.75, 4.0}));
  Strategy again(cfg, two_plays(), tcfg, Logger::null(), 2);
  EXPECT_EQ(again.weights(), learned);
  std::filesystem::remove_all(dir);
}

TEST(Strategy, ReplacingThePlaybookKeepsTheWeightsOfPlaysWithTheSameName) {
  tactics::TacticsConfig tcfg;
  Strategy s(config(), two_plays(), tcfg, Logger::null(), 1);
  world::World w = running_world();
  frames(s, w, 30);
  w.game.phase = world::GamePhase::kStop;
  w.game.our_score = 1;
  frames(s, w, 1);
  ASSERT_DOUBLE_EQ(weight(s, "a"), 4.0);
  play::Playbook pb;
  pb.entries.push_back(entry("new", "PLAY N\nROLE 1\nstop\n", 2.0));
  pb.entries.push_back(entry("a", "PLAY A2\nAPPLICABLE offense\nROLE 1\nstop\n", 1.0));
  s.replace_playbook(pb);
  EXPECT_EQ(s.weights(), (std::vector<double>{2.0, 4.0}));
  EXPECT_EQ(stats(s, "a").succeeded, 1);
  EXPECT_EQ(s.current_play(), "");
  w.game.phase = world::GamePhase::kRunning;
  frames(s, w, 1);
  EXPECT_FALSE(s.current_play().empty());
}

// A tactic that throws from estimated_time_s, to see that nothing escapes update().
class Throwing final : public tactics::Tactic {
 public:
  std::string_view name() const override { return "stop"; }
  bool active() const override { return false; }
  double estimated_time_s(const tactics::Context&, const world::RobotState&) const override {
    throw std::runtime_error("broken estimate");
  }
  tactics::Result run(const tactics::Context&, const world::RobotState&) override { return {}; }
  std::unique_ptr<tactics::Tactic> clone() const override { return std::make_unique<Throwing>(); }
};

TEST(Strategy, NoExceptionEscapesUpdateAndTheTeamStops) {
  std::vector<LogRecord> records;
  tactics::TacticsConfig tcfg;
  const TacticFactory factory =
      [](const play::TacticCall& call) -> std::unique_ptr<tactics::Tactic> {
    if (call.name == "stop") return std::make_unique<Throwing>();
    return tactics::make_tactic(call);
  };
  Strategy s(config(), two_plays(), tcfg, Logger::capture(&records), 1, factory);
  world::World w = running_world();
  StrategyOutput out;
  EXPECT_NO_THROW(out = s.update(w));
  ASSERT_EQ(out.robots.size(), w.us.size());
  for (const auto& r : out.robots) {
    EXPECT_TRUE(r.held);
    EXPECT_EQ(r.intent.mode, tactics::Intent::Mode::kStop);
  }
  EXPECT_TRUE(logged(records, "broken estimate"));
}

TEST(Strategy, WithNoApplicablePlayEveryoneRunsTheDefault) {
  play::Playbook pb;
  pb.entries.push_back(entry("d", "PLAY D\nAPPLICABLE defense\nROLE 1\nstop\n"));
  tactics::TacticsConfig tcfg;
  Strategy s(config(), pb, tcfg, Logger::null(), 1);
  const StrategyOutput out = s.update(running_world());
  EXPECT_EQ(out.play, "");
  for (const auto& r : out.robots) EXPECT_NE(r.tactic, "");
}

}  // namespace
}  // namespace playmaker::exec

namespace playmaker::exec {
namespace {

// The 25 CMDragons 2002 plays, as play files parsed by the real parser (skipped without them).
play::Playbook cmdragons_playbook() {
  play::Playbook pb;
  const std::filesystem::path folder =
      std::filesystem::path(PLAYMAKER_REFERENCE_DIR) / "cmdragons-2002" / "plays";
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return pb;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec))
    if (e.path().extension() == ".ply") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    auto r = play::load_play(f);
    if (r.ok()) pb.entries.push_back({.name = f.stem().string(), .weight = 1.0, .play = *r.value});
  }
  return pb;
}

TEST(Strategy, RunsTheCmdragonsPlaybookThroughAKickoff) {
  const play::Playbook pb = cmdragons_playbook();
  if (pb.entries.empty()) GTEST_SKIP() << "no ../shared/reference/cmdragons-2002/plays";
  EXPECT_EQ(pb.entries.size(), 25u);
  tactics::TacticsConfig tcfg;
  Strategy s(StrategyConfig{}, pb, tcfg, Logger::null(), 1);
  world::World w = running_world();
  w.game.phase = world::GamePhase::kStop;
  frames(s, w, 5);
  w.game.phase = world::GamePhase::kKickoff;
  w.game.restart_owner = world::Side::kUs;
  w.high_level.situation = world::Situation::kSpecial;
  frames(s, w, 1);
  EXPECT_EQ(s.current_play(), "K_position");
  frames(s, w, 20);
  w.game.ready = true;  // NORMAL_START: only the kicker moves
  const StrategyOutput out = s.update(w);
  int moving = 0;
  for (const auto& r : out.robots) moving += (!r.held && r.job == Job::kRole) ? 1 : 0;
  EXPECT_EQ(moving, 1);
  w.game.phase = world::GamePhase::kRunning;  // the kick was taken: TIMEOUT 0 ends the play
  w.game.restart_owner = world::Side::kNone;
  w.game.ready = false;
  w.high_level.situation = world::Situation::kOffense;
  frames(s, w, 2);
  EXPECT_NE(s.current_play(), "K_position");
  EXPECT_NE(s.current_play(), "");
  for (int i = 0; i < 600; ++i) {
    w.t_s += 1.0 / 60;
    w.ball.pos_m = {std::sin(i * 0.01), 0.5 * std::cos(i * 0.013)};
    w.high_level.situation =
        w.ball.pos_m.x() > 0 ? world::Situation::kOffense : world::Situation::kDefense;
    const StrategyOutput o = s.update(w);
    ASSERT_EQ(o.robots.size(), w.us.size());
  }
  int selections = 0;
  for (const auto& st : s.stats()) selections += st.selections;
  EXPECT_GE(selections, 3);
}

}  // namespace
}  // namespace playmaker::exec
