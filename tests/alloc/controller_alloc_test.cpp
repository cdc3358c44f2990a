// How much Controller::tick allocates once warmed up, on a recorded game (as BM_Tick replays
// it). Not yet zero: the test reports the count and holds it at today's ceiling, so that a change
// that allocates more per frame is seen; lower the ceiling as allocations are removed.
// PLAYMAKER_ALLOC_BACKTRACE=1 prints where each one happens. Today (26.5 a frame, 5 robots),
// roughly: the World copied out of WorldModel::update and into Controller::world_ (~12: its
// robot vectors), the TeamCommands built and copied into last_commands_ (~5), one RobotCommand
// per robot whose wheel-speed vector is copied from MotionOutput (5), the executor's per-robot
// tactic name strings and outputs (~3), role assignment's std::function (1).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "app_config.h"
#include "controller.h"
#include "counting_new.h"
#include "playmaker/play/parser.h"
#include "playmaker/sim/formation.h"
#include "playmaker/sim/simulator.h"

namespace playmaker::app {
namespace {

using playmaker::testing::CountAllocations;

// Allocations per frame of the recorded game's second half today (see the top of this file).
constexpr double kTodaysPerFrame = 28.0;

struct RecordedFrame {
  double now_s = 0.0;
  std::vector<DetectionFrame> frames;
  std::vector<RefereeMessage> referee;
};

AppConfig team_config(TeamColor color, bool defends_positive_x) {
  AppConfig c = load_app_config(default_config_path());
  c.team.color = color;
  c.team.defends_positive_x = defends_positive_x;
  c.strategy.weights_path.clear();
  c.world.latency_s = c.sim.camera.latency_s + c.sim.physics.frame_dt_s;
  return c;
}

play::Playbook main_playbook(const AppConfig& c) {
  auto r = play::load_playbook(c.playbook);
  return r.value ? *r.value : play::Playbook{};
}

// 20 s of main.plb against itself, as the blue controller receives it (BM_Tick's recording).
std::vector<RecordedFrame> record_game() {
  const AppConfig blue_cfg = team_config(TeamColor::kBlue, false);
  const AppConfig yellow_cfg = team_config(TeamColor::kYellow, true);
  sim::Simulator sim(blue_cfg.sim, blue_cfg.field, blue_cfg.robot, 7);
  sim::place_kickoff_formation(sim, TeamColor::kBlue, {0, 1, 2, 3, 4}, 4, false, true);
  sim::place_kickoff_formation(sim, TeamColor::kYellow, {0, 1, 2, 3, 4}, 4, true, false);
  sim.place_ball({0.0, 0.0});
  Controller blue(blue_cfg, main_playbook(blue_cfg), Logger::null(), 1);
  Controller yellow(yellow_cfg, main_playbook(yellow_cfg), Logger::null(), 2);
  std::vector<RecordedFrame> out;
  while (sim.time_s() < 20.0) {
    RecordedFrame f{sim.time_s(), sim.take_detections(), sim.take_referee_messages()};
    const TickInput in{
        .now_s = f.now_s, .frames = f.frames, .referee = f.referee, .legacy_referee = {}};
    sim.set_commands(blue.tick(in));
    sim.set_commands(yellow.tick(in));
    sim.step();
    out.push_back(std::move(f));
  }
  return out;
}

TEST(ControllerAllocation, TickAllocatesNoMoreThanToday) {
  const std::vector<RecordedFrame> game = record_game();
  const AppConfig cfg = team_config(TeamColor::kBlue, false);
  Controller controller(cfg, main_playbook(cfg), Logger::null(), 3);
  const auto tick = [&](const RecordedFrame& f) {
    const TickInput in{
        .now_s = f.now_s, .frames = f.frames, .referee = f.referee, .legacy_referee = {}};
    return controller.tick(in);
  };
  // The first half warms up (the kickoff restart, then the running game); the second is counted.
  const std::size_t start = game.size() / 2;
  for (std::size_t k = 0; k < start; ++k) (void)tick(game[k]);
  long total = 0, worst = 0;
  for (std::size_t k = start; k < game.size(); ++k) {
    long n = 0;
    {
      const CountAllocations count;
      const TeamCommands cmds = tick(game[k]);
      n = count.count();
    }
    total += n;
    worst = std::max(worst, n);
  }
  const double frames = static_cast<double>(game.size() - start);
  std::printf(
      "Controller::tick after warm-up: %.1f allocations per frame (worst %ld) over %.0f "
      "frames\n",
      static_cast<double>(total) / frames, worst, frames);
  EXPECT_LE(static_cast<double>(total) / frames, kTodaysPerFrame);
}

}  // namespace
}  // namespace playmaker::app
