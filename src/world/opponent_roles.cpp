#include "playmaker/world/opponent_roles.h"

#include <algorithm>
#include <array>
#include <bitset>
#include <limits>

#include "open_angle.h"

namespace playmaker::world {

std::optional<OpponentSelector> find_opponent_selector(std::string_view name) {
  for (const auto& info : kOpponentSelectors)
    if (info.name == name) return info.selector;
  return std::nullopt;
}

std::string_view to_string(OpponentSelector s) {
  for (const auto& info : kOpponentSelectors)
    if (info.selector == s) return info.name;
  return "unknown";
}

namespace {

// The minimum open angle of a pass target for best_pass: 0.2442 rad (14 degrees), CMDragons'
// orole_best_pass.
constexpr double kBestPassMinOpenAngleRad = 0.2442;
// Obstacle radius for the open-angle evaluation: a robot's radius plus the ball's (the ball's
// centre must pass this far from a robot's centre).
constexpr double kShotObstacleRadiusM = 0.09 + 0.0215;
// The opponents already picked, by index into world.them: a fixed set so that a frame's
// assignment allocates nothing. Opponents past the first kMaxOpponents are not candidates (the
// SSL's ids are 0-15).
constexpr std::size_t kMaxOpponents = 64;
using Taken = std::bitset<kMaxOpponents>;

// Index into world.them of their goalie: the referee's goalie id when that robot is tracked,
// else (no referee id) the opponent inside their defense area nearest their goal, as CMDragons'
// World::updateHighLevel found it. -1 when none.
int their_goalie_index(const World& w) {
  const int id = w.game.their_goalie_id;
  if (id >= 0) {
    for (std::size_t i = 0; i < w.them.size(); ++i)
      if (w.them[i].id == id) return static_cast<int>(i);
    return -1;
  }
  const Rect area = w.field.their_defense_area().grown(0.09);
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < w.them.size(); ++i) {
    const Vec2& p = w.them[i].pose.pos_m;
    if (!area.contains(p)) continue;
    const double d = (p - w.field.their_goal_center()).norm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

// Open angle of an opponent's shot at our goal, blocked by our robots (the 2002 code counted only
// our goalie; our field players block shots as well).
double shot_angle(const World& w, const Vec2& from) {
  std::array<Vec2, 16> obstacles;
  std::size_t n = 0;
  for (const auto& r : w.us)
    if (n < obstacles.size()) obstacles[n++] = r.pose.pos_m;
  return open_angle(from, w.field.our_goal_line(), std::span(obstacles.data(), n),
                    kShotObstacleRadiusM)
      .width_rad;
}

// Picks the candidate minimising `cost` (infinite cost = not eligible); -1 when none.
template <typename Cost>
int pick_min(const World& w, const Taken& taken, Cost cost) {
  int best = -1;
  double best_c = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < std::min(w.them.size(), kMaxOpponents); ++i) {
    if (taken[i]) continue;
    const double c = cost(w.them[i]);
    if (c < best_c) {
      best_c = c;
      best = static_cast<int>(i);
    }
  }
  return best;
}

int select(const World& w, OpponentSelector s, const Taken& taken) {
  const Vec2& ball = w.ball.pos_m;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  switch (s) {
    case OpponentSelector::kBestShot:
      return pick_min(w, taken, [&](const RobotState& r) { return -shot_angle(w, r.pose.pos_m); });
    case OpponentSelector::kMostDownfield:
      return pick_min(w, taken, [](const RobotState& r) { return -r.pose.pos_m.x(); });
    case OpponentSelector::kMostUpfield:
      return pick_min(w, taken, [](const RobotState& r) { return r.pose.pos_m.x(); });
    case OpponentSelector::kClosestToBall:
      return pick_min(w, taken, [&](const RobotState& r) { return (r.pose.pos_m - ball).norm(); });
    case OpponentSelector::kClosestToShot: {
      // Nearest the segment from the ball to their goal's centre: the opponent most in the way
      // of our shot (CMDragons orole_closest_to_shot).
      const Segment shot{ball, w.field.their_goal_center()};
      return pick_min(w, taken, [&](const RobotState& r) { return distance(shot, r.pose.pos_m); });
    }
    case OpponentSelector::kBestPass:
      // An opponent with an open shot at our goal wider than 0.2442 rad, nearest the ball: the
      // one a pass would go to (CMDragons orole_best_pass).
      return pick_min(w, taken, [&](const RobotState& r) {
        if (shot_angle(w, r.pose.pos_m) < kBestPassMinOpenAngleRad) return kInf;
        return (r.pose.pos_m - ball).norm();
      });
    case OpponentSelector::kGoalie:
      break;  // handled by the caller
  }
  return -1;
}

}  // namespace

void assign_opponent_roles(const World& w, std::span<const OpponentSelector> selectors,
                           std::vector<int>& out) {
  out.assign(selectors.size(), -1);
  Taken taken;
  int goalie = their_goalie_index(w);
  if (goalie >= static_cast<int>(kMaxOpponents)) goalie = -1;
  for (std::size_t k = 0; k < selectors.size(); ++k) {
    int index = -1;
    if (selectors[k] == OpponentSelector::kGoalie) {
      if (goalie >= 0 && !taken[static_cast<std::size_t>(goalie)]) index = goalie;
    } else {
      // The goalie is hidden from every other selector, whether or not a goalie role took it.
      Taken mask = taken;
      if (goalie >= 0) mask[static_cast<std::size_t>(goalie)] = true;
      index = select(w, selectors[k], mask);
    }
    if (index >= 0) {
      taken[static_cast<std::size_t>(index)] = true;
      out[k] = w.them[static_cast<std::size_t>(index)].id;
    }
  }
}

std::vector<int> assign_opponent_roles(const World& w,
                                       std::span<const OpponentSelector> selectors) {
  std::vector<int> out;
  assign_opponent_roles(w, selectors, out);
  return out;
}

}  // namespace playmaker::world
