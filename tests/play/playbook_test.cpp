// Playbooks (.plb): `weight name` lines, comments, and entries that fail without stopping the rest.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include <unistd.h>

#include "playmaker/play/parser.h"
#include "playmaker/play/playbook_reloader.h"

namespace playmaker::play {
namespace {

namespace fs = std::filesystem;

const char* kGoodPlay = "PLAY Good\nAPPLICABLE offense\nROLE 1\n\tshoot A\n";

PlayLoader loader(std::map<std::string, std::string> plays) {
  return [plays](const std::string& name) -> std::optional<ParseResult<Play>> {
    const auto it = plays.find(name);
    if (it == plays.end()) return std::nullopt;
    return parse_play(it->second, name + ".ply");
  };
}

TEST(Playbook, ReadsWeightsNamesCommentsAndBlankLines) {
  const auto r = parse_playbook(
      "# offence\n"
      "1\tgood\n"
      "\n"
      "  0.25 other   # a trailing comment\n"
      "# 1 commented_out\n",
      "t.plb", loader({{"good", kGoodPlay}, {"other", kGoodPlay}}));
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.value->entries.size(), 2u);
  EXPECT_EQ(r.value->entries[0].name, "good");
  EXPECT_EQ(r.value->entries[0].weight, 1.0);
  EXPECT_EQ(r.value->entries[0].span, (SourceSpan{2, 1}));
  EXPECT_EQ(r.value->entries[0].play.name, "Good");
  EXPECT_EQ(r.value->entries[1].weight, 0.25);
  EXPECT_EQ(r.value->file, "t.plb");
}

struct BadPlaybook {
  const char* text;
  int line;
  int column;
  const char* message;
};

class MalformedPlaybook : public ::testing::TestWithParam<BadPlaybook> {};

TEST_P(MalformedPlaybook, ReportsTheEntryAndLoadsTheRest) {
  const auto& c = GetParam();
  const auto r =
      parse_playbook(std::string(c.text) + "\n1 good\n", "t.plb",
                     loader({{"good", kGoodPlay}, {"broken", "PLAY B\nROLE 1\n\tfoo\n"}}));
  ASSERT_TRUE(r.value.has_value());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].file, "t.plb");
  EXPECT_EQ(r.diagnostics[0].line, c.line);
  EXPECT_EQ(r.diagnostics[0].column, c.column);
  EXPECT_EQ(r.diagnostics[0].message, c.message);
  ASSERT_EQ(r.value->entries.size(), 1u);
  EXPECT_EQ(r.value->entries[0].name, "good");
}

INSTANTIATE_TEST_SUITE_P(
    Table, MalformedPlaybook,
    ::testing::Values(
        BadPlaybook{"1 missing", 1, 3,
                    "play 'missing' not found: there is no missing.ply beside the playbook"},
        BadPlaybook{"0 good2", 1, 1, "a play's weight must be > 0, saw '0'"},
        BadPlaybook{"-1 good2", 1, 1, "a play's weight must be > 0, saw '-1'"},
        BadPlaybook{"good", 1, 1, "expected a weight (a number > 0) and a play name, saw 'good'"},
        BadPlaybook{"1", 1, 2, "expected a play name after the weight, saw end of line"},
        BadPlaybook{"1 a b", 1, 5, "unexpected 'b' after the play name 'a'"},
        BadPlaybook{"1 x.ply", 1, 3, "write the play's name without '.ply': 'x'"},
        BadPlaybook{"1x good", 1, 1, "malformed number '1x'"},
        BadPlaybook{"1 broken", 1, 3, "play 'broken' has errors and is left out of the playbook"}));

TEST(Playbook, ABrokenPlayPassesOnItsOwnDiagnostics) {
  const auto r =
      parse_playbook("1 broken\n", "t.plb", loader({{"broken", "PLAY B\nROLE 1\n\tfoo\n"}}));
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[1].file, "broken.ply");
  EXPECT_EQ(r.diagnostics[1].line, 3);
  EXPECT_EQ(r.diagnostics[1].message, "unknown tactic 'foo' (plays/README.md lists the tactics)");
}

TEST(Playbook, ADuplicateEntryIsAnError) {
  const auto r = parse_playbook("1 good\n2 good\n", "t.plb", loader({{"good", kGoodPlay}}));
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "play 'good' is listed twice (first at line 1)");
  EXPECT_EQ(r.value->entries.size(), 1u);
}

TEST(Playbook, AnEmptyPlaybookIsAnError) {
  const auto r = parse_playbook("# nothing\n", "t.plb", loader({}));
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "the playbook lists no play: write 'weight name' lines");
}

TEST(Playbook, AMissingFileIsOneDiagnosticWithoutALine) {
  const auto r = load_playbook("/nonexistent/x.plb");
  EXPECT_FALSE(r.value.has_value());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "/nonexistent/x.plb: error: cannot read the playbook: no such file");
}

// A scratch folder for files, removed at the end.
class ScratchDir {
 public:
  ScratchDir()
      : dir_(fs::temp_directory_path() / ("playmaker_play_" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
  }
  ~ScratchDir() { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  const fs::path& path() const { return dir_; }

 private:
  fs::path dir_;
};

TEST(Playbook, LoadsPlaysBesideThePlaybook) {
  ScratchDir d;
  d.write("a.ply", kGoodPlay);
  d.write("book.plb", "1 a\n1 b\n");
  const auto r = load_playbook(d.path() / "book.plb");
  ASSERT_TRUE(r.value.has_value());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].file, (d.path() / "book.plb").string());
  EXPECT_EQ(r.diagnostics[0].line, 2);
  ASSERT_EQ(r.value->entries.size(), 1u);
  EXPECT_EQ(r.value->entries[0].play.file, (d.path() / "a.ply").string());
}

TEST(PlaybookReloader, KeepsTheLastGoodPlaybookWhenTheNewOneHasErrors) {
  ScratchDir d;
  d.write("a.ply", kGoodPlay);
  d.write("b.ply", "PLAY B\nAPPLICABLE defense\nROLE 1\n\tactive_def\n");
  d.write("book.plb", "1 a\n");
  std::vector<LogRecord> logs;
  PlaybookReloader reloader(d.path() / "book.plb", Logger::capture(&logs));
  EXPECT_EQ(reloader.current(), nullptr);
  const ReloadReport first = reloader.reload();
  EXPECT_TRUE(first.replaced);
  EXPECT_TRUE(first.diagnostics.empty());
  ASSERT_NE(reloader.current(), nullptr);
  EXPECT_EQ(reloader.current()->entries.size(), 1u);
  EXPECT_EQ(reloader.generation(), 1);

  // Between games someone breaks a play: the report names it, the old playbook stays.
  d.write("b.ply", "PLAY B\nROLE 1\n\tactive_deff\n");
  d.write("book.plb", "1 a\n1 b\n");
  const ReloadReport broken = reloader.reload();
  EXPECT_FALSE(broken.replaced);
  ASSERT_EQ(broken.diagnostics.size(), 2u);
  EXPECT_EQ(broken.diagnostics[1].line, 3);
  EXPECT_EQ(reloader.current()->entries.size(), 1u);
  EXPECT_EQ(reloader.generation(), 1);
  bool logged = false;
  for (const auto& rec : logs) logged |= rec.message.find("active_deff") != std::string::npos;
  EXPECT_TRUE(logged);

  // Fixed: the next request takes it.
  d.write("b.ply", "PLAY B\nAPPLICABLE defense\nROLE 1\n\tactive_def\n");
  EXPECT_EQ(reloader.reload_if_requested(), std::nullopt);
  reloader.request_reload();
  const auto fixed = reloader.reload_if_requested();
  ASSERT_TRUE(fixed.has_value());
  EXPECT_TRUE(fixed->replaced);
  EXPECT_EQ(reloader.current()->entries.size(), 2u);
  EXPECT_EQ(reloader.generation(), 2);
  EXPECT_EQ(reloader.reload_if_requested(), std::nullopt);
}

TEST(PlaybookReloader, TakesAPartialPlaybookOnlyWhenNothingGoodIsLoaded) {
  ScratchDir d;
  d.write("a.ply", kGoodPlay);
  d.write("book.plb", "1 a\n1 missing\n");
  PlaybookReloader reloader(d.path() / "book.plb", Logger::null());
  const ReloadReport r = reloader.reload();
  EXPECT_TRUE(r.replaced);
  EXPECT_EQ(r.diagnostics.size(), 1u);
  ASSERT_NE(reloader.current(), nullptr);
  EXPECT_EQ(reloader.current()->entries.size(), 1u);

  PlaybookReloader strict(d.path() / "book.plb", Logger::null(),
                          PlaybookReloader::Options{.accept_partial_when_empty = false});
  EXPECT_FALSE(strict.reload().replaced);
  EXPECT_EQ(strict.current(), nullptr);
}

}  // namespace
}  // namespace playmaker::play
