#include "playmaker/motion/motion_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "playmaker/core/random.h"
#include "playmaker/sim/simulator.h"

namespace playmaker::motion {
namespace {

constexpr double kDt = 1.0 / 60.0;

TEST(BrakingSpeed, DiscreteFramesArriveExactly) {
  // Holding each commanded speed for one frame, the robot covers exactly the distance and
  // reaches the arrival speed (within one frame's change).
  for (const double d : {0.005, 0.1, 0.7, 2.0}) {
    double x = 0.0, v = braking_speed(d, 0.0, 3.0, kDt);
    int frames = 0;
    while (v > 1e-9 && frames < 10000) {
      x += v * kDt;
      v = std::max(0.0, braking_speed(d - x, 0.0, 3.0, kDt));
      ++frames;
    }
    EXPECT_NEAR(x, d, 0.002) << d;
  }
  EXPECT_NEAR(braking_speed(0.0, 1.0, 3.0, kDt), 1.0 - 0.5 * 3.0 * kDt, 0.01);
}

TEST(MotionController, WheelSpeedsRoundTrip) {
  const RobotModel robot;
  const MotionController mc({}, robot);
  Rng rng(3);
  for (int i = 0; i < 100; ++i) {
    const Vec2 v{rng.uniform(-2, 2), rng.uniform(-2, 2)};
    const double w = rng.uniform(-8, 8);
    const auto wheels = mc.wheel_speeds(v, w);
    ASSERT_EQ(wheels.size(), 4u);
    const Command back = mc.body_velocity(wheels);
    EXPECT_NEAR(back.vel_robot_mps.x(), v.x(), 1e-9);
    EXPECT_NEAR(back.vel_robot_mps.y(), v.y(), 1e-9);
    EXPECT_NEAR(back.angular_radps, w, 1e-9);
  }
  // Pure rotation turns every wheel the same way at d·w / r.
  for (const double s : mc.wheel_speeds({0, 0}, 1.0)) {
    EXPECT_NEAR(s, robot.wheel_distance_m / robot.wheel_radius_m, 1e-12);
  }
}

// Drives a point robot that does exactly what it is told (a frame's command held for the frame,
// integrated finely so that the rotation during the frame matters) and checks every frame
// against the limits.
struct KinematicRun {
  bool arrived = false;
  double max_speed_mps = 0.0;
  double max_accel_mps2 = 0.0;
  double max_angular_speed_radps = 0.0;
  double max_angular_accel_radps2 = 0.0;
  double pos_error_m = 0.0;
  double heading_error_rad = 0.0;
};

KinematicRun run_kinematic(const MotionController& mc, Pose2 pose, const Pose2& target,
                           double max_time_s) {
  KinematicRun r;
  Vec2 vel{0.0, 0.0};
  double w = 0.0;
  for (double t = 0.0; t < max_time_s; t += kDt) {
    Goal goal;
    goal.pos_m = target.pos_m;
    goal.heading_rad = target.theta_rad;
    const Command c = mc.drive(pose, vel, w, goal);
    // Execute the robot-frame command over the frame in small steps, turning as it goes.
    Vec2 moved{0.0, 0.0};
    double heading = pose.theta_rad;
    for (int k = 0; k < 20; ++k) {
      const double h = kDt / 20;
      moved += rotate(c.vel_robot_mps, heading) * h;
      heading += c.angular_radps * h;
    }
    const Vec2 new_vel = moved / kDt;
    r.max_accel_mps2 = std::max(r.max_accel_mps2, (c.vel_field_mps - vel).norm() / kDt);
    r.max_angular_accel_radps2 =
        std::max(r.max_angular_accel_radps2, std::abs(c.angular_radps - w) / kDt);
    r.max_speed_mps = std::max(r.max_speed_mps, c.vel_robot_mps.norm());
    r.max_angular_speed_radps = std::max(r.max_angular_speed_radps, std::abs(c.angular_radps));
    pose.pos_m += moved;
    pose.theta_rad = wrap_angle(heading);
    vel = new_vel;
    w = c.angular_radps;
    // The field-frame motion is the commanded one, although the robot turned meanwhile.
    EXPECT_LT((new_vel - c.vel_field_mps).norm(), 0.01 * std::max(1.0, new_vel.norm()));
    if ((pose.pos_m - target.pos_m).norm() < 0.02 &&
        std::abs(angle_diff(target.theta_rad, pose.theta_rad)) < 2.0 * kPi / 180 &&
        vel.norm() < 0.05 && std::abs(w) < 0.1) {
      r.arrived = true;
      break;
    }
  }
  r.pos_error_m = (pose.pos_m - target.pos_m).norm();
  r.heading_error_rad = std::abs(angle_diff(target.theta_rad, pose.theta_rad));
  return r;
}

TEST(MotionController, KinematicRobotStaysWithinLimitsAndArrives) {
  const RobotModel robot;
  const MotionController mc({}, robot);
  Rng rng(11);
  for (int i = 0; i < 200; ++i) {
    const Pose2 start{{rng.uniform(-1.3, 1.3), rng.uniform(-1.1, 1.1)}, rng.uniform(-kPi, kPi)};
    const Pose2 target{{rng.uniform(-1.3, 1.3), rng.uniform(-1.1, 1.1)}, rng.uniform(-kPi, kPi)};
    const KinematicRun r = run_kinematic(mc, start, target, 6.0);
    EXPECT_TRUE(r.arrived) << i << ": " << r.pos_error_m << " m, " << r.heading_error_rad << " rad";
    EXPECT_LE(r.max_speed_mps, robot.max_speed_mps + 1e-9);
    EXPECT_LE(r.max_accel_mps2, robot.max_accel_mps2 + 1e-6);
    EXPECT_LE(r.max_angular_speed_radps, robot.max_angular_speed_radps + 1e-9);
    EXPECT_LE(r.max_angular_accel_radps2, robot.max_angular_accel_radps2 + 1e-6);
  }
}

TEST(MotionController, TimeNearTheTrapezoidalOptimum) {
  // 2 m from rest to rest at 2 m/s and 3 m/s² takes 1.667 s at best.
  const RobotModel robot;
  const MotionController mc({.accel_fraction = 1.0}, robot);
  Pose2 pose{{-1.0, 0.0}, 0.0};
  Vec2 vel{0.0, 0.0};
  double t = 0.0;
  Goal goal;
  goal.pos_m = {1.0, 0.0};
  while ((pose.pos_m - goal.pos_m).norm() > 0.005 || vel.norm() > 0.01) {
    const Command c = mc.drive(pose, vel, 0.0, goal);
    vel = c.vel_field_mps;
    pose.pos_m += vel * kDt;
    t += kDt;
    ASSERT_LT(t, 3.0);
  }
  EXPECT_LT(t, 1.667 + 0.1);
}

TEST(MotionController, StopBrakesAtTheLimit) {
  const RobotModel robot;
  const MotionController mc({.accel_fraction = 1.0, .angular_accel_fraction = 1.0}, robot);
  const Command c = mc.stop({{0, 0}, 0.0}, {2.0, 0.0}, 5.0);
  EXPECT_NEAR(c.vel_field_mps.x(), 2.0 - robot.max_accel_mps2 * kDt, 1e-9);
  EXPECT_NEAR(c.angular_radps, 5.0 - robot.max_angular_accel_radps2 * kDt, 1e-9);
  const Command rest = mc.stop({{0, 0}, 0.0}, {0.01, 0.0}, 0.1);
  EXPECT_EQ(rest.vel_field_mps, Vec2(0, 0));
  EXPECT_EQ(rest.angular_radps, 0.0);
}

// The same in the Box2D simulator: the robot's true state (as the world model would see it
// without noise) closes the loop.
TEST(MotionController, SimulatedRobotStaysWithinLimitsAndArrives) {
  sim::SimConfig sc;
  sc.referee.enabled = false;
  const RobotModel robot;
  const MotionController mc({}, robot);
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    sim::Simulator sim(sc, FieldGeometry{}, robot, static_cast<std::uint64_t>(trial));
    const Pose2 start{{rng.uniform(-1.0, 1.0), rng.uniform(-0.9, 0.9)}, rng.uniform(-kPi, kPi)};
    const Pose2 target{{rng.uniform(-1.0, 1.0), rng.uniform(-0.9, 0.9)}, rng.uniform(-kPi, kPi)};
    sim.add_robot(TeamColor::kBlue, 0, start);
    sim.place_ball({0.0, 1.15});  // out of the way, by the wall
    Vec2 prev_vel{0.0, 0.0};
    double max_speed = 0.0, max_accel = 0.0;
    bool arrived = false;
    for (int frame = 0; frame < 6 * 60 && !arrived; ++frame) {
      const sim::RobotTruth truth = *sim.robot(TeamColor::kBlue, 0);
      Goal goal;
      goal.pos_m = target.pos_m;
      goal.heading_rad = target.theta_rad;
      const Command c = mc.drive(truth.pose, truth.vel_mps, truth.angular_radps, goal);
      TeamCommands cmds;
      cmds.robots.push_back(
          {.id = 0, .vel_robot_mps = c.vel_robot_mps, .angular_radps = c.angular_radps});
      sim.set_commands(cmds);
      sim.step();
      const sim::RobotTruth after = *sim.robot(TeamColor::kBlue, 0);
      max_speed = std::max(max_speed, after.vel_mps.norm());
      max_accel = std::max(max_accel, (after.vel_mps - prev_vel).norm() / kDt);
      prev_vel = after.vel_mps;
      arrived = (after.pose.pos_m - target.pos_m).norm() < 0.02 &&
                std::abs(angle_diff(target.theta_rad, after.pose.theta_rad)) < 2.0 * kPi / 180 &&
                after.vel_mps.norm() < 0.05;
    }
    EXPECT_TRUE(arrived) << "trial " << trial;
    EXPECT_LE(max_speed, robot.max_speed_mps * 1.01) << "trial " << trial;
    EXPECT_LE(max_accel, robot.max_accel_mps2 * 1.05) << "trial " << trial;
  }
}

}  // namespace
}  // namespace playmaker::motion
