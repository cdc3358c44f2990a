// `playmaker log replay` (issue 15): over a recorded match of ours, with the same seed and
// configuration, a replay reproduces the same frame records — play, step, roles, tactics,
// targets, paths, commands, predicates — in every frame (the controller is deterministic given its
// inputs); and a log of vision and referee records only (another team's, as the SSL's recorder
// keeps them) replays at every vision packet for the colour asked.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include "frame_record.h"
#include "harness.h"
#include "log_player.h"
#include "log_replay.h"
#include "playmaker/io/log_recorder.h"
#include "playmaker/io/ssl_log.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

std::filesystem::path temp_log(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("playmaker-" + name + "-" + std::to_string(::getpid()) + ".log");
}

// 40 s of a refereed match of main.plb against itself (kickoff, play, a stoppage or two).
void record_match(const std::filesystem::path& path, const app::AppConfig& config,
                  const play::Playbook& book, int steps) {
  app::Harness h(config, {.seed = 5});
  app::place_match_formation(h, 5);
  h.add_team(app::match_team(h, TeamColor::kBlue, 5), book);
  h.add_team(app::match_team(h, TeamColor::kYellow, 5), book);
  io::LogRecorder recorder(path);
  h.record_to(&recorder);
  for (int i = 0; i < steps; ++i) h.step();
  recorder.sync();
  ASSERT_EQ(recorder.dropped(), 0u);
}

// What differs between two records of one tick, for the failure message.
std::string difference(const app::RecordedFrame& a, const app::RecordedFrame& b) {
  if (a.play != b.play || a.step != b.step) return "play " + a.play + " vs " + b.play;
  if (a.predicates != b.predicates) return "predicates";
  if (a.game_phase != b.game_phase) return "game phase";
  if (a.us.size() != b.us.size()) return "robot count";
  for (std::size_t i = 0; i < a.us.size(); ++i) {
    const auto& x = a.us[i];
    const auto& y = b.us[i];
    if (x.role_index != y.role_index || x.tactic != y.tactic)
      return "robot " + std::to_string(x.id) + " role/tactic " + x.tactic + " vs " + y.tactic;
    if (x.pos_m != y.pos_m || x.theta_rad != y.theta_rad) return "robot tracked pose";
    if (x.path_m != y.path_m || x.target_m != y.target_m) return "robot path";
    if (x.cmd_vel_mps != y.cmd_vel_mps || x.cmd_angular_radps != y.cmd_angular_radps ||
        x.kick_mps != y.kick_mps)
      return "robot " + std::to_string(x.id) + " command";
  }
  if (a.them != b.them) return "opponents";
  if (a.ball_m != b.ball_m) return "ball";
  return "another field";
}

TEST(LogReplay, OurMatchReplaysToTheSameFrameRecords) {
  const auto path = temp_log("replay");
  const app::AppConfig config = default_app_config();
  const play::Playbook book = playbook_from_file("plays/main.plb");
  constexpr int kSteps = 2400;  // 40 s
  record_match(path, config, book, kSteps);

  std::size_t ticks = 0, same = 0;
  std::set<std::string> plays;
  std::string first_difference;
  const app::ReplaySummary s =
      app::replay_log(path, {.config = config, .playbook = book}, [&](const app::ReplayTick& t) {
        ++ticks;
        ASSERT_NE(t.original, nullptr);
        app::RecordedFrame replayed = *t.frame;
        replayed.tick_s = t.original->tick_s;  // the wall clock: the one thing that differs
        if (replayed == *t.original) {
          ++same;
        } else if (first_difference.empty()) {
          first_difference = std::to_string(t.frame->now_s) + " s, " +
                             std::string(to_string(t.team)) + ": " +
                             difference(replayed, *t.original);
        }
        plays.insert(t.frame->play);
      });
  EXPECT_TRUE(s.ours);
  EXPECT_EQ(ticks, 2u * kSteps);
  EXPECT_EQ(same, ticks) << "first difference at " << first_difference;
  EXPECT_GE(plays.size(), 3u);  // the replay chose plays, as the match did

  // The comparison sees a difference: another seed for the controllers (their ERRT and play
  // selection) makes other records.
  std::size_t differ = 0;
  (void)app::replay_log(path, {.config = config, .playbook = book, .seed = 99},
                        [&](const app::ReplayTick& t) {
                          app::RecordedFrame replayed = *t.frame;
                          replayed.tick_s = t.original->tick_s;
                          replayed.seed = t.original->seed;
                          if (!(replayed == *t.original)) ++differ;
                        });
  EXPECT_GT(differ, ticks / 10);

  // A player that jumps far into the log (decoding each team from its last key record) lands
  // on exactly the moment that playing through every frame reaches: the key records hold all
  // (the plays, the phase, the tactics, every position absolute).
  app::LogPlayer stepped(path);
  double t_s = 0.0;
  for (const double target_s : {7.3, 19.9, 33.3}) {
    for (; t_s < target_s; t_s += 1.0 / 30.0) (void)stepped.advance_to(t_s);
    (void)stepped.advance_to(target_s);
    app::LogPlayer jumped(path);
    (void)jumped.advance_to(target_s);
    const app::LogMoment& a = stepped.moment();
    const app::LogMoment& b = jumped.moment();
    EXPECT_EQ(a.timestamp_ns, b.timestamp_ns);
    for (const TeamColor c : {TeamColor::kBlue, TeamColor::kYellow}) {
      ASSERT_TRUE(a.team(c) && b.team(c));
      // Only the statistics that changed with the record may differ (a key record has all).
      app::RecordedFrame x = *a.team(c), y = *b.team(c);
      x.plays.clear();
      y.plays.clear();
      EXPECT_EQ(x, y) << target_s << " s, " << to_string(c) << ": " << difference(x, y);
    }
    EXPECT_EQ(a.ball_m, b.ball_m);
    EXPECT_EQ(a.referee.has_value(), b.referee.has_value());
  }
  std::filesystem::remove(path);
}

TEST(LogReplay, ALogOfVisionAndRefereeOnlyReplaysForEitherColour) {
  const auto ours = temp_log("replay-ours");
  const auto theirs = temp_log("replay-theirs");
  const app::AppConfig config = default_app_config();
  const play::Playbook book = playbook_from_file("plays/main.plb");
  record_match(ours, config, book, 900);
  // What the SSL's recorder would have kept of that game: no frame records of ours.
  std::size_t vision = 0;
  {
    io::LogReader reader(ours);
    io::LogWriter writer(theirs);
    while (auto r = reader.next()) {
      if (r->type == static_cast<std::int32_t>(io::LogMessageType::kPlaymakerFrame)) continue;
      if (r->type == static_cast<std::int32_t>(io::LogMessageType::kVision2014)) ++vision;
      writer.write(*r);
    }
  }
  for (const TeamColor color : {TeamColor::kBlue, TeamColor::kYellow}) {
    std::size_t ticks = 0, tracked = 0;
    std::set<std::string> plays;
    const app::ReplaySummary s =
        app::replay_log(theirs, {.config = config, .playbook = book, .teams = {color}},
                        [&](const app::ReplayTick& t) {
                          ++ticks;
                          EXPECT_EQ(t.original, nullptr);
                          EXPECT_EQ(t.team, color);
                          if (t.frame->us.size() == 5) ++tracked;
                          if (!t.frame->play.empty()) plays.insert(t.frame->play);
                        });
    EXPECT_FALSE(s.ours);
    // A tick per detection packet (the geometry packets are vision records too).
    EXPECT_EQ(ticks, vision - 3) << to_string(color);        // 15 s: 3 geometry packets
    EXPECT_GT(tracked, ticks * 9 / 10) << to_string(color);  // its five robots, from vision
    EXPECT_FALSE(plays.empty()) << to_string(color);
  }
  std::filesystem::remove(ours);
  std::filesystem::remove(theirs);
}

}  // namespace
}  // namespace playmaker::scenarios
