#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "playmaker/core/log.h"
#include "playmaker/exec/strategy.h"
#include "playmaker/play/parser.h"
#include "playmaker/source_tree.h"
#include "playmaker/tactics/tactics_config.h"

namespace playmaker {
namespace {

// Every .ply of `folder` that parses, weight 1, in name order.
play::Playbook playbook_from(const std::filesystem::path& folder) {
  play::Playbook pb;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return pb;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec))
    if (e.path().extension() == ".ply") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    auto r = play::load_play(f);
    if (r.ok()) pb.entries.push_back({.name = f.stem().string(), .weight = 1.0, .play = *r.value});
  }
  return pb;
}

// 5 v 5 on the 2002 field, the game running; the ball circles the field so that the situation,
// the predicates and with them the plays change as in a game.
world::World world_at(int frame) {
  world::World w;
  w.t_s = frame / 60.0;
  w.game.phase = world::GamePhase::kRunning;
  w.game.our_goalie_id = 4;
  w.game.their_goalie_id = 4;
  const double a = 0.01 * frame;
  w.ball.valid = w.ball.visible = true;
  w.ball.pos_m = {1.1 * std::cos(a), 0.9 * std::sin(a)};
  w.ball.vel_mps = {-1.1 * 0.6 * std::sin(a), 0.9 * 0.6 * std::cos(a)};
  w.high_level.ball_threshold_m = w.ball.pos_m;
  w.high_level.situation =
      w.ball.pos_m.x() > 0 ? world::Situation::kOffense : world::Situation::kDefense;
  w.high_level.possession =
      w.ball.pos_m.y() > 0 ? world::Possession::kOurs : world::Possession::kTheirs;
  w.high_level.field_position = w.ball.pos_m.x() > 0.4    ? world::FieldPosition::kTheirSide
                                : w.ball.pos_m.x() < -0.4 ? world::FieldPosition::kOurSide
                                                          : world::FieldPosition::kMidfield;
  for (int i = 0; i < 5; ++i) {
    world::RobotState r;
    r.id = i;
    r.visible = true;
    r.pose.pos_m = i == 4
                       ? Vec2{-1.3, 0.0}
                       : Vec2{-0.9 + 0.5 * i + 0.1 * std::sin(a + i), 0.6 * std::cos(a * 0.7 + i)};
    w.us.push_back(r);
    r.pose.pos_m = i == 4 ? Vec2{1.3, 0.0} : Vec2{0.9 - 0.5 * i, -0.6 * std::sin(a * 0.5 + i)};
    r.pose.theta_rad = kPi;
    w.them.push_back(r);
  }
  return w;
}

// One frame of play selection and execution (role assignment, opportunism, every robot's tactic,
// sequencing, termination, credit), without navigation, with a 25-play playbook: the CMDragons
// 2002 plays when ../shared/reference is present, else our plays/.
void BM_Strategy(benchmark::State& state) {
  const std::filesystem::path source = PLAYMAKER_SOURCE_DIR;
  play::Playbook pb = playbook_from(source / "../shared/reference/cmdragons-2002/plays");
  if (pb.entries.size() < 25) pb = playbook_from(source / "plays");
  if (pb.entries.empty()) {
    state.SkipWithError("no plays found");
    return;
  }
  const tactics::TacticsConfig tcfg;
  exec::Strategy strategy(exec::StrategyConfig{}, pb, tcfg, Logger::null(), 1);
  // A minute of game, precomputed, so the loop times the strategy alone.
  std::vector<world::World> worlds;
  for (int f = 0; f < 3600; ++f) worlds.push_back(world_at(f));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(strategy.update(worlds[i]));
    if (++i == worlds.size()) {
      // Time runs on: shift the minute rather than jumping back (the clocks must not rewind).
      for (auto& w : worlds) w.t_s += 60.0;
      i = 0;
    }
  }
  state.counters["plays"] = static_cast<double>(pb.entries.size());
}

const auto* const kStrategy5v5 = benchmark::RegisterBenchmark("BM_Strategy/5v5", BM_Strategy);

}  // namespace
}  // namespace playmaker
