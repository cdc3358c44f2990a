#pragma once
// Logging with levels. A Logger is a value that stages hold by reference (main owns the one that
// writes to stderr or a file; tests capture records to assert on them). No global logger.

#include <fmt/format.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace playmaker {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3, kOff = 4 };

[[nodiscard]] std::string_view to_string(LogLevel level);

struct LogRecord {
  LogLevel level = LogLevel::kInfo;
  std::string component;  // the stage or module that speaks ("play", "sim.referee", ...)
  std::string message;

  bool operator==(const LogRecord&) const = default;
};

// Copyable; copies share the sink.
class Logger {
 public:
  using Sink = std::function<void(const LogRecord&)>;

  // Writes "level component: message" lines to stderr from `min_level` up.
  explicit Logger(LogLevel min_level = LogLevel::kInfo);
  Logger(Sink sink, LogLevel min_level);

  // A logger that drops everything.
  [[nodiscard]] static Logger null() { return Logger(LogLevel::kOff); }
  // A logger that appends every record at or above `min_level` to `*records` (which must outlive
  // the logger and its copies).
  [[nodiscard]] static Logger capture(std::vector<LogRecord>* records,
                                      LogLevel min_level = LogLevel::kDebug);

  // A logger into the same sink whose components read "<prefix>.<component>" (one per team when
  // two controllers share a process).
  [[nodiscard]] Logger prefixed(std::string_view prefix) const;

  [[nodiscard]] bool enabled(LogLevel level) const { return level >= min_level_; }
  void log(LogLevel level, std::string_view component, std::string_view message) const;

  template <typename... Args>
  void debug(std::string_view component, fmt::format_string<Args...> f, Args&&... args) const {
    if (enabled(LogLevel::kDebug))
      log(LogLevel::kDebug, component, fmt::format(f, std::forward<Args>(args)...));
  }
  template <typename... Args>
  void info(std::string_view component, fmt::format_string<Args...> f, Args&&... args) const {
    if (enabled(LogLevel::kInfo))
      log(LogLevel::kInfo, component, fmt::format(f, std::forward<Args>(args)...));
  }
  template <typename... Args>
  void warn(std::string_view component, fmt::format_string<Args...> f, Args&&... args) const {
    if (enabled(LogLevel::kWarn))
      log(LogLevel::kWarn, component, fmt::format(f, std::forward<Args>(args)...));
  }
  template <typename... Args>
  void error(std::string_view component, fmt::format_string<Args...> f, Args&&... args) const {
    if (enabled(LogLevel::kError))
      log(LogLevel::kError, component, fmt::format(f, std::forward<Args>(args)...));
  }

 private:
  Sink sink_;
  LogLevel min_level_;
};

// Parses "debug", "info", "warn", "error", "off"; nullopt-like false on anything else.
bool parse_log_level(std::string_view text, LogLevel* out);

}  // namespace playmaker
