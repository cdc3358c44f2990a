#pragma once
// Time-optimal motion under a speed and an acceleration limit (bang-bang / trapezoidal). Tactics
// use it to estimate how long a robot needs for a role; motion control uses it to drive.

namespace playmaker {

// Shortest time to travel `distance_m` (>= 0) starting at speed `v0_mps` along the direction of
// travel (negative: moving away) and ending at rest, with |v| <= vmax and |a| <= amax.
[[nodiscard]] double time_to_stop_at(double distance_m, double v0_mps, double vmax_mps,
                                     double amax_mps2);

// The speed (along the direction to the target) that the trapezoidal profile commands now, so that
// a robot `distance_m` from its target arrives at rest: min(vmax, sqrt(2·a·d)).
[[nodiscard]] double profile_speed(double distance_m, double vmax_mps, double amax_mps2);

}  // namespace playmaker
