// Inputs of the kind the fuzzer (tools/fuzz/fuzz_play_parser.cpp) throws at the parser, kept as
// regressions: the parser never crashes, a play exists exactly when there is no error, and every
// diagnostic points inside the text.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "playmaker/play/parser.h"
#include "playmaker/source_tree.h"

namespace playmaker::play {
namespace {

namespace fs = std::filesystem;

void expect_sane(const std::string& text) {
  const auto r = parse_play(text, "f.ply");
  EXPECT_EQ(r.value.has_value(), r.diagnostics.empty());
  std::size_t lines = 1;
  for (char c : text) lines += c == '\n';
  for (const auto& d : r.diagnostics) {
    EXPECT_GE(d.line, 1);
    EXPECT_LE(static_cast<std::size_t>(d.line), lines + 1);
    EXPECT_GE(d.column, 1);
    EXPECT_FALSE(d.message.empty());
  }
  EXPECT_LE(r.diagnostics.size(), static_cast<std::size_t>(kMaxErrorsPerFile) + 1);
  const PlayLoader none = [](const std::string&) -> std::optional<ParseResult<Play>> {
    return std::nullopt;
  };
  EXPECT_TRUE(parse_playbook(text, "f.plb", none).value.has_value());
}

TEST(ParserRobustness, AdversarialInputs) {
  const std::string nul("PLAY \0x\nROLE 1\n\tstop\0\n", 22);
  for (const std::string& text :
       {std::string(), std::string("\n\n\n"), std::string("{{{{{{{{{{{{{{{{{{{{"),
        std::string("PLAY T\nROLE 1\n\tposition {{{{ 1 2 }}}}\n"), nul,
        std::string("PLAY T\nROLE 1\n\tblock 1e309 -1e309 1\n"),
        std::string("PLAY T\nROLE 1\n\tblock 99999999999999999999 2 1\n"),
        std::string("PLAY T\nROLE 1\n\tpass 2147483648\n"),
        std::string("PLAY T\nFIXEDROLES 99999999999\nROLE 1\n\tstop\n"),
        std::string("PLAY T\nROLE 1\n\tdefend_line { R {1 2} {3 4} 5 }\n"),
        std::string("PLAY T\r\nROLE 1\r\n\tstop\r\n"), std::string("PLAY T\nROLE"),
        std::string("PLAY T\nROLE 1\n\tshoot D"), std::string("PLAY T\nAPPLICABLE {!"),
        std::string("PLAY T\nAPPLICABLE {ball_x_gt 1e400}\nROLE 1\n\tstop\n"),
        std::string(100000, 'x'), std::string(5000, '\n') + "PLAY"}) {
    SCOPED_TRACE(text.substr(0, 60));
    expect_sane(text);
  }
}

TEST(ParserRobustness, FuzzSeedsStayClean) {
  const fs::path seeds = fs::path(PLAYMAKER_SOURCE_DIR) / "tools/fuzz/seeds/play_parser";
  if (!fs::is_directory(seeds)) GTEST_SKIP() << "no seeds at " << seeds;
  int n = 0;
  for (const auto& e : fs::directory_iterator(seeds)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    SCOPED_TRACE(e.path().string());
    expect_sane(ss.str());
    ++n;
  }
  EXPECT_GT(n, 0);
}

}  // namespace
}  // namespace playmaker::play
