#include "playmaker/exec/role_assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "playmaker/core/random.h"

namespace playmaker::exec {
namespace {

CostMatrix matrix(std::vector<std::vector<double>> rows) {
  CostMatrix m(static_cast<int>(rows.size()), static_cast<int>(rows.at(0).size()));
  for (int r = 0; r < m.roles; ++r)
    for (int k = 0; k < m.robots; ++k)
      m.at(r, k) = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)];
  return m;
}

// The least total over every injective assignment of all roles (roles <= robots), by brute force.
double brute_force_min(const CostMatrix& m) {
  std::vector<int> robots(static_cast<std::size_t>(m.robots));
  std::iota(robots.begin(), robots.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double sum = 0;
    for (int r = 0; r < m.roles; ++r) sum += m.at(r, robots[static_cast<std::size_t>(r)]);
    best = std::min(best, sum);
  } while (std::next_permutation(robots.begin(), robots.end()));
  return best;
}

TEST(RoleAssignment, GreedyGivesEachRoleInPriorityOrderTheCheapestRobotLeft) {
  // Role 1 is cheapest on robot 2, role 2 on robot 2 too but it is taken, so robot 0.
  const CostMatrix m = matrix({{3, 2, 1}, {2, 5, 1}, {1, 1, 1}});
  EXPECT_EQ(assign_greedy(m, {}), (std::vector<int>{2, 0, 1}));
}

TEST(RoleAssignment, GreedyBreaksTiesTowardTheLowerIndex) {
  const CostMatrix m = matrix({{1, 1}, {1, 1}});
  EXPECT_EQ(assign_greedy(m, {}), (std::vector<int>{0, 1}));
}

TEST(RoleAssignment, FewerRobotsThanRolesLeavesTheLowestPriorityRolesUnfilled) {
  const CostMatrix m = matrix({{1, 2}, {2, 1}, {0, 0}, {0, 0}});
  EXPECT_EQ(assign_greedy(m, {}), (std::vector<int>{0, 1, -1, -1}));
  EXPECT_EQ(assign_optimal(m, {}, std::vector<int>{1}), (std::vector<int>{0, 1, -1, -1}));
}

TEST(RoleAssignment, PinnedRoleKeepsItsRobotWhateverItCosts) {
  const CostMatrix m = matrix({{0, 9}, {0, 9}});
  const std::vector<int> pinned{-1, 0};  // role 2 is busy on robot 0
  EXPECT_EQ(assign_greedy(m, pinned), (std::vector<int>{1, 0}));
  EXPECT_EQ(assign_optimal(m, pinned, std::vector<int>{1}), (std::vector<int>{1, 0}));
}

TEST(RoleAssignment, PinnedRobotsCountAgainstTheRobotsLeftForLowerRoles) {
  const CostMatrix m = matrix({{1, 1}, {1, 1}, {1, 1}});
  const std::vector<int> pinned{-1, -1, 1};  // role 3 busy: only role 1 gets the other robot
  EXPECT_EQ(assign_greedy(m, pinned), (std::vector<int>{0, -1, 1}));
}

TEST(RoleAssignment, HungarianWithinATierBeatsGreedyWhereGreedyIsShortSighted) {
  // Role 1 alone in the first tier; roles 2 and 3 together. Greedy gives role 2 robot 1 (1.0)
  // and leaves role 3 with robot 2 (5.0); optimal swaps them (1.1 + 1.2).
  const CostMatrix m = matrix({{0.0, 3.0, 3.0}, {9.0, 1.0, 1.1}, {9.0, 1.2, 5.0}});
  const auto greedy = assign_greedy(m, {});
  const auto optimal = assign_optimal(m, {}, std::vector<int>{1});
  EXPECT_EQ(greedy, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(optimal, (std::vector<int>{0, 2, 1}));
  EXPECT_DOUBLE_EQ(total_cost(m, greedy), 6.0);
  EXPECT_DOUBLE_EQ(total_cost(m, optimal), 2.3);
}

TEST(RoleAssignment, TiersKeepAHigherPriorityRolesChoice) {
  // Jointly optimal would give role 1 robot 1 (total 1.5 + 1 < 1 + 9); a tier of its own keeps
  // role 1's cheapest robot, as priority demands.
  const CostMatrix m = matrix({{1.0, 1.5}, {1.0, 9.0}});
  EXPECT_EQ(assign_optimal(m, {}, std::vector<int>{1}), (std::vector<int>{0, 1}));
  EXPECT_EQ(assign_optimal(m, {}, std::vector<int>{}), (std::vector<int>{1, 0}));
}

TEST(RoleAssignment, HungarianMatchesBruteForceOnRandomMatrices) {
  Rng rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int roles = rng.uniform_int(1, 5);
    const int robots = rng.uniform_int(roles, 6);
    CostMatrix m(roles, robots);
    for (double& c : m.cost) c = rng.uniform(0.0, 5.0);
    const auto a = hungarian(m);
    std::vector<int> sorted = a;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
    ASSERT_TRUE(std::all_of(a.begin(), a.end(), [&](int k) { return k >= 0 && k < robots; }));
    EXPECT_NEAR(total_cost(m, a), brute_force_min(m), 1e-9) << "trial " << trial;
    // Optimal with all roles in one tier is the Hungarian; it never costs more than greedy.
    EXPECT_LE(total_cost(m, assign_optimal(m, {}, std::vector<int>{})),
              total_cost(m, assign_greedy(m, {})) + 1e-12);
  }
}

TEST(RoleAssignment, InfiniteCostsDoNotBreakTheSolvers) {
  const double inf = std::numeric_limits<double>::infinity();
  const CostMatrix m = matrix({{inf, 1.0}, {1.0, inf}});
  EXPECT_EQ(hungarian(m), (std::vector<int>{1, 0}));
  EXPECT_EQ(assign_greedy(m, {}), (std::vector<int>{1, 0}));
}

}  // namespace
// assign_default_variants with the times of a table (variant-major).
std::vector<std::size_t> variants_for(std::vector<std::vector<double>> time_s,
                                      std::vector<int> previous, double bias_s = 0.0) {
  return assign_default_variants(time_s.size(), previous, bias_s, [&](int v, int k) {
    return time_s.at(static_cast<std::size_t>(v)).at(static_cast<std::size_t>(k));
  });
}

TEST(DefaultVariants, EachVariantInOrderTakesTheCheapestRobotLeft) {
  // Variant 0 takes robot 1 (its cheapest); variant 1 would also like robot 1 and gets robot 2.
  EXPECT_EQ(variants_for({{3, 1, 2}, {5, 0, 4}}, {-1, -1, -1}),
            (std::vector<std::size_t>{0, 0, 1}));
}

TEST(DefaultVariants, RobotsBeyondTheVariantsWrapAroundInRobotOrder) {
  // Variants 0 and 1 take robots 4 and 3; robots 0, 1, 2 wrap around to 0, 1, 0.
  EXPECT_EQ(variants_for({{5, 5, 5, 5, 0}, {5, 5, 5, 0, 5}}, {-1, -1, -1, -1, -1}),
            (std::vector<std::size_t>{0, 1, 0, 1, 0}));
}

TEST(DefaultVariants, LastFramesVariantKeepsItsRobotWithinTheSwitchBias) {
  // Robot 0 ran variant 0: 1.2 s less the 0.5 s bias beats robot 1's 1.0 s.
  EXPECT_EQ(variants_for({{1.2, 1.0}, {0, 0}}, {0, -1}, 0.5), (std::vector<std::size_t>{0, 1}));
  // A clearly better robot takes it anyway.
  EXPECT_EQ(variants_for({{1.2, 0.5}, {0, 0}}, {0, -1}, 0.5), (std::vector<std::size_t>{1, 0}));
}

TEST(DefaultVariants, AnImpossibleEstimateCountsAsAMillionSecondsBeforeTheBias) {
  // Robot 0 cannot (inf: 1e6 s, less the bias); robot 1 takes 2e6 s: robot 0 keeps variant 0.
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(variants_for({{inf, 2e6}, {0, 0}}, {0, -1}, 0.5), (std::vector<std::size_t>{0, 1}));
}

TEST(DefaultVariants, NoRobotsGiveNoVariants) {
  EXPECT_TRUE(variants_for({{}}, {}).empty());
}

TEST(RoleHolders, RoleOfFindsTheRoleARobotHolds) {
  const std::vector<int> ids{-1, 3, 5};
  EXPECT_EQ(role_of(ids, 5), 2);
  EXPECT_EQ(role_of(ids, 3), 1);
  EXPECT_EQ(role_of(ids, 7), -1);
}

TEST(RoleHolders, TheTopRoleIsTheHighestPriorityFilledOne) {
  EXPECT_EQ(top_role(std::vector<int>{-1, 3, 5}), 1);
  EXPECT_EQ(top_role(std::vector<int>{2, 3}), 0);
  EXPECT_EQ(top_role(std::vector<int>{-1, -1}), -1);
  EXPECT_EQ(top_role(std::vector<int>{}), -1);
}

}  // namespace playmaker::exec
