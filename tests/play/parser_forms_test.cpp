// The play parser on valid input: each form of the language and the syntax tree it gives
// (play-language-facts.md §1.2–§1.7), spans included.

#include <gtest/gtest.h>

#include <string>

#include "playmaker/play/parser.h"

namespace playmaker::play {
namespace {

std::string joined(const std::vector<Diagnostic>& diags) {
  std::string s;
  for (const auto& d : diags) s += d.to_string() + "\n";
  return s;
}

// The first tactic of ROLE 1 when `line` is written as its only tactic (line 3, column 2).
TacticCall first_tactic(const std::string& line) {
  const auto r =
      parse_play("PLAY T\nROLE 1\n\t" + line + "\nROLE 2\n\tstop\nROLE 3\n\tstop\n", "t.ply");
  EXPECT_TRUE(r.ok()) << line << "\n" << joined(r.diagnostics);
  if (!r.value) return {};
  return r.value->roles.at(0).tactics.at(0);
}

Coordinate coord(SideRef side, OriginRef origin, bool dynamic, double x_m, double y_m, int col) {
  return {side, origin, dynamic, Vec2(x_m, y_m), {3, col}};
}

struct CoordinateForm {
  const char* text;  // after "position "
  Coordinate expected;
};

class CoordinateForms : public ::testing::TestWithParam<CoordinateForm> {};

TEST_P(CoordinateForms, ParseToTheirSyntaxTree) {
  const auto& c = GetParam();
  const TacticCall call = first_tactic(std::string("position ") + c.text);
  ASSERT_EQ(call.params.size(), 1u);
  EXPECT_EQ(call.params[0].kind, Param::Kind::kCoordinate);
  EXPECT_EQ(call.params[0].coordinate, c.expected) << c.text;
}

using S = SideRef;
using O = OriginRef;
INSTANTIATE_TEST_SUITE_P(
    Table, CoordinateForms,
    ::testing::Values(
        CoordinateForm{"{-1400 1150}", coord(S::kAbsolute, O::kAbsolute, false, -1.4, 1.15, 11)},
        CoordinateForm{"{ -1400 1150 }", coord(S::kAbsolute, O::kAbsolute, false, -1.4, 1.15, 11)},
        CoordinateForm{"-100 0", coord(S::kAbsolute, O::kAbsolute, false, -0.1, 0.0, 11)},
        CoordinateForm{"{B 1100 800}", coord(S::kBall, O::kAbsolute, false, 1.1, 0.8, 11)},
        CoordinateForm{"B 1100 800", coord(S::kBall, O::kAbsolute, false, 1.1, 0.8, 11)},
        CoordinateForm{"{BB 0 -300}", coord(S::kBall, O::kBall, false, 0.0, -0.3, 11)},
        CoordinateForm{"{BBd -300 -500}", coord(S::kBall, O::kBall, true, -0.3, -0.5, 11)},
        CoordinateForm{"{AB 250 0}", coord(S::kAbsolute, O::kBall, false, 0.25, 0.0, 11)},
        CoordinateForm{"{A 1 2}", coord(S::kAbsolute, O::kAbsolute, false, 0.001, 0.002, 11)},
        CoordinateForm{"{S 500 -200}", coord(S::kStrong, O::kAbsolute, false, 0.5, -0.2, 11)},
        CoordinateForm{"{Od 500 -200}", coord(S::kBallOrStrong, O::kAbsolute, true, 0.5, -0.2, 11)},
        CoordinateForm{"{G 700 0}", coord(S::kField, O::kAbsolute, false, 0.7, 0.0, 11)},
        CoordinateForm{"{d 1.5 -2.5}",
                       coord(S::kAbsolute, O::kAbsolute, true, 0.0015, -0.0025, 11)},
        CoordinateForm{"{SBd 0 1e3}", coord(S::kStrong, O::kBall, true, 0.0, 1.0, 11)}));

TEST(PlayForms, RegionsInBothShapes) {
  const TacticCall rect = first_tactic("dribble_to_shoot { R { B 1100 800 } { B 700 800 } 300}");
  ASSERT_EQ(rect.params.size(), 1u);
  Region expected_rect;
  expected_rect.kind = Region::Kind::kRectangle;
  expected_rect.p1 = coord(S::kBall, O::kAbsolute, false, 1.1, 0.8, 23);
  expected_rect.p2 = coord(S::kBall, O::kAbsolute, false, 0.7, 0.8, 38);
  expected_rect.half_width_m = 0.3;
  expected_rect.span = {3, 19};
  EXPECT_EQ(rect.params[0].region, expected_rect);

  const TacticCall circle = first_tactic("position_for_loose_ball {C {BBd 0 0} 250}");
  Region expected_circle;
  expected_circle.kind = Region::Kind::kCircle;
  expected_circle.p1 = coord(S::kBall, O::kBall, true, 0.0, 0.0, 29);
  expected_circle.radius_m = 0.25;
  expected_circle.span = {3, 26};
  EXPECT_EQ(circle.params[0].region, expected_circle);

  // Without the outer braces, as the grammar allows.
  const TacticCall bare = first_tactic("position_for_pass R {1000 0} {700 0} 500");
  EXPECT_EQ(bare.params[0].region.half_width_m, 0.5);
  EXPECT_EQ(bare.params[0].region.p2.vec_m, Vec2(0.7, 0.0));
}

TEST(PlayForms, ShootModesAndTheirDefaults) {
  const TacticCall plain = first_tactic("shoot");
  ASSERT_EQ(plain.params.size(), 1u);
  EXPECT_EQ(plain.params[0].keyword, "A");
  EXPECT_EQ(plain.params[0].span, (SourceSpan{3, 2}));  // a default points at the tactic
  EXPECT_EQ(first_tactic("shoot N").params.at(0).keyword, "N");
  const TacticCall deflect = first_tactic("shoot D 2");
  ASSERT_EQ(deflect.params.size(), 2u);
  EXPECT_EQ(deflect.params[0].keyword, "D");
  EXPECT_EQ(deflect.params[1].kind, Param::Kind::kRole);
  EXPECT_EQ(deflect.params[1].integer, 2);
  EXPECT_EQ(deflect.params[1].span, (SourceSpan{3, 10}));
}

TEST(PlayForms, EveryParameterKind) {
  const TacticCall block = first_tactic("block 320 900 -1");
  ASSERT_EQ(block.params.size(), 3u);
  EXPECT_EQ(block.params[0].kind, Param::Kind::kLength);
  EXPECT_DOUBLE_EQ(block.params[0].number, 0.32);
  EXPECT_DOUBLE_EQ(block.params[1].number, 0.9);
  EXPECT_EQ(block.params[2].kind, Param::Kind::kInteger);
  EXPECT_EQ(block.params[2].integer, -1);

  const TacticCall vel = first_tactic("velocity 500 -250 1.5");
  EXPECT_DOUBLE_EQ(vel.params[0].number, 0.5);  // mm/s -> m/s
  EXPECT_DOUBLE_EQ(vel.params[1].number, -0.25);
  EXPECT_DOUBLE_EQ(vel.params[2].number, 1.5);  // rad/s as written

  const TacticCall pos = first_tactic("position {-100 0} {BBd -1.57}");
  ASSERT_EQ(pos.params.size(), 2u);
  EXPECT_EQ(pos.params[1].kind, Param::Kind::kDirection);
  EXPECT_EQ(pos.params[1].direction,
            (Direction{S::kBall, O::kBall, true, -1.57, SourceSpan{3, 20}}));
  EXPECT_EQ(first_tactic("position_for_start {-100 250}").params.size(), 1u);

  const TacticCall pass = first_tactic("pass 1");
  EXPECT_EQ(pass.params.at(0).kind, Param::Kind::kRole);
  EXPECT_EQ(pass.params.at(0).integer, 1);

  EXPECT_EQ(first_tactic("steal").params.size(), 0u);
  EXPECT_EQ(first_tactic("steal {1400 0}").params.at(0).coordinate.vec_m, Vec2(1.4, 0.0));
  const TacticCall line = first_tactic("defend_line {B -1100 -250} {B -700 -250} 0 200");
  ASSERT_EQ(line.params.size(), 4u);
  EXPECT_DOUBLE_EQ(line.params[3].number, 0.2);
}

TEST(PlayForms, MarkAcceptsBothSpellingsAndDefaultsToTheBall) {
  const std::string head = "PLAY T\nOROLE 0 best_shot\nROLE 1\n\t";
  for (const char* from : {"ball", "from_ball", "shot", "from_shot", "our_goal", "from_our_goal",
                           "their_goal", "from_their_goal"}) {
    const auto r = parse_play(head + "mark 0 " + from + "\n", "t.ply");
    ASSERT_TRUE(r.ok()) << from << joined(r.diagnostics);
    EXPECT_EQ(r.value->roles[0].tactics[0].params.at(1).keyword, from);
  }
  const auto r = parse_play(head + "mark 0\n", "t.ply");
  ASSERT_TRUE(r.ok()) << joined(r.diagnostics);
  EXPECT_EQ(r.value->roles[0].tactics[0].params.at(1).keyword, "ball");
}

TEST(PlayForms, AWholePlayGivesItsSyntaxTree) {
  const char* text =
      "# a comment line (our extension)\n"
      "PLAY Two Attackers, Corner Dribble 1\n"
      "\n"
      "APPLICABLE offense in_their_corner\n"
      "APPLICABLE {!ball_x_lt -700} {n_opponents_our_side 2}\n"
      "DONE aborted !offense   # trailing comment\n"
      "DONE succeeded {ball_absy_gt 350}\n"
      "TIMEOUT 15\r\n"
      "FIXEDROLES 2 1\n"
      "OROLE 0 closest_to_shot\n"
      "ROLE 1: the dribbler\n"
      "\tdribble_to_shoot {C {B 1100 800} 300}\n"
      "\tshoot A\n"
      "\tnone\n"
      "ROLE 2\n"
      "\tmark 0 from_shot\n"
      "\tNULL\n";
  const auto r = parse_play(text, "plays/t.ply");
  ASSERT_TRUE(r.ok()) << joined(r.diagnostics);
  const Play& p = *r.value;

  Play expected;
  expected.name = "Two Attackers, Corner Dribble 1";
  expected.file = "plays/t.ply";
  expected.span = {2, 1};
  using P = world::Predicate;
  expected.applicable = {
      {{P::kOffense, false, 0.0, {4, 12}}, {P::kInTheirCorner, false, 0.0, {4, 20}}},
      {{P::kBallXLt, true, -0.7, {5, 12}}, {P::kNOpponentsOurSide, false, 2.0, {5, 30}}}};
  expected.done = {{Outcome::kAborted, {{P::kOffense, true, 0.0, {6, 14}}}, {6, 1}},
                   {Outcome::kSucceeded, {{P::kBallAbsYGt, false, 0.35, {7, 16}}}, {7, 1}}};
  expected.timeout_s = 15.0;
  expected.fixed_roles = {1, 0};
  expected.opponent_roles = {{0, world::OpponentSelector::kClosestToShot, {10, 1}}};

  Role r1;
  r1.span = {11, 1};
  TacticCall dribble{"dribble_to_shoot", {}, {12, 2}};
  Param region;
  region.kind = Param::Kind::kRegion;
  region.span = {12, 19};
  region.region.kind = Region::Kind::kCircle;
  region.region.p1 = {S::kBall, O::kAbsolute, false, Vec2(1.1, 0.8), {12, 22}};
  region.region.radius_m = 0.3;
  region.region.span = {12, 19};
  dribble.params.push_back(region);
  TacticCall shoot{"shoot", {}, {13, 2}};
  Param a;
  a.kind = Param::Kind::kKeyword;
  a.keyword = "A";
  a.span = {13, 8};
  shoot.params.push_back(a);
  r1.tactics = {dribble, shoot};

  Role r2;
  r2.span = {15, 1};
  TacticCall mark{"mark", {}, {16, 2}};
  Param orole;
  orole.kind = Param::Kind::kOpponentRole;
  orole.integer = 0;
  orole.span = {16, 7};
  Param from;
  from.kind = Param::Kind::kKeyword;
  from.keyword = "from_shot";
  from.span = {16, 9};
  mark.params = {orole, from};
  r2.tactics = {mark};
  expected.roles = {r1, r2};

  EXPECT_EQ(p.applicable, expected.applicable);
  EXPECT_EQ(p.done, expected.done);
  EXPECT_EQ(p.opponent_roles, expected.opponent_roles);
  EXPECT_EQ(p.roles[0], expected.roles[0]);
  EXPECT_EQ(p.roles[1], expected.roles[1]);
  EXPECT_EQ(p, expected);
}

TEST(PlayForms, OneToMaxRolesAndTheDefaultTimeout) {
  std::string text = "PLAY T\n";
  for (int i = 1; i <= kMaxRoles; ++i) {
    text += "ROLE " + std::to_string(i) + "\n\tstop\n";
    const auto r = parse_play(text, "t.ply");
    ASSERT_TRUE(r.ok()) << joined(r.diagnostics);
    EXPECT_EQ(r.value->roles.size(), static_cast<std::size_t>(i));
    EXPECT_EQ(r.value->timeout_s, kDefaultTimeoutS);
    EXPECT_TRUE(r.value->applicable.empty());
  }
}

TEST(PlayForms, NoneEndsARoleInEverySpelling) {
  for (const char* none : {"none", "None", "NULL"}) {
    const auto r = parse_play(std::string("PLAY T\nROLE 1\n\tstop\n\t") + none + "\n", "t.ply");
    ASSERT_TRUE(r.ok()) << joined(r.diagnostics);
    EXPECT_EQ(r.value->roles[0].tactics.size(), 1u);
  }
}

}  // namespace
}  // namespace playmaker::play
