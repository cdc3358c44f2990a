#include "playmaker/core/motion_profile.h"

#include <algorithm>
#include <cmath>

namespace playmaker {

double time_to_stop_at(double distance_m, double v0_mps, double vmax_mps, double amax_mps2) {
  double d = std::max(0.0, distance_m);
  double t = 0.0;
  double v0 = std::min(v0_mps, vmax_mps);
  if (v0 < 0.0) {
    // Moving away: brake to rest first, which adds the braking distance to the way back.
    t += -v0 / amax_mps2;
    d += v0 * v0 / (2.0 * amax_mps2);
    v0 = 0.0;
  }
  const double brake_d = v0 * v0 / (2.0 * amax_mps2);
  if (v0 > 0.0 && brake_d >= d) {
    // Overshoot: brake, then come back from the far side at rest.
    t += v0 / amax_mps2;
    const double back = brake_d - d;
    return t + time_to_stop_at(back, 0.0, vmax_mps, amax_mps2);
  }
  // Accelerate to the peak speed, cruise, brake.
  const double v_peak = std::sqrt(amax_mps2 * d + 0.5 * v0 * v0);
  if (v_peak <= vmax_mps) return t + (2.0 * v_peak - v0) / amax_mps2;
  const double d_acc = (vmax_mps * vmax_mps - v0 * v0) / (2.0 * amax_mps2);
  const double d_dec = vmax_mps * vmax_mps / (2.0 * amax_mps2);
  const double cruise = d - d_acc - d_dec;
  return t + (vmax_mps - v0) / amax_mps2 + cruise / vmax_mps + vmax_mps / amax_mps2;
}

double profile_speed(double distance_m, double vmax_mps, double amax_mps2) {
  return std::min(vmax_mps, std::sqrt(2.0 * amax_mps2 * std::max(0.0, distance_m)));
}

}  // namespace playmaker
