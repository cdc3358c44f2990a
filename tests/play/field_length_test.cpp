// Field lengths (plays/README.md "Field lengths"): `(their_defense - 300)`, `(0.5 hl)` parse to
// coefficients of the field's sizes and evaluate on the world's field; the 2002 forms stay plain.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "playmaker/core/field.h"
#include "playmaker/play/conditions.h"
#include "playmaker/play/coordinates.h"
#include "playmaker/play/parser.h"
#include "playmaker/source_tree.h"

namespace playmaker::play {
namespace {

namespace fs = std::filesystem;

constexpr auto kHl = static_cast<std::size_t>(FieldSize::kHalfLength);
constexpr auto kHw = static_cast<std::size_t>(FieldSize::kHalfWidth);
constexpr auto kDd = static_cast<std::size_t>(FieldSize::kDefenseDepth);
constexpr auto kDw = static_cast<std::size_t>(FieldSize::kDefenseHalfWidth);
constexpr auto kPm = static_cast<std::size_t>(FieldSize::kPenaltyMark);

// The Division B field, as config/fields/div_b.yaml has it.
FieldGeometry div_b() {
  return load_field(std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config/fields/div_b.yaml");
}

world::World on_field(const FieldGeometry& f, Vec2 ball_m = {0.0, 0.0}) {
  world::World w;
  w.field = f;
  w.ball.pos_m = ball_m;
  w.ball.valid = true;
  w.high_level.ball_threshold_m = ball_m;
  return w;
}

std::string joined(const std::vector<Diagnostic>& diags) {
  std::string s;
  for (const auto& d : diags) s += d.to_string() + "\n";
  return s;
}

// ROLE 1's first tactic when `line` is its only one (line 3).
TacticCall tactic(const std::string& line) {
  const auto r = parse_play("PLAY T\nROLE 1\n\t" + line + "\n", "t.ply");
  EXPECT_TRUE(r.ok()) << line << "\n" << joined(r.diagnostics);
  if (!r.value) return {};
  return r.value->roles.at(0).tactics.at(0);
}
Coordinate coordinate(const std::string& text) {
  const TacticCall c = tactic("position " + text);
  return c.params.empty() ? Coordinate{} : c.params[0].coordinate;
}

TEST(FieldLengthForms, ALandmarkMinusMillimetres) {
  const Coordinate c = coordinate("{(their_defense - 300) 0}");
  EXPECT_EQ(c.vec_m, Vec2(-0.3, 0.0));
  FieldCoefficients x{};
  x[kHl] = 1.0;
  x[kDd] = -1.0;
  EXPECT_EQ(c.x_per_size, x);
  EXPECT_EQ(c.y_per_size, FieldCoefficients{});
  EXPECT_TRUE(c.relative());
  EXPECT_EQ(c.span, (SourceSpan{3, 11}));
}

TEST(FieldLengthForms, NumberTimesNameWithOrWithoutSpaceAndOptionalSpaces) {
  const Coordinate spaced = coordinate("{(0.5 hl) (-0.6 hw)}");
  EXPECT_EQ(spaced.x_per_size[kHl], 0.5);
  EXPECT_EQ(spaced.y_per_size[kHw], -0.6);
  EXPECT_EQ(spaced.vec_m, Vec2(0.0, 0.0));
  EXPECT_EQ(coordinate("{(0.5hl) (-0.6hw)}"), spaced);
  EXPECT_EQ(coordinate("{( 0.5 hl ) ( - 0.6 hw )}"), spaced);
  const Coordinate sum = coordinate("{(hl-300) (-hw+2dd+1.5e2)}");
  EXPECT_EQ(sum.vec_m, Vec2(-0.3, 0.15));
  EXPECT_EQ(sum.x_per_size[kHl], 1.0);
  EXPECT_EQ(sum.y_per_size[kHw], -1.0);
  EXPECT_EQ(sum.y_per_size[kDd], 2.0);
  // Only a number in parentheses: millimetres, as without them.
  EXPECT_EQ(coordinate("{(300) (-200)}"), coordinate("{300 -200}"));
}

TEST(FieldLengthForms, PrefixLettersStayAsTheyWere) {
  const Coordinate c = coordinate("{BBd (-0.1 hl) (-0.1 hw)}");
  EXPECT_EQ(c.side, SideRef::kBall);
  EXPECT_EQ(c.origin, OriginRef::kBall);
  EXPECT_TRUE(c.dynamic);
  EXPECT_EQ(c.x_per_size[kHl], -0.1);
  EXPECT_EQ(c.y_per_size[kHw], -0.1);
}

TEST(FieldLengthForms, RegionsTakeFieldLengthsForEveryLength) {
  const TacticCall r = tactic(
      "position_for_pass {R {(their_defense - 600) (-0.8 dw)} {(their_defense - 600) (0.8 dw)} "
      "(0.3 dd)}");
  ASSERT_EQ(r.params.size(), 1u);
  const Region& rect = r.params[0].region;
  EXPECT_EQ(rect.p1.y_per_size[kDw], -0.8);
  EXPECT_EQ(rect.p2.y_per_size[kDw], 0.8);
  EXPECT_EQ(rect.half_width_m, 0.0);
  EXPECT_EQ(rect.half_width_per_size[kDd], 0.3);
  const TacticCall c = tactic("position_for_loose_ball {C {(our_penalty) 0} 300}");
  const Region& circle = c.params[0].region;
  EXPECT_EQ(circle.p1.x_per_size[kHl], -1.0);
  EXPECT_EQ(circle.p1.x_per_size[kPm], 1.0);
  EXPECT_EQ(circle.radius_m, 0.3);
  EXPECT_FALSE(circle.radius().relative());
}

TEST(FieldLengthForms, TacticLengthParams) {
  const TacticCall b = tactic("block (dd + 150) (dd + 500) 1");
  ASSERT_EQ(b.params.size(), 3u);
  EXPECT_EQ(b.params[0].number, 0.15);
  EXPECT_EQ(b.params[0].per_size[kDd], 1.0);
  EXPECT_EQ(b.params[1].length().m, 0.5);
  EXPECT_EQ(b.params[2].integer, 1);
  const TacticCall d = tactic("defend_point {(our_goal) 0} (dd + 100) (dd + 400)");
  ASSERT_EQ(d.params.size(), 3u);
  EXPECT_EQ(d.params[0].coordinate.x_per_size[kHl], -1.0);
  EXPECT_EQ(d.params[2].length().on(FieldGeometry{}), 0.4 + 0.225);
  const TacticCall l = tactic("defend_line {(our_goal) (dw)} {(our_goal) (-dw)} (dd) (dd + 300)");
  EXPECT_EQ(l.params[2].per_size[kDd], 1.0);
  const TacticCall v = tactic("velocity (0.1 hl) 0 0");
  EXPECT_EQ(v.params[0].per_size[kHl], 0.1);
  // Equality sees the field part.
  EXPECT_NE(tactic("block (dd + 150) 500 1"), tactic("block 150 500 1"));
}

TEST(FieldLengthForms, PredicateArguments) {
  const auto r = parse_play(
      "PLAY T\nAPPLICABLE {ball_x_gt (0.3 hl)} {!ball_absy_gt (hw - 200)}\nROLE 1\n\tstop\n",
      "t.ply");
  ASSERT_TRUE(r.ok()) << joined(r.diagnostics);
  const Conjunction& c = r.value->applicable.at(0);
  EXPECT_EQ(c[0].arg, 0.0);
  EXPECT_EQ(c[0].arg_per_size[kHl], 0.3);
  EXPECT_EQ(c[1].arg, -0.2);
  EXPECT_EQ(c[1].arg_per_size[kHw], 1.0);
  EXPECT_TRUE(c[1].negated);
}

TEST(FieldLengthEvaluation, ScalesWithTheField) {
  const FieldGeometry f2002;
  const FieldGeometry b = div_b();
  const Coordinate c = coordinate("{(their_defense - 300) (-0.6 hw)}");
  const Vec2 small = evaluate(c, on_field(f2002));
  EXPECT_NEAR(small.x(), 1.4 - 0.225 - 0.3, 1e-12);
  EXPECT_NEAR(small.y(), -0.72, 1e-12);
  const Vec2 large = evaluate(c, on_field(b));
  EXPECT_NEAR(large.x(), 3.2, 1e-12);
  EXPECT_NEAR(large.y(), -1.8, 1e-12);
  // Every landmark on Division B.
  for (const auto& [text, x_m] : {std::pair{"their_goal", 4.5},
                                  {"our_goal", -4.5},
                                  {"their_defense", 3.5},
                                  {"our_defense", -3.5},
                                  {"their_penalty", -1.5},
                                  {"our_penalty", 1.5}}) {
    const Coordinate l = coordinate(std::string("{(") + text + ") 0}");
    EXPECT_NEAR(evaluate(l, on_field(b)).x(), x_m, 1e-12) << text;
  }
  const Coordinate s = coordinate("{(gw + dw + cr) (pm)}");
  EXPECT_NEAR(evaluate(s, on_field(b)).x(), 0.5 + 1.0 + 0.5, 1e-12);
  EXPECT_NEAR(evaluate(s, on_field(f2002)).x(), 0.3 + 0.5 + 0.23, 1e-12);
  EXPECT_NEAR(evaluate(s, on_field(f2002)).y(), 0.45, 1e-12);
}

TEST(FieldLengthEvaluation, TheSideLetterReflectsTheFieldTermsToo) {
  const Coordinate c = coordinate("{B (0.5 hl) (-0.6 hw + 100)}");
  const Vec2 ball_left = evaluate(c, on_field(div_b(), {0.0, 1.0}));
  EXPECT_NEAR(ball_left.y(), -1.7, 1e-12);
  const Vec2 ball_right = evaluate(c, on_field(div_b(), {0.0, -1.0}));
  EXPECT_NEAR(ball_right.y(), 1.7, 1e-12);
  EXPECT_NEAR(ball_right.x(), 2.25, 1e-12);
}

TEST(FieldLengthEvaluation, TheBallOriginAddsTheEvaluatedVector) {
  const Coordinate c = coordinate("{AB (-0.1 hl) 0}");
  const Vec2 p = evaluate(c, on_field(div_b(), {1.0, 0.5}));
  EXPECT_NEAR(p.x(), 0.55, 1e-12);
  EXPECT_NEAR(p.y(), 0.5, 1e-12);
}

TEST(FieldLengthEvaluation, FrozenUnlessDynamic) {
  CoordinateValue frozen(coordinate("{(0.5 hl) 0}"));
  CoordinateValue dynamic(coordinate("{d (0.5 hl) 0}"));
  EXPECT_NEAR(frozen.position(on_field(FieldGeometry{})).x(), 0.7, 1e-12);
  EXPECT_NEAR(dynamic.position(on_field(FieldGeometry{})).x(), 0.7, 1e-12);
  // The field changes (a geometry packet): the frozen one keeps its first value.
  EXPECT_NEAR(frozen.position(on_field(div_b())).x(), 0.7, 1e-12);
  EXPECT_NEAR(dynamic.position(on_field(div_b())).x(), 2.25, 1e-12);
}

TEST(FieldLengthEvaluation, ARegionsHalfWidthInFieldUnits) {
  const TacticCall t = tactic("position_for_pass {R {(0.5 hl) (-hw)} {(0.5 hl) (hw)} (0.3 dd)}");
  const Region& r = t.params.at(0).region;
  const ResolvedRegion small = resolve(r, on_field(FieldGeometry{}));
  EXPECT_NEAR(small.half_width_m, 0.0675, 1e-12);
  const ResolvedRegion large = resolve(r, on_field(div_b()));
  EXPECT_NEAR(large.half_width_m, 0.3, 1e-12);
  EXPECT_TRUE(large.contains({2.25 + 0.29, 0.0}));
  EXPECT_FALSE(small.contains({0.7 + 0.29, 0.0}));
  RegionValue value(r);
  EXPECT_NEAR(value.resolve(on_field(div_b())).half_width_m, 0.3, 1e-12);
  // Negative on a field: nothing, not an inside-out region.
  const TacticCall neg = tactic("position_for_pass {R {0 0} {100 0} (0.1 dd - 200)}");
  EXPECT_EQ(resolve(neg.params.at(0).region, on_field(FieldGeometry{})).half_width_m, 0.0);
}

TEST(FieldLengthEvaluation, APredicateArgumentOnTheWorldsField) {
  const auto r = parse_play("PLAY T\nAPPLICABLE {ball_x_gt (0.3 hl)}\nROLE 1\n\tstop\n", "t.ply");
  ASSERT_TRUE(r.ok());
  const PredicateTerm& t = r.value->applicable[0][0];
  // The ball at x = 1 m: beyond 0.3 × 1.4 on the 2002 field, short of 0.3 × 4.5 on Division B.
  EXPECT_TRUE(holds(t, on_field(FieldGeometry{}, {1.0, 0.0})));
  EXPECT_FALSE(holds(t, on_field(div_b(), {1.0, 0.0})));
  EXPECT_TRUE(holds(t, on_field(div_b(), {1.4, 0.0})));
}

struct BadLength {
  const char* text;  // a whole play
  int line;
  int column;
  const char* message;
};

// clang-format off
const BadLength kBadLengths[] = {
    {"PLAY T\nROLE 1\n\tposition {(hx) 0}\n", 3, 13,
     "unknown field size 'hx' in (hx): the sizes are hl hw gw dd dw pm cr and the landmarks "
     "their_goal our_goal their_defense our_defense their_penalty our_penalty"},
    {"PLAY T\nROLE 1\n\tposition {(their_defence - 300) 0}\n", 3, 13,
     "unknown field size 'their_defence' in (their_defence - 300): the sizes are hl hw gw dd dw pm "
     "cr and the landmarks their_goal our_goal their_defense our_defense their_penalty our_penalty; "
     "did you mean 'their_defense'?"},
    {"PLAY T\nROLE 1\n\tposition {() 0}\n", 3, 12,
     "empty field length '()': write millimetres and field sizes, e.g. (their_defense - 300) or "
     "(0.5 hl)"},
    {"PLAY T\nROLE 1\n\tposition {(hl 0}\n", 3, 12,
     "unbalanced '(': expected ')' to close the field length before the end of the line"},
    {"PLAY T\nROLE 1\n\tposition {(hl # 0)}\n", 3, 12,
     "unbalanced '(': expected ')' to close the field length before the end of the line"},
    {"PLAY T\nROLE 1\n\tposition {300) 0}\n", 3, 15,
     "unbalanced ')': no '(' opens it"},
    {"PLAY T\nROLE 1\n\tposition {(hl hw) 0}\n", 3, 16,
     "'hl hw' in (hl hw) multiplies a field size by a field size: a term is a number, a name, or "
     "a number times a name"},
    {"PLAY T\nROLE 1\n\tposition {(hl + ) 0}\n", 3, 18,
     "expected a number or a field size after '+' in (hl + ), saw ')'"},
    {"PLAY T\nROLE 1\n\tposition {(-) 0}\n", 3, 14,
     "expected a number or a field size after '-' in (-), saw ')'"},
    {"PLAY T\nROLE 1\n\tposition {(0.5 hl 300) 0}\n", 3, 20,
     "expected '+' or '-' between the terms of (0.5 hl 300), saw '3'"},
    {"PLAY T\nROLE 1\n\tblock (dd + 150) (dd * 2) 1\n", 3, 23,
     "expected '+' or '-' between the terms of (dd * 2), saw '*'"},
    {"PLAY T\nROLE 1\n\tposition {(hl ((hw)) 0}\n", 3, 16,
     "expected '+' or '-' between the terms of (hl ((hw), saw '('"},
    {"PLAY T\nAPPLICABLE {ball_x_gt (0.3 hx)}\nROLE 1\n\tstop\n", 2, 28,
     "unknown field size 'hx' in (0.3 hx): the sizes are hl hw gw dd dw pm cr and the landmarks "
     "their_goal our_goal their_defense our_defense their_penalty our_penalty"},
    {"PLAY T\nAPPLICABLE {n_opponents_our_side (hl)}\nROLE 1\n\tstop\n", 2, 34,
     "expected the argument of 'n_opponents_our_side' (a count of robots), saw '(hl)'"},
    {"PLAY T\nROLE 1\n\tposition_for_pass {R {0 0} {100 0} (+)}\n", 3, 39,
     "expected a number or a field size after '+' in (+), saw ')'"},
    {"PLAY T\nROLE 1\n\tsteal {(hl) (ab)}\n", 3, 15,
     "unknown field size 'ab' in (ab): the sizes are hl hw gw dd dw pm cr and the landmarks "
     "their_goal our_goal their_defense our_defense their_penalty our_penalty"},
};
// clang-format on

class BadFieldLength : public ::testing::TestWithParam<BadLength> {};

TEST_P(BadFieldLength, ReportsTheExactPlaceAndMessage) {
  const BadLength& c = GetParam();
  const auto r = parse_play(c.text, "t.ply");
  EXPECT_FALSE(r.value.has_value());
  ASSERT_FALSE(r.diagnostics.empty()) << c.text;
  const Diagnostic& d = r.diagnostics.front();
  EXPECT_EQ(r.diagnostics.size(), 1u) << joined(r.diagnostics);
  EXPECT_EQ(d.line, c.line) << joined(r.diagnostics);
  EXPECT_EQ(d.column, c.column) << joined(r.diagnostics);
  EXPECT_EQ(d.message, c.message);
}

INSTANTIATE_TEST_SUITE_P(Table, BadFieldLength, ::testing::ValuesIn(kBadLengths));

// Nothing the 2002 plays or the CMDragons files write is field-relative: they read as before.
// The 2002 plays (all but plays/divisions/, which is written in field lengths for Divisions A
// and B) are as they were: millimetres of the 2002 field.
TEST(FieldLengthForms, The2002PlaysHaveNoFieldRelativeLength) {
  int plays = 0;
  const fs::path root = fs::path(PLAYMAKER_SOURCE_DIR) / "plays";
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".ply") continue;
    if (e.path().parent_path() == root / "divisions") continue;
    const auto r = load_play(e.path());
    if (!r.value) continue;  // the linter tests own that
    ++plays;
    for (const Role& role : r.value->roles) {
      for (const TacticCall& call : role.tactics) {
        for (const Param& p : call.params) {
          EXPECT_FALSE(any(p.per_size)) << e.path();
          EXPECT_FALSE(p.coordinate.relative()) << e.path();
          EXPECT_FALSE(p.region.p1.relative() || p.region.p2.relative()) << e.path();
          EXPECT_FALSE(p.region.half_width().relative() || p.region.radius().relative());
        }
      }
    }
    for (const auto& conj : r.value->applicable)
      for (const PredicateTerm& t : conj) EXPECT_FALSE(t.length_arg().relative()) << e.path();
  }
  EXPECT_GT(plays, 10);
}

// ---------------------------------------------------------------------------------------------
// Playbooks: `robots N` and `robots N-M`.

PlayLoader one_play() {
  return [](const std::string& name) -> std::optional<ParseResult<Play>> {
    return parse_play("PLAY Good\nROLE 1\n\tstop\n", name + ".ply");
  };
}

TEST(PlaybookRobots, AnyTeamSizeByDefault) {
  const auto r = parse_playbook("1 good\n", "t.plb", one_play());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value->min_robots, 1);
  EXPECT_EQ(r.value->max_robots, 11);
}

TEST(PlaybookRobots, ARangeOrOneSizeAnywhereAWeightLineCanBe) {
  const auto range =
      parse_playbook("1 good\nrobots 6-11  # Division B and A\n", "t.plb", one_play());
  ASSERT_TRUE(range.ok()) << joined(range.diagnostics);
  EXPECT_EQ(range.value->min_robots, 6);
  EXPECT_EQ(range.value->max_robots, 11);
  EXPECT_EQ(range.value->entries.size(), 1u);
  const auto one = parse_playbook("robots 5\n1 good\n", "t.plb", one_play());
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one.value->min_robots, 5);
  EXPECT_EQ(one.value->max_robots, 5);
}

struct BadRobots {
  const char* text;
  int line;
  int column;
  const char* message;
};

// clang-format off
const BadRobots kBadRobots[] = {
    {"robots 5\n1 good\nrobots 6\n", 3, 1,
     "second 'robots' line (the first is at line 1): a playbook says its team sizes once"},
    {"robots 0\n1 good\n", 1, 8, "team sizes count from 1 to 11 robots, saw 0-0"},
    {"robots 6-12\n1 good\n", 1, 8, "team sizes count from 1 to 11 robots, saw 6-12"},
    {"robots 8-6\n1 good\n", 1, 8, "'robots 8-6': the smaller team size comes first"},
    {"robots\n1 good\n", 1, 7,
     "expected a team size N or N-M (robots on the field, the goalie included, 1 to 11) after "
     "'robots', saw end of line"},
    {"robots six\n1 good\n", 1, 8,
     "expected a team size N or N-M (robots on the field, the goalie included, 1 to 11) after "
     "'robots', saw 'six'"},
    {"robots 2-4 7\n1 good\n", 1, 12, "unexpected '7' after the team sizes"},
};
// clang-format on

class BadPlaybookRobots : public ::testing::TestWithParam<BadRobots> {};

TEST_P(BadPlaybookRobots, ReportsTheExactPlaceAndMessage) {
  const BadRobots& c = GetParam();
  const auto r = parse_playbook(c.text, "t.plb", one_play());
  ASSERT_EQ(r.diagnostics.size(), 1u) << joined(r.diagnostics);
  EXPECT_EQ(r.diagnostics[0].line, c.line);
  EXPECT_EQ(r.diagnostics[0].column, c.column);
  EXPECT_EQ(r.diagnostics[0].message, c.message);
  ASSERT_TRUE(r.value.has_value());
  EXPECT_EQ(r.value->entries.size(), 1u);  // the rest still loads
}

INSTANTIATE_TEST_SUITE_P(Table, BadPlaybookRobots, ::testing::ValuesIn(kBadRobots));

TEST(PlayRoles, TenRolesForDivisionA) {
  std::string text = "PLAY T\nFIXEDROLES 10 9 8 7 6 5 4 3 2 1\n";
  for (int i = 1; i <= 10; ++i) text += "ROLE " + std::to_string(i) + "\n\tstop\n";
  const auto r = parse_play(text, "t.ply");
  ASSERT_TRUE(r.ok()) << joined(r.diagnostics);
  EXPECT_EQ(r.value->roles.size(), 10u);
  EXPECT_EQ(r.value->fixed_roles.front(), 9);
}

}  // namespace
}  // namespace playmaker::play
