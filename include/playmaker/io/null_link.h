#pragma once
// A RobotLink that sends nothing and keeps the last frame (`playmaker run --dry-run`, tests).
// Copyable.

#include <cstdint>

#include "playmaker/io/robot_link.h"

namespace playmaker::io {

class NullRobotLink final : public RobotLink {
 public:
  void send(const TeamCommands& commands, bool halt) override {
    last_ = commands;
    last_halt_ = halt;
    ++frames_;
  }
  [[nodiscard]] const TeamCommands& last() const { return last_; }
  [[nodiscard]] bool last_halt() const { return last_halt_; }
  [[nodiscard]] std::uint64_t frames() const { return frames_; }

 private:
  TeamCommands last_;
  bool last_halt_ = false;
  std::uint64_t frames_ = 0;
};

}  // namespace playmaker::io
