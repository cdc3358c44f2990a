// Today's kickoff rule for the body (tactics common.kickoff_keep_own_half, on in the divisions'
// configurations): until the ball is in play a position target keeps the whole body in our half.

#include <gtest/gtest.h>

#include "playmaker/play/parser.h"
#include "playmaker/tactics/tactic.h"
#include "test_world.h"

namespace playmaker::tactics {
namespace {

using testing::Ctx;
using testing::robot_at;
using testing::running_world;

Vec2 target_at_kickoff(bool keep_own_half, world::Side owner) {
  Ctx c;
  c.world = running_world({0.0, 0.0});
  c.world.game.phase = world::GamePhase::kKickoff;
  c.world.game.restart_owner = owner;
  c.config.common.kickoff_keep_own_half = keep_own_half;
  const auto r = play::parse_play("PLAY T\nROLE 1\n\tposition {600 900}\n", "t.ply");
  EXPECT_TRUE(r.ok());
  auto t = make_tactic(r.value->roles.at(0).tactics.at(0));
  EXPECT_NE(t, nullptr);
  if (!t) return {};
  return t->run(c.get(), robot_at(0, {-1.0, 0.9})).intent.target.pos_m;
}

TEST(KickoffRule, ATargetInTheirHalfStopsWithTheBodyInOurs) {
  for (const world::Side owner : {world::Side::kUs, world::Side::kThem}) {
    const Vec2 p = target_at_kickoff(true, owner);
    const TacticsConfig cfg;
    EXPECT_NEAR(p.x(), -(cfg.robot.radius_m + cfg.common.defense_area_margin_m), 1e-9);
    EXPECT_NEAR(p.y(), 0.9, 1e-9);
  }
}

TEST(KickoffRule, OffAsIn2002TheTargetStaysWhereThePlaySaid) {
  const Vec2 p = target_at_kickoff(false, world::Side::kThem);
  EXPECT_NEAR(p.x(), 0.6, 1e-9);
}

}  // namespace
}  // namespace playmaker::tactics
