// The team's own plays and playbooks (plays/, plays/experiments/) and the benchmark opponents
// (plays/opponents/) lint clean.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "playmaker/play/parser.h"
#include "playmaker/source_tree.h"

namespace playmaker::play {
namespace {

namespace fs = std::filesystem;

const fs::path kPlays = fs::path(PLAYMAKER_SOURCE_DIR) / "plays";

std::string joined(const std::vector<Diagnostic>& diags) {
  std::string s;
  for (const auto& d : diags) s += d.to_string() + "\n";
  return s;
}

void expect_folder_clean(const fs::path& dir, int min_plays, std::size_t roles) {
  int plays = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".ply") {
      ++plays;
      const auto r = load_play(entry.path());
      EXPECT_TRUE(r.ok()) << joined(r.diagnostics);
      if (r.value && roles > 0) {
        EXPECT_EQ(r.value->roles.size(), roles) << entry.path();
      }
    } else if (entry.path().extension() == ".plb") {
      const auto r = load_playbook(entry.path());
      EXPECT_TRUE(r.ok()) << joined(r.diagnostics);
    }
  }
  EXPECT_GE(plays, min_plays);
}

// Each situation predicate appears, not negated, in some play's APPLICABLE line of `book`.
void expect_covers_every_situation(const play::Playbook& book, const std::string& what) {
  for (world::Predicate p : {world::Predicate::kOffense, world::Predicate::kDefense,
                             world::Predicate::kOurKickoff, world::Predicate::kTheirKickoff,
                             world::Predicate::kOurFreekick, world::Predicate::kTheirFreekick,
                             world::Predicate::kOurPenalty, world::Predicate::kTheirPenalty}) {
    bool found = false;
    for (const auto& e : book.entries)
      for (const auto& conj : e.play.applicable)
        for (const auto& t : conj) found |= t.predicate == p && !t.negated;
    EXPECT_TRUE(found) << what << ": " << world::to_string(p);
  }
}

TEST(OwnPlays, TeamPlaysAndPlaybooksLintClean) {
  expect_folder_clean(kPlays, 20, 4);
}

TEST(OwnPlays, ExperimentPlaysAndPlaybooksLintClean) {
  expect_folder_clean(kPlays / "experiments", 7, 0);
}

// Issue 17: at least five opponents, each a playbook of its own that loads with every play it
// names (its own beside it, the project's by relative path), and covers every situation a match
// has, so that no opponent stands still in one.
TEST(OwnPlays, OpponentPlaybooksLoadAndCoverEverySituation) {
  int playbooks = 0;
  for (const auto& entry : fs::directory_iterator(kPlays / "opponents")) {
    if (entry.path().extension() == ".ply") {
      const auto r = load_play(entry.path());
      EXPECT_TRUE(r.ok()) << joined(r.diagnostics);
      if (r.value) {
        EXPECT_EQ(r.value->roles.size(), 4u) << entry.path();
      }
      continue;
    }
    if (entry.path().extension() != ".plb") continue;
    ++playbooks;
    const auto r = load_playbook(entry.path());
    ASSERT_TRUE(r.ok()) << joined(r.diagnostics);
    EXPECT_GE(r.value->entries.size(), 2u) << entry.path();
    expect_covers_every_situation(*r.value, entry.path().string());
  }
  EXPECT_GE(playbooks, 5);
}

TEST(OwnPlays, MainPlaybookCoversEverySituation) {
  const auto r = load_playbook(kPlays / "main.plb");
  ASSERT_TRUE(r.ok()) << joined(r.diagnostics);
  expect_covers_every_situation(*r.value, "main.plb");
}

TEST(OwnPlays, ExperimentPlaysHaveTheirTeamSizes) {
  for (const char* name : {"x_shoot_aim_rebound", "x_shoot_noaim_rebound", "x_shoot_aim_screen",
                           "x_shoot_noaim_screen"}) {
    const auto r = load_play(kPlays / "experiments" / (std::string(name) + ".ply"));
    ASSERT_TRUE(r.ok()) << joined(r.diagnostics);
    EXPECT_EQ(r.value->roles.size(), 2u) << name;
  }
  for (const char* name : {"x_def_block", "x_def_active_def", "x_def_brick"}) {
    const auto r = load_play(kPlays / "experiments" / (std::string(name) + ".ply"));
    ASSERT_TRUE(r.ok()) << joined(r.diagnostics);
    EXPECT_EQ(r.value->roles.size(), 1u) << name;
  }
}

}  // namespace
}  // namespace playmaker::play
