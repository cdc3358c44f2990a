#include "playmaker/motion/motion_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "playmaker/core/random.h"
#include "playmaker/motion/wheel_kinematics.h"
#include "playmaker/nav/path_planner.h"
#include "playmaker/source_tree.h"

namespace playmaker::motion {
namespace {

constexpr double kDt = 1.0 / 60.0;

// A kinematic robot that does exactly what it is told in its own frame: the robot-frame velocity
// held for the frame while the robot turns at the commanded rate (integrated in 100 sub-steps, so
// that the limits below hold to 1e-4 of the numerical error).
struct KinematicRobot {
  Pose2 pose;
  Vec2 vel_field{0.0, 0.0};  // the average over the last frame (what a tracker would report)
  double angular = 0.0;

  void step(const RobotCommand& cmd, double dt) {
    constexpr int kSub = 100;
    const Vec2 start = pose.pos_m;
    for (int i = 0; i < kSub; ++i) {
      const double h = dt / kSub;
      // Midpoint rule inside the sub-step.
      const double mid = pose.theta_rad + 0.5 * cmd.angular_radps * h;
      pose.pos_m += rotate(cmd.vel_robot_mps, mid) * h;
      pose.theta_rad = wrap_angle(pose.theta_rad + cmd.angular_radps * h);
    }
    vel_field = (pose.pos_m - start) / dt;
    angular = cmd.angular_radps;
  }
};

struct DriveLog {
  bool arrived = false;
  double max_speed = 0.0, max_accel = 0.0, max_angular = 0.0, max_angular_accel = 0.0;
  double t_s = 0.0;
};

DriveLog drive(const MotionController& ctl, KinematicRobot& robot, const Pose2& target,
               std::span<const Vec2> path, double limit_s = 8.0) {
  DriveLog log;
  Vec2 prev_v = robot.vel_field;
  double prev_w = robot.angular;
  for (log.t_s = 0.0; log.t_s < limit_s; log.t_s += kDt) {
    MotionInput in;
    in.pose_attack = robot.pose;
    in.vel_attack_mps = robot.vel_field;
    in.angular_radps = robot.angular;
    in.target_attack = target;
    in.waypoints = path;
    in.dt_s = kDt;
    const MotionOutput out = ctl.update(in);
    robot.step(out.command, kDt);
    log.max_speed = std::max(log.max_speed, robot.vel_field.norm());
    log.max_accel = std::max(log.max_accel, (robot.vel_field - prev_v).norm() / kDt);
    log.max_angular = std::max(log.max_angular, std::abs(robot.angular));
    log.max_angular_accel = std::max(log.max_angular_accel, std::abs(robot.angular - prev_w) / kDt);
    prev_v = robot.vel_field;
    prev_w = robot.angular;
    if ((robot.pose.pos_m - target.pos_m).norm() < 0.02 &&
        std::abs(angle_diff(target.theta_rad, robot.pose.theta_rad)) < 2.0 * kPi / 180.0 &&
        robot.vel_field.norm() < 1e-3 && std::abs(robot.angular) < 1e-3) {
      log.arrived = true;
      break;
    }
  }
  return log;
}

TEST(MotionController, ArrivesWithinLimitsFromRandomStarts) {
  const RobotModel model;
  const MotionController ctl(model);
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    KinematicRobot robot;
    robot.pose = {{rng.uniform(-1.2, 1.2), rng.uniform(-1.0, 1.0)}, rng.uniform(-kPi, kPi)};
    // Some start moving and turning.
    robot.vel_field = rng.uniform(0.0, 1.5) * unit_vector(rng.uniform(-kPi, kPi));
    robot.angular = rng.uniform(-4.0, 4.0);
    const Pose2 target{{rng.uniform(-1.2, 1.2), rng.uniform(-1.0, 1.0)}, rng.uniform(-kPi, kPi)};
    const DriveLog log = drive(ctl, robot, target, {});
    ASSERT_TRUE(log.arrived) << "trial " << trial << " at " << robot.pose.pos_m.transpose()
                             << " theta " << robot.pose.theta_rad;
    EXPECT_LE(log.max_speed, model.max_speed_mps + 1e-4) << trial;
    // The first frame may brake from a start speed: still within the limit.
    EXPECT_LE(log.max_accel, model.max_accel_mps2 + 1e-4) << trial;
    EXPECT_LE(log.max_angular, model.max_angular_speed_radps + 1e-9) << trial;
    EXPECT_LE(log.max_angular_accel, model.max_angular_accel_radps2 + 1e-6) << trial;
  }
}

TEST(MotionController, IsNearTimeOptimalOnAStraightLine) {
  const RobotModel model;
  const MotionController ctl(model);
  KinematicRobot robot;
  const Pose2 target{{2.0, 0.0}, 0.0};
  const DriveLog log = drive(ctl, robot, target, {});
  ASSERT_TRUE(log.arrived);
  // Closed form from rest to rest over 2 m at 2 m/s, 3 m/s^2: 1.6667 s; allow a few frames.
  EXPECT_LT(log.t_s, 1.6667 + 6 * kDt);
}

TEST(MotionController, FollowsAPlannedPathAroundAnObstacle) {
  const RobotModel model;
  const MotionController ctl(model);
  nav::PlanRequest req;
  req.start_m = {-1.0, 0.0};
  req.goal_m = {1.0, 0.0};
  req.circles.push_back({{0.0, 0.0}, 0.25});
  nav::PathPlanner planner;
  const nav::PlanResult plan = planner.plan(req);
  ASSERT_TRUE(plan.found);
  KinematicRobot robot;
  robot.pose.pos_m = req.start_m;
  double min_clearance = 1e9;
  const Pose2 target{req.goal_m, kPi / 2};
  DriveLog log;
  for (int frame = 0; frame < 600 && !log.arrived; ++frame) {
    log = drive(ctl, robot, target, plan.waypoints, kDt);
    min_clearance = std::min(min_clearance, (robot.pose.pos_m - Vec2(0, 0)).norm() - 0.25 - 0.09);
  }
  EXPECT_TRUE(log.arrived) << robot.pose.pos_m.transpose() << " theta " << robot.pose.theta_rad;
  // The profile slows for the corners, so the robot stays close to the path.
  EXPECT_GT(min_clearance, -0.01);
}

TEST(MotionController, CompensatesTheTurnWithinAFrame) {
  const RobotModel model;
  const MotionController ctl(model);
  KinematicRobot robot;
  robot.vel_field = {1.0, 0.0};
  robot.angular = 8.0;  // spinning at full rate while driving straight along +x
  MotionInput in;
  in.pose_attack = robot.pose;
  in.vel_attack_mps = robot.vel_field;
  in.angular_radps = robot.angular;
  in.target_attack = {{10.0, 0.0}, kPi};  // far ahead, turn around
  in.target_vel_attack_mps = {1.0, 0.0};
  const MotionOutput out = ctl.update(in);
  robot.step(out.command, kDt);
  // The displacement over the frame is the commanded field velocity × dt, although the robot
  // turned by ~0.13 rad meanwhile.
  EXPECT_NEAR(robot.pose.pos_m.x(), out.vel_attack_mps.x() * kDt, 1e-7);
  EXPECT_NEAR(robot.pose.pos_m.y(), out.vel_attack_mps.y() * kDt, 1e-7);
  // Without compensation the robot-frame command would be the field velocity itself.
  EXPECT_GT(std::abs(out.command.vel_robot_mps.y()), 0.05);
}

TEST(MotionController, CommandsAreInTheRobotFrame) {
  const MotionController ctl;
  MotionInput in;
  in.pose_attack = {{0.0, 0.0}, kPi / 2};     // facing +y
  in.target_attack = {{0.0, -1.0}, kPi / 2};  // behind the robot
  const MotionOutput out = ctl.update(in);
  EXPECT_LT(out.command.vel_robot_mps.x(), 0.0);  // backwards
  EXPECT_NEAR(out.command.vel_robot_mps.y(), 0.0, 1e-12);
  EXPECT_EQ(out.command.wheel_speeds_radps.size(), 4u);
}

// The controller keeps one MotionController per team and passes a robot's lower limit in the
// input: the command must be the one a controller built for that top speed gives.
TEST(MotionController, AnInputSpeedLimitIsAModelWithThatTopSpeed) {
  const RobotModel model;
  const MotionController ctl(model);
  Rng rng(17);
  const std::vector<Rect> keep_out{{{0.0, -0.5}, {1.0, 0.5}}};
  const std::vector<Vec2> path{{-1.0, 0.0}, {-0.5, 0.6}, {0.8, 0.7}};
  for (int trial = 0; trial < 200; ++trial) {
    // A limit above the model's top speed leaves the model's.
    const double limit_mps = rng.uniform(0.2, 1.5 * model.max_speed_mps);
    RobotModel limited = model;
    limited.max_speed_mps = std::min(model.max_speed_mps, limit_mps);
    const MotionController limited_ctl(limited);
    MotionInput in;
    in.pose_attack = {{rng.uniform(-1.2, 1.2), rng.uniform(-1.0, 1.0)}, rng.uniform(-kPi, kPi)};
    in.vel_attack_mps = rng.uniform(0.0, 2.0) * unit_vector(rng.uniform(-kPi, kPi));
    in.angular_radps = rng.uniform(-4.0, 4.0);
    in.target_attack = {{rng.uniform(-1.2, 1.2), rng.uniform(-1.0, 1.0)}, rng.uniform(-kPi, kPi)};
    if (trial % 2 == 0) in.waypoints = path;
    if (trial % 3 == 0) in.keep_out_attack = keep_out;
    const MotionOutput expected = limited_ctl.update(in);
    in.max_speed_mps = limit_mps;
    const MotionOutput out = ctl.update(in);
    ASSERT_EQ(out.command, expected.command) << trial;
    ASSERT_EQ(out.vel_attack_mps, expected.vel_attack_mps) << trial;
    ASSERT_EQ(out.arrived, expected.arrived) << trial;
  }
}

TEST(WheelKinematics, RoundTrip) {
  RobotModel model;
  Rng rng(3);
  for (int i = 0; i < 100; ++i) {
    const Vec2 v(rng.uniform(-2, 2), rng.uniform(-2, 2));
    const double w = rng.uniform(-8, 8);
    const std::vector<double> ws = wheel_speeds(model, v, w);
    ASSERT_EQ(ws.size(), 4u);
    const BodyVelocity b = body_velocity(model, ws);
    EXPECT_NEAR(b.vel_robot_mps.x(), v.x(), 1e-9);
    EXPECT_NEAR(b.vel_robot_mps.y(), v.y(), 1e-9);
    EXPECT_NEAR(b.angular_radps, w, 1e-9);
  }
  // Three wheels work too; mismatched input gives zero.
  model.wheel_angles_deg = {90.0, 210.0, 330.0};
  const BodyVelocity b = body_velocity(model, wheel_speeds(model, {0.5, -0.2}, 1.0));
  EXPECT_NEAR(b.vel_robot_mps.x(), 0.5, 1e-9);
  EXPECT_NEAR(b.angular_radps, 1.0, 1e-9);
  EXPECT_EQ(body_velocity(model, {1.0}), BodyVelocity{});
}

TEST(WheelKinematics, PureRotationTurnsEveryWheelEqually) {
  const RobotModel model;
  for (const double s : wheel_speeds(model, {0.0, 0.0}, 2.0))
    EXPECT_NEAR(s, 2.0 * model.wheel_distance_m / model.wheel_radius_m, 1e-12);
  // Forward: the front wheels (60°, 300°) turn opposite ways.
  const std::vector<double> fwd = wheel_speeds(model, {1.0, 0.0}, 0.0);
  EXPECT_LT(fwd[0], 0.0);
  EXPECT_GT(fwd[3], 0.0);
}

TEST(DiscreteProfile, BrakesInTimeForAnyStep) {
  for (const double d : {0.001, 0.05, 0.5, 3.0}) {
    for (const double dt : {1.0 / 240, 1.0 / 60, 0.05}) {
      const double v = discrete_profile_speed(d, 0.0, 10.0, 3.0, dt);
      EXPECT_LE(v * dt + v * v / 6.0, d + 1e-12);
    }
  }
  EXPECT_DOUBLE_EQ(discrete_profile_speed(100.0, 0.0, 2.0, 3.0, kDt), 2.0);
}

TEST(MotionRegions, FullSpeedAtAKeepOutRectangleBrakesBeforeItsEdge) {
  // A target beyond the rectangle (as a path cut across a corner would give): the centre stops
  // short of it, whatever the approach angle.
  const std::vector<Rect> keep_out{{{0.0, -0.5}, {1.0, 0.5}}};
  const MotionController mc;
  for (const double angle : {0.0, 0.4, 0.8, 1.2}) {
    KinematicRobot robot;
    robot.pose.pos_m = Vec2(-1.0, 0.0) - 0.6 * Vec2(std::cos(angle), std::sin(angle));
    robot.vel_field = 2.0 * Vec2(std::cos(angle), std::sin(angle));
    MotionInput in;
    in.target_attack = {{0.5, 0.0}, 0.0};
    in.keep_out_attack = keep_out;
    double closest = 1e9;
    for (int i = 0; i < 240; ++i) {
      in.pose_attack = robot.pose;
      in.vel_attack_mps = robot.vel_field;
      robot.step(mc.update(in).command, kDt);
      closest = std::min(closest, distance(keep_out[0], robot.pose.pos_m));
      ASSERT_FALSE(keep_out[0].contains(robot.pose.pos_m)) << angle << " at frame " << i;
    }
    EXPECT_LT(closest, 0.02) << angle;  // it still gets there
  }
}

TEST(MotionRegions, ACentreInsideAKeepOutRectangleLeavesByTheNearestSide) {
  const std::vector<Rect> keep_out{{{0.0, -0.5}, {1.0, 0.5}}};
  const Vec2 v = limit_to_regions(
      {0.5, 0.45}, {0.0, -1.0},
      {.keep_out_attack = keep_out, .max_speed_mps = 2.0, .brake_accel_mps2 = 2.0, .dt_s = kDt});
  EXPECT_GT(v.y(), 0.2);
}

TEST(MotionRegions, TheGoalieHeadingOutOfItsAreaStopsInside) {
  const Rect keep_in{{-1.4, -0.5}, {-1.175, 0.5}};
  const MotionController mc;
  KinematicRobot robot;
  robot.pose.pos_m = {-1.3, 0.2};
  robot.vel_field = {0.0, 2.0};
  MotionInput in;
  in.target_attack = {{-1.3, 1.0}, 0.0};
  in.keep_in_attack = keep_in;
  for (int i = 0; i < 240; ++i) {
    in.pose_attack = robot.pose;
    in.vel_attack_mps = robot.vel_field;
    robot.step(mc.update(in).command, kDt);
    ASSERT_TRUE(keep_in.contains(robot.pose.pos_m)) << "frame " << i;
  }
  // Pushed out, it comes back at once.
  const Vec2 back = limit_to_regions(
      {-1.3, 0.52}, {0.0, 0.0},
      {.keep_in_attack = keep_in, .max_speed_mps = 2.0, .brake_accel_mps2 = 2.0, .dt_s = kDt});
  EXPECT_LT(back.y(), -0.1);
}

TEST(MotionRegions, ARobotAheadIsApproachedOnlyAsFastAsItCanBrakeToTouching) {
  const std::vector<Circle> others{{{0.5, 0.0}, 0.18}};
  // Far away: untouched; at 0.25 m (7 cm gap) at 2 m/s: slowed; touching: no closer, but free to
  // slide past or back off.
  const RegionLimits limits{
      .keep_off_attack = others, .max_speed_mps = 2.0, .brake_accel_mps2 = 2.0, .dt_s = kDt};
  EXPECT_EQ(limit_to_regions({-1.0, 0.0}, {2.0, 0.0}, limits), Vec2(2.0, 0.0));
  EXPECT_LT(limit_to_regions({0.25, 0.0}, {2.0, 0.0}, limits).x(), 0.6);
  const Vec2 touching = limit_to_regions({0.32, 0.0}, {1.0, 1.0}, limits);
  EXPECT_NEAR(touching.x(), 0.0, 1e-12);
  EXPECT_NEAR(touching.y(), 1.0, 1e-12);
}

TEST(MotionConfig, ReadsTheShippedFile) {
  auto node = config::Node::load_file(PLAYMAKER_SOURCE_DIR "/config/motion.yaml");
  MotionConfig cfg;
  read(node, cfg);
  EXPECT_EQ(cfg, MotionConfig{});
}

}  // namespace
}  // namespace playmaker::motion
