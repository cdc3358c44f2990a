// Issue 20: a field robot that turns while it drives along the front of its own defense area
// still brakes before the area. Through the simulator's drive (a velocity in the robot's own
// frame, held through the frame while the body turns, the change capped at the model's
// acceleration) with the Division A robot and field: a robot coming at 2.5 m/s along the area's
// front and in toward a target beside it while its heading target keeps it turning at the
// model's 12 rad/s, and STOP (1.5 m/s) called on the way. In the division matches such robots'
// centres ended up to 0.1 m inside; here, with the motion config as it was, 2-4 cm; with the
// turn limited near the area (motion.region_spin_accel_fraction) 2 mm in one case; with that and
// slowing to STOP's speed at max_accel near the area (motion.slow_to_speed_limit), as
// config/div_a.yaml has them, none.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "app_config.h"
#include "playmaker/motion/motion_controller.h"
#include "playmaker/nav/obstacles.h"
#include "playmaker/sim/simulator.h"

namespace playmaker::scenarios {
namespace {

// How far (m) the centre got into the area (0: never inside), with the spin limit at `fraction`.
double deepest_into_own_area(double spin_fraction, bool slow, double start_y, double target_y,
                             int stop_frame) {
  const app::AppConfig config = app::load_app_config(*app::division_config_path("a"));
  sim::SimConfig sc = config.sim;
  sc.referee.enabled = false;
  sim::Simulator sim(sc, config.field, config.robot, 1);
  sim.add_robot(TeamColor::kBlue, 0, {{-3.2, start_y}, 0.0});
  sim.place_robot(TeamColor::kBlue, 0, {{-3.2, start_y}, 0.0}, {-1.2, -2.2},
                  config.robot.max_angular_speed_radps);
  motion::MotionConfig mc = config.motion;
  mc.region_spin_accel_fraction = spin_fraction;
  mc.slow_to_speed_limit = slow;
  const motion::MotionController controller(config.robot, mc);
  const Rect area = config.field.our_defense_area();
  const std::vector<Rect> keep_out{nav::our_defense_keep_out(config.field, config.robot.radius_m)};
  double deepest = 0.0;
  for (int frame = 0; frame < 120; ++frame) {
    const sim::RobotTruth r = *sim.robot(TeamColor::kBlue, 0);
    const Vec2 p = r.pose.pos_m;
    if (area.contains(p))
      deepest = std::max(
          deepest, std::min({area.max.x() - p.x(), area.max.y() - p.y(), p.y() - area.min.y()}));
    motion::MotionInput in;
    in.pose_attack = r.pose;
    in.vel_attack_mps = r.vel_mps;
    in.angular_radps = r.angular_radps;
    // Beside the area's front corner, facing ever further round: it turns all the way.
    in.target_attack = {{-4.6, target_y}, r.pose.theta_rad + 2.5};
    in.keep_out_attack = keep_out;
    in.turn_limited_near_attack = keep_out;
    in.dt_s = config.loop.frame_period_s;
    if (frame >= stop_frame) in.max_speed_mps = 1.5;  // STOP from here
    TeamCommands t;
    t.team = TeamColor::kBlue;
    RobotCommand c = controller.update(in).command;
    c.id = 0;
    t.robots.push_back(c);
    sim.set_commands(t);
    sim.step();
  }
  return deepest;
}

TEST(AreaBrake, ATurningRobotAlongOurAreasFrontBrakesBeforeIt) {
  double worst_free = 0.0;
  for (const double start_y : {1.2, 0.6}) {
    for (const int stop_frame : {20, 30, 40, 1000}) {
      const double target_y = -1.7;
      const double free = deepest_into_own_area(0.0, false, start_y, target_y, stop_frame);
      const double spin = deepest_into_own_area(1.0, false, start_y, target_y, stop_frame);
      const double slow = deepest_into_own_area(0.0, true, start_y, target_y, stop_frame);
      const double both = deepest_into_own_area(1.0, true, start_y, target_y, stop_frame);
      std::printf(
          "from y %.1f, STOP at frame %4d: into the area %.3f m as before, %.3f with the turn "
          "limited, %.3f slowing to STOP's speed at max_accel, %.3f with both\n",
          start_y, stop_frame, free, spin, slow, both);
      worst_free = std::max(worst_free, free);
      EXPECT_EQ(both, 0.0) << start_y << " " << stop_frame;
    }
  }
  EXPECT_GT(worst_free, 0.01);  // the case is one that went in
}

}  // namespace
}  // namespace playmaker::scenarios
