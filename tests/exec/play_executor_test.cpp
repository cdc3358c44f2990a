#include "playmaker/exec/play_executor.h"
#include "playmaker/tactics/evaluation.h"

#include <gtest/gtest.h>

#include <string>

#include "test_support.h"

// Scripts are written with designated initializers naming only what a test controls; the rest
// keep their defaults on purpose.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace playmaker::exec {
namespace {

using tactics::Status;
using testing::find;
using testing::parse;
using testing::robot;
using testing::running_world;
using testing::Script;

ExecutorConfig quiet_config() {
  ExecutorConfig cfg;
  cfg.opportunism = false;  // on only in the opportunism tests
  return cfg;
}

// Role 1 runs `role1`; the other roles stand far from the ball.
std::string far_play(const std::string& role1) {
  return "PLAY far\nROLE 1\n" + role1 + R"(
none
ROLE 2
position {0 -1000}
none
ROLE 3
position {-1000 800}
none
ROLE 4
position {-1000 -800}
none
)";
}

const std::string kFarPositions = far_play("position {0 0}");

TEST(PlayExecutor, AssignsRolesInPriorityOrderFromAllFieldRobots) {
  // Robot 1 is nearest to both role 1's and role 2's points: role 1 (first) takes it.
  const play::Play p = parse(R"(PLAY priority
ROLE 1
position {0 0}
none
ROLE 2
position {100 0}
none
ROLE 3
position {-800 600}
none
ROLE 4
position {-800 -600}
none
)");
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world();
  *find(w, 0) = robot(0, 0.5, 0.0);   // second nearest to roles 1 and 2
  *find(w, 1) = robot(1, 0.05, 0.0);  // nearest to roles 1 and 2
  *find(w, 2) = robot(2, -0.8, 0.5);
  *find(w, 3) = robot(3, -0.8, -0.5);
  ex.start(p, w.t_s);
  const auto out = ex.update(w).robots;
  EXPECT_EQ(ex.role_robot_ids(), (std::vector<int>{1, 0, 2, 3}));
  EXPECT_EQ(find(out, 1)->role_index, 0);
  EXPECT_EQ(find(out, 0)->role_index, 1);
  EXPECT_EQ(find(out, 4)->job, Job::kGoalie);
  EXPECT_EQ(find(out, 4)->tactic, "goalie");
  EXPECT_EQ(find(out, 1)->tactic, "position");
}

TEST(PlayExecutor, FewerFieldRobotsThanRolesLeavesTheLowestPriorityRolesUnfilled) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world(2);
  ex.start(parse(kFarPositions), w.t_s);
  const auto out = ex.update(w).robots;
  ASSERT_EQ(ex.role_robot_ids().size(), 4u);
  EXPECT_GE(ex.role_robot_ids()[0], 0);
  EXPECT_GE(ex.role_robot_ids()[1], 0);
  EXPECT_EQ(ex.role_robot_ids()[2], -1);
  EXPECT_EQ(ex.role_robot_ids()[3], -1);
  EXPECT_EQ(out.size(), 3u);
  EXPECT_EQ(find(out, 4)->job, Job::kGoalie);
}

TEST(PlayExecutor, ExtraRobotsRunTheSafeDefault) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world(6);
  ex.start(parse(kFarPositions), w.t_s);
  const auto out = ex.update(w).robots;
  int extras = 0;
  for (const auto& o : out) {
    if (o.job != Job::kExtra) continue;
    ++extras;
    EXPECT_EQ(o.tactic, "block");
    EXPECT_EQ(o.intent.mode, tactics::Intent::Mode::kPosition);
  }
  EXPECT_EQ(extras, 2);
}

TEST(PlayExecutor, NoPlayMeansEveryFieldRobotDefendsAndTheGoalieKeepsGoal) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  const auto out = ex.update(running_world()).robots;
  int blocks = 0, positions = 0;
  for (const auto& o : out) {
    if (o.job == Job::kGoalie) {
      EXPECT_EQ(o.tactic, "goalie");
      continue;
    }
    blocks += o.tactic == "block";
    positions += o.tactic == "position";
  }
  // The four default variants of the config, each taken by one robot.
  EXPECT_EQ(blocks, 2);
  EXPECT_EQ(positions, 2);
}

// Two robots equally far from role 1's point, one of them 1 cm nearer on alternate frames.
int role1_changes(double bias_s, double jitter_m, int frames) {
  ExecutorConfig cfg = quiet_config();
  cfg.role_switch_bias_s = bias_s;
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(cfg, tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world();
  ex.start(parse(kFarPositions), w.t_s);
  int changes = 0;
  int holder = -2;
  for (int f = 0; f < frames; ++f) {
    const double e = (f % 2 == 0 ? 1 : -1) * jitter_m;
    *find(w, 0) = robot(0, 0.5 + e, 0.0, kPi);
    *find(w, 1) = robot(1, -0.5 + e, 0.0, 0.0);
    *find(w, 2) = robot(2, 0.0, -1.0);
    *find(w, 3) = robot(3, -1.0, 0.8);
    w.t_s += 1.0 / 60;
    (void)ex.update(w);
    const int now = ex.role_robot_ids()[0];
    if (holder != -2 && now != holder) ++changes;
    holder = now;
  }
  return changes;
}

TEST(PlayExecutor, WithoutTheBiasRolesFollowEveryCentimetre) {
  EXPECT_GE(role1_changes(0.0, 0.01, 20), 15);
}

TEST(PlayExecutor, TheHolderBiasStopsOscillationBetweenEquallyPlacedRobots) {
  EXPECT_EQ(role1_changes(0.3, 0.01, 20), 0);
  // Exactly equal costs and no bias: the tie goes the same way every frame.
  EXPECT_EQ(role1_changes(0.0, 0.0, 20), 0);
}

TEST(PlayExecutor, TheBiasGivesWayToAClearlyBetterRobot) {
  ExecutorConfig cfg = quiet_config();
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(cfg, tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world();
  ex.start(parse(kFarPositions), w.t_s);
  *find(w, 0) = robot(0, 0.3, 0.0, kPi);
  *find(w, 1) = robot(1, -0.6, 0.0);
  (void)ex.update(w);
  EXPECT_EQ(ex.role_robot_ids()[0], 0);
  *find(w, 0) = robot(0, 1.3, 0.0, kPi);  // far now
  *find(w, 1) = robot(1, -0.1, 0.0);
  (void)ex.update(w);
  EXPECT_EQ(ex.role_robot_ids()[0], 1);
}

const char* kBusyPlay = R"(PLAY busy
ROLE 1
charge_ball
none
ROLE 2
stop
none
ROLE 3
stop
none
ROLE 4
stop
none
)";

int holder_after_move(bool busy) {
  std::map<std::string, Script> scripts;
  scripts["charge_ball"] =
      Script{.active = true, .status = [busy](int n, const world::RobotState&) {
               return busy && n >= 1 ? Status::kBusy : Status::kInProgress;
             }};
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::scripted_factory(&scripts));
  world::World w = running_world();
  *find(w, 0) = robot(0, 0.1, 0.0);
  *find(w, 1) = robot(1, 1.0, 0.0);
  ex.start(parse(kBusyPlay), w.t_s);
  (void)ex.update(w);
  EXPECT_EQ(ex.role_robot_ids()[0], 0);
  (void)ex.update(w);  // run 1: busy (mid-kick)
  *find(w, 0) = robot(0, 2.0, 0.0);
  *find(w, 1) = robot(1, 0.1, 0.0);
  (void)ex.update(w);
  return ex.role_robot_ids()[0];
}

TEST(PlayExecutor, ABusyTacticKeepsItsRobot) {
  EXPECT_EQ(holder_after_move(true), 0);
  EXPECT_EQ(holder_after_move(false), 1);
}

TEST(PlayExecutor, FixedRolesGiveTheStaticAssignmentWhenOn) {
  const char* text = R"(PLAY fixed
FIXEDROLES 1 3 4 2
ROLE 1
stop
none
ROLE 2
stop
none
ROLE 3
stop
none
ROLE 4
stop
none
)";
  ExecutorConfig cfg = quiet_config();
  cfg.fixed_roles = true;
  tactics::TacticsConfig tcfg;
  PlayExecutor fixed(cfg, tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world();
  fixed.start(parse(text), w.t_s);
  (void)fixed.update(w);
  // Field robots 0, 1, 2, 3 are slots 1..4: role 1 -> slot 1, role 2 -> slot 3, ...
  EXPECT_EQ(fixed.role_robot_ids(), (std::vector<int>{0, 2, 3, 1}));

  PlayExecutor dynamic(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  dynamic.start(parse(text), w.t_s);
  (void)dynamic.update(w);
  EXPECT_EQ(dynamic.role_robot_ids(), (std::vector<int>{0, 1, 2, 3}));  // stop costs 0: ties
}

TEST(PlayExecutor, OptimalAssignmentBeatsGreedyWithinATier) {
  // The costs of RoleAssignment.HungarianWithinATierBeatsGreedyWhereGreedyIsShortSighted, by robot.
  const auto by_id = [](std::vector<double> c) {
    return [c](const world::World&, const world::RobotState& r) {
      return c.at(static_cast<std::size_t>(r.id));
    };
  };
  std::map<std::string, Script> scripts;
  scripts["stop"] = Script{.cost = by_id({0.0, 3.0, 3.0, 3.0})};
  scripts["position_for_kick"] = Script{.cost = by_id({9.0, 1.0, 1.1, 9.0})};
  scripts["position_for_penalty"] = Script{.cost = by_id({9.0, 1.2, 5.0, 9.0})};
  scripts["charge_ball"] = Script{.cost = by_id({9.0, 9.0, 9.0, 0.0})};
  const play::Play p = parse(R"(PLAY tiers
ROLE 1
stop
ROLE 2
position_for_kick
ROLE 3
position_for_penalty
ROLE 4
charge_ball
)");
  tactics::TacticsConfig tcfg;
  const world::World w = running_world();
  PlayExecutor greedy(quiet_config(), tcfg, Logger::null(), testing::scripted_factory(&scripts));
  greedy.start(p, w.t_s);
  (void)greedy.update(w);
  EXPECT_EQ(greedy.role_robot_ids(), (std::vector<int>{0, 1, 2, 3}));  // total 0+1+5+0 = 6

  ExecutorConfig cfg = quiet_config();
  cfg.assignment = AssignmentMethod::kOptimal;
  PlayExecutor optimal(cfg, tcfg, Logger::null(), testing::scripted_factory(&scripts));
  optimal.start(p, w.t_s);
  (void)optimal.update(w);
  EXPECT_EQ(optimal.role_robot_ids(), (std::vector<int>{0, 2, 1, 3}));  // 0+1.1+1.2+0 = 2.3
}

TEST(PlayExecutor, SequencingMovesEveryRoleOnTogetherAndShortListsKeepTheirTactic) {
  int block_made = 0;
  std::map<std::string, Script> scripts;
  scripts["success"] = Script{.active = true, .status = [](int n, const world::RobotState&) {
                                return n >= 2 ? Status::kCompleted : Status::kInProgress;
                              }};
  scripts["complete"] = Script{.active = true};
  scripts["block"] = Script{.made = &block_made};
  const play::Play p = parse(R"(PLAY seq
ROLE 1
success
complete
none
ROLE 2
stop
position {0 0}
none
ROLE 3
block 400 1000 1
none
ROLE 4
stop
none
)");
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::scripted_factory(&scripts));
  world::World w = running_world();
  ex.start(p, w.t_s);
  for (int f = 0; f < 3; ++f) {
    const ExecutorFrame frame = ex.update(w);
    ASSERT_FALSE(frame.end);
    const auto& out = frame.robots;
    EXPECT_EQ(find(out, ex.role_robot_ids()[0])->tactic, "success");
    EXPECT_EQ(find(out, ex.role_robot_ids()[1])->tactic, "stop");
  }
  EXPECT_EQ(ex.step(), 1);  // role 1 completed on its third run
  const auto out = ex.update(w).robots;
  EXPECT_EQ(find(out, ex.role_robot_ids()[0])->tactic, "complete");
  EXPECT_EQ(find(out, ex.role_robot_ids()[1])->tactic, "position");
  EXPECT_EQ(find(out, ex.role_robot_ids()[2])->tactic, "block");
  EXPECT_EQ(block_made, 1) << "the shorter list keeps the same tactic instance";
  EXPECT_FALSE(ex.sequence_completed());
}

TEST(PlayExecutor, AFailingActiveTacticAbortsThePlay) {
  std::map<std::string, Script> scripts;
  scripts["success"] = Script{.active = true, .status = [](int n, const world::RobotState&) {
                                return n >= 1 ? Status::kFailed : Status::kInProgress;
                              }};
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::scripted_factory(&scripts));
  world::World w = running_world();
  ex.start(parse("PLAY f\nROLE 1\nsuccess\nROLE 2\nstop\n"), w.t_s);
  EXPECT_FALSE(ex.update(w).end);
  EXPECT_FALSE(ex.update(w).end) << "the failure is reported on the next frame";
  const auto end = ex.update(w).end;
  ASSERT_TRUE(end);
  EXPECT_EQ(end->outcome, play::Outcome::kAborted);
  EXPECT_NE(end->reason.find("failed"), std::string::npos) << end->reason;
}

TEST(PlayExecutor, OnlyActiveTacticsAdvanceTheSequence) {
  std::map<std::string, Script> scripts;
  scripts["stop"] =
      Script{.status = [](int, const world::RobotState&) { return Status::kCompleted; }};
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::scripted_factory(&scripts));
  world::World w = running_world();
  ex.start(parse("PLAY n\nROLE 1\nstop\nposition {0 0}\nROLE 2\nstop\n"), w.t_s);
  for (int f = 0; f < 5; ++f) (void)ex.update(w);
  EXPECT_EQ(ex.step(), 0);
}

TEST(PlayExecutor, ACompletedSequenceKeepsRunningUnlessConfiguredToEnd) {
  for (const bool end_on_completion : {false, true}) {
    ExecutorConfig cfg = quiet_config();
    cfg.end_on_sequence_completion = end_on_completion;
    tactics::TacticsConfig tcfg;
    PlayExecutor ex(cfg, tcfg, Logger::null(), testing::real_factory());
    world::World w = running_world();
    ex.start(parse("PLAY c\nROLE 1\ncomplete\nROLE 2\nstop\n"), w.t_s);
    (void)ex.update(w);  // the real `complete` reports Completed at once
    EXPECT_TRUE(ex.sequence_completed());
    const auto end = ex.update(w).end;
    EXPECT_EQ(end.has_value(), end_on_completion);
    if (end) {
      EXPECT_EQ(end->outcome, play::Outcome::kCompleted);
    }
  }
}

TEST(PlayExecutor, DoneConditionsUseThe2002MappingUnlessTurnedOff) {
  const play::Play p = parse("PLAY d\nDONE succeeded offense\nROLE 1\nstop\n");
  for (const bool map : {true, false}) {
    ExecutorConfig cfg = quiet_config();
    cfg.map_done_outcomes = map;
    tactics::TacticsConfig tcfg;
    PlayExecutor ex(cfg, tcfg, Logger::null(), testing::real_factory());
    world::World w = running_world();
    w.high_level.situation = world::Situation::kDefense;
    ex.start(p, w.t_s);
    EXPECT_FALSE(ex.update(w).end);
    w.high_level.situation = world::Situation::kOffense;
    const auto end = ex.update(w).end;
    ASSERT_TRUE(end);
    EXPECT_EQ(end->outcome, map ? play::Outcome::kCompleted : play::Outcome::kSucceeded);
    EXPECT_NE(end->reason.find("DONE succeeded"), std::string::npos) << end->reason;
  }
}

TEST(PlayExecutor, TimeoutCountsOnlyWhileTheGameRuns) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world();
  ex.start(parse("PLAY t\nTIMEOUT 2\nROLE 1\nstop\n"), w.t_s);
  const auto frames = [&](int n, world::GamePhase phase) {
    w.game.phase = phase;
    for (int i = 0; i < n; ++i) {
      w.t_s += 0.1;
      if (auto end = ex.update(w).end) return end;
    }
    return std::optional<PlayEnd>{};
  };
  EXPECT_FALSE(frames(10, world::GamePhase::kRunning));  // 1 s
  EXPECT_FALSE(frames(30, world::GamePhase::kStop));     // 3 s that do not count
  EXPECT_FALSE(frames(9, world::GamePhase::kRunning));   // 1.9 s
  const auto end = frames(2, world::GamePhase::kRunning);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->outcome, play::Outcome::kAborted);  // the sequence never completed
  EXPECT_NE(end->reason.find("TIMEOUT"), std::string::npos);
  EXPECT_NEAR(ex.running_time_s(), 2.0, 1e-9);
}

TEST(PlayExecutor, TimeoutAfterACompletedSequenceIsCompleted) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world();
  ex.start(parse("PLAY t\nTIMEOUT 1\nROLE 1\ncomplete\n"), w.t_s);
  std::optional<PlayEnd> end;
  for (int i = 0; i < 20 && !end; ++i) {
    w.t_s += 0.1;
    end = ex.update(w).end;
  }
  ASSERT_TRUE(end);
  EXPECT_EQ(end->outcome, play::Outcome::kCompleted);
}

TEST(PlayExecutor, TimeoutZeroEndsARestartPlayWhenTheGameResumes) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world();
  w.game.phase = world::GamePhase::kKickoff;
  w.game.restart_owner = world::Side::kUs;
  ex.start(parse("PLAY k\nTIMEOUT 0\nROLE 1\nstop\n"), w.t_s);
  for (int i = 0; i < 30; ++i) {
    w.t_s += 0.1;
    ASSERT_FALSE(ex.update(w).end);
  }
  w.game.phase = world::GamePhase::kRunning;
  w.t_s += 0.1;
  EXPECT_TRUE(ex.update(w).end);
}

TEST(PlayExecutor, TheOwnerMayReplaceAnEndedPlayBeforeTheRobotsRun) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world();
  const play::Play next = parse("PLAY next\nROLE 1\nposition {0 0}\n");
  ex.start(parse("PLAY ends\nDONE succeeded offense\nROLE 1\nstop\n"), w.t_s);
  std::optional<PlayEnd> heard;
  const ExecutorFrame frame = ex.update(w, [&](const std::optional<PlayEnd>& end) {
    heard = end;
    if (end) ex.start(next, w.t_s);
  });
  ASSERT_TRUE(frame.end);
  EXPECT_EQ(heard, frame.end);
  ASSERT_TRUE(ex.play());
  EXPECT_EQ(ex.play()->name, "next");
  EXPECT_EQ(find(frame.robots, ex.role_robot_ids()[0])->tactic, "position")
      << "the robots run the new play in the same frame";
}

TEST(PlayExecutor, AnEndedPlayThatIsNotReplacedKeepsRunning) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world();
  ex.start(parse("PLAY ends\nDONE succeeded offense\nROLE 1\nposition {0 0}\n"), w.t_s);
  int calls = 0;
  const ExecutorFrame frame = ex.update(w, [&](const std::optional<PlayEnd>&) { ++calls; });
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(frame.end);
  EXPECT_TRUE(ex.has_play());
  EXPECT_EQ(find(frame.robots, ex.role_robot_ids()[0])->tactic, "position");
}

TEST(PlayExecutor, WithoutAPlayNothingEnds) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  std::optional<PlayEnd> heard = PlayEnd{};
  const ExecutorFrame frame =
      ex.update(running_world(), [&](const std::optional<PlayEnd>& end) { heard = end; });
  EXPECT_FALSE(frame.end);
  EXPECT_FALSE(heard);
  EXPECT_EQ(frame.robots.size(), 5u);
}

TEST(PlayExecutor, KeepsItsOwnCopyOfTheTacticsConfig) {
  // The config given goes away at once: the executor must not refer to it.
  PlayExecutor ex(ExecutorConfig{}, tactics::TacticsConfig{}, Logger::null(),
                  testing::real_factory());
  ex.start(parse(kFarPositions), 10.0);
  world::World w = running_world();
  w.ball.pos_m = {0.5, 0.0};
  for (int f = 0; f < 3; ++f) EXPECT_EQ(ex.update(w).robots.size(), w.us.size());
}

TEST(PlayExecutor, OnOurRestartOnlyTheHighestPriorityRoleMoves) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world();
  ex.start(parse(kFarPositions), w.t_s);
  const auto held = [&](world::GamePhase phase, world::Side owner, bool ready) {
    w.game.phase = phase;
    w.game.restart_owner = owner;
    w.game.ready = ready;
    const auto out = ex.update(w).robots;
    std::vector<int> ids;
    for (const auto& o : out)
      if (o.held) ids.push_back(o.robot_id);
    return ids;
  };
  const int top = [&] {
    (void)ex.update(w);
    return ex.role_robot_ids()[0];
  }();
  std::vector<int> others;
  for (int id : {0, 1, 2, 3})
    if (id != top) others.push_back(id);
  EXPECT_EQ(held(world::GamePhase::kFreeKick, world::Side::kUs, false), others);
  EXPECT_EQ(held(world::GamePhase::kKickoff, world::Side::kUs, false), std::vector<int>{});
  EXPECT_EQ(held(world::GamePhase::kKickoff, world::Side::kUs, true), others);
  EXPECT_EQ(held(world::GamePhase::kPenalty, world::Side::kThem, true), std::vector<int>{});
  EXPECT_EQ(held(world::GamePhase::kFreeKick, world::Side::kThem, false), std::vector<int>{});
  EXPECT_EQ(held(world::GamePhase::kFreeKick, world::Side::kNone, false), std::vector<int>{4});
  EXPECT_EQ(held(world::GamePhase::kHalt, world::Side::kNone, false),
            (std::vector<int>{0, 1, 2, 3, 4}));
  for (const auto& o : ex.update(w).robots) EXPECT_EQ(o.intent.mode, tactics::Intent::Mode::kStop);
}

// The ball at (0.5, 0); robot 0 just behind it facing their goal, the others far from it.
world::World opportunity_world() {
  world::World w = running_world();
  w.ball.pos_m = {0.5, 0.0};
  *find(w, 0) = robot(0, 0.4, 0.0, 0.0);
  *find(w, 1) = robot(1, -1.0, 0.8);
  *find(w, 2) = robot(2, -1.0, -0.8);
  *find(w, 3) = robot(3, 0.0, -1.0);
  return w;
}

TEST(PlayExecutor, OpportunismShootsInOffenseAndClearsInDefense) {
  ExecutorConfig cfg;  // opportunism on
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(cfg, tcfg, Logger::null(), testing::real_factory());
  world::World w = opportunity_world();
  ex.start(parse(kFarPositions), w.t_s);
  auto out = ex.update(w).robots;
  EXPECT_EQ(ex.opportunist_id(), 0);
  EXPECT_TRUE(find(out, 0)->opportunist);
  EXPECT_EQ(find(out, 0)->tactic, "shoot");
  EXPECT_EQ(find(out, 0)->job, Job::kRole);
  EXPECT_FALSE(find(out, 1)->opportunist);

  w.high_level.situation = world::Situation::kDefense;
  out = ex.update(w).robots;
  EXPECT_EQ(find(out, 0)->tactic, "clear");

  w.game.phase = world::GamePhase::kStop;  // the ball is out of play
  out = ex.update(w).robots;
  EXPECT_EQ(ex.opportunist_id(), -1);
  EXPECT_EQ(find(out, 0)->tactic, "position");
}

TEST(PlayExecutor, APassGivesWayToTheShotOnlyWhenTheGoalIsOpen) {
  // In 2002 every robot at the ball shot, so no play's pass was ever made. Ours: the robot
  // passing keeps its pass while the goal is closed from the ball.
  const play::Play pass_play = parse(far_play("pass 1"));
  ExecutorConfig cfg;  // opportunism on
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(cfg, tcfg, Logger::null(), testing::real_factory());
  world::World w = opportunity_world();
  ex.start(pass_play, w.t_s);
  auto out = ex.update(w).robots;
  EXPECT_EQ(find(out, 0)->tactic, "shoot") << "nothing between the ball and their goal";
  EXPECT_TRUE(find(out, 0)->opportunist);

  // Three of theirs across the goal mouth: the pass goes on.
  for (int i = 0; i < 3; ++i) w.them.push_back(robot(i, 1.2, -0.2 + 0.2 * i));
  PlayExecutor blocked(cfg, tcfg, Logger::null(), testing::real_factory());
  blocked.start(pass_play, w.t_s);
  out = blocked.update(w).robots;
  EXPECT_EQ(blocked.opportunist_id(), -1);
  EXPECT_EQ(find(out, 0)->tactic, "pass");

  cfg.opportunism_min_open_angle_rad = 0.0;
  PlayExecutor as_2002(cfg, tcfg, Logger::null(), testing::real_factory());
  as_2002.start(pass_play, w.t_s);
  EXPECT_EQ(find(as_2002.update(w).robots, 0)->tactic, "shoot") << "0: any shot, as in 2002";
}

TEST(PlayExecutor, WithAShotLeadGateAPassGivesWayOnlyToAShotWithThatLeadOverTheKeeper) {
  const play::Play pass_play = parse(far_play("pass 1"));
  ExecutorConfig cfg;
  cfg.opportunism_min_shot_lead_s = 0.2;
  tactics::TacticsConfig tcfg;
  world::World w = opportunity_world();
  w.ball.pos_m = {-0.9, 0.0};  // 2.3 m out
  *find(w, 0) = robot(0, -1.0, 0.0, 0.0);
  const auto shoots = [&](const ExecutorConfig& c) {
    PlayExecutor ex(c, tcfg, Logger::null(), testing::real_factory());
    ex.start(pass_play, w.t_s);
    return find(ex.update(w).robots, 0)->tactic == "shoot";
  };
  EXPECT_TRUE(shoots(cfg)) << "no keeper: the shot";

  // Their keeper on its line a little to +y: the goal is open past it on the -y side (wider than
  // opportunism_min_open_angle_rad), and the best shot there beats it by 0.1 s.
  w.them.push_back(robot(0, 1.4 - 0.11, 0.12));
  const tactics::Obstacles obs =
      tactics::robot_obstacles(w, tcfg.robot.radius_m + tcfg.shoot.aim_obstacle_margin_m, 0);
  const tactics::ShotAim shot = tactics::best_shot(
      w.ball.pos_m, tactics::their_goal_target(w.field, tcfg.common.ball_radius_m), obs.view(),
      tactics::shot_options(tcfg, tcfg.shoot.kick_speed_mps), w.them, tcfg.robot);
  ASSERT_GT(shot.aim.open_angle_rad, cfg.opportunism_min_open_angle_rad);
  ASSERT_GT(shot.lead_s, 0.0);
  ASSERT_LT(shot.lead_s, 0.2);
  EXPECT_FALSE(shoots(cfg)) << "a 0.2 s gate: the pass goes on";
  cfg.opportunism_min_shot_lead_s = 0.0;
  EXPECT_TRUE(shoots(cfg)) << "a 0 s gate: the shot";
  cfg.opportunism_min_shot_lead_s.reset();
  EXPECT_TRUE(shoots(cfg)) << "the open angle alone";
}

TEST(PlayExecutor, NoOpportunityWhenNobodyCanShootSoon) {
  ExecutorConfig cfg;
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(cfg, tcfg, Logger::null(), testing::real_factory());
  world::World w = opportunity_world();
  *find(w, 0) = robot(0, -1.2, 1.0);
  ex.start(parse(kFarPositions), w.t_s);
  (void)ex.update(w);
  EXPECT_EQ(ex.opportunist_id(), -1);
}

TEST(PlayExecutor, TheCurrentOpportunistKeepsItWithinTheHysteresis) {
  std::vector<double> shoot_s{0.4, 0.45, 9.0, 9.0};
  std::map<std::string, Script> scripts;
  scripts["shoot"] =
      Script{.active = true, .cost = [&](const world::World&, const world::RobotState& r) {
               return shoot_s.at(static_cast<std::size_t>(r.id));
             }};
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(ExecutorConfig{}, tcfg, Logger::null(), testing::scripted_factory(&scripts));
  world::World w = running_world();
  ex.start(parse(kFarPositions), w.t_s);
  (void)ex.update(w);
  EXPECT_EQ(ex.opportunist_id(), 0);
  shoot_s = {0.5, 0.35, 9.0, 9.0};  // 0.5 - 0.2 < 0.35: robot 0 keeps it
  (void)ex.update(w);
  EXPECT_EQ(ex.opportunist_id(), 0);
  shoot_s = {0.5, 0.25, 9.0, 9.0};
  (void)ex.update(w);
  EXPECT_EQ(ex.opportunist_id(), 1);
  shoot_s = {0.6, 0.6, 9.0, 9.0};  // robot 1 at 0.4 with its bias: still within 0.5
  (void)ex.update(w);
  EXPECT_EQ(ex.opportunist_id(), 1);
  shoot_s = {0.8, 0.8, 9.0, 9.0};
  (void)ex.update(w);
  EXPECT_EQ(ex.opportunist_id(), -1);
}

TEST(PlayExecutor, OpportunismReusesTheEstimatesOfARoleRunningTheSameCall) {
  int estimates = 0;
  std::map<std::string, Script> scripts;
  scripts["shoot"] = Script{.active = true, .estimates = &estimates};
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(ExecutorConfig{}, tcfg, Logger::null(), testing::scripted_factory(&scripts));
  world::World w = running_world();
  ex.start(parse("PLAY s\nROLE 1\nshoot A\nROLE 2\nstop\nROLE 3\nstop\nROLE 4\nstop\n"), w.t_s);
  (void)ex.update(w);
  EXPECT_EQ(estimates, 4) << "role 1's four estimates serve opportunism too";
  ex.start(parse("PLAY n\nROLE 1\nshoot N\nROLE 2\nstop\nROLE 3\nstop\nROLE 4\nstop\n"), w.t_s);
  estimates = 0;
  (void)ex.update(w);
  EXPECT_EQ(estimates, 4 + 3) << "shoot N is not the opportunity's shoot A";
}

TEST(PlayExecutor, RoleChangesAreLoggedWithTheRobots) {
  std::vector<LogRecord> records;
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::capture(&records), testing::real_factory());
  world::World w = running_world();
  ex.start(parse(kFarPositions), w.t_s);
  (void)ex.update(w);
  bool found = false;
  for (const auto& r : records)
    found |= r.message.find("role 1 (position): nobody -> robot") != std::string::npos;
  EXPECT_TRUE(found);
}

TEST(PlayExecutor, BadTacticTextInTheConfigIsALoadError) {
  ExecutorConfig cfg;
  cfg.goalie_tactic = "goalkeeper";
  tactics::TacticsConfig tcfg;
  EXPECT_THROW(PlayExecutor(cfg, tcfg, Logger::null(), testing::real_factory()),
               std::invalid_argument);
}

TEST(PlayExecutor, OurPlacementHasTheNearestFieldRobotPlaceTheBallAndNobodyHeld) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world(4);
  w.game.phase = world::GamePhase::kBallPlacement;
  w.game.restart_owner = world::Side::kUs;
  w.game.placement_target_m = Vec2(0.5, 0.5);
  w.ball.pos_m = {-0.75, 0.3};  // robot 3 at (-0.8, 0.5) is the nearest
  auto out = ex.update(w).robots;
  EXPECT_EQ(ex.placer_id(), 3);
  for (const auto& o : out) {
    EXPECT_FALSE(o.held) << o.robot_id;
    if (o.robot_id == 3) {
      EXPECT_EQ(o.job, Job::kPlacer);
      EXPECT_EQ(o.tactic, "place_ball");
    } else {
      // The others keep STOP's distance and speed, and keep off the ball.
      EXPECT_NE(o.job, Job::kPlacer);
      EXPECT_EQ(o.intent.dribbler, 0.0) << o.robot_id;
      EXPECT_EQ(o.intent.kick_speed_mps, 0.0) << o.robot_id;
      if (o.intent.mode == tactics::Intent::Mode::kPosition && o.job != Job::kGoalie) {
        EXPECT_GE((o.intent.target.pos_m - w.ball.pos_m).norm(), tcfg.common.stop_ball_clearance_m)
            << o.robot_id;
        EXPECT_LE(o.intent.max_speed_mps, tcfg.common.stop_max_speed_mps) << o.robot_id;
      }
    }
  }
  // The placer is kept while the placement lasts, even when another robot comes nearer.
  find(w, 0)->pose.pos_m = w.ball.pos_m + Vec2(0.1, 0.0);
  (void)ex.update(w);
  EXPECT_EQ(ex.placer_id(), 3);
  w.game.phase = world::GamePhase::kFreeKick;
  (void)ex.update(w);
  EXPECT_EQ(ex.placer_id(), -1);
}

TEST(PlayExecutor, TheGoaliePlacesTheBallOnlyWhenAlone) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world(1);
  w.game.phase = world::GamePhase::kBallPlacement;
  w.game.restart_owner = world::Side::kUs;
  w.game.placement_target_m = Vec2(-1.0, 0.0);
  w.ball.pos_m = {-1.2, 0.0};  // beside the goalie
  (void)ex.update(w);
  EXPECT_EQ(ex.placer_id(), 0);
  world::World alone = running_world(0);
  alone.game = w.game;
  alone.ball = w.ball;
  PlayExecutor ex2(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  (void)ex2.update(alone);
  EXPECT_EQ(ex2.placer_id(), 4);
}

TEST(PlayExecutor, RobotsOverTheRefereesLimitLeaveTheFieldExtrasFirstNeverTheGoalie) {
  tactics::TacticsConfig tcfg;
  PlayExecutor ex(quiet_config(), tcfg, Logger::null(), testing::real_factory());
  world::World w = running_world(4);  // 4 field robots and the goalie
  w.field.boundary_width_m = 0.3;
  ex.start(parse(far_play("position {0 0}")), w.t_s);
  w.game.our_max_robots = 3;
  const auto out = ex.update(w).robots;
  ASSERT_EQ(ex.taken_off_ids().size(), 2u);
  int off = 0;
  for (const auto& o : out) {
    if (o.job != Job::kOff) continue;
    ++off;
    EXPECT_NE(o.robot_id, 4) << "never the goalie";
    ASSERT_EQ(o.intent.mode, tactics::Intent::Mode::kPosition);
    const Vec2 p = o.intent.target.pos_m;
    // Beyond the touch line by 0.2 m, inside the walls, near the half-way line.
    EXPECT_GE(std::abs(p.y()), w.field.half_width_m() + 0.2 - 1e-9);
    EXPECT_LE(std::abs(p.y()) + tcfg.robot.radius_m,
              w.field.half_width_m() + w.field.boundary_width_m);
    EXPECT_LT(std::abs(p.x()), 1.0);
  }
  EXPECT_EQ(off, 2);
  // The play's roles that remain are filled in priority order: role 1 and 2 are held.
  EXPECT_GE(ex.role_robot_ids()[0], 0);
  EXPECT_GE(ex.role_robot_ids()[1], 0);
  // No limit again: everyone plays.
  w.game.our_max_robots = -1;
  for (const auto& o : ex.update(w).robots) EXPECT_NE(o.job, Job::kOff);
}

}  // namespace
}  // namespace playmaker::exec
