#pragma once
// The simulator's auto-referee: watches the true ball and issues game-controller commands
// (ssl-protocols.md §2) — a kickoff at the start of each half, the teams changing ends at half
// time (RefereeMessage::blue_on_positive_half), goals (STOP, score, kickoff for the
// team that conceded), the ball leaving the field (STOP, placement, free kick for the other team),
// no progress (STOP, a neutral spot, FORCE_START), halves and the end of the match.
//
// Ball placement (RefereeConfig::placement): by default the simulator teleports the ball
// ("restart placement") where `update` says, instead of a robot carrying it as the game
// controller's BALL_PLACEMENT asks: it keeps simulated matches moving and tests simple. No
// BALL_PLACEMENT command is issued; the free kick's message carries the spot in
// designated_position_m. With PlacementMode::kRobots a free kick after the ball out is preceded by
// BALL_PLACEMENT_* for the team that takes it, and the referee watches the true ball and that
// team's robots (update's `ball` and `robots`) until the placement succeeds or its time is up.

#include <optional>
#include <span>
#include <vector>

#include "playmaker/core/field.h"
#include "playmaker/core/referee.h"
#include "playmaker/core/team.h"
#include "playmaker/sim/sim_config.h"
#include "playmaker/sim/truth.h"

namespace playmaker::sim {

// One team's ball placements under PlacementMode::kRobots.
struct TeamPlacementStats {
  int issued = 0;
  int succeeded = 0;
  int failed = 0;  // the time limit passed: the ball was moved and the free kick went to the other
  double succeeded_time_sum_s = 0.0;  // from BALL_PLACEMENT to success, over the succeeded ones
  double succeeded_time_max_s = 0.0;

  bool operator==(const TeamPlacementStats&) const = default;
};
struct PlacementStats {
  TeamPlacementStats blue;
  TeamPlacementStats yellow;

  [[nodiscard]] const TeamPlacementStats& of(TeamColor t) const {
    return t == TeamColor::kBlue ? blue : yellow;
  }
  bool operator==(const PlacementStats&) const = default;
};

// Copyable value.
class AutoReferee {
 public:
  // `robot_radius_m`: how far a robot's body reaches from its centre, for the placement's
  // "no robot of the placing team within 0.05 m of the ball".
  AutoReferee(const RefereeConfig& config, const FieldGeometry& field, double ball_radius_m,
              double robot_radius_m = 0.09);

  // The ball after a physics step. Returns the goal when the ball has just fully crossed a goal
  // line inside the goal and the goal counts (in play; or always when the referee is off, once
  // per entry into a goal).
  // A ball `over_goal` (it crossed the line above the goal: BallTruth::over_goal) is no goal.
  std::optional<GoalEvent> observe_ball(double t_s, const Vec2& ball_m, bool over_goal = false);
  // A robot of `team` touched the ball (for free kicks after the ball out).
  void touched(TeamColor team) { last_touch_ = team; }
  // The team that touched the ball last since the last restart; nullopt: nobody yet.
  [[nodiscard]] std::optional<TeamColor> last_touch() const { return last_touch_; }

  // Once per control frame, after the physics. Returns where to place the ball when a restart
  // needs it there now: as the STOP before the restart begins (as ball placement does, so that
  // both teams take their 0.5 m from the ball where the restart will be), and again when the
  // restart is issued if the ball was moved off the spot meanwhile.
  // `ball` and `robots` (vision frame) are read only while a robots' placement is watched.
  [[nodiscard]] std::optional<Vec2> update(double t_s, const BallTruth& ball,
                                           std::span<const RobotTruth> robots);
  [[nodiscard]] std::optional<Vec2> update(double t_s, const Vec2& ball_m) {
    return update(t_s, BallTruth{ball_m, {0.0, 0.0}}, {});
  }
  // A robots' placement is on (update wants the ball's velocity and the robots).
  [[nodiscard]] bool watching_placement() const { return phase_ == Phase::kPlacement; }
  [[nodiscard]] const PlacementStats& placement_stats() const { return placement_stats_; }

  // A command from a person acting as the referee (the live view's buttons): HALT, STOP,
  // FORCE_START, NORMAL_START, PREPARE_KICKOFF_*, PREPARE_PENALTY_*, DIRECT_FREE_*,
  // INDIRECT_FREE_* and BALL_PLACEMENT_* (which needs `target_m`, the placement's spot, vision
  // frame). After HALT, STOP, a kickoff's or a penalty's preparation or a placement nothing
  // automatic happens until the person's next command (the half's clock runs on); NORMAL_START,
  // FORCE_START and free kicks hand the game back to the auto-referee. Returns where the ball is
  // to be placed now (the centre for a kickoff, the penalty mark for a penalty), in `*place_m`.
  // False, and nothing changed, for any other command, a placement without a target, or once
  // the match is over.
  [[nodiscard]] bool command(double t_s, RefereeCommand command, const Vec2& ball_m,
                             std::optional<Vec2> target_m, std::optional<Vec2>* place_m);

  [[nodiscard]] std::vector<RefereeMessage> take_messages();
  [[nodiscard]] const RefereeMessage& state() const { return state_; }
  // The ball is in play (goals and the ball out count).
  [[nodiscard]] bool in_play() const;
  [[nodiscard]] bool match_over() const { return phase_ == Phase::kOver; }
  // Which goal a team defends now, in the vision frame (the ends change at half time).
  [[nodiscard]] bool defends_positive_x(TeamColor team) const;

 private:
  enum class Phase {
    kRunning,         // the ball is in play
    kStopped,         // STOP, waiting for `restart_` at `restart_at_s_`
    kPrepareKickoff,  // PREPARE_KICKOFF_*, until NORMAL_START at `restart_at_s_`
    kKickoffReady,    // NORMAL_START, until the ball moves
    kFreeKick,        // DIRECT_FREE_*, until the ball moves
    kPlacement,       // BALL_PLACEMENT_* (PlacementMode::kRobots), until it succeeds or fails
    kHalfTime,        // the break, until `restart_at_s_`
    kOver,            // POST_GAME, HALT
    kManual,          // a person's command (command()), until their next one
  };
  enum class RestartKind { kKickoff, kFreeKick, kForceStart };
  struct Restart {
    RestartKind kind = RestartKind::kKickoff;
    TeamColor team = TeamColor::kBlue;
    Vec2 pos_m{0.0, 0.0};
    bool placed = false;  // the ball is (being) teleported to pos_m: no robots' placement
  };

  // What advance_phase() did to this frame: whether the frame ends there (nothing more to watch),
  // and the ball's placement it asks for.
  struct PhaseStep {
    bool frame_done = false;
    std::optional<Vec2> place;
  };

  // update() less the STOP's placement: the phases, and the placement again at the restart.
  [[nodiscard]] std::optional<Vec2> step(double t_s, const BallTruth& ball,
                                         std::span<const RobotTruth> robots);
  // A robots' placement this frame: success (the free kick), failure (the ball teleported and a
  // STOP before the other team's free kick), or on.
  [[nodiscard]] PhaseStep watch_placement(double t_s, const BallTruth& ball,
                                          std::span<const RobotTruth> robots);
  // The first frame: a kickoff after a STOP, or straight into play.
  void start(double t_s, const Vec2& ball_m);
  // The half's clock; at its end, half time or the end of the match. True when it ended now.
  bool end_half_when_due(double t_s);
  // The break, the STOP, the kickoff's preparation and a restart waiting to be taken.
  [[nodiscard]] PhaseStep advance_phase(double t_s, const Vec2& ball_m);
  // The end of a STOP: the restart it was for; the placement when the ball is off its spot.
  [[nodiscard]] std::optional<Vec2> take_restart(double t_s, const Vec2& ball_m);
  // The ball in play: out of the field, or no progress for too long.
  void watch_ball(double t_s, const Vec2& ball_m, bool over_goal);
  void issue(double t_s, RefereeCommand command, std::optional<Vec2> designated = std::nullopt);
  // A NORMAL_START or FORCE_START in a stage before a half: the half begins.
  void begin_half_if_before(double t_s);
  void stop_then(double t_s, const Restart& restart);
  void ball_out(double t_s, const Vec2& ball_m);
  [[nodiscard]] Vec2 neutral_spot(const Vec2& ball_m) const;

  RefereeConfig config_;
  FieldGeometry field_;
  double ball_radius_m_;
  double robot_radius_m_;
  RefereeMessage state_;
  std::vector<RefereeMessage> outbox_;
  Phase phase_ = Phase::kRunning;
  Restart restart_;
  double restart_at_s_ = 0.0;
  bool blue_positive_ = false;  // blue defends +x now
  double half_start_s_ = 0.0;
  bool half_started_ = false;
  bool goal_armed_ = true;  // re-armed when the ball is back on the field
  std::optional<TeamColor> last_touch_;
  Vec2 progress_anchor_m_{0.0, 0.0};  // where the ball was when it last made progress
  double progress_anchor_s_ = 0.0;
  Vec2 restart_spot_m_{0.0, 0.0};  // the ball's spot at a kickoff or free kick
  std::optional<Vec2> placement_;  // for update() to return: the STOP's restart spot
  bool started_ = false;
  double placement_start_s_ = 0.0;
  double placement_ok_since_s_ = -1.0;  // the ball placed and left alone since (-1: not now)
  PlacementStats placement_stats_;
};

}  // namespace playmaker::sim
