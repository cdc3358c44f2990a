#pragma once
// Shots on target, for the credit of the play that took them (plays/README.md, "Outcomes"). A
// shot on target is a ball that we touched last, leaving our robot fast or rolling free, toward
// their goal fast enough to reach the goal line between the posts, with no robot but their goalie
// in its way: a shot that scores unless the goalie saves it. A shot blocked by a field robot, one
// wide of the posts, one that dies before the line and a ball we dribble are not on target.
//
// The test of one frame is a pure function; ShotWatch adds who touched the ball last (the team
// whose robot is nearer when one is within reach of its body) and reports each shot once, on the
// first frame it is seen. Copyable; allocation-free.

#include "playmaker/tactics/tactics_config.h"
#include "playmaker/world/world.h"

namespace playmaker::exec {

// Whether `world`'s ball, as it rolls now, is a shot on target if we kicked it (the kick and
// last-touch conditions are ShotWatch's); our robot `kicker_id` (-1: none), which the ball is
// leaving, is no obstacle. `min_speed_mps`: a slower ball is no shot. Ball radius, rolling
// deceleration and robot radius from `tactics`.
[[nodiscard]] bool ball_heading_into_their_goal(const world::World& world,
                                                const tactics::TacticsConfig& tactics,
                                                double min_speed_mps, int kicker_id = -1);

class ShotWatch {
 public:
  // One frame: true on the first frame of a shot on target of ours (while the game runs), false
  // on every other.
  [[nodiscard]] bool update(const world::World& world, const tactics::TacticsConfig& tactics,
                            double min_speed_mps);

  [[nodiscard]] world::Side last_touch() const { return last_touch_; }

 private:
  world::Side last_touch_ = world::Side::kNone;  // kNone: not touched since we started
  bool reported_ = false;  // this touch's shot has been reported (until the ball is touched)
};

}  // namespace playmaker::exec
