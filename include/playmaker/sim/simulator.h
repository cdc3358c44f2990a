#pragma once
// The Box2D simulator (DESIGN.md §5): robots, ball, walls and goals of a field; kicker and
// dribbler; a camera model and the auto-referee. It moves only when `step()` is called, one
// control frame at a time (lock-step with its caller, never wall-clock), and a run with the same
// seed, configuration and commands repeats exactly.
//
//   Simulator sim(config, field, robot_model, seed);
//   sim.add_robot(TeamColor::kBlue, 0, {{-0.5, 0.0}, 0.0});
//   sim.place_ball({0.0, 0.0});
//   for (;;) {
//     sim.set_commands(blue_commands);   // held until replaced
//     sim.step();                        // 1/60 s: 4 physics steps, camera, referee
//     for (auto& frame : sim.take_detections()) ...
//   }

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "playmaker/core/detection.h"
#include "playmaker/core/field.h"
#include "playmaker/core/referee.h"
#include "playmaker/core/robot_command.h"
#include "playmaker/core/robot_model.h"
#include "playmaker/sim/auto_referee.h"
#include "playmaker/sim/sim_config.h"
#include "playmaker/sim/truth.h"

namespace playmaker::sim {

// Owns the Box2D world. Not copyable (Box2D worlds are not), movable.
class Simulator {
 public:
  // Throws std::invalid_argument when the configuration cannot be simulated.
  Simulator(const SimConfig& config, const FieldGeometry& field, const RobotModel& robot,
            std::uint64_t seed);
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Adds a robot at rest. Throws std::invalid_argument when (team, id) is already there or the
  // id is not 0..15.
  void add_robot(TeamColor team, int id, const Pose2& pose);
  void remove_robot(TeamColor team, int id);  // no-op when absent
  [[nodiscard]] bool has_robot(TeamColor team, int id) const;
  // Teleports a robot (it keeps its command). Throws std::invalid_argument when absent.
  void place_robot(TeamColor team, int id, const Pose2& pose, const Vec2& vel_mps = {0.0, 0.0},
                   double angular_radps = 0.0);
  // Teleports the ball; it rolls from `vel_mps` (no sliding phase). A dribbler lets go of it.
  void place_ball(const Vec2& pos_m, const Vec2& vel_mps = {0.0, 0.0});

  // The team's commands, held until replaced; its robots without a command brake to a stop.
  // With config.radio.command_loss_probability > 0 a robot's new command is lost now and then
  // (seeded): the robot keeps the command it had.
  void set_commands(const TeamCommands& commands);
  // How many robot commands the simulated radio has lost so far.
  [[nodiscard]] std::uint64_t lost_commands() const;

  // One control frame: config.physics.substeps physics steps, then the camera and the referee.
  void step();

  [[nodiscard]] double time_s() const;
  [[nodiscard]] std::uint64_t frame_number() const;
  [[nodiscard]] TruthState truth() const;
  [[nodiscard]] BallTruth ball() const;
  [[nodiscard]] std::optional<RobotTruth> robot(TeamColor team, int id) const;

  // Camera frames whose latency has elapsed, oldest first; each is returned once.
  [[nodiscard]] std::vector<DetectionFrame> take_detections();
  // Referee messages issued since the last call, oldest first.
  [[nodiscard]] std::vector<RefereeMessage> take_referee_messages();
  // A person acting as the referee (AutoReferee::command): the command is issued now, and the
  // ball placed at once where it asks (the centre for a kickoff, the penalty mark for a penalty).
  // `target_m` is a ball placement's spot (vision frame). False, and nothing changed, for a
  // command a person does not issue here (timeouts, goals), a placement without a target or one
  // outside the field's lines, and once the match is over.
  bool issue_referee_command(RefereeCommand command, std::optional<Vec2> target_m = std::nullopt);
  // The referee's current state (command, stage, time left, score).
  [[nodiscard]] const RefereeMessage& referee() const;
  // The auto-referee's robots' placements so far (RefereeConfig::placement).
  [[nodiscard]] const PlacementStats& placement_stats() const;
  [[nodiscard]] bool match_over() const;
  // The team whose robot touched the ball last (AutoReferee::last_touch); nullopt: nobody since
  // the last restart.
  [[nodiscard]] std::optional<TeamColor> last_touch() const;
  // Every goal so far.
  [[nodiscard]] const std::vector<GoalEvent>& goals() const;

  // Called after every physics substep (tests check for tunnelling there). Empty to remove.
  void set_substep_observer(std::function<void(const Simulator&)> observer);

  [[nodiscard]] const SimConfig& config() const;
  [[nodiscard]] const FieldGeometry& field() const;
  [[nodiscard]] const RobotModel& robot_model() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace playmaker::sim
