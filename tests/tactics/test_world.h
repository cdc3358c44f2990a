#pragma once
// Constructed Worlds for the tactics' unit tests: the 2002 field, a running game, robots placed
// by hand.

#include <vector>

#include "playmaker/tactics/tactic.h"
#include "playmaker/tactics/tactics_config.h"
#include "playmaker/world/world.h"

namespace playmaker::tactics::testing {

inline world::RobotState robot_at(int id, Vec2 pos, double theta = 0.0) {
  world::RobotState r;
  r.id = id;
  r.pose = {pos, theta};
  r.visible = true;
  return r;
}

inline world::World running_world(Vec2 ball = {0.0, 0.0}, Vec2 ball_vel = {0.0, 0.0}) {
  world::World w;
  w.game.phase = world::GamePhase::kRunning;
  w.ball.pos_m = ball;
  w.ball.vel_mps = ball_vel;
  w.ball.valid = true;
  w.ball.visible = true;
  w.high_level.ball_threshold_m = ball;
  return w;
}

// A Context over `w` (kept alive by the caller) with roles and opponent roles.
struct Ctx {
  world::World world;
  TacticsConfig config;
  std::vector<int> roles;
  std::vector<int> oroles;
  int role_index = 0;
  [[nodiscard]] Context get() const { return Context{world, config, roles, oroles, role_index}; }
};

}  // namespace playmaker::tactics::testing
