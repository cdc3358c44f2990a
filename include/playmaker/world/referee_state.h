#pragma once
// The game state for our colour, from the referee: the SSL game controller's messages
// (RefereeMessage) and the legacy serial referee box's characters (ssl-protocols.md §2). A state
// machine of its own so that it is tested on command sequences alone. Copyable value-like class.
//
// Phases follow the rules: PREPARE_KICKOFF/PREPARE_PENALTY set the phase, NORMAL_START makes it
// ready, and the ball is in play (kRunning) once it has moved ball_moved_m from where it was at
// NORMAL_START, or after ready_timeout_s. A direct or indirect free kick is ready at once and in
// play once the ball moves (or after free_kick_timeout_s). FORCE_START is in play at once.

#include <cstdint>
#include <optional>

#include "playmaker/core/geometry.h"
#include "playmaker/core/log.h"
#include "playmaker/core/referee.h"
#include "playmaker/core/team.h"
#include "playmaker/world/world.h"
#include "playmaker/world/world_config.h"

namespace playmaker::world {

// What one legacy referee character means.
struct LegacyRefereeEvent {
  enum class Kind {
    kCommand,      // a game-controller command (halt, stop, start, restarts, timeout, goal)
    kStage,        // a stage change (first half, half time, second half, overtime, shootout)
    kGoalRemoved,  // `d`/`D`: a goal of `team` is taken back
    kCard,         // `y`/`Y`/`r`/`R`: informational
    kCancel,       // `c`: cancels the last command sent; informational
  };
  Kind kind = Kind::kCommand;
  RefereeCommand command = RefereeCommand::kHalt;          // kCommand
  RefereeStage stage = RefereeStage::kNormalFirstHalfPre;  // kStage
  TeamColor team = TeamColor::kBlue;                       // kGoalRemoved, kCard

  bool operator==(const LegacyRefereeEvent&) const = default;
};

// The legacy referee box's character (lower case yellow, upper case blue); nullopt for a
// character that is not in the protocol.
[[nodiscard]] std::optional<LegacyRefereeEvent> parse_legacy_referee_char(char c);

class RefereeState {
 public:
  RefereeState(const RefereeConfig& config, TeamColor our_color, int our_goalie_id, Logger logger);

  // A game-controller message. A new command is recognised by its command_counter; scores, the
  // stage, the goalies and the side are taken from every message. A message with a command or
  // stage outside the protocol is reported and ignored.
  void on_message(const RefereeMessage& message);
  // A legacy referee character received at t_s. An unknown character is reported and ignored.
  void on_legacy_char(char c, double t_s);
  // Advances the timers and watches the ball for a restart being taken. `ball_m` is the ball in
  // any fixed frame (the vision frame), nullopt when there is no ball track.
  void update(double now_s, const std::optional<Vec2>& ball_m);

  // The state; placement_target_m is in the VISION frame here (the world model flips it).
  [[nodiscard]] const GameState& state() const { return state_; }
  // From the game controller, when it said so: blue's goal is at +x of the vision frame.
  [[nodiscard]] std::optional<bool> blue_on_positive_half() const { return blue_positive_; }
  void set_our_color(TeamColor c) { our_color_ = c; }

 private:
  void apply_command(RefereeCommand c, double t_s, const std::optional<Vec2>& placement);
  [[nodiscard]] Side side_of(TeamColor c) const {
    return c == our_color_ ? Side::kUs : Side::kThem;
  }

  RefereeConfig config_;
  TeamColor our_color_;
  Logger logger_;
  GameState state_;
  bool have_message_ = false;
  std::optional<bool> blue_positive_;
  double command_t_s_ = 0.0;
  double now_s_ = 0.0;
  // Where the ball was when the restart became ready (nullopt until a ball was seen), and when.
  bool watching_ball_ = false;
  std::optional<Vec2> ball_at_ready_m_;
  double ready_t_s_ = 0.0;
  double ready_timeout_s_ = 0.0;
};

}  // namespace playmaker::world
