#include "playmaker/sim/rules_monitor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace playmaker::sim {
namespace {

std::size_t index_of(TeamColor c) {
  return c == TeamColor::kBlue ? 0 : 1;
}

std::optional<TeamColor> kickoff_team(RefereeCommand c) {
  if (c == RefereeCommand::kPrepareKickoffBlue) return TeamColor::kBlue;
  if (c == RefereeCommand::kPrepareKickoffYellow) return TeamColor::kYellow;
  return std::nullopt;
}

std::optional<TeamColor> free_kick_team(RefereeCommand c) {
  switch (c) {
    case RefereeCommand::kDirectFreeBlue:
    case RefereeCommand::kIndirectFreeBlue:
      return TeamColor::kBlue;
    case RefereeCommand::kDirectFreeYellow:
    case RefereeCommand::kIndirectFreeYellow:
      return TeamColor::kYellow;
    default:
      return std::nullopt;
  }
}

std::optional<TeamColor> placing_team(RefereeCommand c) {
  if (c == RefereeCommand::kBallPlacementBlue) return TeamColor::kBlue;
  if (c == RefereeCommand::kBallPlacementYellow) return TeamColor::kYellow;
  return std::nullopt;
}

}  // namespace

std::string_view to_string(Rule rule) {
  switch (rule) {
    case Rule::kOwnDefenseArea:
      return "own_defense_area";
    case Rule::kOpponentDefenseArea:
      return "opponent_defense_area";
    case Rule::kStopSpeed:
      return "stop_speed";
    case Rule::kStopDistance:
      return "stop_distance";
    case Rule::kFreeKickDistance:
      return "free_kick_distance";
    case Rule::kKickoffPosition:
      return "kickoff_position";
    case Rule::kTooManyRobots:
      return "too_many_robots";
    case Rule::kBallSpeed:
      return "ball_speed";
  }
  return "?";
}

std::uint64_t TeamRulesReport::violations() const {
  return std::accumulate(rules.begin(), rules.end(), std::uint64_t{0},
                         [](std::uint64_t n, const RuleCount& c) { return n + c.frames; });
}

std::uint64_t TeamRulesReport::episodes() const {
  return std::accumulate(rules.begin(), rules.end(), std::uint64_t{0},
                         [](std::uint64_t n, const RuleCount& c) { return n + c.episodes; });
}

RulesMonitor::RulesMonitor(const FieldGeometry& field, double robot_radius_m,
                           const RulesConfig& config)
    : field_(field), robot_radius_m_(robot_radius_m), config_(config) {}

void RulesMonitor::set_team(TeamColor color, const RulesTeam& team) {
  teams_[index_of(color)] = team;
}

void RulesMonitor::set_max_allowed(TeamColor color, int robots) {
  max_allowed_[index_of(color)] = robots;
}

bool RulesMonitor::flag(std::size_t team, Rule rule, std::size_t slot) {
  const auto r = static_cast<std::size_t>(rule);
  now_[team][r][slot] = true;
  RuleCount& count = team < 2
                         ? report_.team(team == 0 ? TeamColor::kBlue : TeamColor::kYellow)[rule]
                         : report_.unattributed_ball_speed;
  ++count.frames;
  if (before_[team][r][slot]) return false;
  ++count.episodes;
  return report_.first_episodes.size() < kKeptEpisodes;
}

void RulesMonitor::keep(Rule rule, std::optional<TeamColor> team, int id, double t_s,
                        std::string what) {
  report_.first_episodes.push_back({rule, team, id, t_s, std::move(what)});
}

void RulesMonitor::new_command(const RefereeMessage& referee, const Vec2& ball_m, double t_s) {
  const RefereeCommand c = referee.command;
  Restart next;
  next.stop = c == RefereeCommand::kStop;
  next.free_kick = free_kick_team(c);
  next.placing = placing_team(c);
  next.kickoff = kickoff_team(c);
  // The NORMAL_START of a kickoff: its rules hold until the ball is in play.
  if (c == RefereeCommand::kNormalStart && restart_.kickoff) next.kickoff = restart_.kickoff;
  next.ball_m = ball_m;
  next.since_s = t_s;
  restart_ = next;
  command_ = c;
  command_counter_ = referee.command_counter;
}

void RulesMonitor::observe(const TruthState& truth, const RefereeMessage& referee,
                           std::optional<TeamColor> last_touch) {
  ++report_.frames;
  report_.robot_frames += truth.robots.size();
  const Vec2& ball_m = truth.ball.pos_m;
  if (!seen_ || referee.command != command_ || referee.command_counter != command_counter_)
    new_command(referee, ball_m, truth.t_s);
  seen_ = true;
  if (!restart_.taken && (ball_m - restart_.ball_m).norm() > config_.ball_moved_m)
    restart_.taken = true;
  const double ball_speed = truth.ball.vel_mps.norm();
  report_.max_ball_speed_mps = std::max(report_.max_ball_speed_mps, ball_speed);

  before_ = now_;
  for (auto& team : now_)
    for (auto& rule : team) rule.fill(false);
  // HALT: nobody moves and nothing is judged; the episodes going on end.
  if (referee.command == RefereeCommand::kHalt) return;

  // The game controller's limit after a yellow card (TeamInfo.max_allowed_bots), when it sends one.
  if (referee.max_allowed_blue) set_max_allowed(TeamColor::kBlue, *referee.max_allowed_blue);
  if (referee.max_allowed_yellow) set_max_allowed(TeamColor::kYellow, *referee.max_allowed_yellow);
  const bool blue_positive = referee.blue_on_positive_half.value_or(teams_[0].defends_positive_x);
  std::array<int, 2> on_field{0, 0};
  const Rect walls = field_.walled_area();
  for (const RobotTruth& r : truth.robots) {
    if (walls.contains(r.pose.pos_m)) ++on_field[index_of(r.team)];
    check_robot(r, ball_m, (r.team == TeamColor::kBlue) == blue_positive, truth.t_s);
  }

  for (const TeamColor c : {TeamColor::kBlue, TeamColor::kYellow}) {
    const std::size_t i = index_of(c);
    int allowed = teams_[i].robots;
    if (max_allowed_[i] >= 0)
      allowed = allowed < 0 ? max_allowed_[i] : std::min(allowed, max_allowed_[i]);
    if (allowed >= 0 && on_field[i] > allowed && flag(i, Rule::kTooManyRobots, kTeamSlot)) {
      keep(Rule::kTooManyRobots, c, -1, truth.t_s,
           fmt::format("{:.3f} s: {} has {} robots on the field, {} allowed ({})", truth.t_s,
                       to_string(c), on_field[i], allowed, to_string(referee.command)));
    }
  }

  if (ball_speed > config_.max_ball_speed_mps + config_.ball_speed_tolerance_mps) {
    const std::size_t i = last_touch ? index_of(*last_touch) : 2;
    if (flag(i, Rule::kBallSpeed, kTeamSlot)) {
      keep(Rule::kBallSpeed, last_touch, -1, truth.t_s,
           fmt::format("{:.3f} s: ball at {:.3f} m/s, over {} m/s, last touched by {} ({})",
                       truth.t_s, ball_speed, config_.max_ball_speed_mps,
                       last_touch ? to_string(*last_touch) : std::string_view("nobody"),
                       to_string(referee.command)));
    }
  }
}

void RulesMonitor::check_robot(const RobotTruth& r, const Vec2& ball_m, bool positive, double t_s) {
  if (r.id < 0 || r.id >= static_cast<int>(kTeamSlot)) return;  // not a pattern id
  const std::size_t i = index_of(r.team);
  const auto slot = static_cast<std::size_t>(r.id);
  const Vec2& p = r.pose.pos_m;
  const std::string_view team = to_string(r.team);
  const std::string_view command = to_string(command_);
  auto note = [&](Rule rule, const std::string& what) {
    if (flag(i, rule, slot))
      keep(rule, r.team, r.id, t_s,
           fmt::format("{:.3f} s: {} robot {} at ({:.3f}, {:.3f}) {} ({})", t_s, team, r.id, p.x(),
                       p.y(), what, command));
  };

  // The vision frame's areas: a team that defends +x has its own at +x.
  const Rect own = positive ? field_.their_defense_area() : field_.our_defense_area();
  const Rect other = positive ? field_.our_defense_area() : field_.their_defense_area();
  const double touch_m = robot_radius_m_ + config_.defense_area_margin_m;
  if (r.id != teams_[i].goalie_id && distance(own, p) < touch_m)
    note(Rule::kOwnDefenseArea, "in its own defense area");
  if (distance(other, p) < touch_m) note(Rule::kOpponentDefenseArea, "in the opponent's area");

  const double ball_m_away = (p - ball_m).norm();
  const double near_m = config_.ball_distance_m - config_.ball_distance_tolerance_m;
  const bool after_grace = t_s - restart_.since_s >= config_.stop_grace_s;
  const bool stopped = restart_.stop || (restart_.placing && *restart_.placing != r.team);
  if (stopped && after_grace) {
    const double speed = r.vel_mps.norm();
    if (speed > config_.stop_speed_mps + config_.stop_speed_tolerance_mps)
      note(Rule::kStopSpeed, fmt::format("moves at {:.3f} m/s", speed));
    if (ball_m_away < near_m)
      note(Rule::kStopDistance, fmt::format("{:.3f} m from the ball", ball_m_away));
  }
  if (restart_.free_kick && *restart_.free_kick != r.team && !restart_.taken &&
      ball_m_away < near_m)
    note(Rule::kFreeKickDistance, fmt::format("{:.3f} m from the ball", ball_m_away));

  // Judged from NORMAL_START, when the kick may be taken, until the ball is in play: the
  // preparation is the time the rules give the teams to get there.
  const bool kickoff_prepare = kickoff_team(command_).has_value();
  if (restart_.kickoff && !kickoff_prepare && !restart_.taken) {
    // How far the body reaches into the other half (the own half is x > 0 for a team at +x).
    const double over_m = (positive ? -p.x() : p.x()) + robot_radius_m_;
    const bool defending = *restart_.kickoff != r.team;
    const double circle_m =
        field_.center_circle_radius_m + robot_radius_m_ - config_.kickoff_tolerance_m;
    // The kicker at the ball may reach over the line to kick it (its body touches the ball).
    const bool kicker = !defending && (p - ball_m).norm() < robot_radius_m_ + 0.05;
    if (over_m > config_.kickoff_tolerance_m && !kicker)
      note(Rule::kKickoffPosition, "outside its own half");
    else if (defending && p.norm() < circle_m)
      note(Rule::kKickoffPosition, "in the centre circle");
  }
}

}  // namespace playmaker::sim
