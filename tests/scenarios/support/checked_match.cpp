#include "support/checked_match.h"

#include <fmt/format.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <thread>

#include "harness.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {

namespace {

// PLAYMAKER_SCENARIO_TRACE="SEED blue|yellow ID FROM_S TO_S": one robot's truth, our world
// model's estimate of its velocity, its command and its tactic every frame of that window of
// match SEED, on stderr (what found the spin that took the brake's grip, area_brake_test.cpp).
struct TraceRequest {
  std::uint64_t seed = 0;
  bool blue = true;
  int id = -1;
  double from_s = 0.0, to_s = 0.0;
};

std::optional<TraceRequest> trace_request() {
  const char* env = std::getenv("PLAYMAKER_SCENARIO_TRACE");
  if (!env) return std::nullopt;
  unsigned long long seed = 0;
  char team[16] = {};
  TraceRequest t;
  if (std::sscanf(env, "%llu %15s %d %lf %lf", &seed, team, &t.id, &t.from_s, &t.to_s) != 5)
    return std::nullopt;
  t.seed = seed;
  t.blue = team[0] == 'b';
  return t;
}

void print_trace_line(const app::Harness& h, double t_s, const sim::RobotTruth& r,
                      const std::string& tactic) {
  const app::Controller& c = h.controller(r.team);
  Vec2 est(0.0, 0.0), cmd(0.0, 0.0);
  for (const auto& u : c.world().us)
    if (u.id == r.id) est = c.flipped() ? Vec2(-u.vel_mps) : u.vel_mps;  // to the field frame
  for (const auto& k : c.commands().robots)
    if (k.id == r.id) cmd = rotate(k.vel_robot_mps, r.pose.theta_rad);  // at the frame's end
  std::fprintf(stderr,
               "%.3f s: pos (%.3f, %.3f) vel (%.2f, %.2f) estimated (%.2f, %.2f) command about "
               "(%.2f, %.2f) turning %.1f rad/s, %s\n",
               t_s, r.pose.pos_m.x(), r.pose.pos_m.y(), r.vel_mps.x(), r.vel_mps.y(), est.x(),
               est.y(), cmd.x(), cmd.y(), r.angular_radps, tactic.c_str());
}

}  // namespace

CheckedMatch run_checked_match(const app::AppConfig& config, const std::string& blue_playbook,
                               const std::string& yellow_playbook, std::uint64_t seed,
                               double duration_s) {
  // The configuration's team size: 5 in 2002, 6 in Division B, 11 in Division A.
  const int kRobots = static_cast<int>(config.team.robot_ids.size());
  app::Harness h(config, {.seed = seed, .referee = true});
  app::place_match_formation(h, kRobots);
  const app::SimTeam blue = app::match_team(h, TeamColor::kBlue, kRobots);
  const app::SimTeam yellow = app::match_team(h, TeamColor::kYellow, kRobots);
  h.add_team(blue, playbook_from_file(blue_playbook));
  h.add_team(yellow, playbook_from_file(yellow_playbook));
  const sim::Simulator& sim = h.sim();
  const int goalie = blue.goalie_id;

  const FieldGeometry& f = config.field;
  const Rect negative_area = f.our_defense_area();
  const Rect positive_area = f.their_defense_area();
  CheckedMatch m;
  const std::optional<TraceRequest> trace = trace_request();
  auto tactic_of = [&](TeamColor team, int id) -> std::string {
    for (const auto& rt : h.controller(team).trace().robots)
      if (rt.id == id)
        return fmt::format("{} target ({:.2f}, {:.2f}) waypoint ({:.2f}, {:.2f}) plan {}",
                           rt.tactic, rt.intent.target.pos_m.x(), rt.intent.target.pos_m.y(),
                           rt.waypoint_m.x(), rt.waypoint_m.y(), static_cast<int>(rt.plan));
    return "?";
  };
  auto note = [&](const std::string& what) {
    if (m.first_violation.empty()) m.first_violation = what;
    if (std::getenv("PLAYMAKER_SCENARIO_VERBOSE")) std::fprintf(stderr, "%s\n", what.c_str());
  };
  // Per robot (blue ids, then yellow): the last velocity seen and the last time it was pushed.
  const double push_dv = kPushAccelFactor * config.robot.max_accel_mps2;
  std::vector<Vec2> last_vel(static_cast<std::size_t>(2 * kRobots), Vec2::Zero());
  std::vector<double> pushed_at(static_cast<std::size_t>(2 * kRobots), -1e9);
  double last_t = 0.0;
  while (!sim.match_over() && (duration_s <= 0.0 || sim.time_s() < duration_s)) {
    h.step();
    // The ends change at half time (the simulator carries the robots over).
    const bool blue_positive_now =
        sim.referee().blue_on_positive_half.value_or(blue.defends_positive_x);
    const sim::TruthState truth = sim.truth();
    const double dt = truth.t_s - last_t;
    last_t = truth.t_s;
    for (const auto& r : truth.robots) {
      const bool is_blue = r.team == TeamColor::kBlue;
      if (trace && trace->seed == seed && trace->id == r.id && trace->blue == is_blue &&
          truth.t_s >= trace->from_s && truth.t_s <= trace->to_s)
        print_trace_line(h, truth.t_s, r, tactic_of(r.team, r.id));
      const bool positive = is_blue ? blue_positive_now : !blue_positive_now;
      const Rect& own = positive ? positive_area : negative_area;
      const bool inside = own.contains(r.pose.pos_m);
      const std::size_t slot = static_cast<std::size_t>((is_blue ? 0 : kRobots) + r.id);
      if (slot < last_vel.size()) {
        if (dt > 0.0 && (r.vel_mps - last_vel[slot]).norm() > push_dv * dt)
          pushed_at[slot] = truth.t_s;
        last_vel[slot] = r.vel_mps;
      }
      const bool pushed = slot < pushed_at.size() && truth.t_s - pushed_at[slot] <= kPushedForS;
      if (r.id == goalie && !inside && own.grown(kGoaliePushedM).contains(r.pose.pos_m)) {
        ++m.goalie_pushed_frames;
      } else if (r.id == goalie && !inside) {
        ++(is_blue ? m.goalie_outside_frames_blue : m.goalie_outside_frames_yellow);
        note(fmt::format("{:.2f} s: {} goalie ({}) outside at ({:.3f}, {:.3f}), referee {}",
                         truth.t_s, to_string(r.team), tactic_of(r.team, r.id), r.pose.pos_m.x(),
                         r.pose.pos_m.y(), to_string(sim.referee().command)));
      } else if (r.id != goalie && inside && pushed) {
        ++m.field_pushed_in_frames;
      } else if (r.id != goalie && inside) {
        ++(is_blue ? m.field_in_own_area_frames_blue : m.field_in_own_area_frames_yellow);
        // The nearest other robot: a crowd at the area's line pushes bodies across it.
        const sim::RobotTruth* near = nullptr;
        for (const auto& o : truth.robots)
          if ((o.team != r.team || o.id != r.id) &&
              (!near ||
               (o.pose.pos_m - r.pose.pos_m).norm() < (near->pose.pos_m - r.pose.pos_m).norm()))
            near = &o;
        note(fmt::format(
            "{:.2f} s: {} robot {} ({}) inside its defense area at ({:.3f}, {:.3f}) moving "
            "({:.2f}, {:.2f}), nearest {} {} at {:.3f} m, referee {}",
            truth.t_s, to_string(r.team), r.id, tactic_of(r.team, r.id), r.pose.pos_m.x(),
            r.pose.pos_m.y(), r.vel_mps.x(), r.vel_mps.y(), near ? to_string(near->team) : "-",
            near ? near->id : -1, near ? (near->pose.pos_m - r.pose.pos_m).norm() : 0.0,
            to_string(sim.referee().command)));
      }
    }
  }
  m.score_blue = sim.referee().score_blue;
  m.score_yellow = sim.referee().score_yellow;
  m.sim_seconds = sim.time_s();
  m.safety = h.safety();
  m.rules = h.rules();
  m.lost_commands = sim.lost_commands();
  return m;
}

std::vector<CheckedMatch> run_checked_matches(const app::AppConfig& config, const std::string& ours,
                                              const std::string& theirs, int matches) {
  std::vector<CheckedMatch> results(static_cast<std::size_t>(matches));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < matches; i = next++) {
      const bool ours_blue = i % 2 == 0;
      results[static_cast<std::size_t>(i)] =
          run_checked_match(config, ours_blue ? ours : theirs, ours_blue ? theirs : ours,
                            static_cast<std::uint64_t>(i + 1));
    }
  };
  std::thread second(worker);
  worker();
  second.join();
  return results;
}

}  // namespace playmaker::scenarios
