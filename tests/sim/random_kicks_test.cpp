// 10,000 random kicks at random positions among robots: the ball stays inside the walls, never
// passes through a robot or a wall, and every ball that goes into a goal is scored exactly once.

#include <gtest/gtest.h>

#include <cmath>

#include "playmaker/core/random.h"
#include "playmaker/sim/simulator.h"

namespace playmaker::sim {
namespace {

FieldGeometry div_b() {
  FieldGeometry f;
  f.name = "ssl-div-b";
  f.length_m = 9.0;
  f.width_m = 6.0;
  f.goal_width_m = 1.0;
  f.defense_depth_m = 1.0;
  f.defense_width_m = 2.0;
  f.boundary_width_m = 0.3;
  return f;
}

struct KickResult {
  int goal_entries = 0;  // times the ball fully crossed a goal line inside the goal
  bool entered_positive = false;
  int outside_enclosure = 0;
  int inside_robot = 0;
  int through_robot = 0;
  std::size_t goals = 0;
  int score = 0;
};

// Whether the ball's centre is where the walls allow it: inside the walled area or in a goal,
// `tol_m` of slack for the solver's overlap.
bool in_enclosure(const FieldGeometry& f, const Vec2& p, double r, double tol_m) {
  if (f.walled_area().grown(-(r - tol_m)).contains(p)) return true;
  const double ax = std::abs(p.x()), ay = std::abs(p.y());
  const double hl = f.half_length_m(), gw = 0.5 * f.goal_width_m;
  // In the goal, between its side walls.
  if (ax <= hl + f.goal_depth_m - r + tol_m && ay <= gw - r + tol_m) return true;
  // In the mouth beside a post: at least a radius from the post's corner.
  return ax <= hl && ay <= gw + r && (Vec2(ax, ay) - Vec2(hl, gw)).norm() >= r - tol_m;
}

KickResult run_kick(std::uint64_t seed) {
  Rng rng(seed);
  const bool small_field = rng.uniform() < 0.7;
  const FieldGeometry field = small_field ? FieldGeometry{} : div_b();
  const RobotModel model;
  SimConfig config;
  config.referee.start_with_kickoff = false;
  config.camera.ball_pos_sigma_m = 0.0;
  config.camera.robot_pos_sigma_m = 0.0;
  config.camera.robot_heading_sigma_rad = 0.0;
  const double r_ball = config.ball.radius_m;
  Simulator sim(config, field, model, seed);

  // The kicker, anywhere on the field; half of the kicks aim at a goal.
  const Rect area = field.playing_area().grown(-model.radius_m - 0.01);
  Pose2 kicker{{rng.uniform(area.min.x(), area.max.x()), rng.uniform(area.min.y(), area.max.y())},
               rng.uniform(-kPi, kPi)};
  if (rng.uniform() < 0.5) {
    const double gx = rng.uniform() < 0.5 ? -field.half_length_m() : field.half_length_m();
    const Vec2 aim(gx, rng.uniform(-0.6, 0.6) * field.goal_width_m);
    kicker.theta_rad = angle_of(aim - kicker.pos_m) + rng.gaussian(0.1);
  }
  const Vec2 ball = robot_to_field_point(kicker, {model.front_distance_m + r_ball + 0.002, 0.0});
  KickResult result;
  if (!in_enclosure(field, ball, r_ball, -0.005)) return result;  // faces a wall too closely
  sim.add_robot(TeamColor::kBlue, 0, kicker);
  sim.place_ball(ball);

  // Obstacles: up to nine other robots, some moving, clear of the kicker and the ball.
  TeamCommands blue{TeamColor::kBlue, 0.0, {}}, yellow{TeamColor::kYellow, 0.0, {}};
  int placed = 0;
  for (int attempt = 0; attempt < 30 && placed < 9; ++attempt) {
    const Vec2 p(rng.uniform(area.min.x(), area.max.x()), rng.uniform(area.min.y(), area.max.y()));
    bool clear = (p - ball).norm() > model.radius_m + r_ball + 0.01;
    for (const RobotTruth& r : sim.truth().robots)
      clear = clear && (p - r.pose.pos_m).norm() > 2.0 * model.radius_m + 0.01;
    if (!clear) continue;
    const TeamColor team = placed % 2 == 0 ? TeamColor::kYellow : TeamColor::kBlue;
    const int id = 1 + placed;
    sim.add_robot(team, id, {p, rng.uniform(-kPi, kPi)});
    RobotCommand c;
    c.id = id;
    c.vel_robot_mps = Vec2(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
    c.angular_radps = rng.uniform(-4.0, 4.0);
    (team == TeamColor::kBlue ? blue : yellow).robots.push_back(c);
    ++placed;
  }
  RobotCommand kick;
  kick.id = 0;
  kick.kick_speed_mps = rng.uniform(0.5, 6.5);
  kick.vel_robot_mps = Vec2(0.2, 0.0);
  blue.robots.push_back(kick);
  sim.set_commands(blue);
  sim.set_commands(yellow);

  Vec2 last = ball;
  bool armed = true;
  sim.set_substep_observer([&](const Simulator& s) {
    const TruthState t = s.truth();
    const Vec2 p = t.ball.pos_m;
    if (!in_enclosure(field, p, r_ball, 0.003)) ++result.outside_enclosure;
    for (const RobotTruth& r : t.robots) {
      const Vec2 b = field_to_robot_point(r.pose, p);
      // Inside the outline grown by the ball's radius, less 4 mm for the polygon's chords and
      // the solver's allowed overlap.
      const double tol = 0.004;
      if (b.norm() < model.radius_m + r_ball - tol && b.x() < model.front_distance_m + r_ball - tol)
        ++result.inside_robot;
      // Passing the robot's middle between two steps is tunnelling whatever the outline. (A jump
      // further than any kick goes in a step is the referee placing the ball after a goal.)
      const bool placed_by_referee = (p - last).norm() > 0.1;
      if (!placed_by_referee &&
          touches(Segment{last, p}, Circle{r.pose.pos_m, 0.6 * model.radius_m}))
        ++result.through_robot;
    }
    const double hl = field.half_length_m();
    if (std::abs(p.x()) < hl - r_ball) armed = true;
    if (armed && std::abs(p.x()) > hl + r_ball && std::abs(p.x()) < hl + field.goal_depth_m &&
        std::abs(p.y()) < 0.5 * field.goal_width_m) {
      armed = false;
      ++result.goal_entries;
      result.entered_positive = p.x() > 0.0;
    }
    last = p;
  });
  // 0.6 s: a 6 m/s kick crosses the small field and comes back off a wall; after a goal the
  // referee's STOP (2 s) places the ball on the centre spot and does not end within it, so one
  // kick scores at most once.
  for (int i = 0; i < 36; ++i) sim.step();
  result.goals = sim.goals().size();
  result.score = sim.referee().score_blue + sim.referee().score_yellow;
  if (!sim.goals().empty()) {
    EXPECT_EQ(sim.goals()[0].in_positive_x_goal, result.entered_positive) << "seed " << seed;
  }
  return result;
}

TEST(RandomKicks, BallStaysInsideTheWallsNeverTunnelsAndEveryGoalCountsOnce) {
  constexpr int kKicks = 10000;
  int goals = 0;
  for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(kKicks); ++k) {
    const KickResult r = run_kick(1000 + k);
    ASSERT_EQ(r.outside_enclosure, 0) << "kick " << k;
    ASSERT_EQ(r.inside_robot, 0) << "kick " << k;
    ASSERT_EQ(r.through_robot, 0) << "kick " << k;
    const std::size_t expected = r.goal_entries > 0 ? 1 : 0;
    ASSERT_EQ(r.goals, expected) << "kick " << k << " entered a goal " << r.goal_entries << "x";
    ASSERT_EQ(r.score, static_cast<int>(expected)) << "kick " << k;
    goals += r.goal_entries > 0;
  }
  // The test means something only when many kicks score.
  EXPECT_GT(goals, kKicks / 10);
}

}  // namespace
}  // namespace playmaker::sim
