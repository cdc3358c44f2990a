#include "playmaker/sim/scenario.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "playmaker/sim/simulator.h"

namespace playmaker::sim {
namespace {

constexpr double kDegToRad = kPi / 180.0;

void read_team(config::Node& n, TeamColor& team) {
  n.get_enum("team", team, {{"blue", TeamColor::kBlue}, {"yellow", TeamColor::kYellow}});
}

ScenarioRobot read_robot(config::Node& n) {
  ScenarioRobot r;
  if (!n.has("team")) throw n.error("team", "missing required key 'team'");
  read_team(n, r.team);
  if (!n.has("id")) throw n.error("id", "missing required key 'id'");
  n.get("id", r.id, 0, 15);
  n.require("pos_m", r.pose.pos_m);
  if (n.has("theta_deg") && n.has("theta_rad"))
    throw n.error("theta_rad", "give theta_deg or theta_rad, not both");
  double theta_deg = 0.0;
  n.get("theta_deg", theta_deg, -720.0, 720.0);
  r.pose.theta_rad = theta_deg * kDegToRad;
  n.get("theta_rad", r.pose.theta_rad, -4.0 * kPi, 4.0 * kPi);
  n.finish();
  return r;
}

ScenarioCommand read_command(config::Node& n, double duration_s) {
  ScenarioCommand c;
  n.require("t_s", c.t_s);
  if (c.t_s < 0.0 || c.t_s > duration_s)
    throw n.error("t_s", fmt::format("{} is outside the scenario's 0..{} s", c.t_s, duration_s));
  if (!n.has("team")) throw n.error("team", "missing required key 'team'");
  read_team(n, c.team);
  if (!n.has("id")) throw n.error("id", "missing required key 'id'");
  n.get("id", c.command.id, 0, 15);
  n.get("vel_robot_mps", c.command.vel_robot_mps);
  n.get("angular_radps", c.command.angular_radps, -100.0, 100.0);
  n.get("kick_speed_mps", c.command.kick_speed_mps, 0.0, 20.0);
  n.get("chip", c.command.chip);
  n.get("dribbler", c.command.dribbler, 0.0, 1.0);
  n.finish();
  return c;
}

Scenario read_scenario(config::Node& n) {
  Scenario s;
  s.source_file = n.file();
  // Scenarios start in play; their own `sim.referee` may say otherwise.
  s.sim.referee.start_with_kickoff = false;
  n.get("name", s.name);
  n.get("description", s.description);
  n.require("duration_s", s.duration_s);
  if (s.duration_s <= 0.0 || s.duration_s > 3600.0)
    throw n.error("duration_s", fmt::format("{} is out of range (0, 3600]", s.duration_s));
  if (n.has("seed")) {
    int seed = 0;
    n.get("seed", seed, 0, 2147483647);
    s.seed = static_cast<std::uint64_t>(seed);
  }
  if (auto f = n.child("field")) read(*f, s.field);
  if (auto r = n.child("robot")) read(*r, s.robot);
  if (auto c = n.child("sim")) read(*c, s.sim);
  if (auto b = n.child("ball")) {
    b->require("pos_m", s.ball.pos_m);
    b->get("vel_mps", s.ball.vel_mps);
    b->finish();
  }
  for (config::Node& r : n.children("robots")) {
    ScenarioRobot robot = read_robot(r);
    for (const ScenarioRobot& other : s.robots)
      if (other.team == robot.team && other.id == robot.id)
        throw r.error("id",
                      fmt::format("{} robot {} is listed twice", to_string(robot.team), robot.id));
    s.robots.push_back(robot);
  }
  for (config::Node& c : n.children("commands")) {
    ScenarioCommand command = read_command(c, s.duration_s);
    const bool known = std::any_of(s.robots.begin(), s.robots.end(), [&](const ScenarioRobot& r) {
      return r.team == command.team && r.id == command.command.id;
    });
    if (!known)
      throw c.error("id", fmt::format("no {} robot {} in robots", to_string(command.team),
                                      command.command.id));
    s.commands.push_back(command);
  }
  std::stable_sort(
      s.commands.begin(), s.commands.end(),
      [](const ScenarioCommand& a, const ScenarioCommand& b) { return a.t_s < b.t_s; });
  if (auto e = n.child("expect")) {
    if (e->has("goals_blue")) {
      int g = 0;
      e->get("goals_blue", g, 0, 1000);
      s.expect.goals_blue = g;
    }
    if (e->has("goals_yellow")) {
      int g = 0;
      e->get("goals_yellow", g, 0, 1000);
      s.expect.goals_yellow = g;
    }
    if (e->has("ball_final_pos_m")) {
      Vec2 p(0.0, 0.0);
      e->get("ball_final_pos_m", p);
      s.expect.ball_final_pos_m = p;
    }
    e->get("ball_final_tolerance_m", s.expect.ball_final_tolerance_m, 0.0, 100.0);
    e->finish();
  }
  n.finish();
  return s;
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& path) {
  config::Node n = config::Node::load_file(path);
  return read_scenario(n);
}

Scenario parse_scenario(std::string_view text, std::string name) {
  config::Node n = config::Node::load_string(text, std::move(name));
  return read_scenario(n);
}

int ScenarioResult::goals_of(TeamColor team) const {
  return static_cast<int>(std::count_if(goals.begin(), goals.end(),
                                        [&](const GoalEvent& g) { return g.scored_by == team; }));
}

ScenarioResult run_scenario(const Scenario& scenario, std::uint64_t seed, bool record_tracks) {
  Simulator sim(scenario.sim, scenario.field, scenario.robot, seed);
  for (const ScenarioRobot& r : scenario.robots) sim.add_robot(r.team, r.id, r.pose);
  sim.place_ball(scenario.ball.pos_m, scenario.ball.vel_mps);

  ScenarioResult result;
  result.name = scenario.name;
  result.seed = seed;
  if (record_tracks) result.tracks.push_back(sim.truth());
  // Each robot's current command; a robot without one brakes to a stop.
  std::map<std::pair<TeamColor, int>, RobotCommand> current;
  std::size_t next = 0;
  const auto frames = static_cast<std::uint64_t>(
      std::llround(scenario.duration_s / scenario.sim.physics.frame_dt_s));
  for (std::uint64_t frame = 0; frame < frames; ++frame) {
    // Commands due by this frame's start (a tolerance for the sum of frame steps).
    bool changed = frame == 0;
    while (next < scenario.commands.size() && scenario.commands[next].t_s <= sim.time_s() + 1e-9) {
      const ScenarioCommand& c = scenario.commands[next++];
      current[{c.team, c.command.id}] = c.command;
      changed = true;
    }
    if (changed) {
      for (const TeamColor team : {TeamColor::kBlue, TeamColor::kYellow}) {
        TeamCommands t{team, sim.time_s(), {}};
        for (const auto& [key, command] : current)
          if (key.first == team) t.robots.push_back(command);
        sim.set_commands(t);
      }
    }
    sim.step();
    (void)sim.take_detections();
    for (RefereeMessage& m : sim.take_referee_messages())
      result.referee_messages.push_back(std::move(m));
    if (record_tracks) result.tracks.push_back(sim.truth());
  }
  result.frames = frames;
  result.goals = sim.goals();
  result.final_state = sim.truth();

  const ScenarioExpect& e = scenario.expect;
  if (e.goals_blue && result.goals_of(TeamColor::kBlue) != *e.goals_blue)
    result.failed_expectations.push_back(fmt::format(
        "expected {} blue goals, saw {}", *e.goals_blue, result.goals_of(TeamColor::kBlue)));
  if (e.goals_yellow && result.goals_of(TeamColor::kYellow) != *e.goals_yellow)
    result.failed_expectations.push_back(fmt::format(
        "expected {} yellow goals, saw {}", *e.goals_yellow, result.goals_of(TeamColor::kYellow)));
  if (e.ball_final_pos_m) {
    const Vec2 p = result.final_state.ball.pos_m;
    const double d = (p - *e.ball_final_pos_m).norm();
    if (d > e.ball_final_tolerance_m)
      result.failed_expectations.push_back(
          fmt::format("expected the ball within {} m of ({:.3f}, {:.3f}), it ended at ({:.3f}, "
                      "{:.3f}), {:.3f} m away",
                      e.ball_final_tolerance_m, e.ball_final_pos_m->x(), e.ball_final_pos_m->y(),
                      p.x(), p.y(), d));
  }
  return result;
}

namespace {

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_robot(const RobotTruth& r) {
  return fmt::format(
      R"({{"team":"{}","id":{},"pos_m":[{:.4f},{:.4f}],"theta_rad":{:.4f},"vel_mps":[{:.4f},{:.4f}],"angular_radps":{:.4f},"has_ball":{}}})",
      to_string(r.team), r.id, r.pose.pos_m.x(), r.pose.pos_m.y(), r.pose.theta_rad, r.vel_mps.x(),
      r.vel_mps.y(), r.angular_radps, r.has_ball);
}

std::string json_ball(const BallTruth& b) {
  return fmt::format(R"({{"pos_m":[{:.4f},{:.4f}],"vel_mps":[{:.4f},{:.4f}]}})", b.pos_m.x(),
                     b.pos_m.y(), b.vel_mps.x(), b.vel_mps.y());
}

}  // namespace

std::string format_json(const ScenarioResult& r, bool tracks) {
  std::string out = fmt::format(R"({{"scenario":{},"seed":{},"frames":{},"duration_s":{:.4f},)",
                                json_string(r.name), r.seed, r.frames, r.final_state.t_s);
  out += R"("goals":[)";
  for (std::size_t i = 0; i < r.goals.size(); ++i) {
    out += fmt::format(R"({}{{"team":"{}","t_s":{:.4f},"goal":"{}"}})", i ? "," : "",
                       to_string(r.goals[i].scored_by), r.goals[i].t_s,
                       r.goals[i].in_positive_x_goal ? "+x" : "-x");
  }
  out += fmt::format(R"(],"score":{{"blue":{},"yellow":{}}},"referee":[)",
                     r.goals_of(TeamColor::kBlue), r.goals_of(TeamColor::kYellow));
  for (std::size_t i = 0; i < r.referee_messages.size(); ++i) {
    const RefereeMessage& m = r.referee_messages[i];
    out += fmt::format(R"({}{{"t_s":{:.4f},"command":"{}","stage":"{}"}})", i ? "," : "", m.t_s,
                       to_string(m.command), to_string(m.stage));
  }
  out += R"(],"final":{"ball":)" + json_ball(r.final_state.ball) + R"(,"robots":[)";
  for (std::size_t i = 0; i < r.final_state.robots.size(); ++i)
    out += (i ? "," : "") + json_robot(r.final_state.robots[i]);
  out += fmt::format(R"(]}},"expectations_met":{},"failed_expectations":[)", r.expectations_met());
  for (std::size_t i = 0; i < r.failed_expectations.size(); ++i)
    out += (i ? "," : "") + json_string(r.failed_expectations[i]);
  out += "]";
  if (tracks) {
    out += R"(,"tracks":[)";
    for (std::size_t i = 0; i < r.tracks.size(); ++i) {
      const TruthState& t = r.tracks[i];
      out += fmt::format(R"({}{{"t_s":{:.4f},"ball":[{:.4f},{:.4f}],"robots":[)", i ? "," : "",
                         t.t_s, t.ball.pos_m.x(), t.ball.pos_m.y());
      for (std::size_t k = 0; k < t.robots.size(); ++k) {
        const RobotTruth& rb = t.robots[k];
        out += fmt::format(R"({}["{}",{},{:.4f},{:.4f},{:.4f}])", k ? "," : "", to_string(rb.team),
                           rb.id, rb.pose.pos_m.x(), rb.pose.pos_m.y(), rb.pose.theta_rad);
      }
      out += "]}";
    }
    out += "]";
  }
  return out + "}\n";
}

std::string format_text(const ScenarioResult& r, bool tracks) {
  std::string out = fmt::format("scenario {} (seed {}): {} frames, {:.2f} s\n", r.name, r.seed,
                                r.frames, r.final_state.t_s);
  for (const GoalEvent& g : r.goals)
    out += fmt::format("  goal for {} at {:.3f} s (the {} goal)\n", to_string(g.scored_by), g.t_s,
                       g.in_positive_x_goal ? "+x" : "-x");
  out += fmt::format("  score: blue {}, yellow {}\n", r.goals_of(TeamColor::kBlue),
                     r.goals_of(TeamColor::kYellow));
  for (const RefereeMessage& m : r.referee_messages)
    out += fmt::format("  referee {:.3f} s: {}\n", m.t_s, to_string(m.command));
  const BallTruth& b = r.final_state.ball;
  out += fmt::format("  ball at ({:.3f}, {:.3f}) m, moving ({:.3f}, {:.3f}) m/s\n", b.pos_m.x(),
                     b.pos_m.y(), b.vel_mps.x(), b.vel_mps.y());
  for (const RobotTruth& rb : r.final_state.robots)
    out += fmt::format("  {} {} at ({:.3f}, {:.3f}) m, {:.1f} deg{}\n", to_string(rb.team), rb.id,
                       rb.pose.pos_m.x(), rb.pose.pos_m.y(), rb.pose.theta_rad * 180.0 / kPi,
                       rb.has_ball ? ", holding the ball" : "");
  if (tracks) {
    out += "  tracks: t_s ball_x ball_y then team id x y theta_rad per robot\n";
    for (const TruthState& t : r.tracks) {
      out += fmt::format("  {:.4f} {:.4f} {:.4f}", t.t_s, t.ball.pos_m.x(), t.ball.pos_m.y());
      for (const RobotTruth& rb : t.robots)
        out += fmt::format("  {} {} {:.4f} {:.4f} {:.4f}", to_string(rb.team), rb.id,
                           rb.pose.pos_m.x(), rb.pose.pos_m.y(), rb.pose.theta_rad);
      out += "\n";
    }
  }
  for (const std::string& f : r.failed_expectations) out += "  FAILED: " + f + "\n";
  return out;
}

}  // namespace playmaker::sim
