// libFuzzer target for the console referee (io/console_referee.h):
//   - every line of the input through parse_console_referee: a command, an error, or (blank or
//     comment) neither; a command has a known referee command, a placement target exactly for
//     `placement`, finite and within 20 m, and a scorer exactly for `goal`;
//   - the whole input through a pipe into a ConsoleRefereeSource, which must deliver exactly the
//     messages that the lines give one by one (counters 1, 2, ..., the running score), count every
//     bad line, and reach the end of the input.
// Seeds: tools/fuzz/seeds/console_referee/. Run by `tools/test --fuzz`.

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "playmaker/core/clock.h"
#include "playmaker/io/console_referee.h"

namespace {

using playmaker::RefereeCommand;

void check(bool ok) {
  if (!ok) std::abort();
}

void check_parse(const playmaker::io::ConsoleParse& p) {
  check(!(p.command.has_value() && !p.error.empty()));
  if (!p.command) return;
  const auto& c = *p.command;
  const int wire = static_cast<int>(c.command);
  check(wire >= 0 && wire < playmaker::kRefereeCommandCount);
  const bool placement = c.command == RefereeCommand::kBallPlacementBlue ||
                         c.command == RefereeCommand::kBallPlacementYellow;
  check(c.designated_position_m.has_value() == placement);
  if (c.designated_position_m) {
    check(c.designated_position_m->allFinite());
    check(std::abs(c.designated_position_m->x()) <= 20.0 &&
          std::abs(c.designated_position_m->y()) <= 20.0);
  }
  if (c.goal) check(c.command == RefereeCommand::kStop);
}

// The input's lines as the source splits them: at '\n', the last one unterminated.
std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) {
      lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The source drops a line of more than 4096 bytes; the comparison below is for inputs where that
  // cannot happen (and a pipe holds them whole).
  if (size > 4096) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string_view> lines = lines_of(text);

  // What the source must deliver: one message per command line, from a reference source fed by
  // parse_console_referee directly (apply is the documented way to get a line's message).
  playmaker::SimClock clock(5.0);
  playmaker::io::ConsoleRefereeSource reference(clock, playmaker::Logger::null(), -1);
  std::vector<playmaker::RefereeMessage> expected;
  std::uint64_t bad_lines = 0;
  for (const std::string_view line : lines) {
    const auto p = playmaker::io::parse_console_referee(line);
    check_parse(p);
    if (!p.error.empty()) ++bad_lines;
    if (p.command) expected.push_back(reference.apply(*p.command));
  }
  for (std::size_t i = 0; i < expected.size(); ++i)
    check(expected[i].command_counter == static_cast<std::uint32_t>(i + 1));

  int fds[2];
  if (::pipe(fds) != 0) return 0;
  check(::write(fds[1], text.data(), text.size()) == static_cast<ssize_t>(text.size()));
  ::close(fds[1]);
  playmaker::io::RefereeInput out;
  {
    playmaker::io::ConsoleRefereeSource source(clock, playmaker::Logger::null(), fds[0]);
    // 8 reads of 512 bytes a poll: two polls read 4096 bytes and see the end.
    for (int i = 0; i < 3; ++i) source.poll(&out);
    check(out.messages == expected);
    check(source.stats().received == expected.size());
    check(source.stats().malformed == bad_lines);
    check(out.legacy.empty());
  }
  ::close(fds[0]);
  return 0;
}
