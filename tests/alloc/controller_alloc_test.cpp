// Controller::tick allocates nothing once warmed up, on a recorded game (as BM_Tick replays it):
// the world model, the strategy, the executor and the controller rebuild their outputs in
// storage kept from the last frame. The frames that may allocate are the play events: a play
// selected or ended, or a tactic made (a play's roles, a default, the goalie, an opportunist).
// PLAYMAKER_ALLOC_BACKTRACE=1 prints where each allocation happens, and after each counted frame
// whether it had an event.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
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

// Plays selected and ended and tactics made so far: a change is an event of the game, and only
// those frames may allocate.
std::uint64_t play_events(const Controller& c) {
  std::uint64_t n = c.strategy().executor().tactics_made();
  for (const exec::PlayStats& s : c.strategy().stats())
    n += static_cast<std::uint64_t>(s.selections + s.succeeded + s.completed + s.aborted +
                                    s.failed + s.uncredited);
  return n;
}

TEST(ControllerAllocation, TickAllocatesNothingOnceWarmedUpButForPlayEvents) {
  const std::vector<RecordedFrame> game = record_game();
  const AppConfig cfg = team_config(TeamColor::kBlue, false);
  Controller controller(cfg, main_playbook(cfg), Logger::null(), 3);
  const auto tick = [&](const RecordedFrame& f) -> const TeamCommands& {
    const TickInput in{
        .now_s = f.now_s, .frames = f.frames, .referee = f.referee, .legacy_referee = {}};
    return controller.tick(in);
  };
  // The first half warms up (the kickoff restart, then the running game); the second is counted.
  const std::size_t start = game.size() / 2;
  for (std::size_t k = 0; k < start; ++k) (void)tick(game[k]);
  long quiet_allocations = 0, event_allocations = 0, worst_quiet = 0;
  int event_frames = 0;
  for (std::size_t k = start; k < game.size(); ++k) {
    const std::uint64_t events_before = play_events(controller);
    long n = 0;
    {
      const CountAllocations count;
      (void)tick(game[k]);
      n = count.count();
    }
    if (std::getenv("PLAYMAKER_ALLOC_BACKTRACE") != nullptr)  // which frame the traces were in
      std::fprintf(stderr, "=== frame %zu, event %d\n", k,
                   play_events(controller) != events_before);
    if (play_events(controller) != events_before) {
      ++event_frames;
      event_allocations += n;
    } else {
      quiet_allocations += n;
      worst_quiet = std::max(worst_quiet, n);
    }
  }
  const auto frames = static_cast<int>(game.size() - start);
  std::printf(
      "Controller::tick after warm-up, %d frames: %ld allocations in the %d without a play event "
      "(worst %ld), %ld in the %d with one\n",
      frames, quiet_allocations, frames - event_frames, worst_quiet, event_allocations,
      event_frames);
  EXPECT_EQ(quiet_allocations, 0);
  EXPECT_GT(frames - event_frames, frames * 9 / 10);  // events are rare: the test sees the loop
}

}  // namespace
}  // namespace playmaker::app
