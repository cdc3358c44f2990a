#pragma once
// Time sources behind one interface: the simulator and tests advance a SimClock in fixed steps;
// the competition loop reads a monotonic real clock. All times are seconds as double.

#include <chrono>

namespace playmaker {

class Clock {
 public:
  virtual ~Clock() = default;
  [[nodiscard]] virtual double now_s() const = 0;
};

// A clock that moves only when told to. Copyable.
class SimClock final : public Clock {
 public:
  explicit SimClock(double start_s = 0.0) : now_s_(start_s) {}
  [[nodiscard]] double now_s() const override { return now_s_; }
  void advance(double dt_s) { now_s_ += dt_s; }
  void set(double t_s) { now_s_ = t_s; }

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

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace playmaker
