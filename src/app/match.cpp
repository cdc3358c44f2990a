#include "match.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <stdexcept>
#include <thread>

#include "controller.h"
#include "harness.h"
#include "playmaker/io/log_recorder.h"
#include "playmaker/play/parser.h"
#include "playmaker/source_tree.h"

namespace playmaker::app {
namespace {

TeamReport report_for(const Controller& c, const std::filesystem::path& playbook,
                      bool fixed_weights, int goals) {
  TeamReport r;
  r.color = c.color();
  r.playbook = playbook.filename().string() + (fixed_weights ? ":fixed" : "");
  r.goals = goals;
  r.plays = c.strategy().stats();
  return r;
}

// Steps the match until the referee ends it or `duration_s` has passed, paced at `speed_x`.
void play_to_the_end(Harness& h, const MatchSettings& s) {
  const sim::Simulator& sim = h.sim();
  const auto pace_start = std::chrono::steady_clock::now();
  const double pace_start_s = sim.time_s();
  while (!sim.match_over() && (s.duration_s <= 0.0 || sim.time_s() < s.duration_s)) {
    h.step();
    if (s.on_step) s.on_step(h);
    if (s.speed_x > 0.0) {
      // Against the start, not the last frame: a slow frame is caught up, not carried forward.
      std::this_thread::sleep_until(
          pace_start +
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>((sim.time_s() - pace_start_s) / s.speed_x)));
    }
  }
}

// The worst and the 99th percentile of the ticks' wall-clock times (reorders them).
void note_tick_times(std::span<double> tick_s, MatchReport& r) {
  if (tick_s.empty()) return;
  const auto p99 =
      tick_s.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(tick_s.size() - 1));
  std::nth_element(tick_s.begin(), p99, tick_s.end());
  r.tick_p99_s = *p99;
  r.tick_max_s = *std::max_element(tick_s.begin(), tick_s.end());
}

}  // namespace

TeamSpec parse_team_spec(const std::string& spec) {
  constexpr std::string_view kFixed = ":fixed";
  if (spec.size() > kFixed.size() && spec.ends_with(kFixed))
    return {.playbook = spec.substr(0, spec.size() - kFixed.size()), .fixed_weights = true};
  return {.playbook = spec};
}

MatchReport run_match(const MatchSettings& s, const Logger& log) {
  const auto wall_start = std::chrono::steady_clock::now();
  const auto blue_path = s.blue.playbook.empty() ? s.config.playbook : s.blue.playbook;
  const auto yellow_path = s.yellow.playbook.empty() ? s.config.playbook : s.yellow.playbook;
  play::Playbook blue_book = load_playbook_or_throw(blue_path, log);
  play::Playbook yellow_book = load_playbook_or_throw(yellow_path, log);

  Harness h(s.config,
            {.seed = s.seed,
             .referee = true,
             .camera_vision = s.camera_vision,
             .vision_config = s.vision_config},
            log);
  const int robots =
      s.robots_per_team > 0 ? s.robots_per_team : static_cast<int>(s.config.team.robot_ids.size());
  warn_unless_fits_team(blue_book, robots, log);
  warn_unless_fits_team(yellow_book, robots, log);
  place_match_formation(h, robots);
  SimTeam blue = match_team(h, TeamColor::kBlue, robots);
  blue.fixed_weights = s.blue.fixed_weights;
  SimTeam yellow = match_team(h, TeamColor::kYellow, robots);
  yellow.fixed_weights = s.yellow.fixed_weights;
  h.add_team(blue, std::move(blue_book));
  h.add_team(yellow, std::move(yellow_book));
  const sim::SimConfig& sim_config = h.sim().config();
  // Every tick's wall-clock time, for the report's max and p99: two a frame.
  h.reserve_tick_times(
      2 * static_cast<std::size_t>(
              (s.duration_s > 0.0 ? s.duration_s : 2.0 * sim_config.referee.half_length_s + 60.0) /
              sim_config.physics.frame_dt_s));
  std::uint64_t r_log_records = 0;
  std::optional<io::LogRecorder> recorder;
  if (!s.log_path.empty()) {
    recorder.emplace(s.log_path);  // throws, naming the file, when it cannot be written
    h.record_to(&*recorder);
  }
  const sim::Simulator& sim = h.sim();
  play_to_the_end(h, s);
  if (recorder) {
    recorder->sync();
    r_log_records = recorder->written();
  }

  MatchReport r;
  r.sim_seconds = sim.time_s();
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  r.speed_x = r.wall_seconds > 0.0 ? r.sim_seconds / r.wall_seconds : 0.0;
  r.goals = sim.goals();
  r.score_blue = sim.referee().score_blue;
  r.score_yellow = sim.referee().score_yellow;
  r.blue =
      report_for(h.controller(TeamColor::kBlue), blue_path, s.blue.fixed_weights, r.score_blue);
  r.yellow = report_for(h.controller(TeamColor::kYellow), yellow_path, s.yellow.fixed_weights,
                        r.score_yellow);
  r.safety = h.safety();
  r.rules = h.rules();
  r.robot = s.config.robot;
  r.lost_commands = sim.lost_commands();
  r.placement_by_robots = s.config.sim.referee.placement == sim::PlacementMode::kRobots;
  r.placements = sim.placement_stats();
  if (recorder) {
    r.log_path = s.log_path.string();
    r.log_records = r_log_records;
    r.log_dropped = recorder->dropped();
    r.log_error = recorder->error();
  }
  note_tick_times(h.tick_times_s(), r);
  return r;
}

void warn_unless_fits_team(const play::Playbook& book, int robots, const Logger& log) {
  if (book.fits_team(robots)) return;
  log.warn("match", "{}: its plays are for {}-{} robots (its `robots` line), this team has {}",
           book.file, book.min_robots, book.max_robots, robots);
}

play::Playbook load_playbook_or_throw(const std::filesystem::path& path, const Logger& log) {
  auto result = play::load_playbook(path);
  for (const auto& d : result.diagnostics) log.error("match", "{}", d.to_string());
  if (!result.value || result.value->entries.empty()) {
    throw std::runtime_error(path.string() + ": no play could be loaded");
  }
  return std::move(*result.value);
}

std::filesystem::path realistic_sim_config_path() {
  return std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config" / "sim_realistic.yaml";
}

namespace {

nlohmann::json team_json(const TeamReport& t) {
  nlohmann::json plays = nlohmann::json::array();
  for (const auto& p : t.plays) {
    plays.push_back({{"name", p.name},
                     {"selections", p.selections},
                     {"outcomes",
                      {{"succeeded", p.succeeded},
                       {"completed", p.completed},
                       {"aborted", p.aborted},
                       {"failed", p.failed},
                       {"uncredited", p.uncredited}}},
                     {"shots_on_target", p.shots_on_target},
                     {"floored", p.floored},
                     {"weight", p.weight}});
  }
  return {{"playbook", t.playbook}, {"goals", t.goals}, {"plays", plays}};
}

nlohmann::json safety_json(const MatchReport& r) {
  const sim::SafetyReport& s = r.safety;
  return {
      {"violations", s.violations()},
      {"commands", s.commands},
      {"non_finite_commands", s.non_finite_commands},
      {"over_speed_commands", s.over_speed_commands},
      {"over_angular_commands", s.over_angular_commands},
      {"over_kick_commands", s.over_kick_commands},
      {"bad_dribbler_commands", s.bad_dribbler_commands},
      {"max_command_speed_mps", s.max_command_speed_mps},
      {"speed_limit_mps", r.robot.max_speed_mps},
      {"max_command_angular_radps", s.max_command_angular_radps},
      {"angular_limit_radps", r.robot.max_angular_speed_radps},
      {"max_command_kick_speed_mps", s.max_command_kick_speed_mps},
      {"kick_limit_mps", r.robot.max_kick_speed_mps},
      {"command_dribbler_range", {s.min_command_dribbler, s.max_command_dribbler}},
      {"non_finite_robots", s.non_finite_robots},
      {"over_speed_robots", s.over_speed_robots},
      {"max_robot_speed_mps", s.max_robot_speed_mps},
      {"first_violation", s.first_violation},
      {"lost_commands", r.lost_commands},
      {"tick_max_ms", 1e3 * r.tick_max_s},
      {"tick_p99_ms", 1e3 * r.tick_p99_s},
  };
}

nlohmann::json episode_json(const sim::RuleEpisode& e) {
  return {{"rule", std::string(sim::to_string(e.rule))},
          {"robot", e.robot_id},
          {"t_s", e.t_s},
          {"what", e.what}};
}

nlohmann::json rules_json(const sim::RulesReport& r) {
  nlohmann::json j = {{"violations", r.violations()},
                      {"episodes", r.episodes()},
                      {"frames", r.frames},
                      {"robot_frames", r.robot_frames},
                      {"max_ball_speed_mps", r.max_ball_speed_mps}};
  for (const TeamColor c : {TeamColor::kBlue, TeamColor::kYellow}) {
    const sim::TeamRulesReport& t = r.team(c);
    nlohmann::json team = {{"violations", t.violations()}, {"episodes", t.episodes()}};
    for (int i = 0; i < sim::kRuleCount; ++i) {
      const auto rule = static_cast<sim::Rule>(i);
      team[std::string(sim::to_string(rule))] = {{"frames", t[rule].frames},
                                                 {"episodes", t[rule].episodes}};
    }
    nlohmann::json first = nlohmann::json::array();
    for (const auto& e : r.first_episodes)
      if (e.team == c) first.push_back(episode_json(e));
    team["first_episodes"] = first;
    j[std::string(to_string(c))] = team;
  }
  nlohmann::json first = nlohmann::json::array();
  for (const auto& e : r.first_episodes)
    if (!e.team) first.push_back(episode_json(e));
  j["unattributed_ball_speed"] = {{"frames", r.unattributed_ball_speed.frames},
                                  {"episodes", r.unattributed_ball_speed.episodes},
                                  {"first_episodes", first}};
  return j;
}

// "own_defense_area 3 (41 frames), ..." for the rules a team broke; "none" when it broke none.
std::string rules_line(const sim::TeamRulesReport& t) {
  std::string out;
  for (int i = 0; i < sim::kRuleCount; ++i) {
    const auto rule = static_cast<sim::Rule>(i);
    if (t[rule].episodes == 0 && t[rule].frames == 0) continue;
    out += fmt::format("{}{} {} ({} frames)", out.empty() ? "" : ", ", sim::to_string(rule),
                       t[rule].episodes, t[rule].frames);
  }
  return out.empty() ? "none" : out;
}

nlohmann::json placement_json(const sim::TeamPlacementStats& p) {
  return {{"issued", p.issued},
          {"succeeded", p.succeeded},
          {"failed", p.failed},
          {"succeeded_time_sum_s", p.succeeded_time_sum_s},
          {"succeeded_time_max_s", p.succeeded_time_max_s}};
}

}  // namespace

std::string to_json(const MatchReport& r) {
  nlohmann::json goals = nlohmann::json::array();
  for (const auto& g : r.goals) {
    goals.push_back({{"team", std::string(to_string(g.scored_by))}, {"t_s", g.t_s}});
  }
  nlohmann::json j = {
      {"score", {{"blue", r.score_blue}, {"yellow", r.score_yellow}}},
      {"sim_seconds", r.sim_seconds},
      {"wall_seconds", r.wall_seconds},
      {"speed_x", r.speed_x},
      {"goals", goals},
      {"plays", {{"blue", team_json(r.blue)}, {"yellow", team_json(r.yellow)}}},
      {"safety", safety_json(r)},
      {"rules", rules_json(r.rules)},
      {"placements",
       {{"by", r.placement_by_robots ? "robots" : "teleport"},
        {"blue", placement_json(r.placements.blue)},
        {"yellow", placement_json(r.placements.yellow)}}},
  };
  if (!r.log_path.empty()) {
    j["log"] = {{"path", r.log_path},
                {"records", r.log_records},
                {"dropped", r.log_dropped},
                {"error", r.log_error}};
  }
  return j.dump(2);
}

std::string to_text(const MatchReport& r) {
  std::string out = fmt::format(
      "Score: blue {} - {} yellow   ({:.0f} s simulated in {:.1f} s, "
      "{:.0f}x real time)\n",
      r.score_blue, r.score_yellow, r.sim_seconds, r.wall_seconds, r.speed_x);
  for (const auto& g : r.goals) {
    out += fmt::format("  goal {} at {:.1f} s\n", to_string(g.scored_by), g.t_s);
  }
  const sim::SafetyReport& sr = r.safety;
  out += fmt::format(
      "Safety: {} violations in {} commands; fastest command {:.3f} of {:.3f} m/s, robot {:.3f} "
      "m/s; {} commands lost; tick max {:.2f} ms, p99 {:.2f} ms\n",
      sr.violations(), sr.commands, sr.max_command_speed_mps, r.robot.max_speed_mps,
      sr.max_robot_speed_mps, r.lost_commands, 1e3 * r.tick_max_s, 1e3 * r.tick_p99_s);
  if (!sr.first_violation.empty()) out += fmt::format("  first: {}\n", sr.first_violation);
  const sim::RulesReport& rr = r.rules;
  out += fmt::format("Rules: {} episodes, {} robot-frames; fastest ball {:.2f} m/s\n",
                     rr.episodes(), rr.violations(), rr.max_ball_speed_mps);
  out += fmt::format("  blue: {}\n  yellow: {}\n", rules_line(rr.blue), rules_line(rr.yellow));
  if (rr.unattributed_ball_speed.episodes > 0)
    out += fmt::format("  ball_speed nobody touched: {} ({} frames)\n",
                       rr.unattributed_ball_speed.episodes, rr.unattributed_ball_speed.frames);
  if (!rr.first_episodes.empty()) out += fmt::format("  first: {}\n", rr.first_episodes[0].what);
  if (r.placement_by_robots) {
    const auto line = [](const sim::TeamPlacementStats& p) {
      return fmt::format("{} issued, {} succeeded ({:.1f} s mean, {:.1f} s max), {} failed",
                         p.issued, p.succeeded,
                         p.succeeded > 0 ? p.succeeded_time_sum_s / p.succeeded : 0.0,
                         p.succeeded_time_max_s, p.failed);
    };
    out += fmt::format("Placements: blue {}; yellow {}\n", line(r.placements.blue),
                       line(r.placements.yellow));
  }
  if (!r.log_path.empty()) {
    out += fmt::format("Log: {} records in {}{}{}\n", r.log_records, r.log_path,
                       r.log_dropped > 0 ? fmt::format(", {} dropped", r.log_dropped) : "",
                       r.log_error.empty() ? "" : "; stopped: " + r.log_error);
  }
  for (const TeamReport* t : {&r.blue, &r.yellow}) {
    out += fmt::format("\n{} ({}): {} goals\n", to_string(t->color), t->playbook, t->goals);
    out += fmt::format("  {:<34} {:>5} {:>5} {:>5} {:>5} {:>5} {:>5} {:>10}\n", "play", "sel",
                       "succ", "comp", "abrt", "fail", "shots", "weight");
    for (const auto& p : t->plays) {
      out += fmt::format("  {:<34} {:>5} {:>5} {:>5} {:>5} {:>5} {:>5} {:>10.4g}{}\n", p.name,
                         p.selections, p.succeeded, p.completed, p.aborted, p.failed,
                         p.shots_on_target, p.weight,
                         p.floored > 0 ? fmt::format("  (floored {}x)", p.floored) : "");
    }
  }
  return out;
}

}  // namespace playmaker::app
