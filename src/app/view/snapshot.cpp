#include "view/snapshot.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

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

void fill_team(const Controller& c, ViewTeam& t) {
  const TickTrace& trace = c.trace();
  const world::World& w = c.world();
  const bool flipped = c.flipped();
  t.color = c.color();
  t.play = trace.play;
  t.step = trace.step;
  t.phase = world::to_string(w.game.phase);
  t.vision_stale = trace.vision_stale;
  t.defends_positive_x = flipped;
  t.predicates = 0;
  for (std::size_t i = 0; i < world::kPredicates.size() && i < 32; ++i) {
    const world::PredicateInfo& p = world::kPredicates[i];
    if (p.arg == world::PredicateArg::kNone && world::evaluate(p.predicate, w)) {
      t.predicates |= 1u << i;
    }
  }
  t.robots.resize(trace.robots.size());
  for (std::size_t i = 0; i < trace.robots.size(); ++i) {
    const RobotTrace& rt = trace.robots[i];
    ViewPlan& plan = t.robots[i];
    plan.id = rt.id;
    plan.tactic = rt.tactic;
    plan.role_index = rt.role_index;
    if (rt.intent.mode == tactics::Intent::Mode::kPosition) {
      plan.target_m = to_vision(rt.intent.target.pos_m, flipped);
    } else {
      plan.target_m.reset();
    }
    plan.path_m.resize(rt.path_m.size());
    std::transform(rt.path_m.begin(), rt.path_m.end(), plan.path_m.begin(),
                   [flipped](const Vec2& p) { return to_vision(p, flipped); });
  }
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

void fill_snapshot(const Harness& h, std::span<const TeamColor> ours, ViewSnapshot& s) {
  const sim::Simulator& sim = h.sim();
  const sim::TruthState truth = sim.truth();
  s.t_s = truth.t_s;
  s.field = sim.field();
  s.robot_radius_m = h.config().robot.radius_m;
  s.ball_radius_m = sim.config().ball.radius_m;
  s.ball_valid = true;
  s.ball_m = truth.ball.pos_m;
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

void fill_snapshot(const LogMoment& m, ViewSnapshot& s) {
  s.t_s = m.t_s;
  s.field = m.field;
  s.ball_valid = m.ball_m.has_value();
  s.ball_m = m.ball_m.value_or(Vec2{0.0, 0.0});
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
  for (const ViewTeam& t : s.teams) {
    nlohmann::json plans = nlohmann::json::array();
    for (const ViewPlan& p : t.robots) {
      nlohmann::json path = nlohmann::json::array();
      for (const Vec2& q : p.path_m) path.push_back(point_mm(q));
      plans.push_back({{"id", p.id},
                       {"tactic", p.tactic},
                       {"role", p.role_index},
                       {"target", p.target_m ? point_mm(*p.target_m) : nlohmann::json()},
                       {"path", path}});
    }
    nlohmann::json predicates = nlohmann::json::array();
    for (std::size_t i = 0; i < world::kPredicates.size() && i < 32; ++i) {
      if ((t.predicates & (1u << i)) != 0) predicates.push_back(world::kPredicates[i].name);
    }
    teams.push_back({{"color", to_string(t.color)},
                     {"play", t.play},
                     {"step", t.step},
                     {"phase", t.phase},
                     {"vision_stale", t.vision_stale},
                     {"defends_positive_x", t.defends_positive_x},
                     {"predicates", predicates},
                     {"tick_ms", t.tick_s * 1e3},
                     {"robots", plans}});
  }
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
      {"robots", robots},
      {"teams", teams},
      {"referee",
       {{"command", to_string(s.command)},
        {"stage", to_string(s.stage)},
        {"stage_time_left_s", std::round(s.stage_time_left_s * 100.0) / 100.0}}},
      {"score", {{"blue", s.score_blue}, {"yellow", s.score_yellow}}},
      {"match_over", s.match_over},
      {"speed_x", s.speed_x},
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
