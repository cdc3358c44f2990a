// The 25 CMDragons 2002 plays and their playbooks (GPL: read from the shared reference folder,
// never copied into the repository) parse as play-language-facts.md says they should.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "playmaker/play/parser.h"
#include "playmaker/source_tree.h"

namespace playmaker::play {
namespace {

namespace fs = std::filesystem;

fs::path reference_plays() {
  return fs::path(PLAYMAKER_REFERENCE_DIR) / "cmdragons-2002" / "plays";
}

#define SKIP_WITHOUT_REFERENCE()                                                       \
  if (!fs::is_directory(reference_plays()))                                            \
  GTEST_SKIP() << "the CMDragons 2002 plays are not at " << reference_plays().string() \
               << " (they are GPL and not part of the repository)"

std::string joined(const std::vector<Diagnostic>& diags) {
  std::string s;
  for (const auto& d : diags) s += d.to_string() + "\n";
  return s;
}

TEST(CmdragonsPlays, EveryShippedPlayParsesWithoutError) {
  SKIP_WITHOUT_REFERENCE();
  int count = 0;
  for (const auto& entry : fs::directory_iterator(reference_plays())) {
    if (entry.path().extension() != ".ply") continue;
    ++count;
    const auto result = load_play(entry.path());
    EXPECT_TRUE(result.ok()) << joined(result.diagnostics);
    if (result.value) {
      EXPECT_EQ(result.value->roles.size(), 4u) << entry.path();
    }
  }
  EXPECT_EQ(count, 25);
}

TEST(CmdragonsPlays, DeflectShotNamesRoleTwoByIndexOne) {
  SKIP_WITHOUT_REFERENCE();
  const auto r = load_play(reference_plays() / "o2_deflect1.ply");
  ASSERT_TRUE(r.ok()) << joined(r.diagnostics);
  const TacticCall& shoot = r.value->roles[0].tactics[0];
  ASSERT_EQ(shoot.params.size(), 2u);
  EXPECT_EQ(shoot.params[0].keyword, "D");
  EXPECT_EQ(shoot.params[1].kind, Param::Kind::kRole);
  EXPECT_EQ(shoot.params[1].integer, 1);
  EXPECT_EQ(r.value->timeout_s, 10.0);
}

TEST(CmdragonsPlays, FixedRolesAreStoredFromZero) {
  SKIP_WITHOUT_REFERENCE();
  const auto r = load_play(reference_plays() / "d_naive.ply");
  ASSERT_TRUE(r.ok()) << joined(r.diagnostics);
  EXPECT_EQ(r.value->fixed_roles, (std::vector<int>{2, 3, 0, 1}));
}

void expect_two_missing(const char* playbook, int k_line, int p_line, std::size_t loaded) {
  const fs::path path = reference_plays() / playbook;
  const auto r = load_playbook(path);
  ASSERT_TRUE(r.value.has_value());
  ASSERT_EQ(r.diagnostics.size(), 2u) << joined(r.diagnostics);
  EXPECT_EQ(r.diagnostics[0].file, path.string());
  EXPECT_EQ(r.diagnostics[0].line, k_line);
  EXPECT_EQ(r.diagnostics[0].column, 3);
  EXPECT_EQ(r.diagnostics[0].message,
            "play 'k_position' not found: there is no k_position.ply beside the playbook");
  EXPECT_EQ(r.diagnostics[1].line, p_line);
  EXPECT_EQ(r.diagnostics[1].message,
            "play 'p_position' not found: there is no p_position.ply beside the playbook");
  EXPECT_EQ(r.value->entries.size(), loaded);
  for (const auto& e : r.value->entries) EXPECT_FALSE(e.play.roles.empty()) << e.name;
}

TEST(CmdragonsPlays, AdvancedPlaybookReportsItsTwoMissingPlaysAndLoadsTheRest) {
  SKIP_WITHOUT_REFERENCE();
  expect_two_missing("advanced.plb", 22, 26, 13);
}

TEST(CmdragonsPlays, BasicPlaybookReportsItsTwoMissingPlaysAndLoadsTheRest) {
  SKIP_WITHOUT_REFERENCE();
  expect_two_missing("basic.plb", 10, 14, 7);
}

}  // namespace
}  // namespace playmaker::play
