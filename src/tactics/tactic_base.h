#pragma once
// What every tactic shares: the rules applied to each Intent (defense areas, the goalie's area,
// STOP and HALT), the look-ups of teammates by play role and opponents by OROLE, and a base that
// gives clone() from the tactic's parameters. Internal to the tactics module.

#include <memory>
#include <string_view>
#include <utility>

#include "playmaker/tactics/evaluation.h"
#include "playmaker/tactics/skills.h"
#include "playmaker/tactics/tactic.h"
#include "playmaker/tactics/tactics_config.h"

namespace playmaker::tactics {

// kPlacer: a field robot placing the ball in our BALL_PLACEMENT (place_ball): it may handle the
// ball, never kick it, and keeps the other rules of a field robot.
enum class AreaRule { kFieldRobot, kGoalie, kPlacer };

// The rules of the game on an Intent (run() calls it last):
// - HALT: stop;
// - STOP, our ball placement (every robot but the placer) and the opponents' restarts before
//   their kick: keep stop_ball_clearance_m from the ball (the target is pushed out of that
//   circle); in STOP, our placement and theirs at most stop_max_speed_mps, no kick;
// - their ball placement: the target is also moved out of stop_ball_clearance_m around the
//   segment from the ball to the placement's target, perpendicular to it;
// - field robots: never into either defense area (the target moves out of it by the robot radius
//   plus a margin, and may_enter_our_defense_area is false);
// - the goalie: its target is clamped into our defense area.
[[nodiscard]] Result apply_rules(const Context& ctx, const world::RobotState& robot, Result r,
                                 AreaRule rule);

// Moves `p` out of both defense areas grown by `grow_m`, along the ray from that goal's centre.
[[nodiscard]] Vec2 outside_defense_areas(const FieldGeometry& field, const Vec2& p, double grow_m);
// Clamps `p` into our defense area shrunk by `margin_m`.
[[nodiscard]] Vec2 inside_our_defense_area(const FieldGeometry& field, const Vec2& p,
                                           double margin_m);

// The robot holding play role `role` (nullptr when unfilled or not seen).
[[nodiscard]] const world::RobotState* teammate(const Context& ctx, int role);
// The opponent OROLE `orole` picked (nullptr when none).
[[nodiscard]] const world::RobotState* opponent(const Context& ctx, int orole);

// evaluation.h's their_goal_target on the context's field and ball.
[[nodiscard]] Segment their_goal_target(const Context& ctx);

// Every robot but `robot` as a disc an aimed kick must miss (radius + shoot.aim_obstacle_margin_m).
[[nodiscard]] Obstacles aim_obstacles(const Context& ctx, const world::RobotState& robot);
// A shot's aim at their goal from `from_m` at `speed_mps` past `obstacles` (aim_obstacles), as
// shoot.aim says: the widest gap's centre, or the point with the most lead over their robots.
[[nodiscard]] Aim shot_aim(const Context& ctx, const Vec2& from_m, double speed_mps,
                           const Obstacles& obstacles);
// A clear's aim from the ball: the widest gap between the robots on the far end line (less
// clear.end_line_margin_m at each end).
[[nodiscard]] Aim far_end_line_aim(const Context& ctx, const world::RobotState& robot);

// clone() from the parameters: each tactic keeps its parameters in `P` and its per-run state in
// members of its own, so a clone starts fresh (Tactic's contract).
template <typename Derived, typename P>
class TacticWith : public Tactic {
 public:
  explicit TacticWith(P params) : p_(std::move(params)) {}
  [[nodiscard]] std::unique_ptr<Tactic> clone() const override {
    return std::make_unique<Derived>(p_);
  }

 protected:
  P p_;
};

struct NoParams {};

}  // namespace playmaker::tactics
