#include "experiment/trial.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "harness.h"
#include "match.h"
#include "playmaker/core/log.h"
#include "playmaker/sim/formation.h"
#include "playmaker/source_tree.h"

namespace playmaker::app::experiment {
namespace {

constexpr std::size_t index_of(OffensePlay p) {
  return static_cast<std::size_t>(p);
}
constexpr std::size_t index_of(Defender d) {
  return static_cast<std::size_t>(d);
}

// Robot ids in the simulator: blue attacks +x with 0 (the kicker) and 1, yellow defends +x with 0.
const std::vector<int> kAttackers{0, 1};
const std::vector<int> kDefender{0};

}  // namespace

std::string_view name(OffensePlay play) {
  switch (play) {
    case OffensePlay::kShootAimRebound:
      return "shoot_aim_rebound";
    case OffensePlay::kShootNoaimRebound:
      return "shoot_noaim_rebound";
    case OffensePlay::kShootAimScreen:
      return "shoot_aim_screen";
    case OffensePlay::kShootNoaimScreen:
      return "shoot_noaim_screen";
  }
  return "?";
}

std::string_view label(OffensePlay play) {
  switch (play) {
    case OffensePlay::kShootAimRebound:
      return "shoot(aim) + rebound";
    case OffensePlay::kShootNoaimRebound:
      return "shoot(no aim) + rebound";
    case OffensePlay::kShootAimScreen:
      return "shoot(aim) + screen";
    case OffensePlay::kShootNoaimScreen:
      return "shoot(no aim) + screen";
  }
  return "?";
}

std::string_view name(Defender defender) {
  switch (defender) {
    case Defender::kBlock:
      return "block";
    case Defender::kActiveDef:
      return "active_def";
    case Defender::kBrick:
      return "brick";
  }
  return "?";
}

std::optional<OffensePlay> offense_play_named(std::string_view n) {
  for (OffensePlay p : kOffensePlays)
    if (name(p) == n) return p;
  return std::nullopt;
}

std::optional<Defender> defender_named(std::string_view n) {
  for (Defender d : kDefenders)
    if (name(d) == n) return d;
  return std::nullopt;
}

std::filesystem::path default_experiment_plays_folder() {
  return std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "plays" / "experiments";
}

TrialRunner::TrialRunner(AppConfig config, const std::filesystem::path& plays_folder)
    : config_(std::move(config)) {
  const std::filesystem::path folder =
      plays_folder.empty() ? default_experiment_plays_folder() : plays_folder;
  // A bad play file is the user's to see at once, on stderr, before any trial runs.
  const Logger log(LogLevel::kWarn);
  for (OffensePlay p : kOffensePlays) {
    offense_[index_of(p)] =
        load_playbook_or_throw(folder / ("only_" + std::string(name(p)) + ".plb"), log);
  }
  for (Defender d : kDefenders) {
    defense_[index_of(d)] =
        load_playbook_or_throw(folder / ("def_" + std::string(name(d)) + ".plb"), log);
  }
}

TrialResult TrialRunner::run(OffensePlay play, Defender defender, std::uint64_t seed,
                             const FrameObserver& observer) const {
  Harness h(config_, {.seed = seed, .referee = false});
  sim::place_kickoff_formation(h.sim(), TeamColor::kBlue, kAttackers, -1,
                               /*defends_positive_x=*/false, /*kicking=*/true);
  sim::place_kickoff_formation(h.sim(), TeamColor::kYellow, kDefender, -1,
                               /*defends_positive_x=*/true, /*kicking=*/false);
  h.sim().place_ball({0.0, 0.0});
  h.add_team({.color = TeamColor::kBlue, .robot_ids = kAttackers, .defends_positive_x = false},
             offense_[index_of(play)]);
  h.add_team({.color = TeamColor::kYellow, .robot_ids = kDefender, .defends_positive_x = true},
             defense_[index_of(defender)]);
  const double start_s = h.sim().time_s();
  while (h.sim().time_s() - start_s < kTrialTimeLimitS) {
    h.step();
    if (observer) observer(h.sim().truth(), h.controller(TeamColor::kBlue));
    // A goal in the defender's goal (+x) is the offense's, whoever touched the ball last.
    for (const sim::GoalEvent& g : h.sim().goals()) {
      if (g.in_positive_x_goal) return {.scored = true, .time_s = g.t_s - start_s};
    }
  }
  return {.scored = false, .time_s = kTrialTimeLimitS};
}

}  // namespace playmaker::app::experiment
