#pragma once
// The skills beneath the tactics: go to a pose, capture the ball onto the dribbler, aim and kick,
// receive a moving ball. Each fills an Intent for one robot and one frame; the ones that keep
// state between frames (which phase of an approach) are small classes a tactic owns.

#include <optional>

#include "playmaker/tactics/evaluation.h"
#include "playmaker/tactics/tactic.h"
#include "playmaker/tactics/tactics_config.h"

namespace playmaker::tactics {

// Drive to `target` (kPosition), arriving with `target_vel_mps`.
[[nodiscard]] Intent go_to_pose(const Pose2& target, const Vec2& target_vel_mps = {0.0, 0.0});
// Within `pos_tol_m` of the target position and, when heading_tol_rad >= 0, of its heading.
[[nodiscard]] bool at_pose(const world::RobotState& robot, const Pose2& target, double pos_tol_m,
                           double heading_tol_rad = -1.0);

// The heading from `from` toward `to` (0 when they coincide).
[[nodiscard]] double facing(const Vec2& from_m, const Vec2& to_m);

// Where the robot's centre is when the ball touches the middle of its front, facing `dir`.
[[nodiscard]] Vec2 contact_point(const Vec2& ball_m, const Vec2& dir, const TacticsConfig& cfg);

// True when the ball is on the robot's front: the world says so, or the ball lies within
// `tolerance_m` of the front's middle (capture.on_front_tolerance_m for the ball skill).
[[nodiscard]] bool ball_on_front(const world::RobotState& robot, const world::BallState& ball,
                                 const TacticsConfig& cfg, double tolerance_m);

// How to kick once the ball is lined up. The defaults are shoot.yaml's (ShootConfig) for a caller
// that sets only the speed (test_kick); the tactics build theirs from their config.
struct KickOrder {
  double speed_mps = 0.0;
  double aim_tolerance_rad = 0.04;
  double lateral_tolerance_m = 0.015;
  double abort_heading_rad = 0.2;
  double abort_lateral_m = 0.05;
  double approach_distance_m = 0.1;
  double run_speed_mps = 0.8;
  // After the kick, start over (approach the ball again) this long after it; negative: stay
  // kicked, the tactic is done (a pass: the receiver has the ball now).
  double again_after_s = -1.0;
  bool chip = false;  // a chip kick (where the robot has a chipper: RobotModel)
};

// Gets behind the ball relative to a target point and then either kicks it at the target
// (with a KickOrder) or takes it onto the dribbler and holds it facing the target.
//   approach: to the point `approach_distance` behind the contact point, facing the target, going
//             around the ball;
//   final:    straight into the ball at low speed, dribbler on; the kicker is armed only while
//             the heading and the lateral offset are within the order's tolerances;
//   holding:  the ball on the front: turn about the ball toward the target (in small heading
//             steps, so the dribbler keeps it) and kick when aligned.
// run() is the whole skill for one frame; beneath it the phase change (next_phase) and the output
// of a phase (command_for) are pure functions of a Lineup, so that they can be tested on numbers
// alone. Movable and copyable (a tactic clones it).
class BallSkill {
 public:
  enum class Phase { kApproach, kFinal, kHolding };
  struct Out {
    Intent intent;
    bool holding = false;    // the ball is on the front
    bool committed = false;  // in the kick run with the kicker armed (the tactic is Busy)
    bool kicked = false;     // the ball left at speed toward the target (until again_after_s)
  };

  // The tolerances of one run: the kick order's, or capture.yaml's without one (steal, dribbling).
  struct Limits {
    double reach_m = 0.0;     // robot centre to ball centre with the ball on the front's middle
    double approach_m = 0.0;  // the approach point is this far behind the contact point
    double aim_tolerance_rad = 0.0;
    double lateral_tolerance_m = 0.0;
    double abort_heading_rad = 0.0;
    double abort_lateral_m = 0.0;
    bool kick = false;  // with a kick order
    bool operator==(const Limits&) const = default;
  };
  // Where the robot stands against the ball in one frame (attack frame, as the World): what the
  // phase change and a phase's command are computed from.
  struct Lineup {
    Vec2 ball_now_m{0.0, 0.0};  // where the ball is
    Vec2 ball_m{0.0, 0.0};      // where it is met: there, a little ahead, or where intercepted
    Vec2 dir{1.0, 0.0};  // unit, from ball_m toward the target (or the nearest reachable way)
    double dir_rad = 0.0;
    Vec2 contact_m{0.0, 0.0};      // the robot's centre when the ball touches its front's middle
    double along_m = 0.0;          // the robot's centre along dir from ball_m: behind it, negative
    double lateral_m = 0.0;        // ... and its distance from the line through ball_m along dir
    double heading_err_rad = 0.0;  // |dir_rad - the robot's heading|
    bool holding = false;          // the ball is on the front
    bool may_touch = true;         // the referee lets us play the ball
    // The ball deep in a corner, beyond where a centre can go on both axes: every line that can
    // be reached kicks it into the corner, from where it comes straight back. Then dir points
    // into the corner, the robot takes the ball on the dribbler without kicking and backs out
    // with it until a line can be reached again.
    bool cornered = false;
    // Not cornered, but a wall turned dir from the line to the target (reachable_dir).
    bool wall_turned = false;
    // The ball still against a wall and an opponent's body on contact_m, nearer the ball than
    // ours (capture.wall_yield_*): the two would jam there.
    bool jammed = false;
  };

  [[nodiscard]] Out run(const Context& ctx, const world::RobotState& robot, const Vec2& target_m,
                        const std::optional<KickOrder>& kick);

  [[nodiscard]] static Limits limits_for(const TacticsConfig& cfg,
                                         const std::optional<KickOrder>& kick);
  [[nodiscard]] static Lineup line_up(const Context& ctx, const world::RobotState& robot,
                                      const Vec2& target_m, const Limits& lim);
  // The phase table (capture.yaml holds the numbers):
  //   the referee does not let us play the ball  -> approach (wait behind it, lined up);
  //   the ball on the front                      -> holding;
  //   holding, the ball lost                     -> final (try the final run again), and the
  //             final's abort below applies at once;
  //   approach, lined up within final_entry_tolerance_scale times the tolerances, the centre
  //             between the approach point (plus final_entry_slack_m) and the contact point
  //             (plus final_entry_past_contact_m)   -> final;
  //   final, the errors past the abort limits, the centre beside the ball (nearer than
  //             final_abort_reach_fraction of the reach) or far behind the approach point
  //             (final_abort_slack_m)              -> approach;
  //   otherwise the phase stays.
  [[nodiscard]] static Phase next_phase(Phase now, const Lineup& l, const Limits& lim,
                                        const CaptureConfig& cap);
  // What `phase` commands: approach: to the approach point, around the ball; final: into the
  // ball, dribbler on, the kicker armed when within the tolerances; holding: turn about the ball
  // and kick when aligned. `committed` is set when the kicker is armed.
  [[nodiscard]] static Out command_for(Phase phase, const Lineup& l, const Limits& lim,
                                       const world::RobotState& robot, const TacticsConfig& cfg,
                                       const std::optional<KickOrder>& kick);
  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] bool kicked() const { return kicked_; }
  void reset() { *this = BallSkill{}; }

 private:
  // Standing back from a ball jammed on a wall (Lineup::jammed, capture.wall_yield_*): the
  // intent while it lasts, nullopt otherwise; keeps the jam's clocks.
  [[nodiscard]] std::optional<Intent> wall_yield(const Lineup& l, const Limits& lim,
                                                 const CaptureConfig& cap, double now,
                                                 bool ball_moving);

  Phase phase_ = Phase::kApproach;
  bool kicked_ = false;
  double armed_until_t_s_ = -1.0;  // kicks are detected until this world time after arming
  double kicked_t_s_ = 0.0;
  Vec2 kick_dir_{1.0, 0.0};
  // Backing out of a corner with the ball (Lineup::cornered) until this world time, along
  // -back_dir_: the camera often loses a ball behind the robot there, so the world cannot say
  // whether it is still on the dribbler until it is out.
  double backing_until_t_s_ = -1.0;
  Vec2 back_dir_{1.0, 0.0};
  double held_at_wall_since_t_s_ = -1.0;  // held facing a wall, still, without a kick: since
  // Jammed at a ball on a wall by a nearer opponent (capture.wall_yield_*): since when, standing
  // back until when, and contesting (no yield) until when; world times.
  double jammed_since_t_s_ = -1.0;
  double yield_until_t_s_ = -1.0;
  double contest_until_t_s_ = -1.0;
};

// Dribbles a held ball to `target` facing `heading_rad` (slowly, dribbler on).
[[nodiscard]] Intent dribble_to(const Context& ctx, const world::RobotState& robot,
                                const Pose2& target);

// Receives a moving ball: to the interception point on its line, facing the ball, dribbler on.
// With `kick_at` the kicker is armed and the robot faces between the ball and that point (a
// deflection). Falls back to meeting a slow ball where it will stop.
struct ReceiveOut {
  Intent intent;
  Interception meet;
  bool received = false;  // the ball is on the front
};
[[nodiscard]] ReceiveOut receive_ball(const Context& ctx, const world::RobotState& robot,
                                      const std::optional<Vec2>& kick_at = std::nullopt,
                                      double kick_speed_mps = 0.0);

// Estimated time for `robot` to get the ball onto its front facing `target_m` (interception plus
// turning): the role-assignment cost of every ball-handling tactic.
[[nodiscard]] double time_to_ball_s(const Context& ctx, const world::RobotState& robot,
                                    const Vec2& target_m);

}  // namespace playmaker::tactics
