// The play parser on malformed input: every case pins the first diagnostic's line, column and
// message and the number of diagnostics (STYLE.md habit 8).

#include <gtest/gtest.h>

#include <string>

#include "playmaker/play/parser.h"

namespace playmaker::play {
namespace {

struct BadPlay {
  const char* text;
  int line;
  int column;
  std::size_t count;
  const char* message;
};

// clang-format off
const BadPlay kBadPlays[] = {
    {"PLAY T\nAPPLICABEL offense\nROLE 1\n\tshoot A\n",
     2, 1, 1,
     "unknown keyword 'APPLICABEL'; did you mean 'APPLICABLE'?"},
    {"PLAY T\nAPPLICABLE offence\nROLE 1\n\tshoot A\n",
     2, 12, 1,
     "unknown predicate 'offence'; did you mean 'offense'? (plays/README.md lists the predicates)"},
    {"PLAY T\nAPPLICABLE\nROLE 1\n\tshoot A\n",
     2, 11, 1,
     "expected a predicate after APPLICABLE, saw end of line"},
    {"PLAY T\nAPPLICABLE ball_x_gt 100\nROLE 1\n\tshoot A\n",
     2, 12, 1,
     "predicate 'ball_x_gt' takes an argument: write {ball_x_gt X}"},
    {"PLAY T\nAPPLICABLE {ball_x_gt}\nROLE 1\n\tshoot A\n",
     2, 22, 1,
     "expected the argument of 'ball_x_gt' (a length in mm), saw '}'"},
    {"PLAY T\nAPPLICABLE {offense 3}\nROLE 1\n\tshoot A\n",
     2, 21, 1,
     "predicate 'offense' takes no argument, saw '3'"},
    {"PLAY T\nAPPLICABLE {ball_x_gt 100\nROLE 1\n\tshoot A\n",
     2, 26, 1,
     "expected '}' to close the predicate opened at column 12, saw end of line"},
    {"PLAY T\nAPPLICABLE {n_opponents_our_side 1.5}\nROLE 1\n\tshoot A\n",
     2, 34, 1,
     "expected the argument of 'n_opponents_our_side' (a count of robots), saw '1.5'"},
    {"PLAY T\nDONE success offense\nROLE 1\n\tshoot A\n",
     2, 6, 1,
     "unknown DONE status 'success'; expected succeeded, failed, aborted or completed"},
    {"PLAY T\nDONE aborted\nROLE 1\n\tshoot A\n",
     2, 13, 1,
     "expected a predicate after DONE, saw end of line"},
    {"PLAY T\nTIMEOUT ten\nROLE 1\n\tshoot A\n",
     2, 9, 1,
     "expected the timeout in seconds after TIMEOUT, saw 'ten'"},
    {"PLAY T\nTIMEOUT -1\nROLE 1\n\tshoot A\n",
     2, 9, 1,
     "the timeout must be >= 0 seconds, saw '-1'"},
    {"PLAY T\nTIMEOUT 5 6\nROLE 1\n\tshoot A\n",
     2, 11, 1,
     "unexpected '6' after the timeout"},
    {"PLAY T\nTIMEOUT 5\nTIMEOUT 6\nROLE 1\n\tshoot A\n",
     3, 1, 1,
     "second TIMEOUT (the first is at line 2)"},
    {"PLAY T\nOROLE 0 closest_to_goal\nROLE 1\n\tshoot A\n",
     2, 9, 1,
     "unknown opponent selector 'closest_to_goal'; did you mean 'closest_to_ball'?"},
    {"PLAY T\nOROLE 1 best_shot\nROLE 1\n\tshoot A\n",
     2, 7, 1,
     "OROLE 1 is declared as number 0: tactics refer to OROLEs in declaration order, so number them 0, 1, 2..."},
    {"PLAY T\nROLE 1\n\tshoot A\n\tmark 0\n",
     4, 7, 1,
     "'mark' refers to OROLE 0, but the play declares no OROLE"},
    {"PLAY T\nOROLE 0 best_shot\nROLE 1\n\tshoot A\n\tmark 1\n",
     5, 7, 1,
     "'mark' refers to OROLE 1, but the play declares only OROLE 0"},
    {"PLAY T\nROLE 1\n\tshot A\n",
     3, 2, 1,
     "unknown tactic 'shot'; did you mean 'shoot'? (plays/README.md lists the tactics)"},
    {"PLAY T\nROLE 1\n\tpass 5\nROLE 2\n\tstop\n",
     3, 7, 1,
     "'pass' refers to role 5, but the play's roles are 0 to 1 (role indices count from 0: ROLE 1 is 0)"},
    {"PLAY T\nROLE 1\n\tpass 0\nROLE 2\n\tstop\n",
     3, 7, 1,
     "'pass' in ROLE 1 refers to its own role (index 0)"},
    {"PLAY T\nROLE 1\n\tshoot X\n",
     3, 8, 1,
     "unknown keyword 'X' for <mode> of 'shoot'; expected A, N or D"},
    {"PLAY T\nROLE 1\n\tshoot D\nROLE 2\n\tstop\n",
     3, 9, 1,
     "expected <role> of 'shoot' (a role index, counted from 0), saw end of line"},
    {"PLAY T\nROLE 1\n\tblock 300 500\n",
     3, 15, 1,
     "expected <side_pref> of 'block' (an integer), saw end of line"},
    {"PLAY T\nROLE 1\n\tblock 300 500 2\n",
     3, 16, 1,
     "<side_pref> of 'block' must be -1 to 1, saw '2'"},
    {"PLAY T\nROLE 1\n\tblock 300 x 1\n",
     3, 12, 1,
     "expected <max_dist_mm> of 'block' (a length in mm), saw 'x'"},
    {"PLAY T\nROLE 1\n\tstop now\n",
     3, 7, 1,
     "unexpected 'now' after the parameters of 'stop' (stop)"},
    {"PLAY T\nROLE 1\n\tdefend_point {Q 100 200} 0 500\n",
     3, 16, 1,
     "bad coordinate prefix 'Q': expected a side letter A, B, S, O or G, then an origin letter A or B, then d, e.g. 'BBd'"},
    {"PLAY T\nROLE 1\n\tdefend_point {100 200 0 500\n",
     3, 24, 1,
     "expected '}' to close the coordinate opened at column 15, saw '0'"},
    {"PLAY T\nROLE 1\n\tdribble_to_shoot {X {1 2} {3 4} 5}\n",
     3, 20, 1,
     "expected <region> of 'dribble_to_shoot' ({R p1 p2 w} or {C c r}), saw 'X'"},
    {"PLAY T\nROLE 1\n\tdribble_to_shoot {R {1 2} {3 4} -5}\n",
     3, 34, 1,
     "the region's half-width must be >= 0, saw '-5'"},
    {"PLAY T\nROLE 1\n\tmark 0 from_goal\nOROLE 0 best_shot\n",
     3, 9, 2,
     "unknown keyword 'from_goal' for <from> of 'mark'; did you mean 'from_ball'?"},
    {"PLAY T\nROLE 1\n\tshoot A\n\tnone\n\tclear\n",
     5, 2, 1,
     "'clear' after 'none' in ROLE 1 is never run: 'none' ends the role's tactics"},
    {"PLAY T\nROLE 1\n\tnone\n",
     2, 1, 1,
     "ROLE 1 has no tactic: a role runs at least one"},
    {"PLAY T\nROLE 1\n\tshoot A\nAPPLICABLE offense\n",
     4, 1, 1,
     "'APPLICABLE' after the first ROLE: APPLICABLE, DONE, TIMEOUT, FIXEDROLES and OROLE come before the roles"},
    {"APPLICABLE offense\nROLE 1\n\tshoot A\n",
     1, 1, 1,
     "expected 'PLAY <name>' before 'APPLICABLE': a play file starts with its PLAY line"},
    {"",
     1, 1, 1,
     "empty play file: expected 'PLAY <name>'"},
    {"PLAY T\nAPPLICABLE offense\n",
     2, 1, 1,
     "the play has no ROLE: a play has 1 to 10 roles"},
    {"PLAY T\nshoot A\nROLE 1\n\tshoot A\n",
     2, 1, 1,
     "tactic 'shoot' before the first ROLE: write 'ROLE 1' above it"},
    {"PLAY T\nROLE 1\n\tshoot A\nROLE 2\n\tstop\nROLE 3\n\tstop\nROLE 4\n\tstop\nROLE 5\n\tstop\nROLE 6\n\tstop\n"
     "ROLE 7\n\tstop\nROLE 8\n\tstop\nROLE 9\n\tstop\nROLE 10\n\tstop\nROLE 11\n\tstop\n",
     22, 1, 1,
     "a play has at most 10 roles; this is role 11"},
    {"PLAY T\nFIXEDROLES 1 2\nROLE 1\n\tshoot A\n",
     2, 1, 1,
     "FIXEDROLES lists 2 robot slots but the play has 1 role"},
    {"PLAY T\nFIXEDROLES 0\nROLE 1\n\tshoot A\n",
     2, 12, 1,
     "FIXEDROLES slots count from 1 to 10, saw '0'"},
    {"PLAY T\nFIXEDROLES 1 1\nROLE 1\n\tshoot A\nROLE 2\n\tstop\n",
     2, 1, 1,
     "FIXEDROLES must list each slot 1 to 2 once"},
    {"PLAY T\nROLE 2\n\tshoot A\n",
     2, 6, 1,
     "ROLE 2 is the play's role 1: number the roles 1, 2, 3... in order"},
    {"PLAY\nROLE 1\n\tshoot A\n",
     1, 5, 1,
     "expected the play's name after PLAY, saw end of line"},
    {"PLAY T\nPLAY U\nROLE 1\n\tshoot A\n",
     2, 1, 1,
     "second PLAY line (the first is at line 1): one play per file"},
    {"PLAY T\nROLE 1\n\tdefend_point {100 2e999} 0 500\n",
     3, 20, 1,
     "number '2e999' is out of range"},
    {"PLAY T\nROLE 1\n\tblock 12ab 500 1\n",
     3, 8, 1,
     "malformed number '12ab'"},
    {"PLAY T\nROLE 1\n\tshoot A @\n",
     3, 10, 1,
     "unexpected character '@'"},
    {"PLAY T\nROLE 1\n\tposition {100 200} {AB}\n",
     3, 24, 1,
     "expected the angle of <facing> of 'position' (radians), saw '}'"},
    {"PLAY T\nROLE 1\n\tvelocity 1 2\n",
     3, 14, 1,
     "expected <va_radps> of 'velocity' (a number), saw end of line"},
    {"PLAY T\nAPPLICABLE !{offense}\nROLE 1\n\tshoot A\n",
     2, 13, 1,
     "expected a predicate, saw '{'"},
};
// clang-format on

class MalformedPlay : public ::testing::TestWithParam<BadPlay> {};

TEST_P(MalformedPlay, ReportsTheExactPlaceAndMessage) {
  const BadPlay& c = GetParam();
  const auto r = parse_play(c.text, "t.ply");
  EXPECT_FALSE(r.value.has_value());
  ASSERT_FALSE(r.diagnostics.empty()) << c.text;
  std::string all;
  for (const auto& d : r.diagnostics) all += d.to_string() + "\n";
  EXPECT_EQ(r.diagnostics.size(), c.count) << all;
  const Diagnostic& d = r.diagnostics.front();
  EXPECT_EQ(d.file, "t.ply");
  EXPECT_EQ(d.line, c.line) << all;
  EXPECT_EQ(d.column, c.column) << all;
  EXPECT_EQ(d.message, c.message);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedPlay, ::testing::ValuesIn(kBadPlays));

TEST(MalformedPlay, TableHasAtLeastTwentyFiveCases) {
  EXPECT_GE(std::size(kBadPlays), 25u);
}

TEST(Diagnostic, PrintsGnuStyle) {
  EXPECT_EQ((Diagnostic{"plays/a.ply", 3, 7, "unknown tactic 'x'"}).to_string(),
            "plays/a.ply:3:7: error: unknown tactic 'x'");
  EXPECT_EQ((Diagnostic{"plays/a.ply", 0, 0, "cannot read the play: no such file"}).to_string(),
            "plays/a.ply: error: cannot read the play: no such file");
}

TEST(MalformedPlay, ReportsSeveralErrorsAndRecoversAtTheNextLine) {
  const auto r = parse_play(
      "PLAY T\n"
      "APPLICABLE offence\n"
      "DONE win offense\n"
      "ROLE 1\n"
      "\tshot A\n"
      "\tblock 1 2\n"
      "ROLE 2\n"
      "\tstop\n",
      "t.ply");
  ASSERT_EQ(r.diagnostics.size(), 4u);
  EXPECT_EQ(r.diagnostics[0].line, 2);
  EXPECT_EQ(r.diagnostics[1].line, 3);
  EXPECT_EQ(r.diagnostics[2].line, 5);
  EXPECT_EQ(r.diagnostics[3].line, 6);
}

TEST(MalformedPlay, StopsAfterTheErrorCap) {
  std::string text = "PLAY T\nROLE 1\n";
  for (int i = 0; i < 50; ++i) text += "\tfoo\n";
  const auto r = parse_play(text, "t.ply");
  ASSERT_EQ(r.diagnostics.size(), static_cast<std::size_t>(kMaxErrorsPerFile) + 1);
  EXPECT_EQ(r.diagnostics.back().message,
            "too many errors (20); the rest of the file is not checked");
  EXPECT_EQ(r.diagnostics.back().line, 2 + kMaxErrorsPerFile);
}

TEST(MalformedPlay, ShowsUnprintableBytesEscaped) {
  const auto r = parse_play("PLAY T\nROLE 1\n\tshoot \x01\n", "t.ply");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "unexpected character '\\x01'");
  EXPECT_EQ(r.diagnostics[0].column, 8);
}

}  // namespace
}  // namespace playmaker::play
