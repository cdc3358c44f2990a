#pragma once
// One team's strategy: play selection, the play executor, credit and adaptation (the seed paper,
// sections 3.3-4; play-language-facts.md §1.8-§1.9). The integrator calls update() once per frame
// between WorldModel::update and navigation.
//
// Each frame:
// 1. Referee events. A goal for us credits Succeeded, against us Failed; a restart credits
//    (penalty ours Succeeded, theirs Failed; any other restart ours Completed, theirs Aborted) —
//    once per stoppage, to the responsible play: the current play if it had run for
//    responsible_min_runtime_s (2 s) when the game stopped, else the last play if it ended less
//    than responsible_max_runtime_s (4 s) before. A goal, a restart, or any change into a special
//    state (kickoff, free kick, penalty, placement) ends the current play and re-selects.
// 2. The current play may end by itself (the end PlayExecutor::update finds before its robots
//    run); it is credited with its outcome.
// 3. Credit changes weights only for a run longer than credit_min_runtime_s (1 s). A run during
//    which we shot on target (exec/shot_watch.h) and that ends Aborted is credited Completed
//    (CreditConfig::shot_on_target_completes; plays/README.md, "Outcomes").
// 4. Selection when there is no play, after the events of 1, or when the play ended and the game
//    is not stopped (in Stop/Halt an ended play keeps running until the game goes on).
// 5. The executor runs the play (2 to 4 happen inside its update(), between its end check and
//    its robots).
// Weights are saved (atomically, .plb) when the game enters Stop or Halt and on destruction, when
// StrategyConfig::weights_path is set, and loaded from there at construction. With a weights sink
// set (the competition loop's writer thread) the save on Stop/Halt goes to the sink instead, and
// the destructor saves nothing: the sink's owner saves at shutdown.
//
// Nothing thrown escapes update(): on an exception the team stops for the frame, the play is
// dropped without credit and a new one is selected next frame. Movable, not copyable.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "playmaker/core/log.h"
#include "playmaker/core/random.h"
#include "playmaker/exec/play_executor.h"
#include "playmaker/exec/shot_watch.h"
#include "playmaker/exec/strategy_config.h"
#include "playmaker/play/adaptation.h"
#include "playmaker/play/ast.h"
#include "playmaker/play/selection.h"
#include "playmaker/play/weights.h"
#include "playmaker/world/world.h"

namespace playmaker::exec {

struct StrategyOutput {
  std::vector<RobotOutput> robots;  // one per World::us robot, in the same (id) order
  std::string play;                 // the play being executed ("" when none)
  int step = 0;                     // its sequence step, 0-based

  [[nodiscard]] const RobotOutput* find(int robot_id) const {
    for (const auto& r : robots)
      if (r.robot_id == robot_id) return &r;
    return nullptr;
  }
};

// For the match report.
struct PlayStats {
  std::string name;
  int selections = 0;
  // Credited outcomes (those that changed the weight).
  int succeeded = 0;
  int completed = 0;
  int aborted = 0;
  int failed = 0;
  int uncredited = 0;       // ends that ran too briefly for credit, or were interrupted
  int shots_on_target = 0;  // runs with a shot on target (credited or not)
  // Selections at which its weight was raised to the floor (play::PlayWeights), since the
  // playbook was loaded.
  int floored = 0;
  double weight = 0.0;
  bool operator==(const PlayStats&) const = default;
};

class Strategy {
 public:
  // Its executor keeps its own copy of `tactics_config`. Throws std::invalid_argument when a
  // tactic text of `cfg` does not parse. `factory` defaults to tactics::make_tactic.
  Strategy(const StrategyConfig& cfg, play::Playbook playbook,
           const tactics::TacticsConfig& tactics_config, Logger log, std::uint64_t seed,
           TacticFactory factory = {});
  Strategy(const Strategy&) = delete;
  Strategy& operator=(const Strategy&) = delete;
  Strategy(Strategy&&) noexcept;
  Strategy& operator=(Strategy&&) noexcept;
  // Saves the weights when weights_path is set.
  ~Strategy();

  // One frame. The output is the strategy's own, valid until the next update (copy it to keep
  // it), rebuilt in place so that a warmed-up frame allocates nothing.
  [[nodiscard]] const StrategyOutput& update(const world::World& world);

  // A new playbook (reload between games): plays with the same name keep their learned weight and
  // statistics, new plays start from their playbook weight. The current play is dropped without
  // credit; selection happens on the next update().
  void replace_playbook(play::Playbook playbook);
  void set_tactics_config(const tactics::TacticsConfig& tactics_config);

  // Writes the current weights to `path` atomically (.plb). Logged; never throws.
  [[nodiscard]] play::WriteResult save_weights(const std::filesystem::path& path) const;
  // Where the saves on Stop/Halt go instead of the disk: the weights and the file's header
  // comment, for the sink to write (to weights_path) off the frame. Empty: save on this thread.
  using WeightsSink =
      std::function<void(std::vector<play::WeightEntry> weights, std::string header)>;
  void set_weights_sink(WeightsSink sink) { weights_sink_ = std::move(sink); }
  [[nodiscard]] std::vector<play::WeightEntry> weight_entries() const;
  [[nodiscard]] std::string weights_header() const;
  // Takes the weights of the plays that `path` names (others keep theirs). False when the file
  // cannot be read; bad lines are logged and skipped.
  bool load_weights(const std::filesystem::path& path);
  // Takes the weights of the plays named (others keep theirs); returns how many it took.
  int set_weights(const std::vector<play::WeightEntry>& weights);

  [[nodiscard]] std::string current_play() const;
  [[nodiscard]] std::vector<PlayStats> stats() const;
  // Changes whenever stats() may have (a selection, a credit, an uncredited end, weights loaded or
  // a new playbook): a recorder compares it instead of the statistics every frame.
  [[nodiscard]] std::uint64_t stats_version() const { return stats_version_; }
  [[nodiscard]] const std::vector<double>& weights() const { return weights_.values(); }
  [[nodiscard]] const play::Playbook& playbook() const { return playbook_; }
  [[nodiscard]] const PlayExecutor& executor() const { return executor_; }

 private:
  struct Run {
    std::size_t entry = 0;
    double start_t_s = 0.0;
    double probability = 1.0;  // with which it was selected
    std::optional<double> end_t_s;
    bool credited = false;
    bool shot_on_target = false;  // we shot on target while it ran
  };

  const StrategyOutput& update_unguarded(const world::World& world);
  void handle_referee(const world::World& world, bool* reselect);
  void credit(Run& run, play::Outcome outcome, const std::string& reason, double until_t_s);
  void credit_stoppage(play::Outcome outcome, const std::string& reason, double stoppage_t_s);
  void end_current(std::optional<play::Outcome> outcome, const std::string& reason, double t_s);
  void select(const world::World& world);
  [[nodiscard]] static bool our_placement(const world::GameState& g);

  StrategyConfig cfg_;
  play::Playbook playbook_;
  Logger log_;
  Rng rng_;
  PlayExecutor executor_;
  play::PlayWeights weights_;  // per playbook entry
  ShotWatch shot_watch_;
  StrategyOutput out_;            // update()'s, rebuilt in place every frame
  std::vector<PlayStats> stats_;  // per playbook entry
  std::vector<std::uint8_t> applicable_;

  std::optional<Run> current_;
  std::optional<Run> last_;
  std::optional<world::GameState> prev_game_;
  double last_running_t_s_ = 0.0;
  bool stoppage_credit_pending_ = false;  // the game ran since the last credit for a stoppage
  std::optional<std::size_t> executing_;  // the entry the executor runs (maybe ended, in Stop)
  bool logged_nothing_ = false;           // "nothing applicable" was logged and still holds
  WeightsSink weights_sink_;
  std::uint64_t stats_version_ = 0;
};

}  // namespace playmaker::exec
