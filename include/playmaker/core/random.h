#pragma once
// A seeded random source whose sequence is the same on every platform and standard library
// (xoshiro256** seeded by splitmix64, our own uniform and Gaussian): a seeded simulator run or
// play selection repeats exactly. Copyable: a copy continues the same sequence.

#include <cstdint>

namespace playmaker {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1);

  [[nodiscard]] std::uint64_t next_u64();
  // Uniform in [0, 1).
  [[nodiscard]] double uniform();
  [[nodiscard]] double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi].
  [[nodiscard]] int uniform_int(int lo, int hi);
  // Normal with mean 0 and standard deviation `sigma` (Box-Muller, the spare kept).
  [[nodiscard]] double gaussian(double sigma = 1.0);
  [[nodiscard]] bool bernoulli(double p) { return uniform() < p; }
  // An independent stream derived from this one's seed and `stream`, for one subsystem.
  [[nodiscard]] Rng fork(std::uint64_t stream) const;

 private:
  std::uint64_t seed_;
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace playmaker
