#pragma once
// Helpers for the exec tests: worlds built by hand, plays parsed from inline text with the real
// parser, and ScriptedTactic.
//
// ScriptedTactic is a TEST tactic implementing the Tactic interface with a status and a cost the
// test controls (busy from frame N, succeeding on frame N, a cost that alternates). The rules that
// depend only on what real tactics do (priority order, switching, opportunism, termination) are
// tested with the real tactics of src/tactics through tactics::make_tactic; ScriptedTactic stands
// in only where a test must dictate a status or cost that a real tactic would reach only by
// simulating the robots.

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "playmaker/exec/play_executor.h"
#include "playmaker/play/parser.h"
#include "playmaker/tactics/tactic.h"
#include "playmaker/tactics/tactics_config.h"
#include "playmaker/world/world.h"

namespace playmaker::exec::testing {

struct Script {
  bool active = false;
  // Cost of `robot` (default: its distance to the origin at 1 m/s).
  std::function<double(const world::World&, const world::RobotState&)> cost;
  // Status on the n-th run of an instance (n from 0); default: in progress.
  std::function<tactics::Status(int n, const world::RobotState&)> status;
  // Instances made, over all instances of this script (for identity checks).
  int* made = nullptr;
  // estimated_time_s calls, over all instances.
  int* estimates = nullptr;
};

class ScriptedTactic final : public tactics::Tactic {
 public:
  ScriptedTactic(std::string name, Script script) : name_(std::move(name)), s_(std::move(script)) {
    if (s_.made) ++*s_.made;
  }
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] bool active() const override { return s_.active; }
  [[nodiscard]] double estimated_time_s(const tactics::Context& ctx,
                                        const world::RobotState& robot) const override {
    if (s_.estimates) ++*s_.estimates;
    return s_.cost ? s_.cost(ctx.world, robot) : robot.pose.pos_m.norm();
  }
  [[nodiscard]] tactics::Result run(const tactics::Context&,
                                    const world::RobotState& robot) override {
    tactics::Result r;
    r.intent.mode = tactics::Intent::Mode::kPosition;
    r.intent.target = robot.pose;
    r.status = s_.status ? s_.status(runs_, robot) : tactics::Status::kInProgress;
    ++runs_;
    return r;
  }
  [[nodiscard]] std::unique_ptr<tactics::Tactic> clone() const override {
    return std::make_unique<ScriptedTactic>(name_, s_);
  }
  [[nodiscard]] int runs() const { return runs_; }

 private:
  std::string name_;
  Script s_;
  int runs_ = 0;
};

// A factory that makes a ScriptedTactic for every call whose name has a script and the real
// tactic otherwise.
inline TacticFactory scripted_factory(const std::map<std::string, Script>* scripts) {
  return [scripts](const play::TacticCall& call) -> std::unique_ptr<tactics::Tactic> {
    if (const auto it = scripts->find(call.name); it != scripts->end())
      return std::make_unique<ScriptedTactic>(call.name, it->second);
    return tactics::make_tactic(call);
  };
}
inline TacticFactory real_factory() {
  return [](const play::TacticCall& call) { return tactics::make_tactic(call); };
}

inline play::Play parse(const std::string& text) {
  auto r = play::parse_play(text, "test.ply");
  std::string diags;
  for (const auto& d : r.diagnostics) diags += d.to_string() + "\n";
  EXPECT_TRUE(r.ok()) << diags;
  return r.value.value_or(play::Play{});
}

inline world::RobotState robot(int id, double x_m, double y_m, double theta_rad = 0.0) {
  world::RobotState r;
  r.id = id;
  r.pose.pos_m = {x_m, y_m};
  r.pose.theta_rad = theta_rad;
  r.visible = true;
  return r;
}

// The 2002 field, the game running, us in offense, the ball at the centre; robots 0..n-1 at
// (-0.2*(i+1), 0.5), and the goalie (id 4) in our goal when `goalie`.
inline world::World running_world(int field_robots = 4, bool goalie = true) {
  world::World w;
  w.t_s = 10.0;
  w.ball.valid = true;
  w.ball.visible = true;
  w.game.phase = world::GamePhase::kRunning;
  w.game.our_goalie_id = goalie ? 4 : -1;
  w.high_level.situation = world::Situation::kOffense;
  int id = 0;
  for (int i = 0; i < field_robots; ++i, ++id) {
    if (id == 4) ++id;
    w.us.push_back(robot(id, -0.2 * (i + 1), 0.5));
  }
  if (goalie) w.us.push_back(robot(4, -1.3, 0.0));
  std::sort(w.us.begin(), w.us.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return w;
}

inline world::RobotState* find(world::World& w, int id) {
  for (auto& r : w.us)
    if (r.id == id) return &r;
  return nullptr;
}

inline const RobotOutput* find(const std::vector<RobotOutput>& out, int id) {
  for (const auto& o : out)
    if (o.robot_id == id) return &o;
  return nullptr;
}

}  // namespace playmaker::exec::testing
