#pragma once
// A whole match as `playmaker sim` plays it (app/harness.h: kickoff formation, the auto-referee,
// two halves), with the truth checked every frame against the defense-area rules, and the
// commands and motion against the robot model's limits.

#include <cstdint>
#include <string>
#include <vector>

#include "app_config.h"
#include "playmaker/sim/rules_monitor.h"
#include "playmaker/sim/safety_monitor.h"

namespace playmaker::scenarios {

inline constexpr double kGoaliePushedM = 0.01;
// A robot whose velocity changed by more than kPushAccelFactor × its model's acceleration in a
// frame was pushed (its wheels cannot do that: a contact did); a field robot's centre inside its
// own area within kPushedForS of that counts apart (field_pushed_in_frames).
inline constexpr double kPushAccelFactor = 1.3;
inline constexpr double kPushedForS = 0.5;

struct CheckedMatch {
  int score_blue = 0;
  int score_yellow = 0;
  double sim_seconds = 0.0;
  // Frames in which a field robot's centre was inside its own defense area, per team, but for
  // field_pushed_in_frames: within kPushedForS of a push (a contact that changed its velocity
  // faster than its wheels can), both teams. A pushed robot at speed beside the area's line
  // cannot brake before it crosses (seen in Division A: a blocker at 1.2 m/s toward the line
  // 6 cm from its body's keep-out after a team mate hit it, its centre 3.6 cm inside 0.18 s later);
  // the controller's own driving is what the first two check.
  int field_in_own_area_frames_blue = 0;
  int field_in_own_area_frames_yellow = 0;
  int field_pushed_in_frames = 0;
  // Frames in which a goalie's centre was outside its own defense area, per team, by more than
  // kGoaliePushedM; within it, the frames are counted apart (goalie_pushed_frames): a goalie at
  // its area's line that a crowd of robots pushes a few millimetres over it (the realistic
  // preset's latency lets contact move it before the controller answers; the one seen, its
  // target was 45 mm inside). No SSL rule keeps the keeper in its area; this checks our goalie
  // tactic.
  int goalie_outside_frames_blue = 0;
  int goalie_outside_frames_yellow = 0;
  int goalie_pushed_frames = 0;  // both teams
  std::string first_violation;   // when and who, for the test's message
  sim::SafetyReport safety;      // both teams' commands and every robot's motion
  sim::RulesReport rules;        // today's SSL rules, as the harness's monitor counts them
  std::uint64_t lost_commands = 0;
};

// Playbooks relative to the source tree; duration 0: until the referee ends the match. Each
// team has config.team.robot_ids.size() robots, ids 0..n-1, the last the goalie.
[[nodiscard]] CheckedMatch run_checked_match(const app::AppConfig& config,
                                             const std::string& blue_playbook,
                                             const std::string& yellow_playbook, std::uint64_t seed,
                                             double duration_s = 0.0);

// Matches 1..`matches` (seed = number) of `ours` against `theirs`, on two threads (each match is
// independent and deterministic by seed): ours plays blue in odd-numbered matches and yellow in
// even ones, so that both ends and both first kickoffs are played. Results in match order.
[[nodiscard]] std::vector<CheckedMatch> run_checked_matches(const app::AppConfig& config,
                                                            const std::string& ours,
                                                            const std::string& theirs, int matches);

// Ours's goals and the opponent's in match `i` (0-based) of run_checked_matches.
[[nodiscard]] inline int ours_goals(const CheckedMatch& m, int i) {
  return i % 2 == 0 ? m.score_blue : m.score_yellow;
}
[[nodiscard]] inline int theirs_goals(const CheckedMatch& m, int i) {
  return i % 2 == 0 ? m.score_yellow : m.score_blue;
}

}  // namespace playmaker::scenarios
