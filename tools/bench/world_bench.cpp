#include <benchmark/benchmark.h>

#include <vector>

#include "playmaker/core/random.h"
#include "playmaker/world/predicates.h"
#include "playmaker/world/world_model.h"

namespace playmaker::world {
namespace {

// One control frame of the world model for five robots a side and the ball: one camera frame
// with noisy detections, the commands we sent, tracking, the latency prediction (100 ms, our
// robots through their commands), the referee state and the high level; then every predicate
// evaluated once. The detections are precomputed so that only the world model is timed.
void BM_WorldUpdate(benchmark::State& state) {
  constexpr int per_team = 5;
  WorldConfig config;
  WorldModel model(config, FieldGeometry{}, TeamConfig{}, RobotModel{}, Logger::null());
  Rng rng(7);
  constexpr int kFrames = 600;
  constexpr double kDt = 1.0 / 60.0;
  std::vector<DetectionFrame> frames(kFrames);
  for (int k = 0; k < kFrames; ++k) {
    DetectionFrame& f = frames[static_cast<std::size_t>(k)];
    f.frame_number = static_cast<std::uint64_t>(k);
    f.t_capture_s = k * kDt;
    for (int i = 0; i < per_team; ++i) {
      const double t = k * kDt;
      const Vec2 p{-1.0 + 0.4 * i + 0.3 * std::sin(t + i), 0.5 * std::cos(0.7 * t + i)};
      f.robots_blue.push_back({i, p + Vec2(rng.gaussian(0.002), rng.gaussian(0.002)), 0.5 * t + i});
      f.robots_yellow.push_back({i, -p + Vec2(rng.gaussian(0.002), rng.gaussian(0.002)), -0.3 * t});
    }
    f.balls.push_back({{0.5 * std::sin(0.5 * k * kDt), 0.1}});
  }
  TeamCommands commands;
  for (int i = 0; i < per_team; ++i) {
    RobotCommand c;
    c.id = i;
    c.vel_robot_mps = {0.5, 0.1};
    c.angular_radps = 0.5;
    commands.robots.push_back(c);
  }

  int k = 0;
  double t0 = 0.0;
  for (auto _ : state) {
    DetectionFrame& f = frames[static_cast<std::size_t>(k)];
    const double t = t0 + k * kDt;
    f.t_capture_s = t;
    WorldInput in;
    in.now_s = t + 0.05;
    in.frames = std::span(&f, 1);
    in.last_commands = &commands;
    World w = model.update(in);
    int n = 0;
    for (const auto& info : kPredicates) n += evaluate(info.predicate, w, 0.0);
    benchmark::DoNotOptimize(n);
    benchmark::DoNotOptimize(w);
    if (++k == kFrames) {
      k = 0;
      t0 += kFrames * kDt;
    }
  }
}
BENCHMARK(BM_WorldUpdate)->Name("BM_WorldUpdate/5v5");

}  // namespace
}  // namespace playmaker::world
