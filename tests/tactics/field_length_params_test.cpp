// Tactic length parameters written as field lengths (`block (dd + 150) (dd + 500) 0`) are
// resolved on the context's world every run, so one play works on any field.

#include <gtest/gtest.h>

#include <filesystem>

#include "playmaker/core/field.h"
#include "playmaker/source_tree.h"

#include "playmaker/play/parser.h"
#include "playmaker/tactics/tactic.h"
#include "test_world.h"

namespace playmaker::tactics {
namespace {

using testing::Ctx;
using testing::robot_at;
using testing::running_world;

// The Division B field, as config/fields/div_b.yaml has it.
FieldGeometry div_b() {
  return load_field(std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config/fields/div_b.yaml");
}

play::TacticCall parsed(const std::string& line) {
  const auto r = play::parse_play("PLAY T\nROLE 1\n\t" + line + "\n", "t.ply");
  EXPECT_TRUE(r.ok()) << line;
  return r.value ? r.value->roles.at(0).tactics.at(0) : play::TacticCall{};
}

// The distance from our goal centre the block stands at, on `field`, with the ball far away.
double block_distance_m(const FieldGeometry& field) {
  Ctx c;
  c.world = running_world({0.0, 0.3});
  c.world.field = field;
  auto t = make_tactic(parsed("block (dd + 150) (dd + 500) 0"));
  EXPECT_NE(t, nullptr);
  if (!t) return 0.0;
  const Result r = t->run(c.get(), robot_at(0, {0.0, 0.0}));
  return (r.intent.target.pos_m - field.our_goal_center()).norm();
}

TEST(FieldLengthParams, BlockStandsItsFieldRelativeMaximumFromOurGoalOnEachField) {
  EXPECT_NEAR(block_distance_m(FieldGeometry{}), 0.225 + 0.5, 1e-9);
  EXPECT_NEAR(block_distance_m(div_b()), 1.0 + 0.5, 1e-9);
}

TEST(FieldLengthParams, APlainLengthStaysMillimetres) {
  Ctx c;
  c.world = running_world({0.0, 0.3});
  c.world.field = div_b();
  auto t = make_tactic(parsed("block 150 1600 0"));
  const Result r = t->run(c.get(), robot_at(0, {0.0, 0.0}));
  EXPECT_NEAR((r.intent.target.pos_m - c.world.field.our_goal_center()).norm(), 1.6, 1e-9);
}

TEST(FieldLengthParams, DefendPointResolvesItsCoordinateAndLengthsOnTheField) {
  Ctx c;
  c.world = running_world({0.0, 0.0});
  c.world.field = div_b();
  auto t = make_tactic(parsed("defend_point {(our_goal) 0} (dd + 100) (dd + 400)"));
  const Result r = t->run(c.get(), robot_at(0, {0.0, 0.0}));
  EXPECT_NEAR(r.intent.target.pos_m.x(), -4.5 + 1.4, 1e-9);
  EXPECT_NEAR(r.intent.target.pos_m.y(), 0.0, 1e-9);
}

TEST(FieldLengthParams, VelocityInFieldLengthsPerSecond) {
  Ctx c;
  c.world = running_world();
  c.world.field = div_b();
  auto t = make_tactic(parsed("velocity (0.1 hl) (-0.1 hw) 0"));
  const Result r = t->run(c.get(), robot_at(0, {0.0, 0.0}));
  EXPECT_NEAR(r.intent.vel_mps.x(), 0.45, 1e-9);
  EXPECT_NEAR(r.intent.vel_mps.y(), -0.3, 1e-9);
}

}  // namespace
}  // namespace playmaker::tactics
