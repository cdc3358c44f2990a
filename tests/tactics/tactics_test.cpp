// Each tactic's Intent and Status on constructed Worlds (unit level; the simulator scenarios are
// in tests/scenarios/).

#include <gtest/gtest.h>

#include <cmath>

#include "playmaker/core/random.h"

#include "playmaker/play/tactic_registry.h"
#include "playmaker/tactics/tactic.h"
#include "playmaker/tactics/tactics_config.h"
#include "test_world.h"

namespace playmaker::tactics {
namespace {

using play::Param;
using testing::Ctx;
using testing::robot_at;
using testing::running_world;

Param length(double m) {
  Param p;
  p.kind = Param::Kind::kLength;
  p.number = m;
  return p;
}
Param integer(Param::Kind kind, int v) {
  Param p;
  p.kind = kind;
  p.integer = v;
  return p;
}
Param keyword(std::string k) {
  Param p;
  p.kind = Param::Kind::kKeyword;
  p.keyword = std::move(k);
  return p;
}
Param coord(double x, double y, play::OriginRef origin = play::OriginRef::kAbsolute,
            bool dynamic = false) {
  Param p;
  p.kind = Param::Kind::kCoordinate;
  p.coordinate.vec_m = {x, y};
  p.coordinate.origin = origin;
  p.coordinate.dynamic = dynamic;
  return p;
}
Param direction(double a) {
  Param p;
  p.kind = Param::Kind::kDirection;
  p.direction.angle_rad = a;
  return p;
}
Param rect_region(Vec2 a, Vec2 b, double half_width) {
  Param p;
  p.kind = Param::Kind::kRegion;
  p.region.kind = play::Region::Kind::kRectangle;
  p.region.p1.vec_m = a;
  p.region.p2.vec_m = b;
  p.region.half_width_m = half_width;
  return p;
}

std::unique_ptr<Tactic> make(std::string name, std::vector<Param> params = {}) {
  play::TacticCall call;
  call.name = std::move(name);
  call.params = std::move(params);
  auto t = make_tactic(call);
  EXPECT_NE(t, nullptr) << call.name;
  return t;
}

TEST(MakeTactic, EveryRegisteredTacticIsMadeAndKnowsItsName) {
  for (const auto& info : play::tactic_registry()) {
    play::TacticCall call;
    call.name = std::string(info.name);
    auto t = make_tactic(call);
    ASSERT_NE(t, nullptr) << info.name;
    EXPECT_EQ(t->name(), info.name);
    EXPECT_EQ(t->active(), info.active) << info.name;
    auto c = t->clone();
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->name(), info.name);
  }
}

TEST(MakeTactic, UnknownNameIsNull) {
  play::TacticCall call;
  call.name = "dance";
  EXPECT_EQ(make_tactic(call), nullptr);
}

TEST(Position, CompletesWithin20mm) {
  Ctx c;
  c.world = running_world({0.5, 0.5});
  auto t = make("position", {coord(-0.5, 0.3)});
  auto far = robot_at(0, {0.0, 0.0});
  Result r = t->run(c.get(), far);
  EXPECT_EQ(r.intent.mode, Intent::Mode::kPosition);
  EXPECT_NEAR((r.intent.target.pos_m - Vec2(-0.5, 0.3)).norm(), 0.0, 1e-12);
  EXPECT_EQ(r.status, Status::kInProgress);
  EXPECT_FALSE(r.intent.may_enter_our_defense_area);
  auto near = robot_at(0, {-0.5 + 0.015, 0.3});
  EXPECT_EQ(t->run(c.get(), near).status, Status::kCompleted);
  auto not_quite = robot_at(0, {-0.5 + 0.03, 0.3});
  EXPECT_EQ(t->run(c.get(), not_quite).status, Status::kInProgress);
}

TEST(Position, FacesTheGivenDirectionOrTheBall) {
  Ctx c;
  c.world = running_world({0.5, 0.3});
  auto with_dir = make("position", {coord(-0.5, 0.3), direction(1.0)});
  EXPECT_NEAR(with_dir->run(c.get(), robot_at(0, {0, 0})).intent.target.theta_rad, 1.0, 1e-12);
  auto to_ball = make("position", {coord(-0.5, 0.3)});
  EXPECT_NEAR(to_ball->run(c.get(), robot_at(0, {0, 0})).intent.target.theta_rad, 0.0, 1e-12);
}

TEST(Position, NonDynamicBallRelativeCoordinateFreezesAtFirstUse) {
  Ctx c;
  c.world = running_world({0.2, 0.0});
  auto frozen = make("position", {coord(-0.3, 0.0, play::OriginRef::kBall, false)});
  auto dynamic = make("position", {coord(-0.3, 0.0, play::OriginRef::kBall, true)});
  const auto r = robot_at(0, {0, 0.5});
  EXPECT_NEAR(frozen->run(c.get(), r).intent.target.pos_m.x(), -0.1, 1e-12);
  EXPECT_NEAR(dynamic->run(c.get(), r).intent.target.pos_m.x(), -0.1, 1e-12);
  c.world.ball.pos_m = {0.6, 0.0};
  EXPECT_NEAR(frozen->run(c.get(), r).intent.target.pos_m.x(), -0.1, 1e-12);
  EXPECT_NEAR(dynamic->run(c.get(), r).intent.target.pos_m.x(), 0.3, 1e-12);
}

TEST(Position, EstimatesDoNotFreezeAndACloneStartsFresh) {
  Ctx c;
  c.world = running_world({0.2, 0.0});
  auto t = make("position", {coord(-0.3, 0.0, play::OriginRef::kBall, false)});
  const auto r = robot_at(0, {0, 0.5});
  // An estimate before the first run must not freeze the coordinate.
  (void)t->estimated_time_s(c.get(), r);
  c.world.ball.pos_m = {0.6, 0.0};
  EXPECT_NEAR(t->run(c.get(), r).intent.target.pos_m.x(), 0.3, 1e-12);  // frozen now
  c.world.ball.pos_m = {0.0, 0.0};
  EXPECT_NEAR(t->run(c.get(), r).intent.target.pos_m.x(), 0.3, 1e-12);
  auto fresh = t->clone();
  EXPECT_NEAR(fresh->run(c.get(), r).intent.target.pos_m.x(), -0.3, 1e-12);
}

TEST(Position, TargetsInsideADefenseAreaAreMovedOut) {
  Ctx c;
  c.world = running_world({0.5, 0.5});
  const FieldGeometry& f = c.world.field;
  for (Vec2 p : {Vec2{-1.35, 0.0}, Vec2{-1.3, 0.45}, Vec2{1.35, -0.1}}) {
    auto t = make("position", {coord(p.x(), p.y())});
    const Result r = t->run(c.get(), robot_at(0, {0, 0}));
    const Vec2 q = r.intent.target.pos_m;
    const double grow = c.config.robot.radius_m;
    EXPECT_FALSE(f.our_defense_area().grown(grow).contains(q)) << q.transpose();
    EXPECT_FALSE(f.their_defense_area().grown(grow).contains(q)) << q.transpose();
    EXPECT_TRUE(f.playing_area().contains(q));
  }
}

TEST(Rules, StopKeepsHalfAMetreFromTheBallAndGoesSlowly) {
  Ctx c;
  c.world = running_world({0.0, 0.0});
  c.world.game.phase = world::GamePhase::kStop;
  auto t = make("position", {coord(0.1, 0.0)});
  const Result r = t->run(c.get(), robot_at(0, {-1.0, 0.0}));
  EXPECT_GE(r.intent.ball_clearance_m, 0.5);
  EXPECT_GT(r.intent.max_speed_mps, 0.0);
  EXPECT_LE(r.intent.max_speed_mps, 1.5);
  EXPECT_GE((r.intent.target.pos_m - c.world.ball.pos_m).norm(), 0.5 + c.config.robot.radius_m);
  auto shoot = make("shoot");
  const Result s = shoot->run(c.get(), robot_at(0, {-0.2, 0.0}));
  EXPECT_EQ(s.intent.kick_speed_mps, 0.0);
  EXPECT_GE((s.intent.target.pos_m - c.world.ball.pos_m).norm(), 0.5);
}

TEST(Rules, OurKickoffWaitsBehindTheBallUntilNormalStart) {
  Ctx c;
  c.world = running_world({0.0, 0.0});
  c.world.game.phase = world::GamePhase::kKickoff;
  c.world.game.restart_owner = world::Side::kUs;
  c.world.game.ready = false;
  auto shoot = make("shoot");
  // Lined up just behind the ball, facing it: before NORMAL_START it neither kicks, dribbles
  // nor drives into the ball (seeded matches: kickoffs were kicked during PREPARE_KICKOFF).
  world::RobotState r = robot_at(0, {-0.12, 0.0});
  for (int i = 0; i < 30; ++i) {
    const Result s = shoot->run(c.get(), r);
    EXPECT_EQ(s.intent.kick_speed_mps, 0.0);
    EXPECT_EQ(s.intent.dribbler, 0.0);
    EXPECT_TRUE(s.intent.avoid_ball);
    EXPECT_NE(s.status, Status::kSucceeded);
    c.world.t_s += 1.0 / 60.0;
  }
  c.world.game.ready = true;
  bool kicked = false;
  for (int i = 0; i < 30 && !kicked; ++i) {
    kicked = shoot->run(c.get(), r).intent.kick_speed_mps > 0.0;
    c.world.t_s += 1.0 / 60.0;
  }
  EXPECT_TRUE(kicked) << "after NORMAL_START the kick is taken";
}

// Kicks the ball from just behind it (facing +x) and lets it leave at 5 m/s: `t` has seen the
// kick on return.
void kick_and_let_it_go(Ctx& c, Tactic& t, const world::RobotState& r) {
  bool armed = false;
  for (int i = 0; i < 30 && !armed; ++i) {
    armed = t.run(c.get(), r).intent.kick_speed_mps > 0.0;
    c.world.t_s += 1.0 / 60.0;
  }
  ASSERT_TRUE(armed);
  c.world.ball.pos_m = {0.1, 0.0};
  c.world.ball.vel_mps = {5.0, 0.0};
}

TEST(Shoot, GoesForTheBallAgainAfterItsKick) {
  // The play keeps running a completed sequence (2002), so a shooter whose shot was blocked
  // shoots again; it used to stand where it kicked until the play ended.
  Ctx c;
  c.world = running_world({0.0, 0.0});
  auto shoot = make("shoot");
  const world::RobotState r = robot_at(0, {-0.12, 0.0});
  kick_and_let_it_go(c, *shoot, r);
  const Result kicked = shoot->run(c.get(), r);
  EXPECT_EQ(kicked.status, Status::kSucceeded);
  EXPECT_LT((kicked.intent.target.pos_m - r.pose.pos_m).norm(), 1e-9) << "stays for the kick";
  // The shot came back off a defender and lies still at (0.4, 0.3).
  c.world.ball.pos_m = {0.4, 0.3};
  c.world.ball.vel_mps = {0.0, 0.0};
  c.world.t_s += c.config.shoot.kick_again_after_s + 0.05;
  const Result again = shoot->run(c.get(), r);
  EXPECT_EQ(again.status, Status::kInProgress);
  EXPECT_GT((again.intent.target.pos_m - r.pose.pos_m).norm(), 0.2) << "goes for the ball";
}

TEST(Pass, StaysDoneAfterItsKick) {
  // The receiver has the ball now; the passer must not come after it.
  Ctx c;
  c.world = running_world({0.0, 0.0});
  c.world.us = {robot_at(0, {-0.12, 0.0}), robot_at(1, {1.5, 0.0}, kPi)};
  c.roles = {0, 1};
  auto pass = make("pass", {integer(Param::Kind::kRole, 1)});
  kick_and_let_it_go(c, *pass, c.world.us[0]);
  EXPECT_EQ(pass->run(c.get(), c.world.us[0]).status, Status::kCompleted);
  c.world.t_s += c.config.shoot.kick_again_after_s + 0.05;
  c.world.ball.pos_m = {1.3, 0.0};
  c.world.ball.vel_mps = {0.0, 0.0};
  const Result after = pass->run(c.get(), c.world.us[0]);
  EXPECT_EQ(after.status, Status::kCompleted);
  EXPECT_LT((after.intent.target.pos_m - c.world.us[0].pose.pos_m).norm(), 1e-9);
}

TEST(Shoot, LinesUpOnABallAgainstTheWallFromWhereItCanGet) {
  // On the 2002 field the walls are on the lines: behind a ball lying against the touch line on
  // its line to the goal is outside the walls. The robot lines up inside them instead, kicking
  // into the wall at the nearest angle it can reach (the ball comes off it).
  Ctx c;
  const double hw = c.world.field.half_width_m();
  const double max_y = hw - c.config.robot.radius_m - c.config.common.wall_clearance_m;
  c.world = running_world({0.3, hw - c.config.common.ball_radius_m - 0.001});
  c.world.field.boundary_width_m = 0.0;
  auto shoot = make("shoot");
  const world::RobotState r = robot_at(0, {0.0, 0.6});
  const Result res = shoot->run(c.get(), r);
  EXPECT_LE(res.intent.target.pos_m.y(), max_y + 1e-9);
  const Vec2 dir = unit_vector(res.intent.target.theta_rad);
  EXPECT_GT(dir.y(), 0.5) << "into the wall";
  EXPECT_GT(dir.x(), 0.0) << "toward their goal";
  // In the open field it lines up straight behind the ball on its line to the goal.
  c.world = running_world({0.3, 0.0});
  c.world.field.boundary_width_m = 0.0;
  const Result open = shoot->run(c.get(), r);
  EXPECT_NEAR(open.intent.target.theta_rad, 0.0, 1e-9);
  EXPECT_LT(open.intent.target.pos_m.x(), 0.3);
}

TEST(Rules, HaltStops) {
  Ctx c;
  c.world = running_world();
  c.world.game.phase = world::GamePhase::kHalt;
  for (const char* n : {"position", "shoot", "goalie", "velocity"}) {
    auto t = make(n);
    EXPECT_EQ(t->run(c.get(), robot_at(0, {-1.0, 0.0})).intent.mode, Intent::Mode::kStop) << n;
  }
}

TEST(Block, StandsBetweenBallAndGoal) {
  Ctx c;
  c.world = running_world({0.0, 0.6});
  auto t = make("block", {length(0.32), length(0.9), integer(Param::Kind::kInteger, 0)});
  const Result r = t->run(c.get(), robot_at(0, {0.5, 0.0}));
  const Vec2 goal = c.world.field.our_goal_center();
  const Vec2 p = r.intent.target.pos_m;
  EXPECT_LT(distance(Segment{goal, c.world.ball.pos_m}, p), 1e-9);
  const double d = (p - goal).norm();
  EXPECT_GE(d, 0.32 - 1e-9);
  EXPECT_LE(d, 0.9 + 1e-9);
  EXPECT_NEAR(d, 0.9, 1e-9);  // the ball is far: as far out as allowed
  EXPECT_FALSE(c.world.field.our_defense_area().grown(0.09).contains(p));
}

TEST(Block, SidePreferenceShiftsToThatSide) {
  Ctx c;
  c.world = running_world({0.0, 0.0});
  auto left = make("block", {length(0.32), length(0.9), integer(Param::Kind::kInteger, 1)});
  auto right = make("block", {length(0.32), length(0.9), integer(Param::Kind::kInteger, -1)});
  const auto r = robot_at(0, {0.5, 0.0});
  EXPECT_GT(left->run(c.get(), r).intent.target.pos_m.y(), 0.05);
  EXPECT_LT(right->run(c.get(), r).intent.target.pos_m.y(), -0.05);
}

TEST(Goalie, StaysInsideTheDefenseArea) {
  Ctx c;
  const Rect area = c.world.field.our_defense_area();
  for (Vec2 ball : {Vec2{0.0, 0.0}, Vec2{-1.3, 1.1}, Vec2{-1.0, -0.6}, Vec2{1.0, 0.0}}) {
    c.world = running_world(ball);
    auto t = make("goalie");
    const Result r = t->run(c.get(), robot_at(4, {-1.3, 0.0}));
    EXPECT_TRUE(area.contains(r.intent.target.pos_m)) << ball.transpose();
    EXPECT_TRUE(r.intent.may_enter_our_defense_area);
  }
}

// common.goalie_keeps_stop_clearance: in a STOP with the ball in our area near the goal line the
// ball's circle pushes the goalie's target over the line and the area pulls it back within it;
// with the option on the goalie finds a point of the circle inside the area instead.
TEST(Goalie, KeepsClearOfTheBallInAStopWhenTheRulesSaySo) {
  Ctx c;
  c.world = running_world({-1.25, 0.3});
  c.world.game.phase = world::GamePhase::kStop;
  const double keep = c.config.common.stop_ball_clearance_m + c.config.robot.radius_m +
                      c.config.common.defense_area_margin_m;
  const Rect area = c.world.field.our_defense_area();
  ASSERT_FALSE(c.config.common.goalie_keeps_stop_clearance);  // off for the 2002 matches
  auto old = make("goalie");
  const Vec2 before = old->run(c.get(), robot_at(4, {-1.3, 0.0})).intent.target.pos_m;
  EXPECT_LT((before - c.world.ball.pos_m).norm(), keep);
  c.config.common.goalie_keeps_stop_clearance = true;
  auto t = make("goalie");
  const Vec2 after = t->run(c.get(), robot_at(4, {-1.3, 0.0})).intent.target.pos_m;
  EXPECT_GE((after - c.world.ball.pos_m).norm(), keep);
  EXPECT_TRUE(area.contains(after)) << after.transpose();
}

TEST(Goalie, CoversTheBallsLineToTheGoal) {
  Ctx c;
  c.world = running_world({0.0, 0.4});
  auto t = make("goalie");
  const Vec2 p = t->run(c.get(), robot_at(4, {-1.3, 0.0})).intent.target.pos_m;
  EXPECT_GT(p.y(), 0.0);  // toward the ball's side
  EXPECT_LT(distance(Segment{c.world.field.our_goal_center(), c.world.ball.pos_m}, p), 1e-6);
}

TEST(Goalie, MeetsAShotWhereItCrossesTheGoalieLine) {
  Ctx c;
  // A shot from (0, 0) at the goal's +y corner.
  const Vec2 v = (Vec2(-1.4, 0.25) - Vec2(0.0, 0.0)).normalized() * 3.0;
  c.world = running_world({0.0, 0.0}, v);
  auto t = make("goalie");
  const Vec2 p = t->run(c.get(), robot_at(4, {-1.3, 0.0})).intent.target.pos_m;
  const double line_x = -1.4 + c.config.goalie.depth_m;
  EXPECT_NEAR(p.x(), line_x, 1e-9);
  EXPECT_NEAR(p.y(), 0.25 * (0.0 - line_x) / 1.4, 1e-6);
}

TEST(Mark, StandsBetweenItsOpponentAndTheBall) {
  Ctx c;
  c.world = running_world({0.5, 0.5});
  c.world.them = {robot_at(3, {-0.5, -0.2})};
  c.oroles = {3};
  auto t = make("mark", {integer(Param::Kind::kOpponentRole, 0), keyword("from_ball")});
  const Vec2 p = t->run(c.get(), robot_at(0, {0.0, 0.0})).intent.target.pos_m;
  const Vec2 opp = c.world.them[0].pose.pos_m;
  EXPECT_LT(distance(Segment{opp, c.world.ball.pos_m}, p), 1e-9);
  EXPECT_NEAR((p - opp).norm(), c.config.mark.distance_m, 1e-9);
}

TEST(Mark, OurGoalReferenceStandsGoalSide) {
  Ctx c;
  c.world = running_world({0.5, 0.5});
  c.world.them = {robot_at(3, {-0.3, 0.2})};
  c.oroles = {3};
  auto t = make("mark", {integer(Param::Kind::kOpponentRole, 0), keyword("our_goal")});
  const Vec2 p = t->run(c.get(), robot_at(0, {0.0, 0.0})).intent.target.pos_m;
  EXPECT_LT(p.x(), -0.3);
  EXPECT_LT(distance(Segment{c.world.them[0].pose.pos_m, c.world.field.our_goal_center()}, p),
            1e-9);
}

TEST(DefendLine, StaysBetweenMinAndMaxFromTheLineTowardTheBall) {
  Ctx c;
  c.world = running_world({0.8, 0.3});
  auto t = make("defend_line", {coord(-1.4, 1.15), coord(-1.4, -1.15), length(1.1), length(1.4)});
  const Vec2 p = t->run(c.get(), robot_at(0, {0.0, 0.0})).intent.target.pos_m;
  EXPECT_GE(p.x(), -1.4 + 1.1 - 1e-9);
  EXPECT_LE(p.x(), -1.4 + 1.4 + 1e-9);
}

TEST(DefendLane, OnTheLaneWhereTheShotLineCrossesIt) {
  Ctx c;
  c.world = running_world({0.0, 0.0});
  auto t = make("defend_lane", {coord(-0.8, -0.5), coord(-0.8, 0.5)});
  const Vec2 p = t->run(c.get(), robot_at(0, {0.0, 0.5})).intent.target.pos_m;
  EXPECT_NEAR(p.x(), -0.8, 1e-9);
  EXPECT_NEAR(p.y(), 0.0, 1e-9);
}

TEST(DefendPoint, OnTheRayToTheBall) {
  Ctx c;
  c.world = running_world({0.0, 0.5});
  auto t = make("defend_point", {coord(-1.0, 0.0), length(0.2), length(0.5)});
  const Vec2 p = t->run(c.get(), robot_at(0, {0.0, 0.0})).intent.target.pos_m;
  EXPECT_NEAR((p - Vec2(-1.0, 0.0)).norm(), 0.5, 1e-9);
  EXPECT_LT(distance(Segment{{-1.0, 0.0}, c.world.ball.pos_m}, p), 1e-9);
}

TEST(Shoot, LinesUpBehindTheBallFirst) {
  Ctx c;
  c.world = running_world({0.4, 0.0});
  c.world.us = {robot_at(0, {0.8, 0.3})};  // on the wrong side
  auto t = make("shoot", {keyword("N")});
  const Result r = t->run(c.get(), c.world.us[0]);
  EXPECT_EQ(r.status, Status::kInProgress);
  EXPECT_LT(r.intent.target.pos_m.x(), 0.4);  // behind the ball
  EXPECT_NEAR(r.intent.target.pos_m.y(), 0.0, 1e-9);
  EXPECT_NEAR(r.intent.target.theta_rad, 0.0, 1e-9);
  EXPECT_EQ(r.intent.kick_speed_mps, 0.0);
  EXPECT_TRUE(r.intent.avoid_ball);
}

TEST(Shoot, ArmsTheKickerWhenAlignedAndSucceedsOnTheKick) {
  Ctx c;
  c.world = running_world({0.4, 0.0});
  const double reach = c.config.robot.front_distance_m + c.config.common.ball_radius_m;
  auto t = make("shoot", {keyword("N")});
  // At the approach point, aligned: the final run with the kicker armed (Busy).
  auto r0 = robot_at(0, {0.4 - reach - c.config.shoot.approach_distance_m, 0.0});
  c.world.us = {r0};
  Result r = t->run(c.get(), r0);
  EXPECT_EQ(r.status, Status::kBusy);
  EXPECT_GT(r.intent.kick_speed_mps, 0.0);
  EXPECT_FALSE(r.intent.avoid_ball);
  EXPECT_GT(r.intent.target.pos_m.x(), 0.4 - reach);
  // Kicked: the ball leaves fast toward the goal.
  c.world.t_s += 1.0 / 60.0;
  c.world.ball.pos_m = {0.5, 0.0};
  c.world.ball.vel_mps = {5.0, 0.0};
  r = t->run(c.get(), robot_at(0, {0.4 - reach, 0.0}));
  EXPECT_EQ(r.status, Status::kSucceeded);
  EXPECT_EQ(r.intent.kick_speed_mps, 0.0);
}

TEST(Shoot, AimPicksTheOpenSidePastTheGoalie) {
  Ctx c;
  c.world = running_world({0.4, 0.0});
  c.world.them = {robot_at(0, {1.3, 0.08})};
  auto t = make("shoot", {keyword("A")});
  const Result r = t->run(c.get(), robot_at(1, {0.0, 0.0}));
  // Lined up on a line through the ball toward the -y side of the goal.
  EXPECT_LT(r.intent.target.theta_rad, -0.05);
  EXPECT_GT(r.intent.target.pos_m.y(), 0.0);  // behind the ball on that line
}

TEST(Shoot, EstimatedTimeGrowsWithDistance) {
  Ctx c;
  c.world = running_world({0.4, 0.0});
  auto t = make("shoot");
  EXPECT_LT(t->estimated_time_s(c.get(), robot_at(0, {0.1, 0.0})),
            t->estimated_time_s(c.get(), robot_at(1, {-1.0, 0.0})));
  // The wrong side of the ball costs the way around it.
  EXPECT_LT(t->estimated_time_s(c.get(), robot_at(0, {0.1, 0.0})),
            t->estimated_time_s(c.get(), robot_at(1, {0.7, 0.0})));
}

// A passer at its approach point behind a ball at the centre, the receiver (role 1) 1 m ahead.
void place_passer_and_receiver(Ctx& c) {
  c.world = running_world({0.0, 0.0});
  const double reach = c.config.robot.front_distance_m + c.config.common.ball_radius_m;
  c.world.us = {robot_at(0, {-reach - c.config.shoot.approach_distance_m, 0.0}),
                robot_at(1, {1.0, 0.0}, kPi)};
  c.roles = {0, 1};
}

TEST(Pass, KicksAtTheReceiverAndCompletes) {
  Ctx c;
  place_passer_and_receiver(c);
  auto t = make("pass", {integer(Param::Kind::kRole, 1)});
  Result r = t->run(c.get(), c.world.us[0]);
  EXPECT_EQ(r.status, Status::kBusy);
  EXPECT_GE(r.intent.kick_speed_mps, c.config.pass.min_kick_speed_mps);
  EXPECT_LE(r.intent.kick_speed_mps, c.config.pass.max_kick_speed_mps);
  c.world.t_s += 1.0 / 60.0;
  c.world.ball.vel_mps = {2.0, 0.0};
  c.world.ball.pos_m = {0.05, 0.0};
  EXPECT_EQ(t->run(c.get(), c.world.us[0]).status, Status::kCompleted);
}

// pass.max_wait_s: in normal play an opponent standing on the lane holds the kick (the ball is
// taken onto the dribbler instead), for at most max_wait_s of holding; a free kick goes at once.
TEST(Pass, WaitsForAnOpenLaneInNormalPlayButNotAtARestart) {
  Ctx c;
  place_passer_and_receiver(c);
  c.world.them = {robot_at(0, {0.5, 0.02}, kPi)};
  ASSERT_GT(c.config.pass.max_wait_s, 0.0);
  auto t = make("pass", {integer(Param::Kind::kRole, 1)});
  EXPECT_EQ(t->run(c.get(), c.world.us[0]).intent.kick_speed_mps, 0.0);
  // The opponent steps off the lane: kick.
  c.world.them[0].pose.pos_m = {0.5, 0.8};
  EXPECT_GT(t->run(c.get(), c.world.us[0]).intent.kick_speed_mps, 0.0);
  // At our free kick the same blocked lane is kicked at once.
  Ctx r;
  place_passer_and_receiver(r);
  r.world.game.phase = world::GamePhase::kFreeKick;
  r.world.game.restart_owner = world::Side::kUs;
  r.world.them = {robot_at(0, {0.5, 0.02}, kPi)};
  auto kick = make("pass", {integer(Param::Kind::kRole, 1)});
  EXPECT_GT(kick->run(r.get(), r.world.us[0]).intent.kick_speed_mps, 0.0);
}

// pass.chip_over_blockers with a chipper: the blocked lane of the test above is chipped over the
// opponent at once, at the speed that lands just past it; without a chipper it waits as above.
TEST(Pass, ChipsOverAnOpponentOnTheLaneWhenTheRobotHasAChipper) {
  Ctx c;
  place_passer_and_receiver(c);
  c.config.pass.chip_over_blockers = true;
  c.config.robot.max_chip_speed_mps = 5.0;
  c.world.them = {robot_at(0, {0.6, 0.02}, kPi)};
  auto t = make("pass", {integer(Param::Kind::kRole, 1)});
  const Intent in = t->run(c.get(), c.world.us[0]).intent;
  EXPECT_TRUE(in.chip);
  ASSERT_GT(in.kick_speed_mps, 0.0);
  const double landing = chip_distance_m(c.config.robot, in.kick_speed_mps);
  EXPECT_GT(landing, 0.6 + c.config.robot.radius_m);
  EXPECT_LT(landing, 1.0 + c.config.pass.chip_max_beyond_m);
  // An open lane is passed flat.
  c.world.them[0].pose.pos_m = {0.5, 0.8};
  auto open = make("pass", {integer(Param::Kind::kRole, 1)});
  const Intent flat = open->run(c.get(), c.world.us[0]).intent;
  EXPECT_FALSE(flat.chip);
  EXPECT_GT(flat.kick_speed_mps, 0.0);
  // Without a chipper the blocked lane waits.
  c.config.robot.max_chip_speed_mps = 0.0;
  c.world.them[0].pose.pos_m = {0.6, 0.02};
  auto none = make("pass", {integer(Param::Kind::kRole, 1)});
  const Intent wait = none->run(c.get(), c.world.us[0]).intent;
  EXPECT_FALSE(wait.chip);
  EXPECT_EQ(wait.kick_speed_mps, 0.0);
}

TEST(Pass, FailsWithoutAReceiver) {
  Ctx c;
  c.world = running_world({0.0, 0.0});
  c.roles = {0, -1};
  auto t = make("pass", {integer(Param::Kind::kRole, 1)});
  EXPECT_EQ(t->run(c.get(), robot_at(0, {-0.3, 0.0})).status, Status::kFailed);
}

TEST(ReceivePass, GoesOnTheBallsLineFacingItAndCompletesWithTheBall) {
  Ctx c;
  c.world = running_world({-0.5, 0.0}, {2.0, 0.0});
  auto t = make("receive_pass");
  const auto r = robot_at(1, {1.0, 0.2}, kPi);
  const Result res = t->run(c.get(), r);
  EXPECT_NEAR(res.intent.target.pos_m.y(), 0.0, 1e-6);
  EXPECT_NEAR(std::abs(res.intent.target.theta_rad), kPi, 1e-6);
  EXPECT_GT(res.intent.dribbler, 0.0);
  EXPECT_EQ(res.status, Status::kInProgress);
  auto holding = r;
  holding.has_ball = true;
  EXPECT_EQ(t->run(c.get(), holding).status, Status::kCompleted);
}

// Our chip in the air (the world model's flight): the receiver waits just past its landing with
// its front there, facing the ball, instead of on the ball's seen line.
TEST(ReceivePass, MeetsOurChipJustPastItsLanding) {
  Ctx c;
  c.world = running_world({-0.5, 0.0}, {3.0, 0.0});
  c.world.ball.height_m = 0.3;
  c.world.ball.chip_landing_m = Vec2{1.2, 0.0};
  auto t = make("receive_pass");
  const Result res = t->run(c.get(), robot_at(1, {1.0, 0.4}, kPi));
  const double reach = c.config.robot.front_distance_m + c.config.common.ball_radius_m;
  EXPECT_NEAR(res.intent.target.pos_m.x(), 1.2 + c.config.receive.chip_meet_after_landing_m + reach,
              1e-6);
  EXPECT_NEAR(res.intent.target.pos_m.y(), 0.0, 1e-6);
  EXPECT_NEAR(std::abs(res.intent.target.theta_rad), kPi, 1e-6);
  EXPECT_EQ(res.status, Status::kInProgress);
}

TEST(Steal, CompletesWithTheBallOnTheFront) {
  Ctx c;
  c.world = running_world({0.0, 0.0});
  auto t = make("steal");
  auto r = robot_at(0, {-0.3, 0.0});
  EXPECT_EQ(t->run(c.get(), r).status, Status::kInProgress);
  r.has_ball = true;
  EXPECT_EQ(t->run(c.get(), r).status, Status::kCompleted);
}

TEST(DribbleToRegion, CompletesOnceTheBallIsInTheRegion) {
  Ctx c;
  c.world = running_world({0.0, 0.0});
  auto t = make("dribble_to_region", {rect_region({0.5, 0.0}, {0.8, 0.0}, 0.2)});
  auto r = robot_at(0, {-0.09, 0.0});
  r.has_ball = true;
  const Result moving = t->run(c.get(), r);
  EXPECT_EQ(moving.status, Status::kInProgress);
  EXPECT_GT(moving.intent.dribbler, 0.0);
  EXPECT_GT(moving.intent.target.pos_m.x(), 0.0);
  c.world.ball.pos_m = {0.6, 0.05};
  r.pose.pos_m = {0.51, 0.05};
  EXPECT_EQ(t->run(c.get(), r).status, Status::kCompleted);
}

TEST(SimpleTactics, StopBrickVelocitySuccessComplete) {
  Ctx c;
  c.world = running_world();
  const auto r = robot_at(0, {0.3, 0.3});
  EXPECT_EQ(make("stop")->run(c.get(), r).intent.mode, Intent::Mode::kStop);
  EXPECT_EQ(make("brick")->run(c.get(), r).intent.mode, Intent::Mode::kStop);
  Param va;
  va.kind = Param::Kind::kNumber;
  va.number = 0.5;
  const Result v = make("velocity", {length(0.2), length(-0.1), va})->run(c.get(), r);
  EXPECT_EQ(v.intent.mode, Intent::Mode::kVelocity);
  EXPECT_NEAR(v.intent.vel_mps.x(), 0.2, 1e-12);
  EXPECT_NEAR(v.intent.vel_mps.y(), -0.1, 1e-12);
  EXPECT_NEAR(v.intent.angular_radps, 0.5, 1e-12);
  EXPECT_EQ(make("success")->run(c.get(), r).status, Status::kSucceeded);
  EXPECT_EQ(make("complete")->run(c.get(), r).status, Status::kCompleted);
}

// Every field-robot tactic, on a spread of balls and robots, never targets a defense area.
TEST(Rules, FieldRobotTargetsNeverInsideADefenseArea) {
  Ctx c;
  std::vector<std::pair<std::string, std::vector<Param>>> calls = {
      {"shoot", {keyword("A")}},
      {"shoot", {keyword("N")}},
      {"clear", {}},
      {"steal", {}},
      {"active_def", {}},
      {"receive_pass", {}},
      {"charge_ball", {}},
      {"position", {coord(-1.35, 0.1)}},
      {"block", {length(0.0), length(0.9), integer(Param::Kind::kInteger, 1)}},
      {"defend_point", {coord(-1.4, 0.0), length(0.0), length(0.3)}},
      {"defend_line", {coord(-1.4, 1.15), coord(-1.4, -1.15), length(0.0), length(0.2)}},
      {"defend_lane", {coord(-1.35, 0.4), coord(-1.2, -0.4)}},
      {"mark", {integer(Param::Kind::kOpponentRole, 0), keyword("our_goal")}},
      {"position_for_loose_ball", {rect_region({-1.4, -0.3}, {-1.0, 0.3}, 0.2)}},
      {"position_for_rebound", {rect_region({1.0, -0.3}, {1.4, 0.3}, 0.2)}},
      {"position_for_pass", {rect_region({1.0, -0.3}, {1.4, 0.3}, 0.2)}},
      {"position_for_kick", {}},
      {"position_for_penalty", {}},
  };
  const FieldGeometry f;
  const double grow = c.config.robot.radius_m;
  for (Vec2 ball : {Vec2{-1.3, 0.0}, Vec2{-1.2, 0.4}, Vec2{1.3, 0.1}, Vec2{0.0, 0.0}}) {
    c.world = running_world(ball);
    c.world.them = {robot_at(2, {-1.25, 0.1})};
    c.oroles = {2};
    for (const auto& [name, params] : calls) {
      auto t = make(name, params);
      for (Vec2 rp : {Vec2{-1.0, 0.0}, Vec2{-1.3, 0.3}, Vec2{1.0, -0.2}}) {
        const Result r = t->run(c.get(), robot_at(0, rp));
        if (r.intent.mode != Intent::Mode::kPosition) continue;
        EXPECT_FALSE(f.our_defense_area().grown(grow).contains(r.intent.target.pos_m))
            << name << " ball " << ball.transpose();
        EXPECT_FALSE(f.their_defense_area().grown(grow).contains(r.intent.target.pos_m))
            << name << " ball " << ball.transpose();
        EXPECT_FALSE(r.intent.may_enter_our_defense_area) << name;
      }
    }
  }
}

}  // namespace
}  // namespace playmaker::tactics

namespace playmaker::tactics {
namespace {

bool finite(const Intent& in) {
  return in.target.pos_m.allFinite() && std::isfinite(in.target.theta_rad) &&
         in.target_vel_mps.allFinite() && in.vel_mps.allFinite() &&
         std::isfinite(in.angular_radps) && std::isfinite(in.kick_speed_mps);
}

// Every registered tactic (with no parameters, or the defaults the factories fill in) on random
// worlds, phases and robots, including degenerate ones (robot on the ball, ball on a goal line,
// nobody else on the field): finite Intents, field targets out of the defense areas, the goalie's
// in ours, and no crash.
TEST(AllTactics, RandomWorldsGiveFiniteLegalIntents) {
  Rng rng(12345);
  const FieldGeometry f;
  const world::GamePhase phases[] = {world::GamePhase::kRunning, world::GamePhase::kStop,
                                     world::GamePhase::kFreeKick, world::GamePhase::kKickoff,
                                     world::GamePhase::kPenalty};
  for (int trial = 0; trial < 200; ++trial) {
    Ctx c;
    const Vec2 ball{rng.uniform(-1.45, 1.45), rng.uniform(-1.25, 1.25)};
    const Vec2 vel =
        trial % 3 == 0 ? Vec2(0.0, 0.0) : Vec2(rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0));
    c.world = running_world(ball, vel);
    c.world.game.phase = phases[trial % 5];
    c.world.game.restart_owner = trial % 2 ? world::Side::kUs : world::Side::kThem;
    c.world.us = {
        robot_at(0, trial % 7 == 0 ? ball : Vec2(rng.uniform(-1.4, 1.4), rng.uniform(-1.2, 1.2)),
                 rng.uniform(-kPi, kPi)),
        robot_at(1, {rng.uniform(-1.4, 1.4), rng.uniform(-1.2, 1.2)})};
    if (trial % 4 != 0)
      c.world.them = {robot_at(0, {rng.uniform(-1.4, 1.4), rng.uniform(-1.2, 1.2)})};
    c.roles = {0, 1};
    c.oroles = {trial % 4 != 0 ? 0 : -1};
    for (const auto& info : play::tactic_registry()) {
      play::TacticCall call;
      call.name = std::string(info.name);
      auto t = make_tactic(call);
      ASSERT_NE(t, nullptr);
      for (int frame = 0; frame < 3; ++frame) {
        const double est = t->estimated_time_s(c.get(), c.world.us[0]);
        EXPECT_TRUE(std::isfinite(est) && est >= 0.0) << info.name;
        const Result r = t->run(c.get(), c.world.us[0]);
        ASSERT_TRUE(finite(r.intent)) << info.name << " trial " << trial;
        if (r.intent.mode != Intent::Mode::kPosition) continue;
        const Vec2 p = r.intent.target.pos_m;
        if (info.name == "goalie") {
          EXPECT_TRUE(f.our_defense_area().contains(p)) << "trial " << trial;
        } else {
          EXPECT_FALSE(f.our_defense_area().grown(0.09).contains(p)) << info.name << " " << trial;
          EXPECT_FALSE(f.their_defense_area().grown(0.09).contains(p)) << info.name << " " << trial;
        }
        c.world.t_s += 1.0 / 60.0;
      }
    }
  }
}

}  // namespace
}  // namespace playmaker::tactics

namespace playmaker::tactics {
namespace {

// A ball beside their defense area's side, the goal seen at a sharp angle: the kick run through
// the ball would take the body into the area, so the run stops at the area's margin with the
// kicker still armed (the front meets the ball before it); it used to call the kick off there,
// and the robot pushed the ball along the edge without ever shooting.
TEST(Rules, AKickRunBesideTheirDefenseAreaStopsAtItsEdgeStillArmed) {
  Ctx c;
  const FieldGeometry f;
  const Vec2 ball{1.27, 0.58};
  c.world = running_world(ball);
  const Vec2 dir = (f.their_goal_center() - ball).normalized();
  const double reach = c.config.robot.front_distance_m + c.config.common.ball_radius_m;
  world::RobotState r = robot_at(0, ball - dir * reach, angle_of(dir));
  r.has_ball = true;
  const Rect keep_out =
      f.their_defense_area().grown(c.config.robot.radius_m + c.config.common.defense_area_margin_m);
  ASSERT_FALSE(keep_out.contains(r.pose.pos_m));
  ASSERT_TRUE(keep_out.contains(ball + dir * c.config.capture.kick_through_m));
  auto shoot = make("shoot", {keyword("N")});
  const Result res = shoot->run(c.get(), r);
  ASSERT_EQ(res.intent.mode, Intent::Mode::kPosition);
  EXPECT_GT(res.intent.kick_speed_mps, 0.0);
  EXPECT_FALSE(keep_out.contains(res.intent.target.pos_m)) << res.intent.target.pos_m.transpose();
  EXPECT_LE((res.intent.target.pos_m - ball).norm(),
            reach + c.config.common.kick_run_edge_slack_m + 1e-9);

  // Off (as in Division A): no kick, the body still out.
  c.config.common.kick_at_area_edge = false;
  auto again = make("shoot", {keyword("N")});
  const Result off = again->run(c.get(), r);
  EXPECT_EQ(off.intent.kick_speed_mps, 0.0);
  EXPECT_FALSE(keep_out.grown(-1e-9).contains(off.intent.target.pos_m));  // on its edge
}

}  // namespace
}  // namespace playmaker::tactics
