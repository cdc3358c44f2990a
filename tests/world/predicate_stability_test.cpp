// The predicates' hysteresis with the whole world model: a ball resting on a boundary under camera
// noise, with a robot of each team at the possession radius, must not make any predicate flicker.

#include <gtest/gtest.h>

#include "playmaker/world/predicates.h"
#include "sim_world.h"

namespace playmaker::world {
namespace {

using testing::quiet_sim;
using testing::SimWorld;

struct Case {
  const char* name;
  Vec2 ball;
};

// Ball positions on each boundary of §1.5 (after the 100 mm dead band, which the ball reaches
// from the centre): the ±400 mm field-position lines, y = 0, and the corner's corner.
const Case kCases[] = {
    {"their side line", {0.5, 0.0}}, {"our side line", {-0.5, 0.0}}, {"at x = 400 mm", {0.4, 0.0}},
    {"centre, y = 0", {0.0, 0.0}},   {"their corner", {1.185, 0.6}}, {"our corner", {-1.185, -0.6}},
};

void add_pair(SimWorld& h, Vec2 ball, double their_distance_m) {
  // One of ours exactly at the possession radius (180 mm), one of theirs, facing away.
  h.sim.add_robot(TeamColor::kBlue, 0, {ball + Vec2(0.0, 0.18), kPi / 2});
  h.sim.add_robot(TeamColor::kYellow, 0, {ball + Vec2(0.0, -their_distance_m), -kPi / 2});
}

TEST(PredicateStability, NoFlickerOnABoundaryUnderNoise) {
  // Both teams at 180 mm, and ours alone at 180 mm (theirs 0.8 m away).
  for (const double their_distance_m : {0.18, 0.8})
    for (const Case& c : kCases) {
      SimWorld h(quiet_sim(2), 50);
      h.sim.place_ball(c.ball);
      add_pair(h, c.ball, their_distance_m);
      h.sim.add_robot(TeamColor::kYellow, 1, {{-0.9, 0.9}, 0.0});  // far from any boundary
      RefereeMessage start;
      start.command = RefereeCommand::kForceStart;
      start.command_counter = 1;
      h.referee.push_back(start);

      std::array<int, kPredicates.size()> changes{};
      std::array<bool, kPredicates.size()> last{};
      for (int k = 0; k < 660; ++k) {  // 1 s to settle, then 10 s
        const World w = h.step();
        for (std::size_t i = 0; i < kPredicates.size(); ++i) {
          const auto& info = kPredicates[i];
          // Arguments on the boundaries too: x = ±400 mm, |y| = 0 and 500 mm, one opponent.
          double arg = 0.0;
          if (info.predicate == Predicate::kBallXGt || info.predicate == Predicate::kBallXLt)
            arg = c.ball.x() > 0 ? 0.4 : -0.4;
          if (info.predicate == Predicate::kBallAbsYGt || info.predicate == Predicate::kBallAbsYLt)
            arg = 0.5;
          if (info.predicate == Predicate::kNOpponentsOurSide) arg = 1;
          const bool v = evaluate(info.predicate, w, arg);
          if (k > 60 && v != last[i]) ++changes[i];
          last[i] = v;
        }
      }
      for (std::size_t i = 0; i < kPredicates.size(); ++i)
        EXPECT_LE(changes[i], 1) << c.name << ", theirs at " << their_distance_m
                                 << " m: " << kPredicates[i].name;
    }
}

// And the dead band does follow a real crossing, once.
TEST(PredicateStability, ARealCrossingChangesThePredicateOnce) {
  SimWorld h(quiet_sim(2), 51);
  h.sim.place_ball({0.0, 0.0}, {1.0, 0.0});  // rolls to x = 1.25 m and stops
  int changes = 0;
  bool last = false;
  for (int k = 0; k < 300; ++k) {
    const bool v = evaluate(Predicate::kTheirSide, h.step());
    if (k > 0 && v != last) ++changes;
    last = v;
  }
  EXPECT_TRUE(last);
  EXPECT_EQ(changes, 1);
}

}  // namespace
}  // namespace playmaker::world
