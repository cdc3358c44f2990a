#pragma once
// A tactic: one robot's parameterised behaviour for a play role (play-language-facts.md §1.7).
// The executor makes one per role and step from the play's TacticCall, asks each for its cost on
// every robot (estimated time) to assign roles, and runs the assigned ones every frame. A tactic
// returns an Intent — where to go, how to handle the ball — that navigation and motion control
// carry out (they come after tactics in the module order), and its status.

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "playmaker/core/geometry.h"
#include "playmaker/play/ast.h"
#include "playmaker/world/world.h"

namespace playmaker::tactics {

struct TacticsConfig;  // tunables from tactics/*.yaml (tactics/tactics_config.h)

enum class Status {
  kInProgress,
  kCompleted,  // did what it was for (e.g. reached its position, the ball is in the region)
  kSucceeded,  // achieved its goal (e.g. kicked the ball at the goal)
  kFailed,
  kAborted,
  kBusy,  // mid-action (e.g. mid-kick): keep this robot on this tactic
};

[[nodiscard]] std::string_view to_string(Status s);

// What a robot should do this frame. Attack frame, SI.
struct Intent {
  enum class Mode { kStop, kPosition, kVelocity };
  Mode mode = Mode::kStop;
  Pose2 target;                   // kPosition: the pose to reach
  Vec2 target_vel_mps{0.0, 0.0};  // kPosition: the velocity wanted on arrival
  Vec2 vel_mps{0.0, 0.0};         // kVelocity: attack-frame velocity
  double angular_radps = 0.0;     // kVelocity
  double kick_speed_mps = 0.0;    // > 0 arms the kicker
  bool chip = false;
  double dribbler = 0.0;          // 0..1
  bool avoid_ball = true;         // navigate around the ball (off when the tactic wants it)
  double ball_clearance_m = 0.0;  // extra distance to keep from the ball (e.g. 0.5 m in STOP)
  bool may_enter_our_defense_area = false;  // only the goalie
  double max_speed_mps = 0.0;               // 0: the robot model's limit
  bool operator==(const Intent&) const = default;
};

struct Result {
  Intent intent;
  Status status = Status::kInProgress;
};

// What a tactic may read besides its own parameters.
struct Context {
  const world::World& world;
  const TacticsConfig& config;
  std::span<const int> role_robot_ids;  // robot id holding each play role (-1: unfilled)
  std::span<const int> opponent_ids;    // opponent id picked by each OROLE (-1: none)
  int role_index = -1;                  // the role this tactic runs for (-1: outside the play)
};

// One instance per role and step; it may keep state between frames (frozen coordinates, a
// kick in progress). Not copyable; clone() makes a fresh copy with the same parameters.
class Tactic {
 public:
  virtual ~Tactic() = default;
  Tactic() = default;
  Tactic(const Tactic&) = delete;
  Tactic& operator=(const Tactic&) = delete;

  [[nodiscard]] virtual std::string_view name() const = 0;
  // Active tactics handle the ball; their success or completion advances the play's sequence.
  [[nodiscard]] virtual bool active() const = 0;
  // How long `robot` would need to carry this tactic out from now; the role-assignment cost.
  [[nodiscard]] virtual double estimated_time_s(const Context& ctx,
                                                const world::RobotState& robot) const = 0;
  // One frame for `robot`.
  [[nodiscard]] virtual Result run(const Context& ctx, const world::RobotState& robot) = 0;
  [[nodiscard]] virtual std::unique_ptr<Tactic> clone() const = 0;
};

// Makes the tactic a play's call names (validated by the play language's tactic registry).
// nullptr when the name is not a known tactic (the linter reports that before a play is run).
[[nodiscard]] std::unique_ptr<Tactic> make_tactic(const play::TacticCall& call);

}  // namespace playmaker::tactics
