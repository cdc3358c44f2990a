#include "playmaker/exec/strategy.h"

#include <fmt/format.h>

#include <exception>
#include <system_error>

#include "playmaker/exec/move_permissions.h"
#include "playmaker/play/adaptation.h"
#include "playmaker/play/conditions.h"

namespace playmaker::exec {
namespace {

constexpr std::string_view kLog = "strategy";

[[nodiscard]] TacticFactory default_factory(TacticFactory factory) {
  if (factory) return factory;
  return [](const play::TacticCall& call) { return tactics::make_tactic(call); };
}

}  // namespace

Strategy::Strategy(const StrategyConfig& cfg, play::Playbook playbook,
                   const tactics::TacticsConfig& tactics_config, Logger log, std::uint64_t seed,
                   TacticFactory factory)
    : cfg_(cfg),
      playbook_(std::move(playbook)),
      log_(log),
      rng_(seed),
      executor_(cfg.executor, tactics_config, log, default_factory(std::move(factory))) {
  std::vector<double> weights;
  for (const auto& e : playbook_.entries) {
    weights.push_back(e.weight);
    stats_.push_back(PlayStats{.name = e.name, .weight = e.weight});
  }
  weights_ = play::PlayWeights(cfg_.adaptation, std::move(weights));
  if (!cfg_.weights_path.empty() && cfg_.load_weights_at_start) {
    std::error_code ec;
    if (std::filesystem::exists(cfg_.weights_path, ec)) load_weights(cfg_.weights_path);
  }
}

Strategy::Strategy(Strategy&&) noexcept = default;
Strategy& Strategy::operator=(Strategy&&) noexcept = default;

Strategy::~Strategy() {
  // A moved-from Strategy has no weights left and saves nothing; with a sink its owner saves.
  if (cfg_.weights_path.empty() || weights_.size() == 0 || weights_sink_) return;
  try {
    (void)save_weights(cfg_.weights_path);
  } catch (...) {
    // Never from a destructor.
  }
}

void Strategy::set_tactics_config(const tactics::TacticsConfig& tactics_config) {
  executor_.set_tactics_config(tactics_config);
}

std::string Strategy::current_play() const {
  return executing_ && *executing_ < playbook_.entries.size() ? playbook_.entries[*executing_].name
                                                              : std::string();
}

std::vector<PlayStats> Strategy::stats() const {
  std::vector<PlayStats> out = stats_;
  for (std::size_t i = 0; i < out.size() && i < weights_.size(); ++i) {
    out[i].weight = weights_[i];
    out[i].floored = weights_.floored(i);
  }
  return out;
}

std::vector<play::WeightEntry> Strategy::weight_entries() const {
  std::vector<play::WeightEntry> out;
  for (std::size_t i = 0; i < playbook_.entries.size() && i < weights_.size(); ++i)
    out.push_back({playbook_.entries[i].name, weights_[i]});
  return out;
}

std::string Strategy::weights_header() const {
  return fmt::format("Playmaker: play weights learned with the {} rule (a playbook: weight name).",
                     play::to_string(cfg_.adaptation.rule));
}

play::WriteResult Strategy::save_weights(const std::filesystem::path& path) const {
  play::WriteResult r;
  try {
    r = play::save_weights(path, weight_entries(), weights_header());
  } catch (const std::exception& e) {
    r.ok = false;
    r.error = e.what();
  }
  if (r.ok)
    log_.info(kLog, "weights saved to {}", path.string());
  else
    log_.error(kLog, "weights not saved: {}", r.error);
  return r;
}

bool Strategy::load_weights(const std::filesystem::path& path) {
  const auto parsed = play::load_weights(path);
  if (!parsed) {
    log_.warn(kLog, "{}: cannot read the weights", path.string());
    return false;
  }
  for (const auto& e : parsed->errors) log_.warn(kLog, "{}", e);
  const int taken = set_weights(parsed->entries);
  log_.info(kLog, "{}: {} play weights loaded", path.string(), taken);
  return true;
}

int Strategy::set_weights(const std::vector<play::WeightEntry>& weights) {
  int taken = 0;
  for (const auto& w : weights) {
    for (std::size_t i = 0; i < playbook_.entries.size(); ++i) {
      if (playbook_.entries[i].name != w.name) continue;
      weights_.set(cfg_.adaptation, i, w.weight);
      ++taken;
    }
  }
  ++stats_version_;
  return taken;
}

void Strategy::replace_playbook(play::Playbook playbook) {
  std::vector<double> weights;
  std::vector<PlayStats> stats;
  for (const auto& e : playbook.entries) {
    double w = e.weight;
    PlayStats s{.name = e.name, .weight = e.weight};
    for (std::size_t i = 0; i < playbook_.entries.size(); ++i) {
      if (playbook_.entries[i].name != e.name) continue;
      w = weights_[i];
      s = stats_[i];
    }
    weights.push_back(w);
    stats.push_back(s);
  }
  if (current_) log_.info(kLog, "{}: dropped for a new playbook (no credit)", current_play());
  playbook_ = std::move(playbook);
  // The groups start afresh (play/adaptation.h): the plays' weights keep their ratios.
  weights_ = play::PlayWeights(cfg_.adaptation, std::move(weights));
  stats_ = std::move(stats);
  ++stats_version_;
  executor_.clear();
  current_.reset();
  last_.reset();
  executing_.reset();
  logged_nothing_ = false;
  log_.info(kLog, "playbook {} with {} plays", playbook_.file, playbook_.entries.size());
}

void Strategy::credit(Run& run, play::Outcome given, const std::string& given_reason,
                      double until_t_s) {
  if (run.entry >= playbook_.entries.size()) return;
  const std::string& name = playbook_.entries[run.entry].name;
  const play::Outcome outcome =
      credited_outcome(given, run.shot_on_target, cfg_.credit.shot_on_target_completes);
  const std::string reason = outcome == given
                                 ? given_reason
                                 : fmt::format("{}, after a shot on target: credited as {}",
                                               given_reason, play::to_string(outcome));
  const double ran_s = until_t_s - run.start_t_s;
  PlayStats& s = stats_[run.entry];
  ++stats_version_;
  if (!(ran_s > cfg_.credit.credit_min_runtime_s)) {
    log_.info(kLog, "{}: {} ({}) after {:.2f} s: no credit (under {:g} s)", name,
              play::to_string(outcome), reason, ran_s, cfg_.credit.credit_min_runtime_s);
    return;
  }
  const double before = weights_[run.entry];
  weights_.adapt(cfg_.adaptation, run.entry, run.probability, outcome);
  run.credited = true;
  switch (outcome) {
    case play::Outcome::kSucceeded:
      ++s.succeeded;
      break;
    case play::Outcome::kCompleted:
      ++s.completed;
      break;
    case play::Outcome::kAborted:
      ++s.aborted;
      break;
    case play::Outcome::kFailed:
      ++s.failed;
      break;
  }
  log_.info(kLog, "{}: {} ({}) after {:.2f} s; weight {:.4g} -> {:.4g} (selected with p={:.3f})",
            name, play::to_string(outcome), reason, ran_s, before, weights_[run.entry],
            run.probability);
}

void Strategy::credit_stoppage(play::Outcome outcome, const std::string& reason,
                               double stoppage_t_s) {
  stoppage_credit_pending_ = false;
  if (current_ && stoppage_t_s - current_->start_t_s > cfg_.credit.responsible_min_runtime_s) {
    credit(*current_, outcome, reason, stoppage_t_s);
  } else if (last_ && last_->end_t_s &&
             stoppage_t_s - *last_->end_t_s < cfg_.credit.responsible_max_runtime_s) {
    credit(*last_, outcome, reason + ", the last play being responsible", *last_->end_t_s);
  } else {
    log_.info(kLog, "{}: no play responsible", reason);
  }
}

void Strategy::end_current(std::optional<play::Outcome> outcome, const std::string& reason,
                           double t_s) {
  if (!current_) return;
  if (outcome) {
    credit(*current_, *outcome, reason, t_s);
  } else {
    log_.info(kLog, "{}: ended ({}) after {:.2f} s", playbook_.entries[current_->entry].name,
              reason, t_s - current_->start_t_s);
  }
  if (!current_->credited) {
    ++stats_[current_->entry].uncredited;
    ++stats_version_;
  }
  last_ = current_;
  last_->end_t_s = t_s;
  current_.reset();
}

void Strategy::handle_referee(const world::World& world, bool* reselect) {
  const world::GameState& g = world.game;
  if (!prev_game_) return;
  const world::GameState& p = *prev_game_;
  const double stoppage_t_s = g.running() ? world.t_s : last_running_t_s_;
  std::string why;
  if (g.our_score > p.our_score) {
    credit_stoppage(play::Outcome::kSucceeded, "goal for us", stoppage_t_s);
    why = "goal for us";
  } else if (g.their_score > p.their_score) {
    credit_stoppage(play::Outcome::kFailed, "goal against us", stoppage_t_s);
    why = "goal against us";
  }
  const bool entered_restart =
      is_restart_phase(g.phase) && (g.phase != p.phase || g.restart_owner != p.restart_owner);
  if (entered_restart) {
    const bool ours = g.restart_owner == world::Side::kUs;
    const bool theirs = g.restart_owner == world::Side::kThem;
    // Placement precedes the free kick that credits; a restart after a goal was credited as the
    // goal.
    if (stoppage_credit_pending_ && g.phase != world::GamePhase::kBallPlacement &&
        (ours || theirs)) {
      const bool penalty = g.phase == world::GamePhase::kPenalty;
      const play::Outcome o = penalty
                                  ? (ours ? play::Outcome::kSucceeded : play::Outcome::kFailed)
                                  : (ours ? play::Outcome::kCompleted : play::Outcome::kAborted);
      credit_stoppage(o, fmt::format("{} for {}", world::to_string(g.phase), ours ? "us" : "them"),
                      stoppage_t_s);
    }
    if (why.empty())
      why = fmt::format("{} for {}", world::to_string(g.phase),
                        ours     ? "us"
                        : theirs ? "them"
                                 : "nobody");
  }
  if (!why.empty()) {
    end_current(std::nullopt, why, world.t_s);
    *reselect = true;
  }
}

bool Strategy::our_placement(const world::GameState& g) {
  return g.phase == world::GamePhase::kBallPlacement && g.restart_owner == world::Side::kUs;
}

void Strategy::select(const world::World& world) {
  applicable_.assign(playbook_.entries.size(), 0);
  for (std::size_t i = 0; i < playbook_.entries.size(); ++i)
    applicable_[i] = play::applicable(playbook_.entries[i].play, world) ? 1 : 0;
  weights_.prepare_selection(cfg_.adaptation, applicable_);
  const play::Selection sel = play::select_play(weights_.values(), applicable_, rng_);
  if (!sel.chosen) {
    // In Stop and Halt a playbook without stoppage plays is normal (the defaults keep their
    // distance); in a running game it is worth a warning.
    if (!logged_nothing_) {
      log_.log(
          world.game.stopped() ? LogLevel::kInfo : LogLevel::kWarn, kLog,
          fmt::format("select: {}; every robot runs the default", play::describe(sel, playbook_)));
    }
    logged_nothing_ = true;
    executor_.clear();
    executing_.reset();
    current_.reset();
    return;
  }
  logged_nothing_ = false;
  if (log_.enabled(LogLevel::kInfo)) log_.info(kLog, "select: {}", play::describe(sel, playbook_));
  const std::size_t i = *sel.chosen;
  ++stats_[i].selections;
  ++stats_version_;
  current_ = Run{};
  current_->entry = i;
  current_->start_t_s = world.t_s;
  current_->probability = sel.probability;
  executing_ = i;
  executor_.start(playbook_.entries[i].play, world.t_s);
}

const StrategyOutput& Strategy::update_unguarded(const world::World& world) {
  const world::GameState& g = world.game;
  if (g.running()) {
    last_running_t_s_ = world.t_s;
    stoppage_credit_pending_ = true;
  }
  // A shot on target is the current play's (opportunism included: it is part of the play).
  if (shot_watch_.update(world, executor_.tactics_config(), cfg_.credit.shot_min_speed_mps) &&
      current_ && !current_->shot_on_target) {
    current_->shot_on_target = true;
    ++stats_[current_->entry].shots_on_target;
    ++stats_version_;
    log_.info(kLog, "{}: a shot on target", playbook_.entries[current_->entry].name);
  }
  bool reselect = false;
  handle_referee(world, &reselect);

  if (prev_game_ && !prev_game_->stopped() && g.stopped() && !cfg_.weights_path.empty()) {
    if (weights_sink_)
      weights_sink_(weight_entries(), weights_header());
    else
      (void)save_weights(cfg_.weights_path);
  }

  // Between the executor's end check and its robots: credit the end, then select when the play
  // ended while the game runs, a referee event asks for it, or nothing runs. An ended play with
  // nothing selected (in Stop) keeps running, its clocks too.
  // Our placement is no play's: the executor's placer places the ball, nothing is selected or
  // credited until the restart after it.
  const bool placing = our_placement(g);
  const ExecutorFrame& frame = executor_.update(world, [&](const std::optional<PlayEnd>& end) {
    if (end && current_ && !placing) end_current(end->outcome, end->reason, world.t_s);
    if (placing) {
      if (current_) end_current(std::nullopt, "ball placement for us", world.t_s);
      executor_.clear();
      executing_.reset();
      return;
    }
    if (reselect || !executor_.has_play() || (!current_ && !g.stopped())) select(world);
  });

  // Copied into storage kept from the last frame: no allocation once warmed up.
  out_.robots.resize(frame.robots.size());
  for (std::size_t i = 0; i < frame.robots.size(); ++i) {
    RobotOutput& o = out_.robots[i];
    o.tactic.reserve(kTacticNameReserve);  // then the copy below keeps this storage
    o = frame.robots[i];
  }
  if (executing_ && *executing_ < playbook_.entries.size())
    out_.play = playbook_.entries[*executing_].name;
  else
    out_.play.clear();
  out_.step = executor_.step();
  prev_game_ = g;
  return out_;
}

const StrategyOutput& Strategy::update(const world::World& world) {
  try {
    return update_unguarded(world);
  } catch (const std::exception& e) {
    log_.error(kLog, "frame at t={:.3f} s failed: {}; the team stops, the play is dropped",
               world.t_s, e.what());
  } catch (...) {
    log_.error(kLog, "frame at t={:.3f} s failed; the team stops, the play is dropped", world.t_s);
  }
  try {
    executor_.clear();
    current_.reset();
    executing_.reset();
    prev_game_ = world.game;
    out_.robots.clear();
    out_.play.clear();
    out_.step = 0;
    for (const auto& r : world.us) {
      RobotOutput o;
      o.robot_id = r.id;
      o.held = true;
      out_.robots.push_back(std::move(o));
    }
  } catch (...) {
    out_.robots.clear();  // nothing allocates here: the team stops
    out_.play.clear();
  }
  return out_;
}

}  // namespace playmaker::exec
