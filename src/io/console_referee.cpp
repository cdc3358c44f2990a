#include "playmaker/io/console_referee.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <vector>

namespace playmaker::io {
namespace {

std::vector<std::string> words_of(std::string_view line) {
  std::vector<std::string> words;
  std::string w;
  for (const char ch : line) {
    if (std::isspace(static_cast<unsigned char>(ch))) {
      if (!w.empty()) words.push_back(std::move(w));
      w.clear();
    } else {
      w += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
  }
  if (!w.empty()) words.push_back(std::move(w));
  return words;
}

std::optional<double> number_of(const std::string& w) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
  if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

struct TeamCommandPair {
  std::string_view word;
  RefereeCommand yellow;
  RefereeCommand blue;
};

constexpr std::array kTeamCommands{
    TeamCommandPair{"kickoff", RefereeCommand::kPrepareKickoffYellow,
                    RefereeCommand::kPrepareKickoffBlue},
    TeamCommandPair{"penalty", RefereeCommand::kPreparePenaltyYellow,
                    RefereeCommand::kPreparePenaltyBlue},
    TeamCommandPair{"freekick", RefereeCommand::kDirectFreeYellow, RefereeCommand::kDirectFreeBlue},
    TeamCommandPair{"timeout", RefereeCommand::kTimeoutYellow, RefereeCommand::kTimeoutBlue},
    TeamCommandPair{"placement", RefereeCommand::kBallPlacementYellow,
                    RefereeCommand::kBallPlacementBlue},
    TeamCommandPair{"goal", RefereeCommand::kStop, RefereeCommand::kStop},
};

ConsoleParse fail(std::string message) {
  return ConsoleParse{std::nullopt, std::move(message)};
}

}  // namespace

std::string_view console_referee_help() {
  return "commands: halt | stop | start | force | kickoff|penalty|freekick|timeout|goal "
         "blue|yellow | placement blue|yellow X_mm Y_mm";
}

ConsoleParse parse_console_referee(std::string_view line) {
  const std::vector<std::string> w = words_of(line);
  if (w.empty() || w[0][0] == '#') return {};
  const std::string& verb = w[0];
  const auto no_arguments = [&](RefereeCommand c) -> ConsoleParse {
    if (w.size() != 1) return fail(fmt::format("'{}' takes no arguments, saw '{}'", verb, w[1]));
    ConsoleCommand command;
    command.command = c;
    return ConsoleParse{command, {}};
  };
  if (verb == "halt") return no_arguments(RefereeCommand::kHalt);
  if (verb == "stop") return no_arguments(RefereeCommand::kStop);
  if (verb == "start" || verb == "normal") return no_arguments(RefereeCommand::kNormalStart);
  if (verb == "force") return no_arguments(RefereeCommand::kForceStart);
  for (const TeamCommandPair& t : kTeamCommands) {
    if (verb != t.word) continue;
    if (w.size() < 2) return fail(fmt::format("'{}' needs a team: expected blue or yellow", verb));
    if (w[1] != "blue" && w[1] != "yellow")
      return fail(fmt::format("'{}': expected blue or yellow, saw '{}'", verb, w[1]));
    const bool blue = w[1] == "blue";
    ConsoleCommand c;
    c.command = blue ? t.blue : t.yellow;
    if (verb == "placement") {
      if (w.size() != 4) return fail("'placement' needs a team and the target X Y in millimetres");
      const std::optional<double> x_mm = number_of(w[2]);
      const std::optional<double> y_mm = number_of(w[3]);
      if (!x_mm || !y_mm)
        return fail(
            fmt::format("'placement': expected X Y in millimetres, saw '{} {}'", w[2], w[3]));
      if (std::abs(*x_mm) > 20000.0 || std::abs(*y_mm) > 20000.0)
        return fail(fmt::format("'placement': {} {} mm is far outside any field", w[2], w[3]));
      c.designated_position_m = Vec2(*x_mm / 1000.0, *y_mm / 1000.0);
    } else if (w.size() != 2) {
      return fail(fmt::format("'{} {}' takes nothing more, saw '{}'", verb, w[1], w[2]));
    }
    if (verb == "goal") c.goal = blue ? TeamColor::kBlue : TeamColor::kYellow;
    return ConsoleParse{c, {}};
  }
  return fail(fmt::format("unknown command '{}'; {}", verb, console_referee_help()));
}

ConsoleRefereeSource::ConsoleRefereeSource(const Clock& clock, Logger log, int fd)
    : clock_(&clock), log_(std::move(log)), fd_(fd) {
  saved_flags_ = ::fcntl(fd_, F_GETFL, 0);
  if (saved_flags_ >= 0) (void)::fcntl(fd_, F_SETFL, saved_flags_ | O_NONBLOCK);
  state_.stage = RefereeStage::kNormalFirstHalf;
}

ConsoleRefereeSource::~ConsoleRefereeSource() {
  if (saved_flags_ >= 0) (void)::fcntl(fd_, F_SETFL, saved_flags_);
}

RefereeMessage ConsoleRefereeSource::apply(const ConsoleCommand& c) {
  state_.t_s = clock_->now_s();
  state_.command = c.command;
  ++state_.command_counter;
  if (c.goal) ++(*c.goal == TeamColor::kBlue ? state_.score_blue : state_.score_yellow);
  state_.designated_position_m = c.designated_position_m;
  return state_;
}

void ConsoleRefereeSource::handle_line(std::string_view line, RefereeInput* out) {
  const ConsoleParse p = parse_console_referee(line);
  if (!p.error.empty()) {
    ++stats_.malformed;
    log_.error("console", "{}", p.error);
    return;
  }
  if (!p.command) return;
  ++stats_.received;
  out->messages.push_back(apply(*p.command));
  log_.info("console", "referee: {}", to_string(p.command->command));
}

void ConsoleRefereeSource::poll(RefereeInput* out) {
  if (eof_) return;
  std::array<char, 512> chunk{};
  for (int i = 0; i < 8; ++i) {
    const ssize_t n = ::read(fd_, chunk.data(), chunk.size());
    if (n == 0) {
      eof_ = true;  // stdin closed (e.g. run in the background): nothing more will come
      break;
    }
    if (n < 0) {
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        ++stats_.failures;
        eof_ = true;
        log_.warn("console", "stdin: {}; console referee off", std::strerror(errno));
      }
      break;
    }
    pending_.append(chunk.data(), static_cast<std::size_t>(n));
    if (pending_.size() > 4096) {  // no line is that long: someone pasted a file
      ++stats_.malformed;
      log_.error("console", "line longer than 4096 characters dropped");
      pending_.clear();
    }
  }
  std::size_t start = 0;
  for (std::size_t nl = pending_.find('\n'); nl != std::string::npos;
       nl = pending_.find('\n', start)) {
    handle_line(std::string_view(pending_).substr(start, nl - start), out);
    start = nl + 1;
  }
  pending_.erase(0, start);
  if (eof_ && !pending_.empty()) {
    handle_line(pending_, out);
    pending_.clear();
  }
}

}  // namespace playmaker::io
