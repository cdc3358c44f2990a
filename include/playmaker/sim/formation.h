#pragma once
// Where robots stand at a kickoff: each team in its own half, facing the other goal, the goalie
// on its goal line, the kicking team's kicker behind the ball, everybody else outside the centre
// circle (the rules' 0.5 m in Divisions A/B scale with the field's centre circle here).

#include <vector>

#include "playmaker/core/field.h"
#include "playmaker/core/geometry.h"
#include "playmaker/core/team.h"
#include "playmaker/sim/simulator.h"

namespace playmaker::sim {

// Poses for `ids` (in that order) in the vision frame. `goalie_id` (may be -1) goes in goal; the
// first of the others is the kicker when `kicking`.
[[nodiscard]] std::vector<Pose2> kickoff_formation(const FieldGeometry& field,
                                                   const std::vector<int>& ids, int goalie_id,
                                                   bool defends_positive_x, bool kicking);

// Adds the robots that are missing, places all of `ids` at the kickoff formation at rest.
void place_kickoff_formation(Simulator& sim, TeamColor team, const std::vector<int>& ids,
                             int goalie_id, bool defends_positive_x, bool kicking);

}  // namespace playmaker::sim
