#pragma once
// Referee commands typed on the console (DESIGN.md §3), for tests on the field without a game
// controller. One command a line, words separated by spaces, case-insensitive:
//   halt | stop | start (normal start) | force (force start)
//   kickoff blue|yellow      penalty blue|yellow     freekick blue|yellow
//   timeout blue|yellow      goal blue|yellow (the score goes up, then STOP)
//   placement blue|yellow X Y   (ball placement target, millimetres, vision frame)
// A bad line gets a message saying what was expected; the loop goes on.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "playmaker/core/referee.h"
#include "playmaker/core/team.h"
#include "playmaker/io/referee_source.h"

namespace playmaker::io {

struct ConsoleCommand {
  RefereeCommand command = RefereeCommand::kHalt;
  std::optional<TeamColor> goal;              // `goal`: who scored
  std::optional<Vec2> designated_position_m;  // `placement`

  bool operator==(const ConsoleCommand&) const = default;
};

struct ConsoleParse {
  std::optional<ConsoleCommand> command;  // nullopt for a blank line or an error
  std::string error;                      // empty unless the line is wrong
};

// One line (without its newline). A blank line or a '#' comment is neither a command nor an error.
[[nodiscard]] ConsoleParse parse_console_referee(std::string_view line);

// The usage text that a bad line points to.
[[nodiscard]] std::string_view console_referee_help();

// Reads a file descriptor (stdin by default) without blocking, line by line, and turns each
// command into a RefereeMessage with a fresh command counter and the running score. Errors go to
// the logger. Does not own the descriptor; sets it non-blocking while it lives (and puts the
// flags back after: stdin's file description is shared with the shell that started us). Not
// copyable.
class ConsoleRefereeSource final : public RefereeSource {
 public:
  explicit ConsoleRefereeSource(const Clock& clock, Logger log = Logger::null(), int fd = 0);
  ~ConsoleRefereeSource() override;
  ConsoleRefereeSource(const ConsoleRefereeSource&) = delete;
  ConsoleRefereeSource& operator=(const ConsoleRefereeSource&) = delete;

  void poll(RefereeInput* out) override;
  [[nodiscard]] const RefereeSourceStats& stats() const override { return stats_; }
  [[nodiscard]] std::string_view name() const override { return "console"; }
  // The message a line would produce now (also used by poll), updating the running state.
  [[nodiscard]] RefereeMessage apply(const ConsoleCommand& command);

 private:
  void handle_line(std::string_view line, RefereeInput* out);

  const Clock* clock_;
  Logger log_;
  int fd_;
  int saved_flags_ = -1;
  bool eof_ = false;
  std::string pending_;  // a line not yet ended
  RefereeMessage state_;
  RefereeSourceStats stats_;
};

}  // namespace playmaker::io
