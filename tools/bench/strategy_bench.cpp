#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app_config.h"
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

// n v n on `field` (the 2002 one by default), the game running; the ball circles the field so
// that the situation, the predicates and with them the plays change as in a game. Positions are
// the 2002 field's, scaled to the field's size; the goalies are robot n-1.
world::World world_at(int frame, int n = 5, const FieldGeometry& field = FieldGeometry{}) {
  const double sx = field.half_length_m() / 1.4;
  const double sy = field.half_width_m() / 1.2;
  world::World w;
  w.field = field;
  w.t_s = frame / 60.0;
  w.game.phase = world::GamePhase::kRunning;
  w.game.our_goalie_id = n - 1;
  w.game.their_goalie_id = n - 1;
  const double a = 0.01 * frame;
  w.ball.valid = w.ball.visible = true;
  w.ball.pos_m = {sx * 1.1 * std::cos(a), sy * 0.9 * std::sin(a)};
  w.ball.vel_mps = {-sx * 1.1 * 0.6 * std::sin(a), sy * 0.9 * 0.6 * std::cos(a)};
  w.high_level.ball_threshold_m = w.ball.pos_m;
  w.high_level.situation =
      w.ball.pos_m.x() > 0 ? world::Situation::kOffense : world::Situation::kDefense;
  w.high_level.possession =
      w.ball.pos_m.y() > 0 ? world::Possession::kOurs : world::Possession::kTheirs;
  w.high_level.field_position = w.ball.pos_m.x() > 0.4 * sx    ? world::FieldPosition::kTheirSide
                                : w.ball.pos_m.x() < -0.4 * sx ? world::FieldPosition::kOurSide
                                                               : world::FieldPosition::kMidfield;
  const double spacing = 2.0 / std::max(1, n - 1);  // the field robots over 2 m of the 2002 field
  for (int i = 0; i < n; ++i) {
    world::RobotState r;
    r.id = i;
    r.visible = true;
    r.pose.pos_m = i == n - 1 ? Vec2{-sx * 1.3, 0.0}
                              : Vec2{sx * (-0.9 + spacing * i + 0.1 * std::sin(a + i)),
                                     sy * 0.6 * std::cos(a * 0.7 + i)};
    w.us.push_back(r);
    r.pose.pos_m = i == n - 1 ? Vec2{sx * 1.3, 0.0}
                              : Vec2{sx * (0.9 - spacing * i), -sy * 0.6 * std::sin(a * 0.5 + i)};
    r.pose.theta_rad = kPi;
    w.them.push_back(r);
  }
  return w;
}

// One frame of play selection and execution (role assignment, opportunism, every robot's tactic,
// sequencing, termination, credit), without navigation, with a 25-play playbook: the CMDragons
// 2002 plays when ../shared/reference is present, else our plays/.
void run_strategy(benchmark::State& state, const play::Playbook& pb,
                  const exec::StrategyConfig& cfg, const tactics::TacticsConfig& tcfg, int robots,
                  const FieldGeometry& field) {
  if (pb.entries.empty()) {
    state.SkipWithError("no plays found");
    return;
  }
  exec::Strategy strategy(cfg, pb, tcfg, Logger::null(), 1);
  // A minute of game, precomputed, so the loop times the strategy alone.
  std::vector<world::World> worlds;
  for (int f = 0; f < 3600; ++f) worlds.push_back(world_at(f, robots, field));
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

void BM_Strategy(benchmark::State& state) {
  const std::filesystem::path source = PLAYMAKER_SOURCE_DIR;
  play::Playbook pb = playbook_from(source / "../shared/reference/cmdragons-2002/plays");
  if (pb.entries.size() < 25) pb = playbook_from(source / "plays");
  run_strategy(state, pb, exec::StrategyConfig{}, tactics::TacticsConfig{}, 5, FieldGeometry{});
}

// Eleven a side on the 12 x 9 m field with config/div_a.yaml's strategy (the Hungarian
// assignment, its extra robots' tactics) and the division plays (plays/divisions/).
// /greedy: the same with the paper's prioritised greedy assignment, for the Hungarian method's
// cost beside it.
void BM_Strategy11(benchmark::State& state, exec::AssignmentMethod method) {
  app::AppConfig c = app::load_app_config(*app::division_config_path("a"));
  c.strategy.executor.assignment = method;
  run_strategy(state, playbook_from(c.playbook.parent_path()), c.strategy, c.tactics,
               static_cast<int>(c.team.robot_ids.size()), c.field);
}

const auto* const kStrategy5v5 = benchmark::RegisterBenchmark("BM_Strategy/5v5", BM_Strategy);
const auto* const kStrategy11v11 = benchmark::RegisterBenchmark("BM_Strategy/11v11", BM_Strategy11,
                                                                exec::AssignmentMethod::kOptimal);
const auto* const kStrategy11v11Greedy = benchmark::RegisterBenchmark(
    "BM_Strategy/11v11/greedy", BM_Strategy11, exec::AssignmentMethod::kGreedy);

}  // namespace
}  // namespace playmaker
