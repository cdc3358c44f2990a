#pragma once
// A minimal closed loop for the tactics' simulator scenarios, written before the integrator's
// controller (src/app/controller.h) was committed: simulator truth (plus a little Gaussian noise,
// seeded) -> World in each team's attack frame -> each robot's tactic -> Intent -> a
// straight-line trapezoidal drive (with a one-waypoint detour around the ball when the Intent
// asks to avoid it) -> RobotCommand. No world model, navigation or play executor: it checks the
// tactics and skills themselves.

#include <cstdint>
#include <memory>
#include <vector>

#include "playmaker/core/random.h"
#include "playmaker/sim/simulator.h"
#include "playmaker/tactics/tactic.h"
#include "playmaker/tactics/tactics_config.h"
#include "playmaker/world/world.h"

namespace playmaker::scenarios {

struct LoopSettings {
  double pos_noise_m = 0.002;       // tracking noise on every position in the World
  double heading_noise_rad = 0.01;  // ... and heading
  world::GamePhase phase = world::GamePhase::kRunning;
};

class TacticLoop {
 public:
  TacticLoop(const sim::SimConfig& sim_config, const FieldGeometry& field, const RobotModel& robot,
             std::uint64_t seed, tactics::TacticsConfig tactics, LoopSettings settings = {});
  TacticLoop(const TacticLoop&) = delete;
  TacticLoop& operator=(const TacticLoop&) = delete;

  // A robot at `pose_field` (the simulator's frame) running `tactic` (may be null: it stands)
  // for play role `role_index` of its team (role ids are filled in the order robots are added).
  void add(TeamColor team, int id, const Pose2& pose_field, std::unique_ptr<tactics::Tactic> tactic,
           int role_index = 0);
  void set_tactic(TeamColor team, int id, std::unique_ptr<tactics::Tactic> tactic);
  void set_phase(world::GamePhase phase) { settings_.phase = phase; }

  // One control frame: worlds, tactics, commands, simulator step.
  void step();
  void run(double seconds);

  [[nodiscard]] sim::Simulator& sim() { return sim_; }
  // The World as `team` saw it in the last step (its attack frame).
  [[nodiscard]] const world::World& world(TeamColor team) const;
  // The last Result of robot (team, id); nullptr when it has no tactic.
  [[nodiscard]] const tactics::Result* result(TeamColor team, int id) const;

 private:
  struct Member {
    TeamColor team;
    int id;
    int role_index;
    std::unique_ptr<tactics::Tactic> tactic;
    tactics::Result last;
    bool has_result = false;
  };
  [[nodiscard]] world::World make_world(TeamColor team);
  [[nodiscard]] RobotCommand drive(const world::World& w, const world::RobotState& r,
                                   const tactics::Intent& in) const;

  sim::Simulator sim_;
  FieldGeometry field_;
  RobotModel robot_;
  tactics::TacticsConfig tactics_;
  LoopSettings settings_;
  Rng rng_;
  std::vector<Member> members_;
  world::World blue_world_, yellow_world_;
};

}  // namespace playmaker::scenarios
