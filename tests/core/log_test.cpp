#include "playmaker/core/log.h"

#include <gtest/gtest.h>

namespace playmaker {
namespace {

TEST(Logger, CapturesAtOrAboveLevel) {
  std::vector<LogRecord> records;
  const Logger log = Logger::capture(&records, LogLevel::kInfo);
  log.debug("play", "hidden {}", 1);
  log.info("play", "selected {} of {}", "o_shoot", 3);
  const Logger copy = log;  // copies share the sink
  copy.error("io", "serial port lost");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0], (LogRecord{LogLevel::kInfo, "play", "selected o_shoot of 3"}));
  EXPECT_EQ(records[1].level, LogLevel::kError);
  log.prefixed("blue").warn("exec", "role change");
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[2].component, "blue.exec");
  LogLevel parsed;
  EXPECT_TRUE(parse_log_level("warn", &parsed));
  EXPECT_EQ(parsed, LogLevel::kWarn);
  EXPECT_FALSE(parse_log_level("loud", &parsed));
}

}  // namespace
}  // namespace playmaker
