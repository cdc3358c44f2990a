// playmaker log info FILE [--json]
//   what an SSL log holds (ours from `playmaker sim --log`, or any team's from the SSL's log
//   recorder): its duration, record counts by type, vision frames, the teams and score from the
//   referee records, and, from our frame records, each team's plays in the order selected.
// playmaker log replay FILE [--team blue|yellow|both] [--config F] [--realism] [--plays PLB]
//                           [--seed N] [--out NEW.log] [--every] [--json]
//   runs our world model and strategy on the log's vision and referee records (log_replay.h) and
//   prints what they predicted and chose: a line whenever a team's play, step, roles, tactics or
//   predicates change (--every: every tick; --json: one JSON object a line), and for a log of
//   ours how many ticks differ from the log's own records. --out writes it all as a new log.

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "frame_record.h"
#include "log_replay.h"
#include "match.h"
#include "playmaker/io/referee_codec.h"
#include "playmaker/io/ssl_log.h"
#include "playmaker/play/parser.h"
#include "playmaker/sim/sim_config.h"
#include "playmaker/world/predicates.h"

namespace playmaker::app {
namespace {

struct TeamSummary {
  std::uint64_t frames = 0;
  std::map<std::string, int> selections;  // play -> times it began
  std::vector<std::string> order;         // plays in the order they began (first 20)
  std::string last_play;
  double max_tick_s = 0.0;
};

struct LogSummary {
  std::uint64_t records = 0;
  std::map<std::int32_t, std::uint64_t> by_type;
  std::optional<std::int64_t> first_ns, last_ns;
  std::uint64_t undecodable = 0;
  std::optional<RefereeMessage> last_referee;
  std::map<std::string, TeamSummary> teams;  // from our frame records, by colour
  bool truncated = false;
};

LogSummary summarise(const std::string& path) {
  io::LogReader reader(path);
  LogSummary s;
  io::LogRecord record;
  while (reader.next(record)) {
    const io::LogRecord* r = &record;
    ++s.records;
    ++s.by_type[r->type];
    if (r->type != static_cast<std::int32_t>(io::LogMessageType::kIndex2021)) {
      if (!s.first_ns) s.first_ns = r->timestamp_ns;
      s.last_ns = r->timestamp_ns;
    }
    const auto bytes =
        std::span(reinterpret_cast<const std::uint8_t*>(r->payload.data()), r->payload.size());
    if (r->type == static_cast<std::int32_t>(io::LogMessageType::kRefbox2013)) {
      std::string error;
      if (auto m = io::decode_referee(bytes, static_cast<double>(r->timestamp_ns) * 1e-9, &error))
        s.last_referee = std::move(m);
      else
        ++s.undecodable;
    } else if (r->type == static_cast<std::int32_t>(io::LogMessageType::kPlaymakerFrame)) {
      // Only what the summary needs: a 10-minute log has 74400 of these.
      const auto f = summarise_frame_record(r->payload);
      if (!f) {
        ++s.undecodable;
        continue;
      }
      TeamSummary& t = s.teams[std::string(to_string(f->team))];
      ++t.frames;
      t.max_tick_s = std::max(t.max_tick_s, f->tick_s);
      // The strategy's own count (a play selected again right after it ended is a new run).
      for (const exec::PlayStats& p : f->plays) t.selections[p.name] = p.selections;
      if (f->play) {  // written when it changed
        if (!f->play->empty() && t.order.size() < 20) t.order.push_back(*f->play);
        t.last_play = *f->play;
      }
    }
  }
  s.truncated = reader.truncated();
  return s;
}

double duration_s(const LogSummary& s) {
  return s.first_ns ? static_cast<double>(*s.last_ns - *s.first_ns) * 1e-9 : 0.0;
}

std::uint64_t vision_frames(const LogSummary& s) {
  std::uint64_t n = 0;
  for (const auto type : {io::LogMessageType::kVision2010, io::LogMessageType::kVision2014}) {
    const auto it = s.by_type.find(static_cast<std::int32_t>(type));
    if (it != s.by_type.end()) n += it->second;
  }
  return n;
}

std::string team_name(const LogSummary& s, bool blue) {
  if (!s.last_referee) return blue ? "blue" : "yellow";
  const std::string& n = blue ? s.last_referee->blue_team_name : s.last_referee->yellow_team_name;
  return n.empty() ? (blue ? "blue" : "yellow") : n;
}

std::string to_text(const std::string& path, const LogSummary& s) {
  std::string out = fmt::format("{}: {} records over {:.1f} s{}\n", path, s.records, duration_s(s),
                                s.truncated ? " (cut short: the last record is "
                                              "incomplete)"
                                            : "");
  for (const auto& [type, n] : s.by_type)
    out += fmt::format("  {:<16} {}\n", io::to_string(type), n);
  const double d = duration_s(s);
  out += fmt::format("Vision: {} frames ({:.1f} a second)\n", vision_frames(s),
                     d > 0.0 ? static_cast<double>(vision_frames(s)) / d : 0.0);
  if (s.last_referee) {
    out += fmt::format("Referee: {} {} - {} {}, last command {}\n", team_name(s, true),
                       s.last_referee->score_blue, s.last_referee->score_yellow,
                       team_name(s, false), to_string(s.last_referee->command));
  } else {
    out += "Referee: no records\n";
  }
  if (s.undecodable > 0) out += fmt::format("Undecodable records: {}\n", s.undecodable);
  for (const auto& [team, t] : s.teams) {
    out += fmt::format("Playmaker {}: {} frames, slowest tick {:.2f} ms; plays selected:\n", team,
                       t.frames, 1e3 * t.max_tick_s);
    for (const auto& [play, n] : t.selections)
      if (n > 0) out += fmt::format("  {:<40} {}\n", play, n);
  }
  return out;
}

std::string to_json(const std::string& path, const LogSummary& s) {
  nlohmann::ordered_json j;
  j["file"] = path;
  j["records"] = s.records;
  j["duration_s"] = duration_s(s);
  j["truncated"] = s.truncated;
  nlohmann::ordered_json types = nlohmann::ordered_json::object();
  for (const auto& [type, n] : s.by_type) types[io::to_string(type)] = n;
  j["by_type"] = types;
  j["vision_frames"] = vision_frames(s);
  if (s.last_referee) {
    j["teams"] = {team_name(s, true), team_name(s, false)};
    j["score"] = {{"blue", s.last_referee->score_blue}, {"yellow", s.last_referee->score_yellow}};
  }
  j["undecodable"] = s.undecodable;
  nlohmann::ordered_json ours = nlohmann::ordered_json::object();
  for (const auto& [team, t] : s.teams) {
    std::map<std::string, int> selected;
    for (const auto& [play, n] : t.selections)
      if (n > 0) selected[play] = n;
    ours[team] = {{"frames", t.frames}, {"plays", selected}, {"first_plays", t.order}};
  }
  j["playmaker"] = ours;
  return j.dump(2);
}

// What a replayed tick chose, for the change lines: the play, its step, and per robot its role
// and tactic; and the predicates.
std::string choice_key(const RecordedFrame& f) {
  std::string key = fmt::format("{}|{}|{}", f.play, f.step, f.predicates);
  for (const RecordedRobot& r : f.us) key += fmt::format("|{}:{}:{}", r.id, r.role_index, r.tactic);
  return key;
}

std::vector<std::string> predicate_names(std::uint32_t bits) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < world::kPredicates.size() && i < 32; ++i)
    if ((bits >> i) & 1u) out.emplace_back(world::kPredicates[i].name);
  return out;
}

std::string tick_text(std::int64_t t_ns, const RecordedFrame& f) {
  std::string robots;
  for (const RecordedRobot& r : f.us) {
    if (!robots.empty()) robots += ", ";
    robots += r.role_index >= 0 ? fmt::format("{} role {} {}", r.id, r.role_index, r.tactic)
                                : fmt::format("{} {}", r.id, r.tactic.empty() ? "-" : r.tactic);
  }
  return fmt::format("{:9.3f} s {:<6} {} {}-{}, play {} step {}; robots {}; predicates {}",
                     1e-9 * static_cast<double>(t_ns), to_string(f.team), f.game_phase, f.our_score,
                     f.their_score, f.play.empty() ? "-" : f.play, f.step,
                     robots.empty() ? "-" : robots, fmt::join(predicate_names(f.predicates), " "));
}

std::string tick_json(std::int64_t t_ns, const RecordedFrame& f) {
  nlohmann::ordered_json j;
  j["t_s"] = 1e-9 * static_cast<double>(t_ns);
  j["team"] = to_string(f.team);
  j["game_phase"] = f.game_phase;
  j["play"] = f.play;
  j["step"] = f.step;
  j["predicates"] = predicate_names(f.predicates);
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const RecordedRobot& r : f.us) {
    robots.push_back({{"id", r.id},
                      {"role", r.role_index},
                      {"tactic", r.tactic},
                      {"target", {r.target_m.x(), r.target_m.y()}},
                      {"cmd", {r.cmd_vel_mps.x(), r.cmd_vel_mps.y(), r.cmd_angular_radps}}});
  }
  j["robots"] = robots;
  return j.dump();
}

// The same tick, but for the wall clock it took.
bool same_tick(const RecordedFrame& a, const RecordedFrame& b) {
  RecordedFrame x = a;
  x.tick_s = b.tick_s;
  return x == b;
}

struct ReplayCliOptions {
  std::string file;
  std::string team = "both";
  std::string config_path;
  bool realism = false;
  std::string plays;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string out;
  bool every = false;
  bool json = false;
};

int run_replay(const ReplayCliOptions& o) {
  ReplayOptions r;
  r.config = load_app_config(o.config_path.empty() ? default_config_path()
                                                   : std::filesystem::path(o.config_path));
  if (o.realism) r.config.sim = sim::load_sim_config(realistic_sim_config_path(), r.config.sim);
  r.playbook = load_playbook_or_throw(
      o.plays.empty() ? r.config.playbook : std::filesystem::path(o.plays), Logger::null());
  if (o.team == "blue") r.teams = {TeamColor::kBlue};
  if (o.team == "yellow") r.teams = {TeamColor::kYellow};
  if (o.seed_given) r.seed = o.seed;
  r.out = o.out;
  std::map<TeamColor, std::string> last;
  std::uint64_t compared = 0, differ = 0;
  std::optional<double> first_difference_s;
  const ReplaySummary s = replay_log(o.file, r, [&](const ReplayTick& t) {
    if (t.original) {
      ++compared;
      if (!same_tick(*t.frame, *t.original)) {
        ++differ;
        if (!first_difference_s) first_difference_s = 1e-9 * static_cast<double>(t.timestamp_ns);
      }
    }
    std::string key = choice_key(*t.frame);
    if (!o.every && last[t.team] == key) return;
    last[t.team] = std::move(key);
    fmt::print("{}\n",
               o.json ? tick_json(t.timestamp_ns, *t.frame) : tick_text(t.timestamp_ns, *t.frame));
  });
  if (o.json) return 0;
  fmt::print("{}: {} records, {} ticks replayed{}{}\n", o.file, s.records, s.ticks,
             s.undecodable > 0 ? fmt::format(", {} records did not decode", s.undecodable) : "",
             s.truncated ? " (the log is cut short)" : "");
  if (s.ours) {
    fmt::print("Against the log's own frame records: {} of {} ticks the same{}\n",
               compared - differ, compared,
               first_difference_s ? fmt::format(" (the first difference at {:.3f} s: another "
                                                "configuration, playbook or build?)",
                                                *first_difference_s)
                                  : "");
  }
  if (!o.out.empty()) fmt::print("Written: {}\n", o.out);
  return 0;
}

}  // namespace

void add_log_command(CLI::App& app, int* exit_code) {
  auto* cmd =
      app.add_subcommand("log", "Read SSL log files (ours from `sim --log`, or any team's)");
  cmd->require_subcommand(1);
  struct Options {
    std::string file;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  auto* info = cmd->add_subcommand("info", "Duration, record counts, teams, score, plays selected");
  info->add_option("file", o->file, "the log (.log or .log.gz)")->required();
  info->add_flag("--json", o->json, "print one JSON object");
  info->callback([o, exit_code] {
    *exit_code = guarded("log info", [&] {
      const LogSummary s = summarise(o->file);
      fmt::print("{}\n", o->json ? to_json(o->file, s) : to_text(o->file, s));
      return 0;
    });
  });

  auto r = std::make_shared<ReplayCliOptions>();
  auto* replay = cmd->add_subcommand(
      "replay", "Run our world model and strategy on a log (ours or any team's) offline");
  replay->add_option("file", r->file, "the log (.log or .log.gz)")->required();
  replay->add_option("--team", r->team, "which team to replay (default both)")
      ->check(CLI::IsMember({"blue", "yellow", "both"}));
  replay->add_option("--config", r->config_path,
                     "the configuration (default config/playmaker.yaml; the match's own for an "
                     "exact replay)");
  replay->add_flag("--realism", r->realism, "the match was played with `sim --realism`");
  replay->add_option("--plays", r->plays, "the playbook to run (default: the config's)");
  replay->add_option("--seed", r->seed, "the controllers' seed (default: the recorded one)")
      ->each([r](const std::string&) { r->seed_given = true; });
  replay->add_option("--out", r->out,
                     "write the replay as a new log: the vision and referee records and the new "
                     "frame records");
  replay->add_flag("--every", r->every, "print every tick, not only changes");
  replay->add_flag("--json", r->json, "one JSON object a line");
  replay->callback(
      [r, exit_code] { *exit_code = guarded("log replay", [&] { return run_replay(*r); }); });
}

}  // namespace playmaker::app
