#pragma once
// `playmaker report`: what a recorded match says of each team's plays — per play the times it
// was selected, its credited outcomes, how long it ran, the goals scored and let in while it ran,
// and its weight over the game — with the match summary `playmaker sim` prints (score, goals,
// ticks). From a log of ours (the frame records); a log of vision and referee records only gives
// the score and the goals.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "playmaker/core/team.h"

namespace playmaker::app {

struct PlayReport {
  std::string name;
  int selections = 0;
  int succeeded = 0;
  int completed = 0;
  int aborted = 0;
  int failed = 0;
  int uncredited = 0;
  double time_run_s = 0.0;
  int goals_for = 0;      // scored while it was the team's play
  int goals_against = 0;  // let in while it was
  double first_weight = 0.0;
  double weight = 0.0;                             // at the end
  std::vector<std::pair<double, double>> weights;  // (log time, weight) at every change
};

struct TeamLogReport {
  TeamColor color = TeamColor::kBlue;
  std::string name;  // the referee's, else the colour
  int goals = 0;
  std::uint64_t frames = 0;
  double tick_max_s = 0.0;
  double tick_p99_s = 0.0;
  std::vector<PlayReport> plays;  // in playbook order (as the frame records list them)
  bool ours = false;              // it has frame records
};

struct GoalReport {
  double t_s = 0.0;
  TeamColor scored_by = TeamColor::kBlue;
};

struct LogReport {
  std::string file;
  double duration_s = 0.0;
  std::uint64_t records = 0;
  bool truncated = false;
  int score_blue = 0;
  int score_yellow = 0;
  std::vector<GoalReport> goals;  // from the referee's score
  TeamLogReport blue;
  TeamLogReport yellow;
};

// Throws io::LogFormatError when `path` is not a log.
[[nodiscard]] LogReport make_log_report(const std::filesystem::path& path);

// The report as Markdown; `plots` names the PNGs (relative to the Markdown file) to link.
[[nodiscard]] std::string to_markdown(const LogReport& r, const std::vector<std::string>& plots);
// Per team with frame records: "<colour>-weights.png" (each play's weight against time) and
// "<colour>-outcomes.png" (outcomes per play, stacked). Returns the names written.
std::vector<std::string> write_report_plots(const LogReport& r, const std::filesystem::path& dir);

}  // namespace playmaker::app
