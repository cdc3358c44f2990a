#include "playmaker/core/log.h"

#include <cstdio>

namespace playmaker {

std::string_view to_string(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug:
      return "debug";
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kWarn:
      return "warn";
    case LogLevel::kError:
      return "error";
    case LogLevel::kOff:
      return "off";
  }
  return "?";
}

Logger::Logger(LogLevel min_level)
    : sink_([](const LogRecord& r) {
        // One fputs per record so that lines from a record never interleave; stderr is
        // unbuffered, so nothing is lost on a crash.
        const std::string line =
            fmt::format("[{}] {}: {}\n", to_string(r.level), r.component, r.message);
        std::fputs(line.c_str(), stderr);
      }),
      min_level_(min_level) {}

Logger::Logger(Sink sink, LogLevel min_level) : sink_(std::move(sink)), min_level_(min_level) {}

Logger Logger::capture(std::vector<LogRecord>* records, LogLevel min_level) {
  return Logger([records](const LogRecord& r) { records->push_back(r); }, min_level);
}

Logger Logger::prefixed(std::string_view prefix) const {
  Sink inner = sink_;
  std::string p(prefix);
  return Logger(
      [inner, p](const LogRecord& r) {
        if (inner) inner(LogRecord{r.level, p + "." + r.component, r.message});
      },
      min_level_);
}

void Logger::log(LogLevel level, std::string_view component, std::string_view message) const {
  if (!enabled(level) || !sink_) return;
  sink_(LogRecord{level, std::string(component), std::string(message)});
}

bool parse_log_level(std::string_view text, LogLevel* out) {
  for (const LogLevel l :
       {LogLevel::kDebug, LogLevel::kInfo, LogLevel::kWarn, LogLevel::kError, LogLevel::kOff}) {
    if (text == to_string(l)) {
      *out = l;
      return true;
    }
  }
  return false;
}

}  // namespace playmaker
