// Our chip in the air: the camera puts a ball in the air where its ray meets the floor, off the
// ball's ground track; the world model predicts the flight of a chip we commanded from the ball
// leaving the robot (World's ball.height_m, chip_landing_m) until it lands. On the simulator,
// against its truth.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "playmaker/sim/simulator.h"
#include "playmaker/world/world_model.h"

namespace playmaker::world {
namespace {

struct ChipRun {
  double worst_track_m = 0.0;   // the world's ball against the truth's ground point, first flight
  double worst_camera_m = 0.0;  // the camera's ball against it
  double worst_height_m = 0.0;  // the world's height against the truth's
  int flight_frames = 0;
  std::optional<Vec2> landing_m;
  Vec2 truth_landing_m{0.0, 0.0};
  bool ended = false;  // no flight in the World after the landing
};

ChipRun chip_run(double chip_mps, bool chipper) {
  sim::SimConfig sc;
  sc.referee.enabled = false;
  sc.camera.ball_pos_sigma_m = 0.001;
  FieldGeometry field;
  field.length_m = 9.0;
  field.width_m = 6.0;
  RobotModel robot;
  robot.max_chip_speed_mps = chipper ? 5.0 : 0.0;
  sim::Simulator s(sc, field, robot, 5);
  const Pose2 pose{{1.0, 1.0}, 0.4};  // away from the camera over the centre
  s.add_robot(TeamColor::kBlue, 0, pose);
  s.place_ball(robot_to_field_point(pose, {robot.front_distance_m + sc.ball.radius_m, 0.0}));
  WorldConfig wc;
  wc.latency_s = 0.0;  // the simulator's camera has none: the World is at the truth's time
  WorldModel model(wc, field, TeamConfig{}, robot, Logger::null());
  ChipRun run;
  bool landed = false;
  for (int k = 0; k < 150; ++k) {
    TeamCommands ours;
    RobotCommand c;
    c.id = 0;
    c.dribbler = 0.0;
    if (k >= 20) {
      c.kick_speed_mps = chip_mps;
      c.chip = true;
    }
    ours.robots.push_back(c);
    s.set_commands(ours);
    const sim::BallTruth before = s.ball();
    s.step();
    const sim::BallTruth b = s.ball();
    // The first landing: the fall turned into a bounce, or it stopped (within this frame's steps).
    const bool bounced = before.vel_z_mps < 0.0 && b.vel_z_mps >= 0.0;
    if (!landed && (bounced || (before.height_m > 0.0 && b.height_m == 0.0))) {
      landed = true;
      run.truth_landing_m = b.pos_m;
    }
    const auto frames = s.take_detections();
    WorldInput in;
    in.now_s = s.time_s();
    in.frames = frames;
    in.last_commands = &ours;
    const World& w = model.update(in);
    if (w.ball.chip_landing_m) {
      ++run.flight_frames;
      if (!run.landing_m) run.landing_m = w.ball.chip_landing_m;
      if (landed) run.ended = false;
    } else if (landed) {
      run.ended = true;
    }
    if (!landed && b.height_m > 0.05) {
      run.worst_track_m = std::max(run.worst_track_m, (w.ball.pos_m - b.pos_m).norm());
      run.worst_height_m = std::max(run.worst_height_m, std::abs(w.ball.height_m - b.height_m));
      for (const auto& f : frames)
        for (const auto& d : f.balls)
          run.worst_camera_m = std::max(run.worst_camera_m, (d.pos_m - b.pos_m).norm());
    }
  }
  return run;
}

TEST(ChipFlight, OurChipsFlightIsPredictedWhereTheCameraIsOff) {
  const ChipRun r = chip_run(4.5, true);
  ASSERT_GT(r.flight_frames, 20);
  ASSERT_TRUE(r.landing_m.has_value());
  // Where the simulator's ball first came down (to within its step and the robot's kick point).
  EXPECT_LT((*r.landing_m - r.truth_landing_m).norm(), 0.08);
  EXPECT_LT(r.worst_track_m, 0.06);
  EXPECT_LT(r.worst_height_m, 0.05);
  // The camera alone is much farther off at the top of the flight.
  EXPECT_GT(r.worst_camera_m, 3.0 * r.worst_track_m);
  EXPECT_TRUE(r.ended) << "the flight ends with the landing";
}

TEST(ChipFlight, NoFlightWithoutAChipper) {
  const ChipRun r = chip_run(4.5, false);
  EXPECT_EQ(r.flight_frames, 0);
}

}  // namespace
}  // namespace playmaker::world
