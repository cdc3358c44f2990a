// WorldModel behaviours on the simulator's camera against its truth (sim_world.h): occlusion,
// expiry, the held ball, kicks and bounces, outliers, camera overlap, the attack frame, and bad
// input.

#include "playmaker/world/world_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim_world.h"

namespace playmaker::world {
namespace {

using testing::kFrameS;
using testing::quiet_sim;
using testing::SimWorld;

constexpr int kVisionLatencyFrames = 2;
constexpr double kVisionLatencyS = kVisionLatencyFrames * kFrameS;

const RobotState* find(const std::vector<RobotState>& team, int id) {
  for (const auto& r : team)
    if (r.id == id) return &r;
  return nullptr;
}

// The estimate at the latest capture, against the truth then.
double robot_error_m(SimWorld& h, int id, TeamColor color) {
  const World est = h.model().predict(h.model().latest_capture_s());
  const sim::RobotTruth& tr = h.robot_at(h.model().latest_capture_s(), color, id);
  const RobotState* r = find(color == TeamColor::kBlue ? est.us : est.them, id);
  return r ? (r->pose.pos_m - tr.pose.pos_m).norm() : 1e9;
}

// One opponent driving a gentle curve (0.8 m/s at 0.6 rad/s: a circle of 1.33 m about
// (-0.8, 0.33), which stays clear of the walls for the 3.5 s the tests drive it).
void add_curving_opponent(SimWorld& h) {
  h.sim.add_robot(TeamColor::kYellow, 3, {{-0.8, -1.0}, 0.0});
  h.opponents = [](double) {
    TeamCommands c;
    RobotCommand rc;
    rc.id = 3;
    rc.vel_robot_mps = {0.8, 0.0};
    rc.angular_radps = 0.6;
    c.robots.push_back(rc);
    return c;
  };
}

TEST(WorldModel, RobotHiddenHalfSecondIsTrackedThrough) {
  SimWorld h(quiet_sim(kVisionLatencyFrames), 21);
  add_curving_opponent(h);
  for (int i = 0; i < 60; ++i) h.step();
  h.hidden_robots = {{TeamColor::kYellow, 3}};
  double worst_m = 0.0;
  for (int i = 0; i < 30; ++i) {  // 0.5 s
    const World w = h.step();
    const RobotState* r = find(w.them, 3);
    ASSERT_NE(r, nullptr) << "dropped while hidden, frame " << i;
    if (i > 2) {
      EXPECT_FALSE(r->visible);
    }
    worst_m = std::max(worst_m, robot_error_m(h, 3, TeamColor::kYellow));
  }
  // Coasting with constant velocity along what is really an arc of 0.8 m/s at 0.6 rad/s: the
  // chord error is about v·w·t²/2 = 6 cm after 0.5 s.
  EXPECT_LT(worst_m, 0.1);
  h.hidden_robots.clear();
  for (int i = 0; i < 6; ++i) h.step();
  const World w = h.step();
  ASSERT_NE(find(w.them, 3), nullptr);
  EXPECT_TRUE(find(w.them, 3)->visible);
  EXPECT_LT(robot_error_m(h, 3, TeamColor::kYellow), 0.005);
}

TEST(WorldModel, RobotHiddenLongerExpiresAndReturnsCleanly) {
  SimWorld h(quiet_sim(kVisionLatencyFrames), 22);
  add_curving_opponent(h);
  for (int i = 0; i < 60; ++i) h.step();
  h.hidden_robots = {{TeamColor::kYellow, 3}};
  bool expired = false;
  for (int i = 0; i < 120; ++i) {  // 2 s; expiry is 1 s
    const World w = h.step();
    if (!find(w.them, 3)) expired = true;
    if (expired) {
      EXPECT_EQ(find(w.them, 3), nullptr) << "came back without a detection";
    }
  }
  EXPECT_TRUE(expired);
  h.hidden_robots.clear();
  World w;
  for (int i = 0; i < 3; ++i) w = h.step();  // the first frame arrives after the vision latency
  ASSERT_NE(find(w.them, 3), nullptr);
  EXPECT_LT(robot_error_m(h, 3, TeamColor::kYellow), 0.01);
  for (int i = 0; i < 30; ++i) w = h.step();
  const sim::RobotTruth& truth = h.robot_at(h.model().latest_capture_s(), TeamColor::kYellow, 3);
  const World est = h.model().predict(h.model().latest_capture_s());
  EXPECT_LT((find(est.them, 3)->vel_mps - truth.vel_mps).norm(), 0.1);
}

TEST(WorldModel, BallHeldOnDribblerStaysAtTheRobotsFrontWhenOccluded) {
  SimWorld h(quiet_sim(kVisionLatencyFrames), 23);
  // The ball at the dribbler of a robot that drives a circle of 0.4 m (0.6 m/s, 1.5 rad/s).
  const RobotModel model;
  h.sim.add_robot(TeamColor::kBlue, 2, {{0.0, -0.4}, 0.0});
  h.sim.place_ball({model.front_distance_m + 0.0215, -0.4});
  bool release = false;
  h.controller = [&](const World&, double) {
    TeamCommands c;
    RobotCommand rc;
    rc.id = 2;
    if (release) {
      rc.kick_speed_mps = 1.5;  // let go: stand and kick it away
    } else {
      rc.vel_robot_mps = {0.6, 0.0};
      rc.angular_radps = 1.5;
      rc.dribbler = 1.0;
    }
    c.robots.push_back(rc);
    return c;
  };
  for (int i = 0; i < 60; ++i) h.step();
  ASSERT_TRUE(h.sim.robot(TeamColor::kBlue, 2)->has_ball) << "the dribbler did not take the ball";
  h.ball_hidden = true;                            // the robot's top hides the ball from the camera
  std::vector<std::pair<double, Vec2>> predicted;  // World::t_s, the ball then
  for (int i = 0; i < 60; ++i) {
    const World w = h.step();
    if (i < 3) continue;  // frames still in the pipe
    ASSERT_TRUE(w.ball.valid);
    EXPECT_FALSE(w.ball.visible);
    ASSERT_TRUE(w.ball.held_by_our_id.has_value()) << "frame " << i;
    EXPECT_EQ(*w.ball.held_by_our_id, 2);
    ASSERT_NE(w.find_us(2), nullptr);
    EXPECT_TRUE(w.find_us(2)->has_ball);
    predicted.emplace_back(w.t_s, w.ball.pos_m);
  }
  // Against the truth at each World::t_s (the ball turns with the robot, 1.5 rad/s).
  for (const auto& [t_s, pos] : predicted)
    if (t_s <= h.now_s()) {
      EXPECT_LT((pos - h.truth_at(t_s).ball.pos_m).norm(), 0.01);
    }
  // Released: the camera sees it again, it is no longer held.
  h.ball_hidden = false;
  release = true;
  World w2;
  for (int i = 0; i < 15; ++i) w2 = h.step();
  EXPECT_TRUE(w2.ball.visible);
  EXPECT_FALSE(w2.ball.held_by_our_id.has_value());
}

// Three frames after a kick the velocity is known to what three noisy positions allow: with
// 2 mm noise 1/60 s apart that is about 0.1 m/s per axis. Measured over five seeds per speed.
// The robot's kicker fires in the physics substep the ball touches it, between two camera frames.
TEST(WorldModel, KickedBallVelocityWithinThreeFrames) {
  const RobotModel model;
  for (const double speed : {2.0, 4.0, 6.0}) {
    double sum2 = 0.0;
    int n = 0;
    for (std::uint64_t seed = 40; seed < 45; ++seed) {
      SimWorld h(quiet_sim(kVisionLatencyFrames), seed);
      // The kicker faces +x at 0.3 rad with the ball a few millimetres off its front.
      const double dir = 0.3;
      const Vec2 kicker{-1.1, 0.15};
      h.sim.add_robot(TeamColor::kBlue, 0, {kicker, dir});
      h.sim.place_ball(kicker + unit_vector(dir) * (model.front_distance_m + 0.0215 + 0.004));
      bool kick = false;
      h.controller = [&](const World&, double) {
        TeamCommands c;
        RobotCommand rc;
        rc.id = 0;
        rc.vel_robot_mps = {kick ? 0.3 : 0.0, 0.0};  // creeps onto the ball, kicker armed
        rc.kick_speed_mps = kick ? speed : 0.0;
        c.robots.push_back(rc);
        return c;
      };
      for (int i = 0; i < 60; ++i) h.step();
      double t_kick = -1.0;  // the substep the ball left the kicker
      h.sim.set_substep_observer([&](const sim::Simulator& s) {
        if (t_kick < 0.0 && s.ball().vel_mps.norm() > 0.5 * speed) t_kick = s.time_s();
      });
      kick = true;
      int frames_after = 0;
      for (int i = 0; i < 120 && frames_after < 3; ++i) {
        h.step();
        for (const auto& f : h.last_delivered)
          if (t_kick >= 0.0 && f.t_capture_s > t_kick) ++frames_after;
      }
      ASSERT_EQ(frames_after, 3) << "no kick, " << speed << " m/s, seed " << seed;
      const double tc = h.model().latest_capture_s();
      const Vec2 est = h.model().predict(tc).ball.vel_mps;
      const Vec2 truth = h.truth_at(tc).ball.vel_mps;
      const double err = (est - truth).norm();
      EXPECT_LT(err, std::max(0.4, 0.1 * speed)) << speed << " m/s, seed " << seed;
      EXPECT_LT(std::abs(angle_diff(angle_of(est), angle_of(truth))), 0.15);
      sum2 += err * err;
      ++n;
    }
    EXPECT_LT(std::sqrt(sum2 / n), 0.2) << speed << " m/s";
  }
}

TEST(WorldModel, BallBouncingOffAWallHasNoVelocitySpike) {
  SimWorld h(quiet_sim(kVisionLatencyFrames), 25);
  // At the end wall beside the goal (y = 0.63 there; the mouth is |y| < 0.3).
  h.sim.place_ball({0.6, 0.5}, {2.5, 0.4});
  double max_speed = 0.0;
  bool bounced = false;
  double after_bounce_err = 0.0;
  for (int i = 0; i < 90; ++i) {
    h.step();
    const double tc = h.model().latest_capture_s();
    const World est = h.model().predict(tc);
    // From the track's third capture on: the ball is already moving when the camera first sees it,
    // so the first velocity is a difference of two noisy positions (seed 25: 2.66 m/s for 2.52 m/s,
    // 0.3 s before the bounce).
    if (tc >= 3 * kFrameS - 1e-9) max_speed = std::max(max_speed, est.ball.vel_mps.norm());
    const sim::BallTruth& truth = h.truth_at(tc).ball;
    if (truth.vel_mps.x() < 0 && !bounced) bounced = true;
    if (bounced && truth.pos_m.x() < 1.2)  // ~0.15 s after the bounce
      after_bounce_err = std::max(after_bounce_err, (est.ball.vel_mps - truth.vel_mps).norm());
  }
  EXPECT_TRUE(bounced);
  EXPECT_LT(max_speed, 2.6);          // never faster than the ball was
  EXPECT_LT(after_bounce_err, 0.15);  // and settled on the rebound
}

TEST(WorldModel, OutliersRejectedUnlessTheyPersist) {
  SimWorld h(quiet_sim(kVisionLatencyFrames), 26);
  h.sim.add_robot(TeamColor::kYellow, 1, {{0.5, 0.5}, 0.0});
  h.sim.place_ball({0.0, 0.0});
  for (int i = 0; i < 30; ++i) h.step();
  // One frame: the robot's pattern read 1 m away, the ball seen as a reflection 1 m away.
  int tampered = 0;
  h.tamper = [&](DetectionFrame& f) {
    if (tampered++ > 0) return;
    f.robots_yellow.at(0).pos_m += Vec2(1.0, 0.0);
    f.balls.at(0).pos_m += Vec2(0.0, 1.0);
  };
  for (int i = 0; i < 10; ++i) {
    const World w = h.step();
    ASSERT_NE(find(w.them, 1), nullptr);
    EXPECT_LT((find(w.them, 1)->pose.pos_m - Vec2(0.5, 0.5)).norm(), 0.01);
    EXPECT_LT(w.ball.pos_m.norm(), 0.01);
  }
  // Moved by hand: persists, so it is taken after a few frames (seven camera frames, as many as
  // eight steps of a loop that updates after its step delivered; this one updates before it).
  h.tamper = nullptr;
  h.sim.place_robot(TeamColor::kYellow, 1, {{-0.5, -0.5}, 0.0});
  h.sim.place_ball({0.0, 1.0});
  World w;
  for (int i = 0; i < 9; ++i) w = h.step();
  EXPECT_LT((find(w.them, 1)->pose.pos_m - Vec2(-0.5, -0.5)).norm(), 0.01);
  EXPECT_LT((w.ball.pos_m - Vec2(0.0, 1.0)).norm(), 0.01);
}

TEST(WorldModel, DuplicateDetectionsFromOverlappingCamerasAreMerged) {
  // Two cameras that both see the whole field (each its half and an overlap of the other).
  sim::SimConfig sc = quiet_sim(kVisionLatencyFrames);
  sc.camera.count = 2;
  sc.camera.overlap_m = 2.0;
  SimWorld h(sc, 27);
  for (int i = 0; i < 4; ++i) h.sim.add_robot(TeamColor::kYellow, i, {{0.3 * i, 0.2}, 0.0});
  h.sim.place_ball({0.1, -0.3});
  double err2 = 0.0;
  int n = 0;
  for (int i = 0; i < 120; ++i) {
    const World w = h.step();
    EXPECT_LE(w.them.size(), 4u);
    if (i < 30) continue;
    EXPECT_EQ(w.them.size(), 4u);
    for (int id = 0; id < 4; ++id) {
      err2 += std::pow(robot_error_m(h, id, TeamColor::kYellow), 2);
      ++n;
    }
  }
  // Two cameras' worth of detections: better than one camera's 2 mm.
  EXPECT_LT(std::sqrt(err2 / n) / std::sqrt(2.0), 0.0015);
}

TEST(WorldModel, CamerasWithSkewedCapturesAreMergedInOrder) {
  sim::SimConfig sc = quiet_sim(kVisionLatencyFrames);
  sc.camera.count = 2;
  sc.camera.overlap_m = 2.0;
  SimWorld h(sc, 28);
  // The second camera's captures 3 ms after the first's.
  h.tamper = [](DetectionFrame& f) {
    if (f.camera_id == 1) f.t_capture_s += 0.003;
  };
  h.sim.add_robot(TeamColor::kYellow, 0, {{0.0, 0.0}, 0.0});
  World w;
  for (int i = 0; i < 60; ++i) w = h.step();
  ASSERT_EQ(w.them.size(), 1u);
  EXPECT_LT(robot_error_m(h, 0, TeamColor::kYellow), 0.003);
}

TEST(WorldModel, FlipsIntoOurAttackFrameWhenWeDefendPositiveX) {
  TeamConfig team;
  team.defends_positive_x = true;
  sim::SimConfig sc = quiet_sim(kVisionLatencyFrames);
  sc.camera.ball_pos_sigma_m = sc.camera.robot_pos_sigma_m = 0.0;
  sc.camera.robot_heading_sigma_rad = 0.0;
  SimWorld h(sc, 29, {}, team);
  h.sim.add_robot(TeamColor::kBlue, 0, {{1.0, 0.5}, 0.3});
  h.sim.add_robot(TeamColor::kYellow, 0, {{-0.2, 0.1}, -2.0});
  h.sim.place_ball({0.4, -0.3});
  World w;
  for (int i = 0; i < 10; ++i) w = h.step();
  ASSERT_EQ(w.us.size(), 1u);
  EXPECT_NEAR(w.us[0].pose.pos_m.x(), -1.0, 1e-6);
  EXPECT_NEAR(w.us[0].pose.pos_m.y(), -0.5, 1e-6);
  EXPECT_NEAR(angle_diff(w.us[0].pose.theta_rad, 0.3 + kPi), 0.0, 1e-6);
  EXPECT_NEAR(w.them[0].pose.pos_m.x(), 0.2, 1e-6);
  EXPECT_NEAR(w.ball.pos_m.x(), -0.4, 1e-6);
  EXPECT_NEAR(w.ball.pos_m.y(), 0.3, 1e-6);

  // The referee says blue (us) defends -x after all: no flip. A placement target is flipped with
  // the rest.
  RefereeMessage m;
  m.command = RefereeCommand::kBallPlacementBlue;
  m.command_counter = 1;
  m.blue_on_positive_half = false;
  m.designated_position_m = Vec2(0.7, 0.2);
  h.referee.push_back(m);
  w = h.step();
  EXPECT_NEAR(w.us[0].pose.pos_m.x(), 1.0, 1e-6);
  ASSERT_TRUE(w.game.placement_target_m.has_value());
  EXPECT_NEAR(w.game.placement_target_m->x(), 0.7, 1e-9);
  m.blue_on_positive_half = true;
  m.command_counter = 2;
  h.referee.push_back(m);
  w = h.step();
  EXPECT_NEAR(w.us[0].pose.pos_m.x(), -1.0, 1e-6);
  EXPECT_NEAR(w.game.placement_target_m->x(), -0.7, 1e-9);
  EXPECT_EQ(w.game.phase, GamePhase::kBallPlacement);
  EXPECT_EQ(w.game.restart_owner, Side::kUs);
}

TEST(WorldModel, BadInputIsReportedAndIgnored) {
  std::vector<LogRecord> records;
  SimWorld h(quiet_sim(kVisionLatencyFrames), 30, {}, {}, 0, {}, Logger::capture(&records));
  h.sim.add_robot(TeamColor::kYellow, 0, {{0.0, 0.0}, 0.0});
  h.sim.place_ball({0.3, 0.0});
  for (int i = 0; i < 10; ++i) h.step();
  h.tamper = [](DetectionFrame& f) {
    f.robots_yellow.push_back({7, {NAN, 0.0}, 0.0});
    f.robots_yellow.push_back({3, {0.1, 0.1}, INFINITY});
    f.robots_blue.push_back({42, {0.1, 0.1}, 0.0});
    f.balls.push_back({{INFINITY, 0.0}});
  };
  RefereeMessage bad;
  bad.command = static_cast<RefereeCommand>(99);
  h.referee.push_back(bad);
  World w;
  for (int i = 0; i < 10; ++i) w = h.step();
  ASSERT_EQ(w.them.size(), 1u);
  EXPECT_LT(w.them[0].pose.pos_m.norm(), 0.01);
  EXPECT_LT((w.ball.pos_m - Vec2(0.3, 0.0)).norm(), 0.01);

  // A non-finite clock, a frame with a non-finite capture time, commands for the other team.
  WorldModel& m = h.model();
  DetectionFrame f;
  f.t_capture_s = NAN;
  TeamCommands other;
  other.team = TeamColor::kYellow;
  other.robots.push_back({});
  WorldInput nan_clock;
  nan_clock.now_s = NAN;
  const World same = m.update(nan_clock);
  EXPECT_EQ(same, w);
  WorldInput in;
  in.now_s = h.now_s();
  in.frames = std::span(&f, 1);
  in.last_commands = &other;
  (void)m.update(in);

  auto count = [&](std::string_view needle) {
    int n = 0;
    for (const auto& r : records)
      if (r.level >= LogLevel::kWarn && r.message.find(needle) != std::string::npos) ++n;
    return n;
  };
  EXPECT_GT(count("non-finite robot"), 0);
  EXPECT_GT(count("non-finite ball"), 0);
  EXPECT_EQ(count("unknown command 99"), 1);
  EXPECT_GT(count("non-finite time"), 0);
  EXPECT_GT(count("non-finite capture time"), 0);
  EXPECT_GT(count("yellow team"), 0);
}

TEST(WorldModel, TracksAgeAndExpireWhenTheCameraStops) {
  SimWorld h(quiet_sim(kVisionLatencyFrames), 31);
  h.sim.add_robot(TeamColor::kYellow, 0, {{0.0, 0.0}, 0.0});
  h.sim.place_ball({0.3, 0.0});
  World w;
  for (int i = 0; i < 30; ++i) w = h.step();
  const double t0 = w.t_s;
  h.camera_on = false;
  for (int i = 0; i < 30; ++i) w = h.step();
  EXPECT_NEAR(w.t_s - t0, 0.5, 1e-6);  // the world's time goes on
  ASSERT_EQ(w.them.size(), 1u);
  // The last two frames were still in the pipe (vision latency) when the camera stopped; the 30th
  // update is at the start of the 30th frame (the simulator steps after it), 29 frames after the
  // last capture.
  EXPECT_NEAR(w.them[0].age_s, 0.5 - kFrameS - kVisionLatencyS, 0.002);
  for (int i = 0; i < 60; ++i) w = h.step();
  EXPECT_TRUE(w.them.empty());
  EXPECT_FALSE(w.ball.valid);
}

TEST(WorldModel, OurRobotsOutsideTheTeamConfigAreNotInUs) {
  TeamConfig team;
  team.robot_ids = {0, 1};
  team.goalie_id = 1;
  SimWorld h(quiet_sim(kVisionLatencyFrames), 32, {}, team);
  for (int id = 0; id < 3; ++id) h.sim.add_robot(TeamColor::kBlue, id, {{0.3 * id, 0.0}, 0.0});
  World w;
  for (int i = 0; i < 10; ++i) w = h.step();
  ASSERT_EQ(w.us.size(), 2u);
  EXPECT_EQ(w.us[0].id, 0);
  EXPECT_EQ(w.us[1].id, 1);
  EXPECT_EQ(w.game.our_goalie_id, 1);
}

}  // namespace
}  // namespace playmaker::world
