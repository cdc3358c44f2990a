#pragma once
// `playmaker log replay`: our world model and strategy run offline on a log's vision and referee
// records — what would Playmaker have seen and chosen in that game, frame by frame.
//
// A log of ours (`playmaker sim --log`, `playmaker run --log`) has a frame record after every
// tick of each team: the replay ticks a fresh Controller at exactly those moments, with exactly
// the input that tick had (the records since the team's previous one) and the recorded
// controller's seed, robots and goalie. The controller is deterministic given its input, so with
// the same configuration and playbook it makes the same frame records again (tests/scenarios/
// replay_test.cpp). A log of another team's (the SSL's log recorder at a competition: vision and
// referee only) is replayed tick per vision packet, the packets restamped on the log's clock as
// our SSL-Vision source does, for either colour: its robots are the ids vision saw, its goalie and
// side the referee's.
//
//   ReplayOptions o{.config = config, .playbook = book, .teams = {TeamColor::kBlue}};
//   replay_log("match.log", o, [](const ReplayTick& t) { print(t.frame); });

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app_config.h"
#include "frame_record.h"
#include "playmaker/io/ssl_log.h"
#include "playmaker/play/ast.h"

namespace playmaker::app {

struct ReplayOptions {
  AppConfig config;         // the game's configuration (its team section is replaced per team)
  play::Playbook playbook;  // what the replayed teams run
  std::vector<TeamColor> teams{TeamColor::kBlue, TeamColor::kYellow};
  std::optional<std::uint64_t> seed;  // instead of the recorded controller's
  // Where to write the replay as a new log: every vision and referee record of the original,
  // as it was, and the replayed teams' new frame records (the original's frame records are left
  // out). Empty: none.
  std::filesystem::path out;
};

// One tick of a replayed team.
struct ReplayTick {
  TeamColor team = TeamColor::kBlue;
  std::int64_t timestamp_ns = 0;            // the log record's
  const RecordedFrame* frame = nullptr;     // what the replayed controller made of it
  const RecordedFrame* original = nullptr;  // the log's own record of that tick (ours), or null
};

struct ReplaySummary {
  std::uint64_t records = 0;
  std::uint64_t ticks = 0;        // of all replayed teams
  std::uint64_t undecodable = 0;  // vision or referee records that did not decode
  bool ours = false;              // the log had our frame records (ticks at their moments)
  bool truncated = false;
};

// Throws io::LogFormatError for a file that is not a log, std::runtime_error when `out` cannot
// be written.
ReplaySummary replay_log(const std::filesystem::path& log, const ReplayOptions& options,
                         const std::function<void(const ReplayTick&)>& on_tick);

}  // namespace playmaker::app
