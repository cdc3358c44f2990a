#include "playmaker/sim/auto_referee.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace playmaker::sim {
namespace {

// A kickoff or free kick is taken when the ball has moved this far from its spot (the rules'
// 0.05 m).
constexpr double kTakenDistance_m = 0.05;
// A ball this close to its placed spot has not been moved.
constexpr double kPlacedTolerance_m = 0.005;
// A robots' placement succeeds with the ball this near its target (the rules' 0.15 m), nearly
// still, and no robot of the placing team within kPlacementClear_m (the rules' 0.05 m) of it, all
// for kPlacementHold_s (the game controller watches for a moment too).
constexpr double kPlacementTolerance_m = 0.15;
constexpr double kPlacementStillSpeed_mps = 0.1;
constexpr double kPlacementClear_m = 0.05;
constexpr double kPlacementHold_s = 0.5;

RefereeCommand placement_for(TeamColor t) {
  return t == TeamColor::kBlue ? RefereeCommand::kBallPlacementBlue
                               : RefereeCommand::kBallPlacementYellow;
}

RefereeCommand kickoff_for(TeamColor t) {
  return t == TeamColor::kBlue ? RefereeCommand::kPrepareKickoffBlue
                               : RefereeCommand::kPrepareKickoffYellow;
}
RefereeCommand free_kick_for(TeamColor t) {
  return t == TeamColor::kBlue ? RefereeCommand::kDirectFreeBlue
                               : RefereeCommand::kDirectFreeYellow;
}

}  // namespace

AutoReferee::AutoReferee(const RefereeConfig& config, const FieldGeometry& field,
                         double ball_radius_m, double robot_radius_m)
    : config_(config),
      field_(field),
      ball_radius_m_(ball_radius_m),
      robot_radius_m_(robot_radius_m),
      blue_positive_(config.blue_defends_positive_x) {
  state_.blue_on_positive_half = blue_positive_;
  if (!config_.enabled) {
    // No referee: the game is simply on, so that controllers reading the state play.
    state_.stage = RefereeStage::kNormalFirstHalf;
    state_.command = RefereeCommand::kForceStart;
  }
}

bool AutoReferee::defends_positive_x(TeamColor team) const {
  return (team == TeamColor::kBlue) == blue_positive_;
}

bool AutoReferee::in_play() const {
  return phase_ == Phase::kRunning || phase_ == Phase::kKickoffReady || phase_ == Phase::kFreeKick;
}

std::optional<GoalEvent> AutoReferee::observe_ball(double t_s, const Vec2& ball_m, bool over_goal) {
  const double hl = field_.half_length_m();
  if (std::abs(ball_m.x()) < hl - ball_radius_m_) goal_armed_ = true;
  if (!goal_armed_ || over_goal) return std::nullopt;
  // Fully over the line (the whole ball behind it), between the posts and not behind the goal's
  // back wall (where a ball can be when there is a boundary).
  if (std::abs(ball_m.x()) <= hl + ball_radius_m_ ||
      std::abs(ball_m.x()) > hl + field_.goal_depth_m ||
      std::abs(ball_m.y()) >= 0.5 * field_.goal_width_m)
    return std::nullopt;
  goal_armed_ = false;
  const bool positive = ball_m.x() > 0.0;
  // The team that defends the other end scores.
  const TeamColor scorer =
      defends_positive_x(TeamColor::kBlue) == positive ? TeamColor::kYellow : TeamColor::kBlue;
  if (config_.enabled) {
    if (!in_play() || !started_) return std::nullopt;
    (scorer == TeamColor::kBlue ? state_.score_blue : state_.score_yellow) += 1;
    stop_then(t_s, {RestartKind::kKickoff, opponent(scorer), {0.0, 0.0}});
  }
  return GoalEvent{scorer, t_s, positive};
}

void AutoReferee::issue(double t_s, RefereeCommand command, std::optional<Vec2> designated) {
  state_.t_s = t_s;
  state_.command = command;
  ++state_.command_counter;
  state_.designated_position_m = designated;
  outbox_.push_back(state_);
}

void AutoReferee::stop_then(double t_s, const Restart& restart) {
  restart_ = restart;
  // Robots place a free kick's ball after the STOP; everything else is teleported now.
  if (restart_.kind != RestartKind::kFreeKick || config_.placement == PlacementMode::kTeleport)
    restart_.placed = true;
  if (restart_.placed) placement_ = restart.pos_m;
  restart_at_s_ = t_s + config_.stop_s;
  phase_ = Phase::kStopped;
  issue(t_s, RefereeCommand::kStop);
}

Vec2 AutoReferee::neutral_spot(const Vec2& ball_m) const {
  // The four points at a quarter of the field's length and width from the centre lines: away from
  // the goals and the walls, and the nearest keeps the game where it was.
  const double x = 0.25 * field_.length_m, y = 0.25 * field_.width_m;
  const std::array<Vec2, 4> spots{Vec2(x, y), Vec2(x, -y), Vec2(-x, y), Vec2(-x, -y)};
  return *std::min_element(spots.begin(), spots.end(), [&](const Vec2& a, const Vec2& b) {
    return (a - ball_m).squaredNorm() < (b - ball_m).squaredNorm();
  });
}

void AutoReferee::ball_out(double t_s, const Vec2& ball_m) {
  const double hl = field_.half_length_m(), hw = field_.half_width_m();
  const double d = config_.restart_line_distance_m;
  const double sy = ball_m.y() >= 0.0 ? 1.0 : -1.0;
  if (std::abs(ball_m.y()) > hw + ball_radius_m_) {
    // Over a touch line: a free kick for the other team where it left, inside the line.
    const bool positive_half = ball_m.x() > 0.0;
    // Nobody touched it yet: the team whose half it left by takes it.
    const TeamColor defender = defends_positive_x(TeamColor::kBlue) == positive_half
                                   ? TeamColor::kBlue
                                   : TeamColor::kYellow;
    const TeamColor kicker = last_touch_ ? opponent(*last_touch_) : defender;
    const Vec2 spot(std::clamp(ball_m.x(), -hl + d, hl - d), sy * (hw - d));
    stop_then(t_s, {RestartKind::kFreeKick, kicker, spot});
    return;
  }
  // Over a goal line beside the goal: a corner for the attackers when a defender touched it last,
  // else a goal kick for the defenders beside their defense area.
  const double sx = ball_m.x() >= 0.0 ? 1.0 : -1.0;
  const TeamColor defender =
      defends_positive_x(TeamColor::kBlue) == (sx > 0.0) ? TeamColor::kBlue : TeamColor::kYellow;
  if (last_touch_ == defender) {
    stop_then(t_s, {RestartKind::kFreeKick, opponent(defender), {sx * (hl - d), sy * (hw - d)}});
  } else {
    const Vec2 spot(sx * std::max(0.0, hl - field_.defense_depth_m - d),
                    sy * std::min(hw - d, 0.5 * field_.defense_width_m + d));
    stop_then(t_s, {RestartKind::kFreeKick, defender, spot});
  }
}

std::optional<Vec2> AutoReferee::update(double t_s, const BallTruth& ball,
                                        std::span<const RobotTruth> robots) {
  std::optional<Vec2> place = step(t_s, ball, robots);
  if (placement_) {
    place = placement_;
    placement_.reset();
  }
  return place;
}

std::optional<Vec2> AutoReferee::step(double t_s, const BallTruth& ball,
                                      std::span<const RobotTruth> robots) {
  const Vec2& ball_m = ball.pos_m;
  state_.t_s = t_s;
  if (!config_.enabled) return std::nullopt;
  if (!started_) start(t_s, ball_m);
  if (phase_ == Phase::kOver) return std::nullopt;
  if (end_half_when_due(t_s)) return std::nullopt;
  const PhaseStep next =
      phase_ == Phase::kPlacement ? watch_placement(t_s, ball, robots) : advance_phase(t_s, ball_m);
  if (next.frame_done) return next.place;
  if (phase_ != Phase::kRunning && phase_ != Phase::kKickoffReady && phase_ != Phase::kFreeKick)
    return std::nullopt;
  watch_ball(t_s, ball_m, ball.over_goal);
  return std::nullopt;
}

void AutoReferee::start(double t_s, const Vec2& ball_m) {
  started_ = true;
  if (config_.start_with_kickoff) {
    state_.stage = RefereeStage::kNormalFirstHalfPre;
    stop_then(t_s, {RestartKind::kKickoff, config_.first_kickoff, {0.0, 0.0}});
    return;
  }
  state_.stage = RefereeStage::kNormalFirstHalf;
  half_start_s_ = t_s;
  half_started_ = true;
  phase_ = Phase::kRunning;
  progress_anchor_m_ = ball_m;
  progress_anchor_s_ = t_s;
  issue(t_s, RefereeCommand::kForceStart);
}

bool AutoReferee::end_half_when_due(double t_s) {
  const bool first_half = state_.stage == RefereeStage::kNormalFirstHalf;
  if (!half_started_ || !(first_half || state_.stage == RefereeStage::kNormalSecondHalf))
    return false;
  const double left_s = config_.half_length_s - (t_s - half_start_s_);
  state_.stage_time_left_s = std::max(0.0, left_s);
  if (left_s > 0.0) return false;
  half_started_ = false;
  if (first_half) {
    state_.stage = RefereeStage::kNormalHalfTime;
    state_.stage_time_left_s = config_.half_time_break_s;
    phase_ = Phase::kHalfTime;
    restart_at_s_ = t_s + config_.half_time_break_s;
    // The teams change ends (the simulator carries the robots over in the break's STOP).
    if (config_.swap_sides_at_half_time) {
      blue_positive_ = !blue_positive_;
      state_.blue_on_positive_half = blue_positive_;
    }
    issue(t_s, RefereeCommand::kStop);
  } else {
    state_.stage = RefereeStage::kPostGame;
    state_.stage_time_left_s = 0.0;
    phase_ = Phase::kOver;
    issue(t_s, RefereeCommand::kHalt);
  }
  return true;
}

AutoReferee::PhaseStep AutoReferee::advance_phase(double t_s, const Vec2& ball_m) {
  switch (phase_) {
    case Phase::kHalfTime:
      state_.stage_time_left_s = std::max(0.0, restart_at_s_ - t_s);
      if (t_s >= restart_at_s_) {
        state_.stage = RefereeStage::kNormalSecondHalfPre;
        state_.stage_time_left_s = 0.0;
        stop_then(t_s, {RestartKind::kKickoff, opponent(config_.first_kickoff), {0.0, 0.0}});
      }
      return {.frame_done = true, .place = std::nullopt};
    case Phase::kStopped:
      if (t_s < restart_at_s_) return {.frame_done = true, .place = std::nullopt};
      return {.frame_done = true, .place = take_restart(t_s, ball_m)};
    case Phase::kPrepareKickoff:
      if (t_s >= restart_at_s_) {
        begin_half_if_before(t_s);
        phase_ = Phase::kKickoffReady;
        progress_anchor_s_ = t_s;
        issue(t_s, RefereeCommand::kNormalStart);
      }
      return {.frame_done = true, .place = std::nullopt};
    case Phase::kKickoffReady:
    case Phase::kFreeKick:
      if ((ball_m - restart_spot_m_).norm() > kTakenDistance_m) {
        phase_ = Phase::kRunning;
        progress_anchor_m_ = ball_m;
        progress_anchor_s_ = t_s;
      } else if (t_s - progress_anchor_s_ > config_.no_progress_s) {
        // Nobody took the restart: the game goes on from where the ball is.
        phase_ = Phase::kRunning;
        progress_anchor_s_ = t_s;
        issue(t_s, RefereeCommand::kForceStart);
        return {.frame_done = true, .place = std::nullopt};
      }
      return {};
    case Phase::kManual:
    case Phase::kPlacement:  // step() watches it
      return {.frame_done = true, .place = std::nullopt};
    case Phase::kRunning:
    case Phase::kOver:
      return {};
  }
  return {};
}

void AutoReferee::begin_half_if_before(double t_s) {
  // A person may start the second half before the break is over (the ends changed when it began).
  if (state_.stage != RefereeStage::kNormalFirstHalfPre &&
      state_.stage != RefereeStage::kNormalSecondHalfPre &&
      state_.stage != RefereeStage::kNormalHalfTime) {
    return;
  }
  state_.stage = state_.stage == RefereeStage::kNormalFirstHalfPre
                     ? RefereeStage::kNormalFirstHalf
                     : RefereeStage::kNormalSecondHalf;
  half_start_s_ = t_s;
  half_started_ = true;
  state_.stage_time_left_s = config_.half_length_s;
}

bool AutoReferee::command(double t_s, RefereeCommand command, const Vec2& ball_m,
                          std::optional<Vec2> target_m, std::optional<Vec2>* place_m) {
  using C = RefereeCommand;
  place_m->reset();
  if (phase_ == Phase::kOver) return false;
  // The team that kicks a penalty attacks the goal the other team defends.
  const auto penalty_mark = [&](TeamColor kicker) {
    const double side = defends_positive_x(opponent(kicker)) ? 1.0 : -1.0;
    return Vec2(side * (field_.half_length_m() - field_.penalty_mark_distance_m), 0.0);
  };
  std::optional<Vec2> designated;
  Phase next = Phase::kManual;
  switch (command) {
    case C::kHalt:
    case C::kStop:
      break;
    case C::kBallPlacementBlue:
    case C::kBallPlacementYellow:
      if (!target_m) return false;
      designated = target_m;
      break;
    case C::kPrepareKickoffBlue:
    case C::kPrepareKickoffYellow:
      *place_m = Vec2(0.0, 0.0);
      break;
    case C::kPreparePenaltyBlue:
    case C::kPreparePenaltyYellow:
      *place_m =
          penalty_mark(command == C::kPreparePenaltyBlue ? TeamColor::kBlue : TeamColor::kYellow);
      break;
    case C::kNormalStart:
      begin_half_if_before(t_s);
      next = Phase::kKickoffReady;
      break;
    case C::kForceStart:
      begin_half_if_before(t_s);
      next = Phase::kRunning;
      break;
    case C::kDirectFreeBlue:
    case C::kDirectFreeYellow:
    case C::kIndirectFreeBlue:
    case C::kIndirectFreeYellow:
      designated = ball_m;
      next = Phase::kFreeKick;
      break;
    default:
      return false;
  }
  // The person has the whistle from the first frame on: no automatic kickoff after theirs.
  started_ = true;
  placement_.reset();
  phase_ = next;
  // A restart waits for the ball to move from where it is (or is placed) now.
  restart_spot_m_ = place_m->value_or(ball_m);
  progress_anchor_m_ = restart_spot_m_;
  progress_anchor_s_ = t_s;
  issue(t_s, command, designated);
  return true;
}

AutoReferee::PhaseStep AutoReferee::watch_placement(double t_s, const BallTruth& ball,
                                                    std::span<const RobotTruth> robots) {
  const TeamColor team = restart_.team;
  const Vec2& target = restart_.pos_m;
  bool ok = (ball.pos_m - target).norm() <= kPlacementTolerance_m &&
            ball.vel_mps.norm() < kPlacementStillSpeed_mps;
  for (const RobotTruth& r : robots) {
    if (!ok) break;
    const double gap_m = (r.pose.pos_m - ball.pos_m).norm() - robot_radius_m_ - ball_radius_m_;
    if (r.team == team && gap_m < kPlacementClear_m) ok = false;
  }
  TeamPlacementStats& stats =
      team == TeamColor::kBlue ? placement_stats_.blue : placement_stats_.yellow;
  if (!ok) {
    placement_ok_since_s_ = -1.0;
  } else if (placement_ok_since_s_ < 0.0) {
    placement_ok_since_s_ = t_s;
  } else if (t_s - placement_ok_since_s_ >= kPlacementHold_s) {
    const double took_s = t_s - placement_start_s_;
    ++stats.succeeded;
    stats.succeeded_time_sum_s += took_s;
    stats.succeeded_time_max_s = std::max(stats.succeeded_time_max_s, took_s);
    // The free kick, taken from where the ball lies now (it counts as taken 0.05 m from there).
    phase_ = Phase::kFreeKick;
    restart_spot_m_ = ball.pos_m;
    progress_anchor_m_ = ball.pos_m;
    progress_anchor_s_ = t_s;
    last_touch_.reset();
    issue(t_s, free_kick_for(team), target);
    return {.frame_done = true, .place = std::nullopt};
  }
  if (t_s - placement_start_s_ < config_.placement_time_s)
    return {.frame_done = true, .place = std::nullopt};
  // Failed: the ball is moved to the spot, and the other team takes the free kick after a STOP.
  ++stats.failed;
  stop_then(t_s, {RestartKind::kFreeKick, opponent(team), target, /*placed=*/true});
  return {.frame_done = true, .place = std::nullopt};
}

std::optional<Vec2> AutoReferee::take_restart(double t_s, const Vec2& ball_m) {
  if (restart_.kind == RestartKind::kFreeKick && !restart_.placed &&
      (ball_m - restart_.pos_m).norm() > kPlacementTolerance_m) {
    // The free kick's team places the ball first.
    phase_ = Phase::kPlacement;
    placement_start_s_ = t_s;
    placement_ok_since_s_ = -1.0;
    ++(restart_.team == TeamColor::kBlue ? placement_stats_.blue : placement_stats_.yellow).issued;
    issue(t_s, placement_for(restart_.team), restart_.pos_m);
    return std::nullopt;
  }
  restart_spot_m_ = restart_.pos_m;
  progress_anchor_m_ = restart_.pos_m;
  progress_anchor_s_ = t_s;
  last_touch_.reset();
  switch (restart_.kind) {
    case RestartKind::kKickoff:
      phase_ = Phase::kPrepareKickoff;
      restart_at_s_ = t_s + config_.prepare_kickoff_s;
      issue(t_s, kickoff_for(restart_.team));
      break;
    case RestartKind::kFreeKick:
      phase_ = Phase::kFreeKick;
      issue(t_s, free_kick_for(restart_.team), restart_.pos_m);
      break;
    case RestartKind::kForceStart:
      phase_ = Phase::kRunning;
      issue(t_s, RefereeCommand::kForceStart);
      break;
  }
  // Already near enough for the robots' placement: taken from where it lies.
  if (!restart_.placed) {
    restart_spot_m_ = ball_m;
    progress_anchor_m_ = ball_m;
    return std::nullopt;
  }
  // Placed when the STOP began; again only if a robot moved it off the spot meanwhile.
  if ((ball_m - restart_.pos_m).norm() > kPlacedTolerance_m) return restart_.pos_m;
  return std::nullopt;
}

void AutoReferee::watch_ball(double t_s, const Vec2& ball_m, bool over_goal) {
  const double hl = field_.half_length_m(), hw = field_.half_width_m();
  const bool past_touch_line = std::abs(ball_m.y()) > hw + ball_radius_m_;
  // Over the goal is over the goal line.
  const bool past_goal_line = std::abs(ball_m.x()) > hl + ball_radius_m_ &&
                              (over_goal || std::abs(ball_m.y()) >= 0.5 * field_.goal_width_m);
  if (past_touch_line || past_goal_line) {
    ball_out(t_s, ball_m);
    return;
  }
  if (phase_ != Phase::kRunning) return;
  if ((ball_m - progress_anchor_m_).norm() > config_.no_progress_distance_m) {
    progress_anchor_m_ = ball_m;
    progress_anchor_s_ = t_s;
  } else if (t_s - progress_anchor_s_ > config_.no_progress_s) {
    stop_then(t_s,
              {RestartKind::kForceStart, opponent(config_.first_kickoff), neutral_spot(ball_m)});
  }
}

std::vector<RefereeMessage> AutoReferee::take_messages() {
  std::vector<RefereeMessage> out;
  out.swap(outbox_);
  return out;
}

}  // namespace playmaker::sim
