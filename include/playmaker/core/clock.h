#pragma once
// Time sources behind one interface: the simulator and tests advance a SimClock in fixed steps;
// the competition loop reads a monotonic real clock. All times are seconds as double.
// sleep_until is how a paced loop waits for its next frame: the real clock sleeps, the simulated
// one jumps, so a test of a wall-clock loop runs in simulated time and cannot flake on a slow
// machine (or under the sanitizers).

#include <chrono>
#include <thread>

namespace playmaker {

class Clock {
 public:
  virtual ~Clock() = default;
  [[nodiscard]] virtual double now_s() const = 0;
  // Returns once now_s() >= t_s (at once when it already is).
  virtual void sleep_until(double t_s) = 0;
};

// A clock that moves only when told to. Copyable.
class SimClock final : public Clock {
 public:
  explicit SimClock(double start_s = 0.0) : now_s_(start_s) {}
  [[nodiscard]] double now_s() const override { return now_s_; }
  void advance(double dt_s) { now_s_ += dt_s; }
  void set(double t_s) { now_s_ = t_s; }
  void sleep_until(double t_s) override { now_s_ = t_s > now_s_ ? t_s : now_s_; }

 private:
  double now_s_;
};

// std::chrono::steady_clock, in seconds since this object was made. Copyable.
class MonotonicClock final : public Clock {
 public:
  MonotonicClock() : start_(std::chrono::steady_clock::now()) {}
  [[nodiscard]] double now_s() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void sleep_until(double t_s) override {
    std::this_thread::sleep_until(start_ +
                                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(t_s)));
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace playmaker
