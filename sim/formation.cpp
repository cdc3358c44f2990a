#include "playmaker/sim/formation.h"

#include <algorithm>
#include <array>

namespace playmaker::sim {

std::vector<Pose2> kickoff_formation(const FieldGeometry& field, const std::vector<int>& ids,
                                     int goalie_id, bool defends_positive_x, bool kicking) {
  const double hl = field.half_length_m(), hw = field.half_width_m();
  // Field-player slots in the frame where this team attacks +x, as fractions of the half length
  // and half width; then the rest of a large team fills a grid further back.
  // Its body clear of the circle and of the kicker at -0.2 m.
  const double outside_circle_x = -(field.center_circle_radius_m + 0.25);
  const std::array<Vec2, 7> slots{
      Vec2(std::min(outside_circle_x, -0.2 * hl), 0.0),
      Vec2(-0.35 * hl, 0.45 * hw),
      Vec2(-0.35 * hl, -0.45 * hw),
      Vec2(-0.6 * hl, 0.2 * hw),
      Vec2(-0.6 * hl, -0.2 * hw),
      Vec2(-0.6 * hl, 0.7 * hw),
      Vec2(-0.6 * hl, -0.7 * hw),
  };
  std::vector<Pose2> out;
  std::size_t slot = 0;
  bool kicker_placed = !kicking;
  for (const int id : ids) {
    Vec2 p;
    if (id == goalie_id) {
      p = Vec2(-hl + 0.1, 0.0);
    } else if (!kicker_placed) {
      p = Vec2(-0.2, 0.0);  // its front 0.09 m behind the ball at the centre
      kicker_placed = true;
    } else if (slot < slots.size()) {
      p = slots[slot++];
    } else {
      // Beside the goal (not in front of the goalie), a row further forward every four.
      const std::size_t k = slot++ - slots.size();
      const std::array<double, 4> ys{-0.85, -0.45, 0.45, 0.85};
      p = Vec2(-0.8 * hl + 0.2 * static_cast<double>(k / 4), ys[k % 4] * hw);
    }
    if (defends_positive_x) p = -p;
    out.push_back({p, defends_positive_x ? kPi : 0.0});
  }
  return out;
}

void place_kickoff_formation(Simulator& sim, TeamColor team, const std::vector<int>& ids,
                             int goalie_id, bool defends_positive_x, bool kicking) {
  const std::vector<Pose2> poses =
      kickoff_formation(sim.field(), ids, goalie_id, defends_positive_x, kicking);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (sim.has_robot(team, ids[i]))
      sim.place_robot(team, ids[i], poses[i]);
    else
      sim.add_robot(team, ids[i], poses[i]);
  }
}

}  // namespace playmaker::sim
