#include "playmaker/core/field.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <limits>

namespace playmaker {
namespace {

struct BadField {
  const char* what;
  const char* text;
  const char* expected;  // the whole error, with file, line and column
};

class FieldConfigErrors : public ::testing::TestWithParam<BadField> {};

TEST_P(FieldConfigErrors, NameFileLineKeyAndRule) {
  const BadField& c = GetParam();
  try {
    config::Node n = config::Node::load_string(c.text, "field.yaml");
    FieldGeometry f;
    read(n, f);
    FAIL() << "no error for " << c.what;
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), c.expected) << c.what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, FieldConfigErrors,
    ::testing::Values(
        BadField{"nan length", "length_m: .nan\n",
                 "field.yaml:1:11: error: length_m: expected a finite number, saw '.nan'"},
        BadField{"infinite width", "width_m: .inf\n",
                 "field.yaml:1:10: error: width_m: expected a finite number, saw '.inf'"},
        BadField{"too long", "length_m: 45\n",
                 "field.yaml:1:11: error: length_m: 45 is out of range [1, 30]"},
        BadField{"negative boundary", "boundary_width_m: -0.3\n",
                 "field.yaml:1:19: error: boundary_width_m: -0.3 is out of range [0, 2]"},
        BadField{"goal wider than the field", "width_m: 2\ngoal_width_m: 2.5\n",
                 "field.yaml:2:15: error: goal_width_m: the goal is wider than the field"},
        BadField{"defense areas overlap", "length_m: 3\ndefense_depth_m: 1.6\n",
                 "field.yaml:2:18: error: defense_depth_m: the two defense areas overlap"},
        BadField{"narrowed under the default defense area", "width_m: 1\ngoal_width_m: 0.5\n",
                 "field.yaml:1:1: error: defense_width_m: the defense area is wider than the "
                 "field"}),
    [](const ::testing::TestParamInfo<BadField>& p) {
      std::string name = p.param.what;
      for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return name;
    });

// validate() is what a geometry packet from the network meets: the same rules without a file.
TEST(FieldGeometry, ValidateNamesTheKeyAndTheRule) {
  EXPECT_EQ(validate(FieldGeometry{}), std::nullopt);
  struct Case {
    double FieldGeometry::*member;
    double value;
    const char* expected;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Case cases[] = {
      {&FieldGeometry::length_m, nan, "length_m: expected a finite number, saw nan"},
      {&FieldGeometry::width_m, -inf, "width_m: expected a finite number, saw -inf"},
      {&FieldGeometry::goal_depth_m, 0.0, "goal_depth_m: 0 is out of range [0.05, 1]"},
      {&FieldGeometry::length_m, 120.0, "length_m: 120 is out of range [1, 30]"},
      {&FieldGeometry::goal_width_m, 2.4, "goal_width_m: the goal is wider than the field"},
      {&FieldGeometry::defense_depth_m, 1.4, "defense_depth_m: the two defense areas overlap"},
      {&FieldGeometry::line_width_m, nan, "line_width_m: expected a finite number, saw nan"},
  };
  for (const Case& c : cases) {
    FieldGeometry f;
    f.*c.member = c.value;
    const auto problem = validate(f);
    ASSERT_TRUE(problem.has_value()) << c.expected;
    EXPECT_EQ(problem->to_string(), c.expected);
  }
}

TEST(FieldGeometry, ReadAcceptsWhatValidateAccepts) {
  config::Node n = config::Node::load_string(
      "length_m: 12\nwidth_m: 9\ngoal_width_m: 1.8\ndefense_depth_m: 1.8\ndefense_width_m: 3.6\n",
      "field.yaml");
  FieldGeometry f;
  read(n, f);
  EXPECT_EQ(f.length_m, 12.0);
  EXPECT_EQ(validate(f), std::nullopt);
}

}  // namespace
}  // namespace playmaker
