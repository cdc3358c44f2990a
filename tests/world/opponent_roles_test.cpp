#include "playmaker/world/opponent_roles.h"

#include <gtest/gtest.h>

namespace playmaker::world {
namespace {

using S = OpponentSelector;

RobotState robot_at(int id, Vec2 p) {
  RobotState r;
  r.id = id;
  r.pose.pos_m = p;
  return r;
}

// The 2.8 m field; our goal at x = -1.4.
World constructed() {
  World w;
  w.ball.valid = true;
  w.ball.pos_m = {0.2, 0.3};
  w.them = {
      robot_at(0, {1.3, 0.0}),    // their goalie, in their defense area
      robot_at(1, {0.25, 0.35}),  // next to the ball
      robot_at(2, {-0.9, -0.8}),  // deep in our half, wide
      robot_at(3, {-0.6, 0.05}),  // in front of our goal, open
      robot_at(4, {0.8, 0.5}),    // their half, off the line ball -> their goal
  };
  w.game.their_goalie_id = 0;
  return w;
}

std::vector<int> assign(const World& w, std::vector<S> selectors) {
  return assign_opponent_roles(w, selectors);
}

TEST(OpponentRoles, LookupByNameAndBack) {
  for (const auto& info : kOpponentSelectors) {
    ASSERT_TRUE(find_opponent_selector(info.name).has_value());
    EXPECT_EQ(*find_opponent_selector(info.name), info.selector);
    EXPECT_EQ(to_string(info.selector), info.name);
  }
  EXPECT_FALSE(find_opponent_selector("closest").has_value());
}

TEST(OpponentRoles, EachSelectorPicksByItsOwnRule) {
  const World w = constructed();
  EXPECT_EQ(assign(w, {S::kClosestToBall}), std::vector<int>{1});
  EXPECT_EQ(assign(w, {S::kMostDownfield}), std::vector<int>{4});  // the goalie is excluded
  EXPECT_EQ(assign(w, {S::kMostUpfield}), std::vector<int>{2});
  EXPECT_EQ(assign(w, {S::kBestShot}), std::vector<int>{3});  // nearest our goal, centred
  EXPECT_EQ(assign(w, {S::kGoalie}), std::vector<int>{0});
}

// §1.10 #2: in 2002 closest_to_shot and best_pass both ran closest_to_ball.
TEST(OpponentRoles, ClosestToShotAndBestPassAreNotClosestToBall) {
  World w = constructed();
  // An opponent right on the segment from the ball to their goal, farther from the ball than #1.
  w.them.push_back(robot_at(5, {0.9, 0.15}));
  EXPECT_EQ(assign(w, {S::kClosestToShot}), std::vector<int>{5});
  // best_pass: an open shot at our goal (> 0.2442 rad), then the nearest the ball. #1 is nearest
  // the ball but its view of our goal is blocked by our robots; #3 is open.
  w.us = {robot_at(0, {-0.05, 0.27}), robot_at(1, {-0.1, 0.2}), robot_at(2, {-0.1, 0.33})};
  EXPECT_EQ(assign(w, {S::kClosestToBall}), std::vector<int>{1});
  EXPECT_EQ(assign(w, {S::kBestPass}), std::vector<int>{3});
}

TEST(OpponentRoles, GreedyInDeclarationOrderEachOpponentOnce) {
  const World w = constructed();
  EXPECT_EQ(assign(w, {S::kClosestToBall, S::kClosestToBall, S::kMostUpfield}),
            (std::vector<int>{1, 4, 2}));
  // More selectors than opponents (the goalie never fills a non-goalie role): -1.
  EXPECT_EQ(assign(w, {S::kMostUpfield, S::kMostUpfield, S::kMostUpfield, S::kMostUpfield,
                       S::kMostUpfield}),
            (std::vector<int>{2, 3, 1, 4, -1}));
  EXPECT_EQ(assign(w, {S::kGoalie, S::kGoalie}), (std::vector<int>{0, -1}));
}

TEST(OpponentRoles, GoalieFromTheRefereeOrTheirDefenseArea) {
  World w = constructed();
  w.game.their_goalie_id = 3;  // the referee says #3 keeps goal (wherever it stands)
  EXPECT_EQ(assign(w, {S::kGoalie, S::kMostDownfield}), (std::vector<int>{3, 0}));
  EXPECT_EQ(assign(w, {S::kBestShot}), std::vector<int>{2});  // #3 excluded: next widest
  w.game.their_goalie_id = -1;  // unknown: the one in their defense area
  EXPECT_EQ(assign(w, {S::kGoalie}), std::vector<int>{0});
  EXPECT_EQ(assign(w, {S::kMostDownfield}), std::vector<int>{4});
  w.them[0].pose.pos_m = {0.0, -1.0};  // nobody in the area: no goalie, nobody excluded
  EXPECT_EQ(assign(w, {S::kGoalie}), std::vector<int>{-1});
  EXPECT_EQ(assign(w, {S::kMostDownfield}), std::vector<int>{4});
}

TEST(OpponentRoles, NoOpponents) {
  World w;
  EXPECT_EQ(assign(w, {S::kBestShot, S::kGoalie}), (std::vector<int>{-1, -1}));
  EXPECT_TRUE(assign(w, {}).empty());
}

}  // namespace
}  // namespace playmaker::world
