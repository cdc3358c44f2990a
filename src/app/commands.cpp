#include "commands.h"

#include <fmt/format.h>

#include <exception>

#include "playmaker/core/config.h"

namespace playmaker::app {

int guarded(std::string_view command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const config::ConfigError& e) {
    fmt::print(stderr, "{}\n", e.what());
  } catch (const std::exception& e) {
    fmt::print(stderr, "playmaker {}: error: {}\n", command, e.what());
  }
  return 1;
}

void add_log_level_option(CLI::App* cmd, std::string* level) {
  cmd->add_option("--log-level", *level,
                  fmt::format("debug | info | warn | error | off (default {})", *level));
}

bool parse_log_level_option(std::string_view command, std::string_view text, LogLevel* out) {
  if (parse_log_level(text, out)) return true;
  fmt::print(stderr,
             "playmaker {}: --log-level: expected debug, info, warn, error or off, saw '{}'\n",
             command, text);
  return false;
}

}  // namespace playmaker::app
