#pragma once
// One trial of the seed paper's play comparison (section 4.1, Table 2), in our simulator: two
// attackers running one of the four offensive plays against one defender running one tactic, no
// goalies, no other robot on the field. Everybody starts in the kickoff formation (the attackers'
// kicker behind the ball on the centre spot, the defender outside the centre circle in its half),
// play starts at once (one FORCE_START, no referee), and the trial succeeds when the ball is in the
// defender's goal within the time limit (20 s). The real stack runs both sides: each team's
// Controller, world model, strategy, tactics, ERRT and motion control, through the one harness
// (app/harness.h) that `playmaker sim` plays.
//
//   const TrialRunner runner(load_app_config(default_config_path()));
//   const TrialResult r = runner.run(OffensePlay::kShootAimScreen, Defender::kBlock, seed);
//
// run() is const and keeps nothing between calls: a runner can serve many threads at once, and
// a trial depends only on its arguments.

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string_view>

#include "app_config.h"
#include "controller.h"
#include "playmaker/play/ast.h"
#include "playmaker/sim/truth.h"

namespace playmaker::app::experiment {

// The offensive plays of Table 2, in the paper's column order.
enum class OffensePlay { kShootAimRebound, kShootNoaimRebound, kShootAimScreen, kShootNoaimScreen };
inline constexpr std::array kOffensePlays{
    OffensePlay::kShootAimRebound, OffensePlay::kShootNoaimRebound, OffensePlay::kShootAimScreen,
    OffensePlay::kShootNoaimScreen};
// The single defender's tactic, in the paper's row order.
enum class Defender { kBlock, kActiveDef, kBrick };
inline constexpr std::array kDefenders{Defender::kBlock, Defender::kActiveDef, Defender::kBrick};

// "shoot_aim_rebound", ...: the play's file is plays/experiments/x_<name>.ply.
[[nodiscard]] std::string_view name(OffensePlay play);
// "shoot(aim) + rebound", ...: as the paper's table heads its columns.
[[nodiscard]] std::string_view label(OffensePlay play);
// "block", "active_def", "brick".
[[nodiscard]] std::string_view name(Defender defender);
[[nodiscard]] std::optional<OffensePlay> offense_play_named(std::string_view name);
[[nodiscard]] std::optional<Defender> defender_named(std::string_view name);

struct TrialResult {
  bool scored = false;
  double time_s = 0.0;  // simulated seconds until the goal, or the time limit
  bool operator==(const TrialResult&) const = default;
};

inline constexpr double kTrialTimeLimitS = 20.0;

class TrialRunner {
 public:
  // Reads the experiment's playbooks from `plays_folder` (default plays/experiments/ of the
  // source tree): only_<play>.plb for the offense, def_<defender>.plb for the defender. Throws
  // std::runtime_error naming the file when one cannot be loaded.
  explicit TrialRunner(AppConfig config, const std::filesystem::path& plays_folder = {});

  // Called after every frame of a trial with the simulator's state and the offense's current
  // play (`playmaker experiment trial` prints them).
  using FrameObserver = std::function<void(const sim::TruthState&, const Controller& offense)>;

  // One trial from `seed` (the simulator's; the controllers' are derived from it).
  [[nodiscard]] TrialResult run(OffensePlay play, Defender defender, std::uint64_t seed,
                                const FrameObserver& observer = {}) const;

 private:
  AppConfig config_;
  std::array<play::Playbook, kOffensePlays.size()> offense_{};
  std::array<play::Playbook, kDefenders.size()> defense_{};
};

// plays/experiments/ of the source tree.
[[nodiscard]] std::filesystem::path default_experiment_plays_folder();

}  // namespace playmaker::app::experiment
