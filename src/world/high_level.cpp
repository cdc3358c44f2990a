#include "playmaker/world/high_level.h"

#include <cmath>
#include <limits>

namespace playmaker::world {

namespace {

double nearest_m(const std::vector<RobotState>& team, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& r : team) best = std::min(best, (r.pose.pos_m - p).norm());
  return best;
}

double follow(double threshold, double value, double band) {
  if (value - band > threshold) return value - band;
  if (value + band < threshold) return value + band;
  return threshold;
}

bool is_restart(GamePhase p) {
  return p == GamePhase::kKickoff || p == GamePhase::kFreeKick || p == GamePhase::kPenalty;
}

}  // namespace

HighLevel update_high_level(const HighLevel& previous, const World& world, double dt_s,
                            const PredicateConfig& c) {
  HighLevel hl = previous;
  dt_s = std::max(0.0, dt_s);
  if (!world.ball.valid) return hl;  // nothing to follow: keep the last state
  const Vec2& ball = world.ball.pos_m;

  // The ball position with a dead band: it moves only once the ball is more than the band away.
  hl.ball_threshold_m = {follow(hl.ball_threshold_m.x(), ball.x(), c.ball_dead_band_m),
                         follow(hl.ball_threshold_m.y(), ball.y(), c.ball_dead_band_m)};

  const double x = hl.ball_threshold_m.x();
  hl.field_position = x > c.side_x_m    ? FieldPosition::kTheirSide
                      : x < -c.side_x_m ? FieldPosition::kOurSide
                                        : FieldPosition::kMidfield;

  // Possession. A team is at the ball within possession_radius_m, and stays so until its nearest
  // robot is farther than the radius plus the hysteresis.
  const double our_d = nearest_m(world.us, ball);
  const double their_d = nearest_m(world.them, ball);
  const double enter = c.possession_radius_m;
  const double leave = c.possession_radius_m + c.possession_hysteresis_m;
  hl.we_at_ball = hl.we_at_ball ? our_d <= leave : our_d <= enter;
  hl.they_at_ball = hl.they_at_ball ? their_d <= leave : their_d <= enter;
  // CMDragons: each team's "alone at the ball" time resets when it leaves the ball, grows while it
  // is there alone, and is held while both are there.
  if (!hl.we_at_ball)
    hl.we_alone_at_ball_s = 0.0;
  else if (!hl.they_at_ball)
    hl.we_alone_at_ball_s += dt_s;
  if (!hl.they_at_ball)
    hl.they_alone_at_ball_s = 0.0;
  else if (!hl.we_at_ball)
    hl.they_alone_at_ball_s += dt_s;
  if (hl.we_alone_at_ball_s > c.our_possession_s && hl.they_alone_at_ball_s < c.their_possession_s)
    hl.possession = Possession::kOurs;
  else if (hl.we_alone_at_ball_s < c.our_possession_s &&
           hl.they_alone_at_ball_s > c.their_possession_s)
    hl.possession = Possession::kTheirs;
  else if (hl.we_alone_at_ball_s == 0.0 && hl.they_alone_at_ball_s == 0.0)
    hl.possession = Possession::kLoose;

  // Situation: updated from the ball while running; Special in any restart, halt, timeout or
  // placement, with possession set from the restart's owner; unchanged during STOP.
  const GamePhase phase = world.game.phase;
  if (phase == GamePhase::kRunning) {
    if (hl.possession == Possession::kTheirs || hl.field_position == FieldPosition::kOurSide)
      hl.situation = Situation::kDefense;
    else if (hl.possession == Possession::kOurs || hl.field_position == FieldPosition::kTheirSide ||
             hl.situation == Situation::kSpecial)
      hl.situation = Situation::kOffense;
  } else if (phase != GamePhase::kStop) {
    hl.situation = Situation::kSpecial;
    if (is_restart(phase)) {
      const Side owner = world.game.restart_owner;
      hl.possession = owner == Side::kUs     ? Possession::kOurs
                      : owner == Side::kThem ? Possession::kTheirs
                                             : Possession::kLoose;
    }
  }
  return hl;
}

}  // namespace playmaker::world
