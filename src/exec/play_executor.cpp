#include "playmaker/exec/play_executor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <utility>

#include "playmaker/exec/role_assignment.h"
#include "playmaker/play/parser.h"
#include "playmaker/tactics/evaluation.h"
#include "playmaker/tactics/skills.h"
#include "playmaker/world/opponent_roles.h"

namespace playmaker::exec {
namespace {

constexpr std::string_view kLog = "exec";
// A frame longer than this (a pause, a replay jump) is not counted whole toward a play's clocks.
constexpr double kMaxFrameDtS = 1.0;
// Errors from tactics that are logged per play (the loop goes on; a tactic that throws every
// frame must not flood the log).
constexpr int kMaxTacticErrorsLogged = 10;

// Two calls of the same tactic with the same parameters, wherever they were written. Calls with a
// coordinate, direction or region are never the same: such a tactic's estimate depends on when it
// froze its coordinates.
[[nodiscard]] bool same_call(const play::TacticCall& a, const play::TacticCall& b) {
  if (a.name != b.name || a.params.size() != b.params.size()) return false;
  for (std::size_t i = 0; i < a.params.size(); ++i) {
    const play::Param& p = a.params[i];
    const play::Param& q = b.params[i];
    if (p.kind != q.kind) return false;
    switch (p.kind) {
      case play::Param::Kind::kNumber:
      case play::Param::Kind::kAngle:
        if (p.number != q.number) return false;
        break;
      case play::Param::Kind::kLength:  // the field-relative part too: (dd + 150) is not 150
        if (p.number != q.number || p.per_size != q.per_size) return false;
        break;
      case play::Param::Kind::kInteger:
      case play::Param::Kind::kRole:
      case play::Param::Kind::kOpponentRole:
        if (p.integer != q.integer) return false;
        break;
      case play::Param::Kind::kKeyword:
        if (p.keyword != q.keyword) return false;
        break;
      case play::Param::Kind::kCoordinate:
      case play::Param::Kind::kDirection:
      case play::Param::Kind::kRegion:
        return false;
    }
  }
  return true;
}

[[nodiscard]] play::TacticCall parse_or_throw(const std::string& text, const std::string& where) {
  std::string error;
  auto call = parse_tactic_text(text, where, &error);
  if (!call) throw std::invalid_argument(error);
  return *call;
}

}  // namespace

std::optional<play::TacticCall> parse_tactic_text(const std::string& text, const std::string& where,
                                                  std::string* error) {
  const std::string source = "PLAY " + where + "\nROLE 1\n" + text + "\n";
  const auto parsed = play::parse_play(source, where);
  const auto fail = [&](const std::string& message) -> std::optional<play::TacticCall> {
    if (error) *error = fmt::format("{}: error: '{}': {}", where, text, message);
    return std::nullopt;
  };
  if (!parsed.ok()) {
    std::string message;
    for (const auto& d : parsed.diagnostics) message += (message.empty() ? "" : "; ") + d.message;
    return fail(message.empty() ? "not a tactic line" : message);
  }
  const play::Play& p = *parsed.value;
  if (p.roles.size() != 1 || p.roles[0].tactics.size() != 1) return fail("expected one tactic");
  return p.roles[0].tactics[0];
}

std::string_view to_string(Job job) {
  switch (job) {
    case Job::kRole:
      return "role";
    case Job::kGoalie:
      return "goalie";
    case Job::kExtra:
      return "extra";
    case Job::kPlacer:
      return "placer";
    case Job::kOff:
      return "off";
  }
  return "?";
}

PlayExecutor::PlayExecutor(const ExecutorConfig& cfg, const tactics::TacticsConfig& tactics_config,
                           Logger log, TacticFactory factory)
    : cfg_(cfg),
      tactics_config_(tactics_config),
      log_(std::move(log)),
      factory_(std::move(factory)) {
  goalie_call_ = parse_or_throw(cfg_.goalie_tactic, "executor.goalie_tactic");
  offense_call_ = parse_or_throw(cfg_.offense_opportunity, "executor.offense_opportunity");
  defense_call_ = parse_or_throw(cfg_.defense_opportunity, "executor.defense_opportunity");
  for (const auto& text : cfg_.extra_robot_tactics)
    extra_calls_.push_back(parse_or_throw(text, "executor.extra_robot_tactics"));
  if (extra_calls_.empty()) extra_calls_.push_back(parse_or_throw("stop", "executor"));
  opportunity_offense_ = make(offense_call_);
  opportunity_defense_ = make(defense_call_);
  placement_call_.name = "place_ball";  // the referee's target
  placement_proto_ = make(placement_call_);
}

PlayExecutor::PlayExecutor(PlayExecutor&&) noexcept = default;
PlayExecutor& PlayExecutor::operator=(PlayExecutor&&) noexcept = default;
PlayExecutor::~PlayExecutor() = default;

void PlayExecutor::set_tactics_config(const tactics::TacticsConfig& tactics_config) {
  tactics_config_ = tactics_config;
}

std::unique_ptr<tactics::Tactic> PlayExecutor::make(const play::TacticCall& call) const {
  if (!factory_) return nullptr;
  ++tactics_made_;
  auto t = factory_(call);
  if (!t) log_.warn(kLog, "no tactic '{}' (line {}): its robot stops", call.name, call.span.line);
  return t;
}

void PlayExecutor::start(const play::Play& play, double t_s) {
  play_ = play;
  const std::size_t n = play_->roles.size();
  roles_.clear();
  roles_.resize(n);
  role_robot_ids_.assign(n, -1);
  n_steps_ = 0;
  for (const auto& r : play_->roles)
    n_steps_ = std::max(n_steps_, static_cast<int>(r.tactics.size()));
  step_ = 0;
  completed_ = false;
  pending_end_.reset();
  end_reported_ = false;
  start_t_s_ = t_s;
  last_t_s_ = t_s;
  running_time_s_ = 0.0;
  elapsed_s_ = 0.0;
  tactic_errors_logged_ = 0;
  opponent_selectors_.clear();
  for (const auto& o : play_->opponent_roles) opponent_selectors_.push_back(o.selector);
  opponent_ids_.assign(opponent_selectors_.size(), -1);
  make_step_tactics(true);
}

void PlayExecutor::clear() {
  play_.reset();
  roles_.clear();
  role_robot_ids_.clear();
  opponent_selectors_.clear();
  opponent_ids_.clear();
  step_ = 0;
  n_steps_ = 0;
  completed_ = false;
  pending_end_.reset();
  end_reported_ = false;
}

void PlayExecutor::make_step_tactics(bool first) {
  for (std::size_t r = 0; r < roles_.size(); ++r) {
    const auto& calls = play_->roles[r].tactics;
    if (calls.empty()) continue;
    // A role whose list is shorter keeps its last tactic: the same instance, with its state.
    if (!first && static_cast<std::size_t>(step_) >= calls.size()) continue;
    const auto& call = calls[std::min(static_cast<std::size_t>(step_), calls.size() - 1)];
    roles_[r].tactic = make(call);
    roles_[r].tactic_name = call.name;
    roles_[r].call = &call;
    roles_[r].busy = false;
  }
}

std::optional<PlayEnd> PlayExecutor::advance_and_check_end(const world::World& world) {
  if (!play_) return std::nullopt;
  const double dt = std::clamp(world.t_s - last_t_s_, 0.0, kMaxFrameDtS);
  last_t_s_ = world.t_s;
  elapsed_s_ += dt;
  if (world.game.running()) running_time_s_ += dt;

  // An ended play runs on until start() or clear(), but its end is reported once: the owner has
  // had it, and a DONE that still holds would otherwise format its reason every frame.
  if (end_reported_) {
    pending_end_.reset();
    return std::nullopt;
  }
  std::optional<PlayEnd> end;
  if (pending_end_) {
    end = std::move(pending_end_);
    pending_end_.reset();
  } else {
    end =
        end_by_rules(*play_, world, running_time_s_, play_timeout_s(*play_, cfg_.default_timeout_s),
                     completed_, cfg_.map_done_outcomes);
  }
  end_reported_ = end.has_value();
  return end;
}

tactics::Context PlayExecutor::context(const world::World& world, int role_index) const {
  return tactics::Context{world, tactics_config_, role_robot_ids_, opponent_ids_, role_index};
}

void PlayExecutor::assign_roles(const world::World& world,
                                const std::vector<const world::RobotState*>& field) {
  const int n = static_cast<int>(roles_.size());
  const int k_count = static_cast<int>(field.size());
  const int fill = std::min(n, k_count);
  const auto index_of = [&](int id) {
    for (int k = 0; k < k_count; ++k)
      if (field[static_cast<std::size_t>(k)]->id == id) return k;
    return -1;
  };

  std::vector<int>& assignment = assignment_.assignment;
  if (cfg_.fixed_roles) {
    // Static: role r -> slot FIXEDROLES[r] (or r); the first `fill` roles are filled, from the
    // robots left over where a slot is missing or taken.
    assignment.assign(static_cast<std::size_t>(n), -1);
    std::vector<char>& used = slot_used_;
    used.assign(static_cast<std::size_t>(k_count), 0);
    for (int r = 0; r < fill; ++r) {
      const int slot = r < static_cast<int>(play_->fixed_roles.size())
                           ? play_->fixed_roles[static_cast<std::size_t>(r)]
                           : r;
      if (slot >= 0 && slot < k_count && !used[static_cast<std::size_t>(slot)]) {
        assignment[static_cast<std::size_t>(r)] = slot;
        used[static_cast<std::size_t>(slot)] = 1;
      }
    }
    for (int r = 0; r < fill; ++r) {
      if (assignment[static_cast<std::size_t>(r)] >= 0) continue;
      for (int k = 0; k < k_count; ++k) {
        if (used[static_cast<std::size_t>(k)]) continue;
        assignment[static_cast<std::size_t>(r)] = k;
        used[static_cast<std::size_t>(k)] = 1;
        break;
      }
    }
  } else {
    // Is the current assignment still whole? (Needed when role switching is off.)
    std::vector<int>& current = current_;
    current.assign(static_cast<std::size_t>(n), -1);
    bool whole = true;
    for (int r = 0; r < n; ++r) {
      const int id = role_robot_ids_[static_cast<std::size_t>(r)];
      current[static_cast<std::size_t>(r)] = id >= 0 ? index_of(id) : -1;
      if ((r < fill) != (current[static_cast<std::size_t>(r)] >= 0)) whole = false;
    }
    if (!cfg_.role_switching && whole) return;

    pinned_.assign(static_cast<std::size_t>(n), -1);
    for (int r = 0; r < n; ++r) {
      const int k = current[static_cast<std::size_t>(r)];
      // A busy tactic keeps its robot; without role switching every present holder keeps it.
      if (k >= 0 && (roles_[static_cast<std::size_t>(r)].busy || !cfg_.role_switching))
        pinned_[static_cast<std::size_t>(r)] = k;
    }
    memo_robots_ = k_count;
    memo_s_.assign(static_cast<std::size_t>(n * k_count), std::numeric_limits<double>::quiet_NaN());
    const auto cost = [&](int r, int k) {
      const auto& tactic = roles_[static_cast<std::size_t>(r)].tactic;
      double c =
          tactic ? tactic->estimated_time_s(context(world, r), *field[static_cast<std::size_t>(k)])
                 : 0.0;
      memo_s_[static_cast<std::size_t>(r * k_count + k)] = c;
      if (k == current[static_cast<std::size_t>(r)]) c -= cfg_.role_switch_bias_s;
      return c;
    };
    if (cfg_.assignment == AssignmentMethod::kOptimal) {
      CostMatrix costs(n, k_count);
      for (int r = 0; r < n; ++r) {
        if (pinned_[static_cast<std::size_t>(r)] >= 0) continue;
        for (int k = 0; k < k_count; ++k) costs.at(r, k) = cost(r, k);
      }
      assignment = assign_optimal(costs, pinned_, cfg_.optimal_tier_ends);
    } else {
      assign_greedy(n, k_count, pinned_, std::ref(cost), assignment_);
    }
  }

  std::vector<int>& ids = next_role_ids_;
  ids.assign(static_cast<std::size_t>(n), -1);
  for (int r = 0; r < n; ++r) {
    const int k = assignment[static_cast<std::size_t>(r)];
    if (k >= 0) ids[static_cast<std::size_t>(r)] = field[static_cast<std::size_t>(k)]->id;
  }
  if (ids != role_robot_ids_ && log_.enabled(LogLevel::kInfo)) {
    std::string changes;
    for (int r = 0; r < n; ++r) {
      const int before = role_robot_ids_[static_cast<std::size_t>(r)];
      const int after = ids[static_cast<std::size_t>(r)];
      if (before == after) continue;
      const auto robot = [](int id) { return id >= 0 ? fmt::format("robot {}", id) : "nobody"; };
      changes +=
          fmt::format("{}role {} ({}): {} -> {}", changes.empty() ? "" : "; ", r + 1,
                      roles_[static_cast<std::size_t>(r)].tactic_name, robot(before), robot(after));
    }
    log_.info(kLog, "{}: {}", play_->name, changes);
  }
  std::swap(role_robot_ids_, ids);  // ids keeps the old storage for the next frame
}

bool PlayExecutor::shot_is_open(const world::World& world) const {
  const double need = cfg_.opportunism_min_open_angle_rad;
  if (need <= 0.0) return true;
  // Our robot nearest the ball is the one that would shoot: not in the way.
  int shooter = -1;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& r : world.us) {
    const double d = (r.pose.pos_m - world.ball.pos_m).squaredNorm();
    if (d < best) {
      best = d;
      shooter = r.id;
    }
  }
  const tactics::Obstacles obs = tactics::robot_obstacles(
      world, tactics_config_.robot.radius_m + tactics_config_.shoot.aim_obstacle_margin_m, shooter);
  const Segment goal =
      tactics::their_goal_target(world.field, tactics_config_.common.ball_radius_m);
  if (!cfg_.opportunism_min_shot_lead_s)
    return tactics::open_angle_rad(world.ball.pos_m, goal, obs.view()) >= need;
  const tactics::ShotAim s = tactics::best_shot(
      world.ball.pos_m, goal, obs.view(),
      tactics::shot_options(tactics_config_, tactics_config_.shoot.kick_speed_mps), world.them,
      tactics_config_.robot);
  return s.led && s.aim.open_angle_rad >= need && s.lead_s >= *cfg_.opportunism_min_shot_lead_s;
}

void PlayExecutor::choose_opportunist(const world::World& world,
                                      const std::vector<const world::RobotState*>& field) {
  const world::Situation situation = world.high_level.situation;
  const tactics::Tactic* proto =
      situation == world::Situation::kOffense   ? opportunity_offense_.get()
      : situation == world::Situation::kDefense ? opportunity_defense_.get()
                                                : nullptr;
  const auto reset = [&] {
    if (opportunist_id_ >= 0) log_.debug(kLog, "opportunist: none (was robot {})", opportunist_id_);
    drop_opportunist();
  };
  if (situation != opportunist_situation_) reset();
  opportunist_situation_ = situation;
  if (!proto) {
    reset();
    return;
  }
  // Mid-kick: stay the opportunist.
  if (opportunist_busy_ && opportunist_tactic_) {
    for (const auto* robot : field)
      if (robot->id == opportunist_id_) return;
  }
  // A role whose tactic is the opportunity's call has this frame's estimate of every robot it
  // considered: the same tactic with the same parameters, on the same world and robot. (Shoot A is
  // usually role 1's tactic: this halves the frame's estimates in offense.)
  const play::TacticCall& proto_call =
      situation == world::Situation::kOffense ? offense_call_ : defense_call_;
  int memo_role = -1;
  if (memo_robots_ == static_cast<int>(field.size())) {
    for (std::size_t r = 0; r < roles_.size() && memo_role < 0; ++r)
      if (roles_[r].call && roles_[r].tactic && same_call(*roles_[r].call, proto_call))
        memo_role = static_cast<int>(r);
  }
  int best_id = -1;
  double best_s = std::numeric_limits<double>::infinity();
  std::optional<bool> open;  // shot_is_open, when first needed
  for (std::size_t k = 0; k < field.size(); ++k) {
    const world::RobotState* robot = field[k];
    const int r = role_of(role_robot_ids_, robot->id);
    if (r >= 0) {
      const auto& role = roles_[static_cast<std::size_t>(r)];
      // Busy robots keep their tactic; a robot already running the same tactic needs no override.
      if (role.busy || (role.tactic && role.tactic->name() == proto->name())) continue;
      // A robot carrying out the play's own ball action gives it up only for an open shot.
      if (situation == world::Situation::kOffense && role.tactic && role.tactic->active()) {
        if (!open) open = shot_is_open(world);
        if (!*open) continue;
      }
    }
    double t =
        memo_role >= 0
            ? memo_s_[static_cast<std::size_t>(memo_role) * static_cast<std::size_t>(memo_robots_) +
                      k]
            : std::numeric_limits<double>::quiet_NaN();
    if (std::isnan(t)) t = proto->estimated_time_s(context(world, r), *robot);
    if (robot->id == opportunist_id_) t -= cfg_.opportunism_bias_s;
    if (t < best_s) {
      best_s = t;
      best_id = robot->id;
    }
  }
  if (best_id < 0 || !(best_s < cfg_.opportunism_time_s)) {
    reset();
    return;
  }
  if (best_id != opportunist_id_ || !opportunist_tactic_) {
    if (log_.enabled(LogLevel::kInfo)) {
      log_.info(kLog, "opportunist: robot {} runs {} (can within {:.2f} s; was {})", best_id,
                proto->name(), best_s,
                opportunist_id_ >= 0 ? fmt::format("robot {}", opportunist_id_) : "nobody");
    }
    ++tactics_made_;
    opportunist_tactic_ = proto->clone();
    opportunist_busy_ = false;
  }
  opportunist_id_ = best_id;
}

void PlayExecutor::advance_sequence(const std::string& why) {
  if (step_ + 1 < n_steps_) {
    ++step_;
    make_step_tactics(false);
    log_.info(kLog, "{}: step {} of {} ({})", play_->name, step_ + 1, n_steps_, why);
  } else if (!completed_) {
    completed_ = true;
    log_.info(kLog, "{}: sequence completed ({})", play_->name, why);
    if (cfg_.end_on_sequence_completion)
      pending_end_ = PlayEnd{play::Outcome::kCompleted, "sequence completed (" + why + ")"};
  }
}

void PlayExecutor::drop_opportunist() {
  opportunist_id_ = -1;
  opportunist_tactic_.reset();
  opportunist_busy_ = false;
}

void PlayExecutor::prepare_robots(const world::World& world, const MovePermissions& may) {
  // The goalie and the field robots (sorted by id, as World::us is).
  const int goalie_id = world.find_us(world.game.our_goalie_id) ? world.game.our_goalie_id : -1;
  if (goalie_id != goalie_id_ || (goalie_id >= 0 && !goalie_tactic_)) {
    goalie_id_ = goalie_id;
    goalie_tactic_ = goalie_id >= 0 ? make(goalie_call_) : nullptr;
  }
  field_.clear();
  for (const auto& r : world.us)
    if (r.id != goalie_id_) field_.push_back(&r);
  choose_taken_off(world);
  if (may.our_placement) {
    choose_placer(world);
  } else if (placer_id_ >= 0 || placement_tactic_) {
    placer_id_ = -1;
    placement_tactic_.reset();
  }

  memo_robots_ = -1;  // no estimates yet this frame
  if (play_) {
    if (!opponent_selectors_.empty())
      world::assign_opponent_roles(world, opponent_selectors_, opponent_ids_);
    assign_roles(world, field_);
  }
  const bool ball_in_play = world.game.running() && world.ball.valid;
  if (cfg_.opportunism && ball_in_play && !may.halted) {
    choose_opportunist(world, field_);
  } else if (opportunist_id_ >= 0) {
    drop_opportunist();
  }
}

void PlayExecutor::choose_taken_off(const world::World& world) {
  const int limit = world.game.our_max_robots;
  const int goalie = goalie_id_ >= 0 ? 1 : 0;
  const int over = limit < 0 ? 0 : static_cast<int>(field_.size()) + goalie - limit;
  if (over <= 0) {
    taken_off_.clear();
    return;
  }
  // Keep who is off while the count stays and they are all seen (no shuffling every frame).
  int kept = 0;
  for (const int id : taken_off_)
    for (const auto* r : field_) kept += r->id == id ? 1 : 0;
  if (kept != static_cast<int>(taken_off_.size()) || kept != over) {
    // Extras first (rank above every role), then the lowest-priority roles.
    off_rank_.clear();
    for (const auto* r : field_) {
      const int role = role_of(role_robot_ids_, r->id);
      off_rank_.emplace_back(role < 0 ? std::numeric_limits<int>::max() : role, r->id);
    }
    std::sort(off_rank_.begin(), off_rank_.end(), std::greater<>());
    taken_off_.clear();
    const int n = std::min(over, static_cast<int>(off_rank_.size()));
    for (int k = 0; k < n; ++k) taken_off_.push_back(off_rank_[static_cast<std::size_t>(k)].second);
    log_.info(kLog, "the referee allows {} robots: {} taken off the field", limit, n);
  }
  std::erase_if(field_, [&](const world::RobotState* r) {
    return std::find(taken_off_.begin(), taken_off_.end(), r->id) != taken_off_.end();
  });
}

void PlayExecutor::choose_placer(const world::World& world) {
  if (!placement_proto_) return;
  const auto seen = [&](int id) {
    if (id == goalie_id_) return field_.empty();
    for (const auto* r : field_)
      if (r->id == id) return true;
    return false;
  };
  if (placer_id_ >= 0 && placement_tactic_ && seen(placer_id_)) return;
  int best_id = -1;
  double best_s = std::numeric_limits<double>::infinity();
  for (const auto* r : field_) {
    const double t = placement_proto_->estimated_time_s(context(world, -1), *r);
    if (t < best_s || best_id < 0) {
      best_s = t;
      best_id = r->id;
    }
  }
  if (best_id < 0) best_id = goalie_id_;  // the goalie only when it is alone
  placer_id_ = best_id;
  placement_tactic_ = best_id >= 0 ? placement_proto_->clone() : nullptr;
  if (best_id >= 0) ++tactics_made_;
  if (best_id >= 0) log_.info(kLog, "ball placement: robot {} places the ball", best_id);
}

void PlayExecutor::run_taken_off(const world::World& world, const world::RobotState& robot,
                                 RobotOutput& o) {
  o.job = Job::kOff;
  o.tactic = "off";
  o.held = move_permissions(world.game).halted;
  if (o.held) return;
  // Beside the nearer touch line, spread along it about the half-way line, the centre 0.2 m past
  // the line (inside the walls, with a margin).
  const FieldGeometry& f = world.field;
  const tactics::TacticsConfig& tc = tactics_config_;
  const double side = robot.pose.pos_m.y() >= 0.0 ? 1.0 : -1.0;
  const double beyond_m =
      std::min(0.2, f.boundary_width_m - tc.robot.radius_m - tc.common.wall_clearance_m);
  int k = 0;
  for (std::size_t i = 0; i < taken_off_.size(); ++i)
    if (taken_off_[i] == robot.id) k = static_cast<int>(i);
  const double x = (k % 2 ? 1.0 : -1.0) * (0.3 + 0.3 * (k / 2));
  o.intent = tactics::go_to_pose({{x, side * (f.half_width_m() + beyond_m)}, -side * 0.5 * kPi});
  o.intent.max_speed_mps = tc.common.stop_max_speed_mps;
  if (!world.game.running()) o.intent.ball_clearance_m = tc.common.stop_ball_clearance_m;
}

void PlayExecutor::choose_default_variants(const world::World& world) {
  // Robots that run the safe default: extras, and holders of a role without a tactic. An
  // instance is kept while its robot and variant stay the same (default_tactic).
  default_ids_.clear();
  for (const world::RobotState& robot : world.us) {
    if (robot.id == goalie_id_) continue;
    const int r = role_of(role_robot_ids_, robot.id);
    if (r < 0 || !roles_[static_cast<std::size_t>(r)].tactic) default_ids_.push_back(&robot);
  }
  default_variant_.assign(default_ids_.size(), 0);
  if (default_ids_.empty()) return;
  if (default_protos_.size() != extra_calls_.size()) {
    default_protos_.clear();
    for (const auto& call : extra_calls_) default_protos_.push_back(make(call));
  }
  std::vector<int> previous(default_ids_.size(), -1);
  for (std::size_t k = 0; k < default_ids_.size(); ++k) {
    for (const auto& e : extras_) {
      if (e.robot_id != default_ids_[k]->id) continue;
      previous[k] = static_cast<int>(e.variant);
      break;
    }
  }
  default_variant_ = assign_default_variants(
      extra_calls_.size(), previous, cfg_.role_switch_bias_s, [&](int v, int k) {
        const auto& proto = default_protos_[static_cast<std::size_t>(v)];
        const world::RobotState& robot = *default_ids_[static_cast<std::size_t>(k)];
        return proto ? proto->estimated_time_s(context(world, -1), robot) : 0.0;
      });
}

tactics::Tactic* PlayExecutor::default_tactic(int robot_id) {
  std::size_t variant = 0;
  for (std::size_t k = 0; k < default_ids_.size(); ++k)
    if (default_ids_[k]->id == robot_id) variant = default_variant_[k];
  for (auto& e : extras_)
    if (e.robot_id == robot_id && e.variant == variant) return e.tactic.get();
  for (auto& e : extras_) {
    if (e.robot_id == robot_id) {
      e.variant = variant;
      e.tactic = make(extra_calls_[variant]);
      return e.tactic.get();
    }
  }
  extras_.push_back({robot_id, variant, make(extra_calls_[variant])});
  return extras_.back().tactic.get();
}

void PlayExecutor::run_tactic(tactics::Tactic* tactic, int role_index, const world::World& world,
                              const world::RobotState& robot, RobotOutput& o) {
  if (!tactic) return;
  o.tactic = tactic->name();
  try {
    tactics::Result res = tactic->run(context(world, role_index), robot);
    o.intent = res.intent;
    o.status = res.status;
  } catch (const std::exception& e) {
    o.intent = tactics::Intent{};
    o.status = tactics::Status::kAborted;
    if (tactic_errors_logged_++ < kMaxTacticErrorsLogged)
      log_.error(kLog, "tactic {} on robot {} threw: {}", tactic->name(), robot.id, e.what());
  }
}

void PlayExecutor::run_goalie(const world::World& world, const world::RobotState& robot,
                              const MovePermissions& may, RobotOutput& o) {
  o.job = Job::kGoalie;
  o.held = goalie_held(may, cfg_.goalie_stops_on_neutral_restart);
  if (o.held) {
    o.tactic = goalie_tactic_ ? std::string(goalie_tactic_->name()) : "";
  } else {
    run_tactic(goalie_tactic_.get(), -1, world, robot, o);
  }
}

void PlayExecutor::run_extra(const world::World& world, const world::RobotState& robot,
                             const MovePermissions& may, RobotOutput& o) {
  o.job = Job::kExtra;
  o.held = extra_held(may);
  tactics::Tactic* t = default_tactic(robot.id);
  if (o.held) {
    if (t) o.tactic = t->name();
  } else if (robot.id == opportunist_id_ && opportunist_tactic_) {
    o.opportunist = true;
    run_tactic(opportunist_tactic_.get(), -1, world, robot, o);
    opportunist_busy_ = o.status == tactics::Status::kBusy;
  } else {
    run_tactic(t, -1, world, robot, o);
  }
}

void PlayExecutor::run_role(const world::World& world, const world::RobotState& robot,
                            int role_index, bool held, StepVerdict& verdict, RobotOutput& o) {
  o.job = Job::kRole;
  o.role_index = role_index;
  RoleState& role = roles_[static_cast<std::size_t>(role_index)];
  o.held = held;
  if (held) {
    o.tactic = role.tactic_name;
    role.busy = false;
    return;
  }
  if (robot.id == opportunist_id_ && opportunist_tactic_) {
    o.opportunist = true;
    run_tactic(opportunist_tactic_.get(), role_index, world, robot, o);
    opportunist_busy_ = o.status == tactics::Status::kBusy;
    role.busy = false;
    return;
  }
  if (!role.tactic) {
    run_tactic(default_tactic(robot.id), role_index, world, robot, o);
    return;
  }
  run_tactic(role.tactic.get(), role_index, world, robot, o);
  role.busy = o.status == tactics::Status::kBusy;
  record_step_result(verdict, role_index, role.tactic_name, role.tactic->active(), o.status);
}

void PlayExecutor::run_robot(const world::World& world, const world::RobotState& robot,
                             const MovePermissions& may, int top_role, StepVerdict& verdict,
                             RobotOutput& o) {
  // A fresh output, keeping the slot's string storage.
  std::string tactic = std::move(o.tactic);
  tactic.clear();
  tactic.reserve(kTacticNameReserve);
  o = RobotOutput{};
  o.tactic = std::move(tactic);
  o.robot_id = robot.id;
  if (robot.id == placer_id_ && placement_tactic_) {
    o.job = Job::kPlacer;
    run_tactic(placement_tactic_.get(), -1, world, robot, o);
    return;
  }
  if (std::find(taken_off_.begin(), taken_off_.end(), robot.id) != taken_off_.end()) {
    run_taken_off(world, robot, o);
    return;
  }
  if (robot.id == goalie_id_) {
    run_goalie(world, robot, may, o);
    return;
  }
  const int r = role_of(role_robot_ids_, robot.id);
  if (r < 0) {
    run_extra(world, robot, may, o);
  } else {
    run_role(world, robot, r, role_held(may, r == top_role), verdict, o);
  }
}

void PlayExecutor::run_frame(const world::World& world, std::vector<RobotOutput>& out) {
  const MovePermissions may = move_permissions(world.game);
  prepare_robots(world, may);
  choose_default_variants(world);
  const int top = top_role(role_robot_ids_);

  StepVerdict verdict;
  out.resize(world.us.size());
  for (std::size_t i = 0; i < world.us.size(); ++i)
    run_robot(world, world.us[i], may, top, verdict, out[i]);

  // Forget default tactics of robots that no longer run one.
  std::erase_if(extras_, [&](const ExtraState& e) {
    for (const auto& o : out)
      if (o.robot_id == e.robot_id) return false;
    return true;
  });
  if (play_) {
    if (verdict.abort) {
      pending_end_ = std::move(verdict.abort);
    } else if (verdict.advance_why) {
      advance_sequence(*verdict.advance_why);
    }
  }
}

}  // namespace playmaker::exec
