#pragma once
// What the scenario tests set up a game from: the configuration `playmaker sim` reads, playbooks
// written in a test or read from the source tree, and the goals a simulator saw. The game itself
// is the match runner's own (app/harness.h).

#include <memory>
#include <string>
#include <vector>

#include "app_config.h"
#include "playmaker/core/team.h"
#include "playmaker/play/ast.h"
#include "playmaker/sim/simulator.h"
#include "playmaker/tactics/tactic.h"

namespace playmaker::scenarios {

// config/playmaker.yaml of the source tree, loaded once per call.
[[nodiscard]] app::AppConfig default_app_config();
// config/playmaker.yaml with the realistic simulation preset (config/sim_realistic.yaml) read over
// its sim section, as `playmaker sim --realism` plays.
[[nodiscard]] app::AppConfig realistic_app_config();

// A playbook from play texts written in the test (one entry per text, weight 1). Fails the
// calling test (ADD_FAILURE) on a parse error.
[[nodiscard]] play::Playbook playbook_from_text(const std::vector<std::string>& play_texts);
// A .plb file of the source tree, e.g. "plays/main.plb".
[[nodiscard]] play::Playbook playbook_from_file(const std::string& relative_path);

// A tactic as a play's line gives it, through the tactics' own factory: `name` and its
// parameters, made with the helpers below (`make_tactic("pass", {role_param(1)})`).
[[nodiscard]] std::unique_ptr<tactics::Tactic> make_tactic(const std::string& name,
                                                           std::vector<play::Param> params = {});
[[nodiscard]] play::Param role_param(int role_index);       // a play role, 0-based
[[nodiscard]] play::Param keyword_param(std::string word);  // "A", "from_ball", ...
[[nodiscard]] play::Param length_param(double m);           // an absolute length
[[nodiscard]] play::Param integer_param(int value);

// Goals of `team` into the goal at +x (`positive_x_goal`) or -x so far.
[[nodiscard]] int goals(const sim::Simulator& sim, TeamColor team, bool positive_x_goal);

}  // namespace playmaker::scenarios
