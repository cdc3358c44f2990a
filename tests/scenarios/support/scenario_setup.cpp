#include "support/scenario_setup.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <utility>

#include "match.h"
#include "playmaker/play/parser.h"
#include "playmaker/source_tree.h"

namespace playmaker::scenarios {

app::AppConfig default_app_config() {
  return app::load_app_config(app::default_config_path());
}

app::AppConfig realistic_app_config() {
  app::AppConfig c = default_app_config();
  c.sim = sim::load_sim_config(app::realistic_sim_config_path(), c.sim);
  return c;
}

play::Playbook playbook_from_text(const std::vector<std::string>& play_texts) {
  play::Playbook book;
  book.file = "<test>";
  for (std::size_t i = 0; i < play_texts.size(); ++i) {
    auto result = play::parse_play(play_texts[i], "<test play " + std::to_string(i) + ">");
    for (const auto& d : result.diagnostics) ADD_FAILURE() << d.to_string();
    if (!result.value) continue;
    play::PlaybookEntry entry;
    entry.name = "test_play_" + std::to_string(i);
    entry.play = std::move(*result.value);
    book.entries.push_back(std::move(entry));
  }
  return book;
}

play::Playbook playbook_from_file(const std::string& relative_path) {
  auto result = play::load_playbook(std::filesystem::path(PLAYMAKER_SOURCE_DIR) / relative_path);
  for (const auto& d : result.diagnostics) ADD_FAILURE() << d.to_string();
  return result.value ? std::move(*result.value) : play::Playbook{};
}

int goals(const sim::Simulator& sim, TeamColor team, bool positive_x_goal) {
  int n = 0;
  for (const auto& g : sim.goals())
    if (g.scored_by == team && g.in_positive_x_goal == positive_x_goal) ++n;
  return n;
}

std::unique_ptr<tactics::Tactic> make_tactic(const std::string& name,
                                             std::vector<play::Param> params) {
  play::TacticCall call;
  call.name = name;
  call.params = std::move(params);
  return tactics::make_tactic(call);
}

play::Param role_param(int role_index) {
  play::Param p;
  p.kind = play::Param::Kind::kRole;
  p.integer = role_index;
  return p;
}

play::Param keyword_param(std::string word) {
  play::Param p;
  p.kind = play::Param::Kind::kKeyword;
  p.keyword = std::move(word);
  return p;
}

play::Param length_param(double m) {
  play::Param p;
  p.kind = play::Param::Kind::kLength;
  p.number = m;
  return p;
}

play::Param integer_param(int value) {
  play::Param p;
  p.kind = play::Param::Kind::kInteger;
  p.integer = value;
  return p;
}

}  // namespace playmaker::scenarios
