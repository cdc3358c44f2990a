#include <benchmark/benchmark.h>

#include "playmaker/core/geometry.h"
#include "playmaker/core/random.h"

namespace playmaker {
namespace {

// A reference point for the machine: the segment-circle test that navigation runs thousands of
// times per frame.
void BM_SegmentCircle(benchmark::State& state) {
  Rng rng(1);
  std::vector<Segment> segs;
  for (int i = 0; i < 1024; ++i)
    segs.push_back(
        {{rng.uniform(-1, 1), rng.uniform(-1, 1)}, {rng.uniform(-1, 1), rng.uniform(-1, 1)}});
  const Circle c{{0.1, 0.2}, 0.09};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(touches(segs[i++ & 1023], c));
  }
}
BENCHMARK(BM_SegmentCircle);

}  // namespace
}  // namespace playmaker
