#pragma once
// The thresholds behind the high-level predicates (play-language-facts.md §1.5). The defaults are
// the CMDragons 2002 numbers, which were chosen for the 2.8 m × 2.4 m F180 field; scale them for a
// bigger field in config/world.yaml. World carries a copy so that `evaluate(p, world)` is a pure
// function of the World value (a test or a log replay evaluates exactly what the match did).

namespace playmaker::world {

struct PredicateConfig {
  // The ball position the predicates read follows the ball only once the ball is more than this
  // far from it, per axis (CMDragons ballXThreshold/ballYThreshold: 100 mm).
  double ball_dead_band_m = 0.1;
  // Field position: their side when x > this, our side when x < -this (2002: 400 mm).
  double side_x_m = 0.4;
  // Possession: a team is at the ball when its nearest robot's centre is within this of the ball
  // (2002: 180 mm).
  double possession_radius_m = 0.18;
  // A team stays at the ball until its nearest robot is farther than possession_radius_m plus
  // this. Not in 2002: it keeps a robot hovering at the radius from resetting its alone-time with
  // every millimetre of tracking drift. 20 mm is ten times the tracked position noise.
  double possession_hysteresis_m = 0.02;
  // How long we (they) must be alone at the ball before it is our (their) ball (2002: 0.2 s and
  // 0.3 s; the asymmetry makes us claim the ball sooner than we concede it).
  double our_possession_s = 0.2;
  double their_possession_s = 0.3;
  // A corner is beyond x = half_length - defense_depth - this and |y| > defense_width / 2
  // (2002: ROBOT_DEF_WIDTH_H = 90 mm, half a robot's width).
  double corner_margin_m = 0.09;
  // n_opponents_our_side counts opponents with x < -this (2002: the same 400 mm as side_x_m).
  double opponents_our_side_x_m = 0.4;

  bool operator==(const PredicateConfig&) const = default;
};

}  // namespace playmaker::world
