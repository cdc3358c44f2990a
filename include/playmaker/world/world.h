#pragma once
// The World: the one value strategy reads each frame (DESIGN.md §1). Tracked, filtered and
// predicted forward by the system latency, expressed in OUR ATTACK FRAME: +x toward the goal we
// attack, our goal at x = -length/2, whichever side we defend in the vision frame (§4). Copyable.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "playmaker/core/field.h"
#include "playmaker/core/geometry.h"
#include "playmaker/core/referee.h"
#include "playmaker/core/team.h"
#include "playmaker/world/predicate_config.h"

namespace playmaker::world {

struct BallState {
  Vec2 pos_m{0.0, 0.0};
  Vec2 vel_mps{0.0, 0.0};
  bool valid = false;    // a track exists (seen at least once and not expired)
  bool visible = false;  // detected in the latest camera frame (else coasting)
  double age_s = 0.0;    // since the last detection
  // The robot holding the ball on its dribbler while the camera lost it, if any.
  std::optional<int> held_by_our_id;
  // Our own chip in its first flight (WorldModel: from the chip we commanded and the ball leaving
  // that robot): pos_m and vel_mps are then its predicted ground track, height_m the gap under
  // it, and it first lands at chip_landing_m at chip_landing_t_s (World::t_s's clock).
  double height_m = 0.0;
  std::optional<Vec2> chip_landing_m;
  double chip_landing_t_s = 0.0;

  bool operator==(const BallState&) const = default;
};

struct RobotState {
  int id = -1;  // pattern id
  Pose2 pose;   // pos_m, theta_rad in our attack frame
  Vec2 vel_mps{0.0, 0.0};
  double angular_radps = 0.0;
  bool visible = false;
  double age_s = 0.0;
  bool has_ball = false;  // the ball is at its front (within the dribbler zone)

  bool operator==(const RobotState&) const = default;
};

// The game as the referee commands it, for our colour.
enum class GamePhase {
  kHalt,           // nobody moves
  kStop,           // keep 0.5 m from the ball, slow
  kRunning,        // normal play (after NORMAL_START / FORCE_START, or a restart's kick was taken)
  kKickoff,        // PREPARE_KICKOFF given (ready = NORMAL_START given, kick not yet taken)
  kFreeKick,       // DIRECT/INDIRECT_FREE given, kick not yet taken
  kPenalty,        // PREPARE_PENALTY given (ready as for kickoff)
  kBallPlacement,  // BALL_PLACEMENT given
  kTimeout,
};

// "halt", "stop", "running", "kickoff", "free kick", "penalty", "ball placement", "timeout".
[[nodiscard]] std::string_view to_string(GamePhase phase);

enum class Side { kNone, kUs, kThem };

struct GameState {
  GamePhase phase = GamePhase::kHalt;
  Side restart_owner = Side::kNone;  // who takes the kickoff / free kick / penalty / placement
  bool ready = false;                // NORMAL_START given for a prepared kickoff or penalty
  RefereeStage stage = RefereeStage::kNormalFirstHalfPre;
  RefereeCommand last_command = RefereeCommand::kHalt;
  std::uint32_t command_counter = 0;
  double since_command_s = 0.0;  // time since the last new command
  int our_score = 0;
  int their_score = 0;
  int our_goalie_id = -1;
  int their_goalie_id = -1;
  std::optional<Vec2> placement_target_m;  // attack frame
  // How many robots the referee lets us have on the field (TeamInfo.max_allowed_bots; -1: no
  // limit given).
  int our_max_robots = -1;

  [[nodiscard]] bool running() const { return phase == GamePhase::kRunning; }
  // Whether our robots may touch the ball now: in normal play, and for our own restart once it
  // may be taken (a free kick at once, a kickoff or penalty after NORMAL_START), and in our ball
  // placement (the placer only: tactics' apply_rules keeps the others off it).
  [[nodiscard]] bool we_may_touch_ball() const {
    if (running()) return true;
    if (restart_owner != Side::kUs) return false;
    return phase == GamePhase::kFreeKick || phase == GamePhase::kBallPlacement ||
           ((phase == GamePhase::kKickoff || phase == GamePhase::kPenalty) && ready);
  }
  [[nodiscard]] bool stopped() const {
    return phase == GamePhase::kStop || phase == GamePhase::kHalt;
  }
  bool operator==(const GameState&) const = default;
};

enum class Possession { kLoose, kOurs, kTheirs };
enum class Situation { kOffense, kDefense, kSpecial };
enum class FieldPosition { kOurSide, kMidfield, kTheirSide };

// The high-level state behind the predicates (play-language-facts.md §1.5), with its hysteresis.
struct HighLevel {
  // The ball position with a dead-band hysteresis (CMDragons ballXThreshold/ballYThreshold): it
  // follows the ball only once the ball is more than the dead band away from it.
  Vec2 ball_threshold_m{0.0, 0.0};
  Possession possession = Possession::kLoose;
  Situation situation = Situation::kSpecial;
  FieldPosition field_position = FieldPosition::kMidfield;
  double we_alone_at_ball_s = 0.0;  // how long only our robot has been within reach
  double they_alone_at_ball_s = 0.0;
  // Whether each team's nearest robot is at the ball (possession radius, with its hysteresis).
  bool we_at_ball = false;
  bool they_at_ball = false;

  bool operator==(const HighLevel&) const = default;
};

struct World {
  double t_s = 0.0;  // the time this world describes (the latest frame + latency)
  FieldGeometry field;
  TeamColor our_color = TeamColor::kBlue;
  BallState ball;
  std::vector<RobotState> us;    // sorted by id; our goalie included
  std::vector<RobotState> them;  // sorted by id
  GameState game;
  HighLevel high_level;
  // The thresholds the predicates use (the world model's config); see predicate_config.h.
  PredicateConfig predicate_config;

  [[nodiscard]] const RobotState* find_us(int id) const {
    for (const auto& r : us)
      if (r.id == id) return &r;
    return nullptr;
  }
  [[nodiscard]] const RobotState* find_them(int id) const {
    for (const auto& r : them)
      if (r.id == id) return &r;
    return nullptr;
  }
  bool operator==(const World&) const = default;
};

}  // namespace playmaker::world
