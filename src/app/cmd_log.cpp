// playmaker log info FILE [--json]
//   what an SSL log holds (ours from `playmaker sim --log`, or any team's from the SSL's log
//   recorder): its duration, record counts by type, vision frames, the teams and score from the
//   referee records, and, from our frame records, each team's plays in the order selected.

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "playmaker/io/referee_codec.h"
#include "playmaker/io/ssl_log.h"
#include "playmaker_frame.pb.h"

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
  while (auto r = reader.next()) {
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
        s.last_referee = std::move(*m);
      else
        ++s.undecodable;
    } else if (r->type == static_cast<std::int32_t>(io::LogMessageType::kPlaymakerFrame)) {
      playmaker::log::TeamFrame f;
      if (!f.ParseFromString(r->payload)) {
        ++s.undecodable;
        continue;
      }
      TeamSummary& t = s.teams[f.team()];
      ++t.frames;
      t.max_tick_s = std::max(t.max_tick_s, 1e-5 * f.tick_10us());
      if (f.play() != t.last_play && !f.play().empty()) {
        ++t.selections[f.play()];
        if (t.order.size() < 20) t.order.push_back(f.play());
      }
      t.last_play = f.play();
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
    for (const auto& [play, n] : t.selections) out += fmt::format("  {:<40} {}\n", play, n);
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
  for (const auto& [team, t] : s.teams)
    ours[team] = {{"frames", t.frames}, {"plays", t.selections}, {"first_plays", t.order}};
  j["playmaker"] = ours;
  return j.dump(2);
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
}

}  // namespace playmaker::app
