#include "view/snapshot.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numbers>

#include "harness.h"
#include "log_player.h"
#include "playmaker/world/predicates.h"

namespace playmaker::app::view {
namespace {

// A point of a team's attack frame in the vision frame: the attack frame is the vision frame
// turned half a circle when the team defends +x (Controller::flipped()).
Vec2 to_vision(const Vec2& p, bool flipped) {
  return flipped ? Vec2{-p.x(), -p.y()} : p;
}

std::string_view to_string(nav::PlanStatus p) {
  switch (p) {
    case nav::PlanStatus::kStraight:
      return "straight";
    case nav::PlanStatus::kReused:
      return "reused";
    case nav::PlanStatus::kPlanned:
      return "planned";
    case nav::PlanStatus::kPartial:
      return "partial";
    case nav::PlanStatus::kStopped:
      return "stopped";
  }
  return "?";
}

// A coordinate as the play language writes it ({[side][origin][d] x y}, mm), appended.
void append_coordinate(const play::Coordinate& c, std::string& out) {
  static constexpr std::array<char, 5> kSides{'A', 'B', 'S', 'O', 'G'};
  out += '{';
  if (c.side != play::SideRef::kAbsolute) out += kSides[static_cast<std::size_t>(c.side)];
  if (c.origin == play::OriginRef::kBall) out += 'B';
  if (c.dynamic) out += 'd';
  if (out.back() != '{') out += ' ';
  fmt::format_to(std::back_inserter(out), "{:.0f} {:.0f}}}", c.vec_m.x() * 1e3, c.vec_m.y() * 1e3);
}

// A tactic call's parameters as a play writes them (lengths in mm, angles in degrees).
void format_params(const play::TacticCall& call, std::string& out) {
  out.clear();
  for (const play::Param& p : call.params) {
    if (!out.empty()) out += ' ';
    switch (p.kind) {
      case play::Param::Kind::kNumber:
        fmt::format_to(std::back_inserter(out), "{:g}", p.number);
        break;
      case play::Param::Kind::kLength:
        fmt::format_to(std::back_inserter(out), "{:.0f}", p.number * 1e3);
        break;
      case play::Param::Kind::kAngle:
        fmt::format_to(std::back_inserter(out), "{:.0f}", p.number * 180.0 / std::numbers::pi);
        break;
      case play::Param::Kind::kInteger:
      case play::Param::Kind::kRole:
      case play::Param::Kind::kOpponentRole:
        fmt::format_to(std::back_inserter(out), "{}", p.integer);
        break;
      case play::Param::Kind::kKeyword:
        out += p.keyword;
        break;
      case play::Param::Kind::kCoordinate:
        append_coordinate(p.coordinate, out);
        break;
      case play::Param::Kind::kDirection:
        fmt::format_to(std::back_inserter(out), "{{{:.0f}}}",
                       p.direction.angle_rad * 180.0 / std::numbers::pi);
        break;
      case play::Param::Kind::kRegion:
        if (p.region.kind == play::Region::Kind::kCircle) {
          out += "{C ";
          append_coordinate(p.region.p1, out);
          fmt::format_to(std::back_inserter(out), " {:.0f}}}", p.region.radius_m * 1e3);
        } else {
          out += "{R ";
          append_coordinate(p.region.p1, out);
          out += ' ';
          append_coordinate(p.region.p2, out);
          fmt::format_to(std::back_inserter(out), " {:.0f}}}", p.region.half_width_m * 1e3);
        }
        break;
    }
  }
}

// The call the play gives role `role_index` at `step` (a role with fewer tactics keeps its last,
// as the executor does); nullptr outside the play.
const play::TacticCall* role_call(const play::Play* play, int role_index, int step) {
  if (play == nullptr || role_index < 0 ||
      static_cast<std::size_t>(role_index) >= play->roles.size()) {
    return nullptr;
  }
  const std::vector<play::TacticCall>& calls =
      play->roles[static_cast<std::size_t>(role_index)].tactics;
  if (calls.empty()) return nullptr;
  return &calls[std::min(static_cast<std::size_t>(std::max(step, 0)), calls.size() - 1)];
}

// Metres to millimetres, rounded: the page needs no more, and the JSON stays short.
double mm(double m) {
  return std::round(m * 1000.0);
}

nlohmann::json point_mm(const Vec2& p) {
  return nlohmann::json::array({mm(p.x()), mm(p.y())});
}

// The value at fraction `q` of the sorted `v` (v is reordered).
double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const auto at = v.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), at, v.end());
  return *at;
}

}  // namespace

void fill_team(const Controller& c, ViewTeam& t) {
  const TickTrace& trace = c.trace();
  const world::World& w = c.world();
  const bool flipped = c.flipped();
  const exec::Strategy& strategy = c.strategy();
  t.color = c.color();
  t.play = trace.play;
  t.step = trace.step;
  t.phase = world::to_string(w.game.phase);
  t.vision_stale = trace.vision_stale;
  t.defends_positive_x = flipped;
  t.play_elapsed_s = strategy.executor().has_play() ? strategy.executor().elapsed_s() : 0.0;
  t.vision_age_s = trace.vision_age_s;
  const std::vector<play::PlaybookEntry>& entries = strategy.playbook().entries;
  const std::vector<double>& weights = strategy.weights();
  t.weights.resize(std::min(entries.size(), weights.size()));
  for (std::size_t i = 0; i < t.weights.size(); ++i) {
    t.weights[i].play = entries[i].name;
    t.weights[i].weight = weights[i];
  }
  t.predicates = 0;
  for (std::size_t i = 0; i < world::kPredicates.size() && i < 32; ++i) {
    const world::PredicateInfo& p = world::kPredicates[i];
    if (p.arg == world::PredicateArg::kNone && world::evaluate(p.predicate, w)) {
      t.predicates |= 1u << i;
    }
  }
  const play::Play* play = strategy.executor().play();
  const std::vector<RobotCommand>& commands = c.commands().robots;
  t.robots.resize(trace.robots.size());
  for (std::size_t i = 0; i < trace.robots.size(); ++i) {
    const RobotTrace& rt = trace.robots[i];
    ViewPlan& plan = t.robots[i];
    plan.id = rt.id;
    plan.tactic = rt.tactic;
    plan.role_index = rt.role_index;
    const play::TacticCall* call = rt.opportunist || rt.job != exec::Job::kRole
                                       ? nullptr
                                       : role_call(play, rt.role_index, trace.step);
    if (call != nullptr && call->name == rt.tactic) {
      format_params(*call, plan.params);
    } else {
      plan.params.clear();
    }
    if (rt.intent.mode == tactics::Intent::Mode::kPosition) {
      plan.target_m = to_vision(rt.intent.target.pos_m, flipped);
    } else {
      plan.target_m.reset();
    }
    plan.path_m.resize(rt.path_m.size());
    std::transform(rt.path_m.begin(), rt.path_m.end(), plan.path_m.begin(),
                   [flipped](const Vec2& p) { return to_vision(p, flipped); });
    plan.job = exec::to_string(rt.job);
    plan.opportunist = rt.opportunist;
    plan.held = rt.held;
    plan.status = tactics::to_string(rt.status);
    plan.plan = to_string(rt.plan);
    if (const world::RobotState* r = w.find_us(rt.id)) {
      plan.vel_mps = to_vision(r->vel_mps, flipped);
      plan.angular_radps = r->angular_radps;
    } else {
      plan.vel_mps.reset();
    }
    plan.command.reset();
    for (const RobotCommand& cmd : commands) {
      if (cmd.id != rt.id) continue;
      plan.command = ViewCommand{.vel_robot_mps = cmd.vel_robot_mps,
                                 .angular_radps = cmd.angular_radps,
                                 .kick_speed_mps = cmd.kick_speed_mps,
                                 .chip = cmd.chip,
                                 .dribbler = cmd.dribbler,
                                 .halt = cmd.halt};
    }
  }
}

void fill_snapshot(const Harness& h, std::span<const TeamColor> ours, ViewSnapshot& s) {
  const sim::Simulator& sim = h.sim();
  const sim::TruthState truth = sim.truth();
  s.t_s = truth.t_s;
  s.field = sim.field();
  s.robot_radius_m = h.config().robot.radius_m;
  s.ball_radius_m = sim.config().ball.radius_m;
  s.ball_valid = true;
  s.ball_m = truth.ball.pos_m;
  s.ball_height_m = truth.ball.height_m;
  s.robots.resize(truth.robots.size());
  for (std::size_t i = 0; i < truth.robots.size(); ++i) {
    s.robots[i] = {
        .team = truth.robots[i].team, .id = truth.robots[i].id, .pose = truth.robots[i].pose};
  }
  s.teams.resize(ours.size());
  for (std::size_t i = 0; i < ours.size(); ++i) fill_team(h.controller(ours[i]), s.teams[i]);
  const RefereeMessage& ref = sim.referee();
  s.command = ref.command;
  s.stage = ref.stage;
  s.stage_time_left_s = ref.stage_time_left_s;
  s.score_blue = ref.score_blue;
  s.score_yellow = ref.score_yellow;
  const std::span<const double> ticks = h.tick_times_s();
  const std::size_t n = std::min(ticks.size(), kRecentTicks);
  s.recent_tick_s.assign(ticks.end() - static_cast<std::ptrdiff_t>(n), ticks.end());
  // The controllers tick in the order they were added, once each a frame.
  for (std::size_t i = 0; i < ours.size(); ++i) {
    s.teams[i].tick_s = ticks.size() >= ours.size() ? ticks[ticks.size() - ours.size() + i] : 0.0;
  }
}

void fill_snapshot(const Controller& c, double now_s, std::span<const float> recent_tick_s,
                   ViewSnapshot& s) {
  const world::World& w = c.world();
  const bool flipped = c.flipped();
  s.t_s = now_s;
  s.field = w.field;
  s.robot_radius_m = c.config().robot.radius_m;
  s.ball_valid = w.ball.valid;
  s.ball_m = to_vision(w.ball.pos_m, flipped);
  s.ball_height_m = w.ball.height_m;
  const TeamColor us = c.color();
  s.robots.resize(w.us.size() + w.them.size());
  std::size_t n = 0;
  for (const auto* team : {&w.us, &w.them}) {
    const TeamColor color = team == &w.us ? us : opponent(us);
    for (const world::RobotState& r : *team) {
      s.robots[n++] = {.team = color,
                       .id = r.id,
                       .pose = {to_vision(r.pose.pos_m, flipped),
                                flipped ? r.pose.theta_rad + std::numbers::pi : r.pose.theta_rad}};
    }
  }
  s.teams.resize(1);
  fill_team(c, s.teams[0]);
  s.teams[0].tick_s = recent_tick_s.empty() ? 0.0 : recent_tick_s.back();
  const world::GameState& g = w.game;
  s.command = g.last_command;
  s.stage = g.stage;
  s.stage_time_left_s = 0.0;  // the world model does not keep it
  s.score_blue = us == TeamColor::kBlue ? g.our_score : g.their_score;
  s.score_yellow = us == TeamColor::kBlue ? g.their_score : g.our_score;
  const std::size_t k = std::min(recent_tick_s.size(), kRecentTicks);
  s.recent_tick_s.assign(recent_tick_s.end() - static_cast<std::ptrdiff_t>(k), recent_tick_s.end());
}

void fill_snapshot(const LogMoment& m, ViewSnapshot& s) {
  s.t_s = m.t_s;
  s.field = m.field;
  s.ball_valid = m.ball_m.has_value();
  s.ball_m = m.ball_m.value_or(Vec2{0.0, 0.0});
  s.ball_height_m = 0.0;  // a log's vision puts every ball on the floor
  s.robots.resize(m.robots.size());
  for (std::size_t i = 0; i < m.robots.size(); ++i) {
    const SeenRobot& r = m.robots[i];
    s.robots[i] = {.team = r.team, .id = r.id, .pose = {r.pos_m, r.theta_rad}};
  }
  std::size_t n = 0;
  for (const TeamColor color : {TeamColor::kBlue, TeamColor::kYellow}) {
    const std::optional<RecordedFrame>& f = m.team(color);
    if (!f) continue;
    if (s.teams.size() <= n) s.teams.resize(n + 1);
    ViewTeam& t = s.teams[n++];
    t.color = color;
    t.play = f->play;
    t.step = f->step;
    t.phase = f->game_phase;
    t.vision_stale = f->vision_stale;
    t.defends_positive_x = f->defends_positive_x;
    t.predicates = f->predicates;
    t.tick_s = f->tick_s;
    t.robots.resize(f->us.size());
    for (std::size_t i = 0; i < f->us.size(); ++i) {
      const RecordedRobot& r = f->us[i];
      ViewPlan& plan = t.robots[i];
      plan.id = r.id;
      plan.tactic = r.tactic;
      plan.role_index = r.role_index;
      if (r.tactic.empty()) {
        plan.target_m.reset();
      } else {
        plan.target_m = f->to_vision(r.target_m);
      }
      plan.path_m.resize(r.path_m.size());
      std::transform(r.path_m.begin(), r.path_m.end(), plan.path_m.begin(),
                     [&f](const Vec2& p) { return f->to_vision(p); });
    }
  }
  s.teams.resize(n);
  if (m.referee) {
    s.command = m.referee->command;
    s.stage = m.referee->stage;
    s.stage_time_left_s = m.referee->stage_time_left_s;
    s.score_blue = m.referee->score_blue;
    s.score_yellow = m.referee->score_yellow;
  }
  for (const ViewTeam& t : s.teams) {
    if (s.recent_tick_s.size() >= kRecentTicks) {
      s.recent_tick_s.erase(s.recent_tick_s.begin());
    }
    s.recent_tick_s.push_back(t.tick_s);
  }
}

namespace {

// One robot's plan in a team's `robots` (web/view/README.md).
nlohmann::json plan_json(const ViewPlan& p) {
  nlohmann::json path = nlohmann::json::array();
  for (const Vec2& q : p.path_m) path.push_back(point_mm(q));
  nlohmann::json plan = {{"id", p.id},
                         {"tactic", p.tactic},
                         {"params", p.params},
                         {"role", p.role_index},
                         {"target", p.target_m ? point_mm(*p.target_m) : nlohmann::json()},
                         {"path", path},
                         {"job", p.job},
                         {"opportunist", p.opportunist},
                         {"held", p.held},
                         {"status", p.status},
                         {"plan", p.plan},
                         {"vel", p.vel_mps ? point_mm(*p.vel_mps) : nlohmann::json()},
                         {"angular", std::round(p.angular_radps * 100.0) / 100.0}};
  if (p.command) {
    const ViewCommand& c = *p.command;
    plan["command"] = {{"vel", point_mm(c.vel_robot_mps)},
                       {"angular", std::round(c.angular_radps * 100.0) / 100.0},
                       {"kick", std::round(c.kick_speed_mps * 100.0) / 100.0},
                       {"chip", c.chip},
                       {"dribbler", std::round(c.dribbler * 100.0) / 100.0},
                       {"halt", c.halt}};
  } else {
    plan["command"] = nullptr;
  }
  return plan;
}

// One team of the snapshot's `teams` (web/view/README.md).
nlohmann::json team_json(const ViewTeam& t) {
  nlohmann::json plans = nlohmann::json::array();
  for (const ViewPlan& p : t.robots) plans.push_back(plan_json(p));
  nlohmann::json weights = nlohmann::json::array();
  for (const ViewWeight& w : t.weights) {
    weights.push_back({{"play", w.play}, {"weight", std::round(w.weight * 1e4) / 1e4}});
  }
  nlohmann::json predicates = nlohmann::json::array();
  for (std::size_t i = 0; i < world::kPredicates.size() && i < 32; ++i) {
    if ((t.predicates & (1u << i)) != 0) predicates.push_back(world::kPredicates[i].name);
  }
  return {
      {"color", to_string(t.color)},
      {"play", t.play},
      {"step", t.step},
      {"phase", t.phase},
      {"vision_stale", t.vision_stale},
      {"defends_positive_x", t.defends_positive_x},
      {"predicates", predicates},
      {"tick_ms", t.tick_s * 1e3},
      {"play_elapsed_s", std::round(t.play_elapsed_s * 100.0) / 100.0},
      {"vision_age_ms", t.vision_age_s ? nlohmann::json(*t.vision_age_s * 1e3) : nlohmann::json()},
      {"weights", weights},
      {"robots", plans}};
}

}  // namespace

std::string to_json(const ViewSnapshot& s) {
  nlohmann::json robots = nlohmann::json::array();
  for (const ViewRobot& r : s.robots) {
    robots.push_back({{"team", to_string(r.team)},
                      {"id", r.id},
                      {"x", mm(r.pose.pos_m.x())},
                      {"y", mm(r.pose.pos_m.y())},
                      {"theta", std::round(r.pose.theta_rad * 1000.0) / 1000.0}});
  }
  nlohmann::json teams = nlohmann::json::array();
  for (const ViewTeam& t : s.teams) teams.push_back(team_json(t));
  std::vector<double> ticks = s.recent_tick_s;
  const double p50_ms = 1e3 * quantile(ticks, 0.5);
  const double p99_ms = 1e3 * quantile(ticks, 0.99);
  const FieldGeometry& f = s.field;
  nlohmann::json j = {
      {"frame", s.frame},
      {"t_s", std::round(s.t_s * 1000.0) / 1000.0},
      {"field",
       {{"name", f.name},
        {"length", mm(f.length_m)},
        {"width", mm(f.width_m)},
        {"goal_width", mm(f.goal_width_m)},
        {"goal_depth", mm(f.goal_depth_m)},
        {"defense_depth", mm(f.defense_depth_m)},
        {"defense_width", mm(f.defense_width_m)},
        {"boundary", mm(f.boundary_width_m)},
        {"center_circle_radius", mm(f.center_circle_radius_m)},
        {"penalty_mark_distance", mm(f.penalty_mark_distance_m)},
        {"robot_radius", mm(s.robot_radius_m)},
        {"ball_radius", mm(s.ball_radius_m)}}},
      {"ball", s.ball_valid ? point_mm(s.ball_m) : nlohmann::json()},
      {"ball_height", mm(s.ball_height_m)},
      {"robots", robots},
      {"teams", teams},
      {"referee",
       {{"command", to_string(s.command)},
        {"stage", to_string(s.stage)},
        {"stage_time_left_s", std::round(s.stage_time_left_s * 100.0) / 100.0}}},
      {"score", {{"blue", s.score_blue}, {"yellow", s.score_yellow}}},
      {"match_over", s.match_over},
      {"speed_x", s.speed_x},
      {"sim_control", s.sim_control},
      {"timing", {{"tick_p50_ms", p50_ms}, {"tick_p99_ms", p99_ms}, {"ticks", ticks.size()}}},
  };
  if (s.replay.active) {
    j["replay"] = {{"duration_s", s.replay.duration_s},
                   {"playing", s.replay.playing},
                   {"speed_x", s.replay.speed_x}};
  } else {
    j["replay"] = nullptr;
  }
  return j.dump();
}

}  // namespace playmaker::app::view
