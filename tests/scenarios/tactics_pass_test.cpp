// Issue 7 acceptance, tactics: a pass between two robots 1.5 m apart is received in >= 80 % of
// 100 seeds (pass <role> on one robot, receive_pass on the other), in the tactics' minimal loop.

#include <gtest/gtest.h>

#include "playmaker/play/ast.h"
#include "support/tactic_loop.h"

namespace playmaker::scenarios {
namespace {

std::unique_ptr<tactics::Tactic> make_pass(int role) {
  play::TacticCall call;
  call.name = "pass";
  play::Param p;
  p.kind = play::Param::Kind::kRole;
  p.integer = role;
  call.params.push_back(p);
  return tactics::make_tactic(call);
}

std::unique_ptr<tactics::Tactic> make(const std::string& name) {
  play::TacticCall call;
  call.name = name;
  return tactics::make_tactic(call);
}

TEST(PassScenario, PassBetweenRobotsOneAndAHalfMetresApartIsReceivedInAtLeast80Of100Seeds) {
  const FieldGeometry field;
  const RobotModel robot;
  int received = 0, completed = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    sim::SimConfig sc;
    sc.referee.enabled = false;
    sc.referee.start_with_kickoff = false;
    TacticLoop loop(sc, field, robot, seed,
                    tactics::load_tactics_config(tactics::default_tactics_folder(), robot));
    Rng rng(seed);
    // Passer and receiver 1.5 m apart on a random line through the middle of the field.
    const double a = rng.uniform(-kPi, kPi);
    const Vec2 mid{rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
    const Vec2 u = unit_vector(a);
    const Vec2 passer = mid - u * 0.75, receiver = mid + u * 0.75;
    loop.add(TeamColor::kBlue, 0, {passer, a + rng.uniform(-1.0, 1.0)}, make_pass(1), 0);
    loop.add(TeamColor::kBlue, 1, {receiver, a + kPi + rng.uniform(-0.5, 0.5)},
             make("receive_pass"), 1);
    // The ball near the passer, somewhere around it.
    loop.sim().place_ball(passer + unit_vector(a + rng.uniform(-1.5, 1.5)) * 0.2);
    bool got = false;
    for (int i = 0; i < 8 * 60 && !got; ++i) {
      loop.step();
      const auto r = loop.sim().robot(TeamColor::kBlue, 1);
      got = r && r->has_ball;
      if (const auto* res = loop.result(TeamColor::kBlue, 1))
        if (res->status == tactics::Status::kCompleted) ++completed, got = true;
    }
    received += got ? 1 : 0;
  }
  RecordProperty("received_of_100", received);
  std::printf("passes received: %d / 100\n", received);
  EXPECT_GE(received, 80);
}

}  // namespace
}  // namespace playmaker::scenarios
