#include "playmaker/world/referee_state.h"

namespace playmaker::world {

namespace {
constexpr std::string_view kComponent = "world.referee";

LegacyRefereeEvent command(RefereeCommand c) {
  return {LegacyRefereeEvent::Kind::kCommand, c};
}
LegacyRefereeEvent stage(RefereeStage s) {
  LegacyRefereeEvent e;
  e.kind = LegacyRefereeEvent::Kind::kStage;
  e.stage = s;
  return e;
}
LegacyRefereeEvent team_event(LegacyRefereeEvent::Kind kind, TeamColor team) {
  LegacyRefereeEvent e;
  e.kind = kind;
  e.team = team;
  return e;
}
}  // namespace

// The serial referee box's characters (uni-bremen protocol page; RoboJackets Commands.hpp), lower
// case yellow and upper case blue. `z` (timeout end) becomes HALT: the box sends the next command
// itself, and nothing should move until it does.
std::optional<LegacyRefereeEvent> parse_legacy_referee_char(char c) {
  using C = RefereeCommand;
  using K = LegacyRefereeEvent::Kind;
  switch (c) {
    case 'H':
      return command(C::kHalt);
    case 'S':
      return command(C::kStop);
    case ' ':
      return command(C::kNormalStart);
    case 's':
      return command(C::kForceStart);
    case 'k':
      return command(C::kPrepareKickoffYellow);
    case 'K':
      return command(C::kPrepareKickoffBlue);
    case 'p':
      return command(C::kPreparePenaltyYellow);
    case 'P':
      return command(C::kPreparePenaltyBlue);
    case 'f':
      return command(C::kDirectFreeYellow);
    case 'F':
      return command(C::kDirectFreeBlue);
    case 'i':
      return command(C::kIndirectFreeYellow);
    case 'I':
      return command(C::kIndirectFreeBlue);
    case 't':
      return command(C::kTimeoutYellow);
    case 'T':
      return command(C::kTimeoutBlue);
    case 'z':
      return command(C::kHalt);
    case 'g':
      return command(C::kGoalYellow);
    case 'G':
      return command(C::kGoalBlue);
    case '1':
      return stage(RefereeStage::kNormalFirstHalf);
    case 'h':
      return stage(RefereeStage::kNormalHalfTime);
    case '2':
      return stage(RefereeStage::kNormalSecondHalf);
    case 'o':
      return stage(RefereeStage::kExtraFirstHalf);
    case 'O':
      return stage(RefereeStage::kExtraSecondHalf);
    case 'a':
      return stage(RefereeStage::kPenaltyShootout);
    case 'd':
      return team_event(K::kGoalRemoved, TeamColor::kYellow);
    case 'D':
      return team_event(K::kGoalRemoved, TeamColor::kBlue);
    case 'y':
    case 'r':
      return team_event(K::kCard, TeamColor::kYellow);
    case 'Y':
    case 'R':
      return team_event(K::kCard, TeamColor::kBlue);
    case 'c':
      return LegacyRefereeEvent{K::kCancel};
    default:
      return std::nullopt;
  }
}

RefereeState::RefereeState(const RefereeConfig& config, TeamColor our_color, int our_goalie_id,
                           Logger logger)
    : config_(config), our_color_(our_color), logger_(std::move(logger)) {
  state_.our_goalie_id = our_goalie_id;
}

void RefereeState::on_message(const RefereeMessage& m) {
  const int command_wire = static_cast<int>(m.command);
  const int stage_wire = static_cast<int>(m.stage);
  if (command_wire < 0 || command_wire >= kRefereeCommandCount) {
    logger_.warn(kComponent, "ignoring a referee message with unknown command {}", command_wire);
    return;
  }
  if (stage_wire < 0 || stage_wire > static_cast<int>(RefereeStage::kPostGame)) {
    logger_.warn(kComponent, "ignoring a referee message with unknown stage {}", stage_wire);
    return;
  }
  if (m.score_blue < 0 || m.score_yellow < 0) {
    logger_.warn(kComponent, "ignoring a referee message with a negative score ({}, {})",
                 m.score_blue, m.score_yellow);
    return;
  }
  state_.stage = m.stage;
  const bool blue = our_color_ == TeamColor::kBlue;
  state_.our_score = blue ? m.score_blue : m.score_yellow;
  state_.their_score = blue ? m.score_yellow : m.score_blue;
  const int our_goalie = blue ? m.goalie_blue : m.goalie_yellow;
  const int their_goalie = blue ? m.goalie_yellow : m.goalie_blue;
  if (our_goalie >= 0 && our_goalie <= 15) state_.our_goalie_id = our_goalie;
  state_.their_goalie_id = (their_goalie >= 0 && their_goalie <= 15) ? their_goalie : -1;
  if (m.blue_on_positive_half) blue_positive_ = m.blue_on_positive_half;
  const std::optional<int>& our_max = blue ? m.max_allowed_blue : m.max_allowed_yellow;
  state_.our_max_robots = our_max && *our_max >= 0 ? *our_max : -1;

  const bool is_new = !have_message_ || m.command_counter != state_.command_counter;
  have_message_ = true;
  if (is_new) {
    state_.command_counter = m.command_counter;
    logger_.info(kComponent, "{} (counter {})", to_string(m.command), m.command_counter);
    apply_command(m.command, m.t_s, m.designated_position_m);
  } else if (state_.phase == GamePhase::kBallPlacement && m.designated_position_m) {
    state_.placement_target_m = m.designated_position_m;
  }
}

void RefereeState::on_legacy_char(char c, double t_s) {
  const auto event = parse_legacy_referee_char(c);
  if (!event) {
    logger_.warn(kComponent, "ignoring unknown legacy referee character 0x{:02x}",
                 static_cast<unsigned>(static_cast<unsigned char>(c)));
    return;
  }
  using K = LegacyRefereeEvent::Kind;
  switch (event->kind) {
    case K::kCommand: {
      // The legacy UDP box repeats its character several times per second; only a change is a
      // new command. (Two goals of one team always have a kickoff between them, so a repeated
      // goal character is the same goal.)
      if (have_message_ && event->command == state_.last_command) return;
      have_message_ = true;
      ++state_.command_counter;
      if (event->command == RefereeCommand::kGoalBlue ||
          event->command == RefereeCommand::kGoalYellow) {
        const TeamColor scorer =
            event->command == RefereeCommand::kGoalBlue ? TeamColor::kBlue : TeamColor::kYellow;
        (scorer == our_color_ ? state_.our_score : state_.their_score) += 1;
      }
      logger_.info(kComponent, "legacy '{}': {}", c, to_string(event->command));
      apply_command(event->command, t_s, std::nullopt);
      return;
    }
    case K::kStage:
      state_.stage = event->stage;
      logger_.info(kComponent, "legacy '{}': stage {}", c, to_string(event->stage));
      return;
    case K::kGoalRemoved: {
      int& score = event->team == our_color_ ? state_.our_score : state_.their_score;
      if (score > 0) --score;
      return;
    }
    case K::kCard:
    case K::kCancel:
      logger_.info(kComponent, "legacy '{}' noted", c);
      return;
  }
}

void RefereeState::apply_command(RefereeCommand c, double t_s,
                                 const std::optional<Vec2>& placement) {
  using C = RefereeCommand;
  state_.last_command = c;
  command_t_s_ = t_s;
  state_.since_command_s = 0.0;
  auto set = [&](GamePhase phase, Side owner) {
    state_.phase = phase;
    state_.restart_owner = owner;
    state_.ready = false;
    state_.placement_target_m.reset();
    watching_ball_ = false;
  };
  auto watch = [&](double timeout_s) {
    watching_ball_ = true;
    ball_at_ready_m_.reset();
    ready_t_s_ = t_s;
    ready_timeout_s_ = timeout_s;
    state_.ready = true;
  };
  switch (c) {
    case C::kHalt:
      set(GamePhase::kHalt, Side::kNone);
      return;
    case C::kStop:
      set(GamePhase::kStop, Side::kNone);
      return;
    case C::kNormalStart:
      if ((state_.phase == GamePhase::kKickoff || state_.phase == GamePhase::kPenalty) &&
          !state_.ready) {
        watch(config_.ready_timeout_s);
      } else if (state_.phase != GamePhase::kFreeKick) {
        // NORMAL_START without a prepared restart (a legacy box's ' ' after a stop): play on.
        set(GamePhase::kRunning, Side::kNone);
      }
      return;
    case C::kForceStart:
      set(GamePhase::kRunning, Side::kNone);
      return;
    case C::kPrepareKickoffYellow:
    case C::kPrepareKickoffBlue:
      set(GamePhase::kKickoff,
          side_of(c == C::kPrepareKickoffBlue ? TeamColor::kBlue : TeamColor::kYellow));
      return;
    case C::kPreparePenaltyYellow:
    case C::kPreparePenaltyBlue:
      set(GamePhase::kPenalty,
          side_of(c == C::kPreparePenaltyBlue ? TeamColor::kBlue : TeamColor::kYellow));
      return;
    case C::kDirectFreeYellow:
    case C::kDirectFreeBlue:
    case C::kIndirectFreeYellow:
    case C::kIndirectFreeBlue: {
      const bool blue = c == C::kDirectFreeBlue || c == C::kIndirectFreeBlue;
      set(GamePhase::kFreeKick, side_of(blue ? TeamColor::kBlue : TeamColor::kYellow));
      watch(config_.free_kick_timeout_s);
      return;
    }
    case C::kTimeoutYellow:
    case C::kTimeoutBlue:
      set(GamePhase::kTimeout,
          side_of(c == C::kTimeoutBlue ? TeamColor::kBlue : TeamColor::kYellow));
      return;
    case C::kGoalYellow:
    case C::kGoalBlue:
      // Deprecated in the game controller (the score fields say it); the phase is unchanged, the
      // controller follows with STOP and a kickoff.
      return;
    case C::kBallPlacementYellow:
    case C::kBallPlacementBlue:
      set(GamePhase::kBallPlacement,
          side_of(c == C::kBallPlacementBlue ? TeamColor::kBlue : TeamColor::kYellow));
      state_.placement_target_m = placement;
      return;
  }
}

void RefereeState::update(double now_s, const std::optional<Vec2>& ball_m) {
  now_s_ = now_s;
  if (have_message_) state_.since_command_s = std::max(0.0, now_s - command_t_s_);
  if (!watching_ball_) return;
  if (!ball_at_ready_m_ && ball_m) ball_at_ready_m_ = ball_m;
  const bool moved =
      ball_at_ready_m_ && ball_m && (*ball_m - *ball_at_ready_m_).norm() >= config_.ball_moved_m;
  const bool timed_out = now_s - ready_t_s_ >= ready_timeout_s_;
  if (moved || timed_out) {
    logger_.info(kComponent, "restart taken ({}): running", moved ? "ball moved" : "timeout");
    state_.phase = GamePhase::kRunning;
    state_.restart_owner = Side::kNone;
    state_.ready = false;
    watching_ball_ = false;
  }
}

std::string_view to_string(GamePhase p) {
  switch (p) {
    case GamePhase::kHalt:
      return "halt";
    case GamePhase::kStop:
      return "stop";
    case GamePhase::kRunning:
      return "running";
    case GamePhase::kKickoff:
      return "kickoff";
    case GamePhase::kFreeKick:
      return "free kick";
    case GamePhase::kPenalty:
      return "penalty";
    case GamePhase::kBallPlacement:
      return "ball placement";
    case GamePhase::kTimeout:
      return "timeout";
  }
  return "?";
}

}  // namespace playmaker::world
