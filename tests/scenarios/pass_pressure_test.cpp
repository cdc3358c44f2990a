// Issue 17, "Skills that the plays need": passing under pressure through the whole stack. A pass
// between two robots 1.5 m apart (pass <role> and receive_pass, as tactics_pass_test.cpp), now
// against two yellow robots that defend through their own controller and playbook: one presses
// the passer (active_def: it goes for the ball), one marks the receiver from the ball's side
// (mark, standing on the direct pass line). The yellow executor reassigns the roles as the ball
// moves, so the marker becomes the ball-winner once the pass is on its way. The issue asks for
// >= 80 % of 100 seeds received.
//
// A trial ends received (the receiver holds the ball, or receive_pass completes, and no yellow
// robot touched the ball since the pass left), intercepted (a yellow robot touched the pass, or
// took the ball before it), or lost (8 s without either).
//
// Run one seed with PLAYMAKER_PRESSURE_SEED=N (PLAYMAKER_SCENARIO_VERBOSE=1 prints every tenth
// of a second of it); PLAYMAKER_PRESSURE_LIST=1 prints how each failed trial ended.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "app_config.h"
#include "harness.h"
#include "match.h"
#include "playmaker/core/random.h"
#include "playmaker/play/ast.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

// Yellow's one play: always applicable; the opponent nearest the ball (the passer) is pressed,
// the other (the receiver) marked from the ball's side.
const char* kPressAndMarkPlay =
    "PLAY Test Press And Mark\n"
    "OROLE 0 closest_to_ball\n"
    "OROLE 1 closest_to_ball\n"
    "ROLE 1\n\tactive_def\n\tnone\n"
    "ROLE 2\n\tmark 1 from_ball\n\tnone\n";

enum class Outcome { kReceived, kIntercepted, kLost };

struct Trial {
  Outcome outcome = Outcome::kLost;
  std::string why;  // for a failure: who took the ball, and when
};

bool inside(const FieldGeometry& f, const Vec2& p, double margin_m) {
  return std::abs(p.x()) < f.half_length_m() - margin_m &&
         std::abs(p.y()) < f.half_width_m() - margin_m &&
         !f.our_defense_area().grown(margin_m).contains(p) &&
         !f.their_defense_area().grown(margin_m).contains(p);
}

void print_frame(app::Harness& loop, std::uint64_t seed, int frame, bool kicked) {
  const auto b = loop.sim().ball();
  const auto touch = loop.sim().last_touch();
  std::printf("seed %llu f%3d ball (%.2f %.2f) z %.2f v %.2f kicked %d touch %s |",
              static_cast<unsigned long long>(seed), frame, b.pos_m.x(), b.pos_m.y(), b.height_m,
              b.vel_mps.norm(), kicked ? 1 : 0,
              touch ? std::string(to_string(*touch)).c_str() : "-");
  for (const auto& t : loop.sim().truth().robots)
    std::printf(" %c%d (%.2f %.2f %.2f)", t.team == TeamColor::kBlue ? 'B' : 'Y', t.id,
                t.pose.pos_m.x(), t.pose.pos_m.y(), t.pose.theta_rad);
  for (const auto& t : loop.controller(TeamColor::kYellow).trace().robots)
    std::printf(" | Y%d %s", t.id, t.tactic.c_str());
  for (const auto& t : loop.controller(TeamColor::kBlue).trace().robots)
    std::printf(" | B%d %s tgt (%.2f %.2f) k%.1f%s", t.id, t.tactic.c_str(),
                t.intent.target.pos_m.x(), t.intent.target.pos_m.y(), t.intent.kick_speed_mps,
                t.intent.chip ? " chip" : "");
  std::printf("\n");
}

// Yellow robot 0 starts as the presser, 1 as the marker.
std::string yellow_name(int id) {
  return id == 0 ? "the presser" : "the marker";
}

Trial pass_once(const app::AppConfig& config, std::uint64_t seed, bool verbose) {
  app::Harness loop(config, {.seed = seed, .referee = false});
  const FieldGeometry& field = loop.sim().field();
  Rng rng(seed);
  // Passer and receiver 1.5 m apart on a random line through the middle of the field.
  const double a = rng.uniform(-kPi, kPi);
  const Vec2 mid{rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
  const Vec2 u = unit_vector(a);
  const Vec2 passer = mid - u * 0.75, receiver = mid + u * 0.75;
  const Vec2 ball = passer + unit_vector(a + rng.uniform(-1.5, 1.5)) * 0.2;
  // The marker near the receiver on the passer's side, a little off the line.
  const Vec2 marker = receiver - u * rng.uniform(0.25, 0.35) + perp(u) * rng.uniform(-0.1, 0.1);
  // The presser 0.5-0.8 m from the passer, anywhere around it that is on the field and clear of
  // the others.
  Vec2 presser = passer - u * 0.6;
  for (int tries = 0; tries < 100; ++tries) {
    const Vec2 p = passer + unit_vector(rng.uniform(-kPi, kPi)) * rng.uniform(0.5, 0.8);
    if (inside(field, p, 0.15) && (p - ball).norm() > 0.3 && (p - receiver).norm() > 0.4 &&
        (p - marker).norm() > 0.4) {
      presser = p;
      break;
    }
  }
  loop.sim().add_robot(TeamColor::kBlue, 0, {passer, a + rng.uniform(-1.0, 1.0)});
  loop.sim().add_robot(TeamColor::kBlue, 1, {receiver, a + kPi + rng.uniform(-0.5, 0.5)});
  loop.sim().add_robot(TeamColor::kYellow, 0, {presser, angle_of(Vec2(ball - presser))});
  loop.sim().add_robot(TeamColor::kYellow, 1, {marker, angle_of(Vec2(ball - marker))});
  loop.add_team({.color = TeamColor::kBlue, .robot_ids = {0, 1}}, {});
  loop.add_team({.color = TeamColor::kYellow, .robot_ids = {0, 1}, .defends_positive_x = true},
                playbook_from_text({kPressAndMarkPlay}));
  loop.run_tactic(TeamColor::kBlue, 0, make_tactic("pass", {role_param(1)}), 0);
  loop.run_tactic(TeamColor::kBlue, 1, make_tactic("receive_pass"), 1);
  loop.sim().place_ball(ball);
  bool kicked = false;
  for (int i = 0; i < 8 * 60; ++i) {
    loop.step();
    if (verbose && i % 6 == 0) print_frame(loop, seed, i, kicked);
    if (const auto* res = loop.tactic_result(TeamColor::kBlue, 0))
      if (res->status == tactics::Status::kCompleted) kicked = true;
    const auto b = loop.sim().ball();
    const std::string at = " at " + std::to_string(i / 60.0).substr(0, 4) + " s";
    if (kicked && loop.sim().last_touch() == TeamColor::kYellow) {
      // The one that touched it: the yellow robot nearest the ball.
      int near = 0;
      double best = std::numeric_limits<double>::infinity();
      for (int id : {0, 1})
        if (const auto y = loop.sim().robot(TeamColor::kYellow, id))
          if ((y->pose.pos_m - b.pos_m).norm() < best) {
            best = (y->pose.pos_m - b.pos_m).norm();
            near = id;
          }
      return {Outcome::kIntercepted, yellow_name(near) + " touched the pass" + at};
    }
    for (int id : {0, 1})
      if (const auto y = loop.sim().robot(TeamColor::kYellow, id); y && y->has_ball)
        return {
            Outcome::kIntercepted,
            yellow_name(id) + (kicked ? " took the pass" : " took the ball before the kick") + at};
    const auto r = loop.sim().robot(TeamColor::kBlue, 1);
    bool got = r && r->has_ball;
    if (const auto* res = loop.tactic_result(TeamColor::kBlue, 1))
      if (res->status == tactics::Status::kCompleted) got = true;
    if (got) return {Outcome::kReceived, ""};
  }
  return {Outcome::kLost, kicked ? "kicked, nobody had it after 8 s" : "no kick in 8 s"};
}

// Today 68 of 100 received, 31 intercepted, 1 not kicked in 8 s: the marker touched 14 passes and
// took the ball before 3 kicks, the presser touched 12 and took it before 2. The passer waits for
// its lane (tactics/pass.yaml max_wait_s 2: it holds the ball until a pass would be ahead of both
// defenders all the way, evaluation.h pass_lead_s); kicking at once it was 56 (25 touched by the
// marker, 14 by the presser, 4 taken before the kick). Tried and not kept: aiming up to 0.4 m
// beside the receiver, picked by the same lead (28: the marker, 0.25 m in front of the receiver,
// is always nearer the new lane than the receiver is), a faster pass when it leads more (44 with
// arrival at 2 m/s, 41 at 3 m/s: the receiver's dribbler loses a fast ball), and the receiver
// getting open around its spot by the same lead (63 within 0.3 m, 47 within 0.6 m with 1 s of
// waiting: the marker follows it).
// With equal robots a marker on the lane in front of the receiver leaves a flat pass no lane, and
// the lead says so: 66 of the 68 received were kicked when the 2 s ran out with the marker still
// on the lane (lead about -0.85 s, the ball's time to it). They got through because the marker,
// made the ball-winner by the yellow executor once the ball came its way, left the lane to get
// behind the ball (active_def's approach), and because the presser had given up on the held ball
// by then. So the gain is what holding the ball does to these defenders, not a lane found; the
// rest of the way to 80 is a chip over the marker, which the 2002 robot does not have, or a
// receiver who is not marked.
constexpr int kGoal = 80;
constexpr int kFloor = 65;

struct Tally {
  int received = 0, intercepted = 0, lost = 0;
};

// The 100 seeds (or PLAYMAKER_PRESSURE_SEED's one, which must be received).
Tally run_trials(const app::AppConfig& config, const char* label) {
  const bool verbose = std::getenv("PLAYMAKER_SCENARIO_VERBOSE") != nullptr;
  const bool list = std::getenv("PLAYMAKER_PRESSURE_LIST") != nullptr;
  Tally n;
  std::uint64_t first = 1, last = 100;
  if (const char* only = std::getenv("PLAYMAKER_PRESSURE_SEED"))
    first = last = std::strtoull(only, nullptr, 10);
  for (std::uint64_t seed = first; seed <= last; ++seed) {
    const Trial t = pass_once(config, seed, verbose);
    n.received += t.outcome == Outcome::kReceived ? 1 : 0;
    n.intercepted += t.outcome == Outcome::kIntercepted ? 1 : 0;
    n.lost += t.outcome == Outcome::kLost ? 1 : 0;
    if (list && t.outcome != Outcome::kReceived)
      std::printf("%s seed %llu: %s\n", label, static_cast<unsigned long long>(seed),
                  t.why.c_str());
  }
  std::printf(
      "%s passes under pressure: received %d, intercepted %d, lost %d / %d (issue 17 asks "
      "%d %%)\n",
      label, n.received, n.intercepted, n.lost, static_cast<int>(last - first + 1), kGoal);
  ::testing::Test::RecordProperty("received", n.received);
  ::testing::Test::RecordProperty("intercepted", n.intercepted);
  ::testing::Test::RecordProperty("lost", n.lost);
  return n;
}

TEST(PassUnderPressure, PassPastAPresserAndAMarkerIsReceived) {
  const Tally n = run_trials(default_app_config(), "2002");
  if (std::getenv("PLAYMAKER_PRESSURE_SEED")) {
    EXPECT_EQ(n.received, 1);
    return;
  }
  // The 80 is not reached with the 2002 robot: this holds today's rate so that it does
  // not slip back.
  EXPECT_GE(n.received, kFloor);
}

// The same trials with today's Division B robot (config/div_b.yaml: 3 m/s at 3.5 m/s², a 5 m/s
// chipper) in the middle of its field: as shipped a pass the marker stands on is chipped over it
// (tactics/pass.yaml chip_over_blockers, evaluation.h chip_over); the world model predicts our
// chip's flight from the command and the ball leaving the robot (vision alone puts a ball in the
// air off its track, where the camera's ray through it meets the floor), and receive_pass meets it
// just past its landing (tactics/receive.yaml chip_meet_after_landing_m). Today 90 of 100 received
// (the presser touched 6 passes, the marker 1 and took the ball before 1 kick; 1 not kicked, 1
// lost); passing flat, 58 (the marker
// touched 19 and took the ball before 6 kicks, the presser 8 and 4, 5 not kicked). Before the
// receiver knew the flight, chipping gave 60: the chip cleared the marker and came down on the
// receiver, and the marker touched 29 of the bounces. Under the realistic simulation
// (config/sim_realistic.yaml: 35 ms latency, missed detections, two cameras, lost commands,
// kick-speed spread) 82 chipped (the presser touched 8, the marker 5), 41 flat. The chip's
// clearance over the opponents (tactics/pass.yaml chip_clearance_m) is set for the spread:
// ideal / realistic / Division A received 91 / 73 / 89 at 0.03 m, 92 / 78 / 90 at 0.1, 90 / 82 /
// 88 at 0.15 (shipped), 87 / 85 / 85 at 0.2, and at 0.25 most clearings need a landing past the
// limit (63 / 45 / 62: flat passes).
TEST(PassUnderPressure, WithTodaysDivisionBRobotThePassIsChippedOverTheMarker) {
  app::AppConfig config = app::load_app_config(*app::division_config_path("b"));
  ASSERT_GT(config.robot.max_chip_speed_mps, 0.0);
  ASSERT_TRUE(config.tactics.pass.chip_over_blockers);
  const Tally chipped = run_trials(config, "division b, chipped");
  app::AppConfig realistic = config;
  realistic.sim = sim::load_sim_config(app::realistic_sim_config_path(), config.sim);
  const Tally chipped_realistic = run_trials(realistic, "division b, chipped, realistic");
  config.tactics.pass.chip_over_blockers = false;
  const Tally flat = run_trials(config, "division b, flat");
  realistic.tactics.pass.chip_over_blockers = false;
  const Tally flat_realistic = run_trials(realistic, "division b, flat, realistic");
  if (std::getenv("PLAYMAKER_PRESSURE_SEED")) return;
  EXPECT_GE(chipped.received, kGoal);
  EXPECT_GE(flat.received, 55);
  EXPECT_GE(chipped_realistic.received, 75);
  EXPECT_GT(chipped_realistic.received, flat_realistic.received);
}

// And with the Division A robot (3.5 m/s at 4 m/s², a 5.5 m/s chipper) on its field: today 88
// chipped, 54 flat.
TEST(PassUnderPressure, WithTodaysDivisionARobotToo) {
  app::AppConfig config = app::load_app_config(*app::division_config_path("a"));
  ASSERT_TRUE(config.tactics.pass.chip_over_blockers);
  const Tally chipped = run_trials(config, "division a, chipped");
  config.tactics.pass.chip_over_blockers = false;
  const Tally flat = run_trials(config, "division a, flat");
  if (std::getenv("PLAYMAKER_PRESSURE_SEED")) return;
  EXPECT_GE(chipped.received, kGoal);
  EXPECT_GT(chipped.received, flat.received);
}

}  // namespace
}  // namespace playmaker::scenarios
