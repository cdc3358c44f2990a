#include "playmaker/play/weights.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "playmaker/core/random.h"

namespace playmaker::play {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("playmaker_weights_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<WeightEntry> random_entries(Rng& rng, int n, const std::string& prefix) {
  std::vector<WeightEntry> out;
  for (int i = 0; i < n; ++i)
    out.push_back({prefix + std::to_string(i), std::exp(rng.uniform(-20.0, 20.0))});
  return out;
}

TEST(Weights, FormatThenParseGivesTheSameDoublesBitForBit) {
  Rng rng(11);
  const auto entries = random_entries(rng, 500, "play_");
  const std::string text = format_weights(entries, "learned\nagainst: test");
  EXPECT_EQ(text.rfind("# learned\n# against: test\n", 0), 0u) << text.substr(0, 40);
  const WeightsParse parsed = parse_weights(text, "w.plb");
  EXPECT_TRUE(parsed.errors.empty());
  EXPECT_EQ(parsed.entries, entries);
}

TEST(Weights, ReadsTheCmdragonsPlaybookFormat) {
  const WeightsParse p = parse_weights(
      "# Offensive Plays\n1\to2_shoot1\n# 1\to2_corner_spin1\n\n0.25 o3_mark1\r\n", "advanced.plb");
  EXPECT_TRUE(p.errors.empty());
  EXPECT_EQ(p.entries, (std::vector<WeightEntry>{{"o2_shoot1", 1.0}, {"o3_mark1", 0.25}}));
}

TEST(Weights, BadLinesAreReportedAtTheirLineAndColumnAndSkipped) {
  const WeightsParse p = parse_weights(
      "1 good\nfast o2_shoot1\n  0 zero\n-1 negative\ninf big\n2\n3 two words\n1 last",
      "running.plb");
  EXPECT_EQ(p.entries, (std::vector<WeightEntry>{{"good", 1.0}, {"last", 1.0}}));
  ASSERT_EQ(p.errors.size(), 6u);
  EXPECT_EQ(p.errors[0], "running.plb:2:1: error: expected a weight, saw 'fast'");
  EXPECT_EQ(p.errors[1], "running.plb:3:3: error: a weight must be finite and > 0, saw '0'");
  EXPECT_EQ(p.errors[2], "running.plb:4:1: error: a weight must be finite and > 0, saw '-1'");
  EXPECT_EQ(p.errors[3], "running.plb:5:1: error: a weight must be finite and > 0, saw 'inf'");
  EXPECT_EQ(p.errors[4], "running.plb:6:2: error: expected a play name after the weight");
  EXPECT_EQ(p.errors[5], "running.plb:7:7: error: unexpected 'words' after the play name");
}

TEST(Weights, SaveThenLoadRoundTripsAndReplacesTheOldFile) {
  const auto dir = temp_dir("roundtrip");
  const auto path = dir / "running.plb";
  EXPECT_FALSE(load_weights(path));
  const std::vector<WeightEntry> a{{"x", 1.0 / 3.0}, {"y", 4.0}};
  const std::vector<WeightEntry> b{{"x", 0.1}, {"z", 1e-4}};
  ASSERT_TRUE(save_weights(path, a).ok);
  EXPECT_EQ(load_weights(path)->entries, a);
  ASSERT_TRUE(save_weights(path, b).ok);
  EXPECT_EQ(load_weights(path)->entries, b);
  // Only the file itself is left: no temporary beside it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(Weights, AFailedWriteLeavesTheOldFileAndSaysWhy) {
  const auto dir = temp_dir("fail");
  const auto path = dir / "running.plb";
  ASSERT_TRUE(save_weights(path, std::vector<WeightEntry>{{"x", 2.0}}).ok);
  const WriteResult r =
      save_weights(dir / "missing" / "running.plb", std::vector<WeightEntry>{{"x", 3.0}});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("missing"), std::string::npos) << r.error;
  EXPECT_EQ(load_weights(path)->entries, (std::vector<WeightEntry>{{"x", 2.0}}));
  std::filesystem::remove_all(dir);
}

TEST(Weights, AWriterKilledMidWriteNeverLeavesATornFile) {
  // A child process rewrites a large weights file in a loop, alternating two versions; it is
  // killed (SIGKILL: no clean-up of any kind) at some moment. The file must then hold exactly
  // one of the versions.
  const auto dir = temp_dir("crash");
  const auto path = dir / "running.plb";
  Rng rng(5);
  const auto a = random_entries(rng, 4000, "a");
  const auto b = random_entries(rng, 4000, "b");
  ASSERT_TRUE(save_weights(path, a).ok);
  for (int round = 0; round < 6; ++round) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      for (int i = 0;; ++i) (void)save_weights(path, i % 2 ? a : b);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(15 + 10 * round));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const auto loaded = load_weights(path);
    ASSERT_TRUE(loaded);
    EXPECT_TRUE(loaded->errors.empty());
    EXPECT_TRUE(loaded->entries == a || loaded->entries == b) << "round " << round;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace playmaker::play
