#include "playmaker/world/world_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "playmaker/core/invariant.h"
#include "playmaker/world/high_level.h"

namespace playmaker::world {
namespace {
// Our chip, seen leaving a robot commanded to chip within kChipCommandWindowS: the ball faster
// than kChipMinSpeedMps, within kChipDetectReachM of its front and moving within acos(
// kChipDetectCos) of its heading.
constexpr double kChipCommandWindowS = 0.3;
constexpr double kChipMinSpeedMps = 1.0;
constexpr double kChipDetectReachM = 0.6;
constexpr double kChipDetectCos = 0.9;
// A ball in the air higher than this is on nobody's dribbler.
constexpr double kReachHeightM = 0.03;

constexpr std::string_view kComponent = "world";
constexpr int kBlue = 0;
constexpr int kYellow = 1;

bool finite(const Vec2& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

// Vision frame -> attack frame (DESIGN.md §4): a half turn about the centre when we defend +x.
Vec2 flip_point(const Vec2& p, bool flip) {
  return flip ? Vec2(-p) : p;
}
double flip_angle(double a, bool flip) {
  return flip ? wrap_angle(a + kPi) : a;
}

}  // namespace

WorldModel::WorldModel(const WorldConfig& config, const FieldGeometry& field,
                       const TeamConfig& team, const RobotModel& robot, Logger logger)
    : config_(config),
      field_(field),
      team_(team),
      robot_model_(robot),
      limits_{robot.max_accel_mps2, robot.max_angular_accel_radps2},
      logger_(logger),
      our_color_(team.color),
      referee_(config.referee, team.color, team.goalie_id, logger),
      latest_capture_s_(-std::numeric_limits<double>::infinity()) {
  for (auto& team_tracks : robots_)
    for (auto& t : team_tracks) t.filter = RobotFilter(config_.robot);
  ball_.filter = BallFilter(config_.ball);
  sorted_frames_.reserve(16);
  group_balls_.reserve(32);
  last_world_.field = field_;
  last_world_.our_color = our_color_;
  last_world_.predicate_config = config_.predicates;
  last_world_.game = referee_.state();
}

bool WorldModel::flipped() const {
  if (const auto blue_positive = referee_.blue_on_positive_half())
    return (our_color_ == TeamColor::kBlue) == *blue_positive;
  return team_.defends_positive_x;
}

const World& WorldModel::update(const WorldInput& input) {
  try {
    return update_impl(input);
  } catch (const std::exception& e) {
    logger_.error(kComponent, "update failed, keeping the last world: {}", e.what());
  } catch (...) {
    logger_.error(kComponent, "update failed, keeping the last world");
  }
  return last_world_;
}

const World& WorldModel::update_impl(const WorldInput& in) {
  if (!std::isfinite(in.now_s)) {
    logger_.warn(kComponent, "ignoring an update with a non-finite time");
    return last_world_;
  }
  if (in.last_commands) record_commands(*in.last_commands);
  for (const RefereeMessage& m : in.referee) referee_.on_message(m);
  for (const char c : in.legacy_referee) referee_.on_legacy_char(c, in.now_s);

  // Frames in capture order; one that is too late to use is dropped.
  sorted_frames_.clear();
  for (const DetectionFrame& f : in.frames) {
    if (!std::isfinite(f.t_capture_s)) {
      logger_.warn(kComponent, "camera {}: ignoring a frame with a non-finite capture time",
                   f.camera_id);
      continue;
    }
    if (f.t_capture_s < latest_capture_s_ - config_.tracking.max_out_of_order_s) {
      logger_.debug(kComponent, "camera {}: frame {} is {:.3f} s late, dropped", f.camera_id,
                    f.frame_number, latest_capture_s_ - f.t_capture_s);
      continue;
    }
    sorted_frames_.push_back(&f);
  }
  // Insertion sort: stable, as std::stable_sort, without its temporary buffer (an update
  // allocates nothing), and quick for the few frames an update gets.
  for (std::size_t i = 1; i < sorted_frames_.size(); ++i) {
    const DetectionFrame* f = sorted_frames_[i];
    std::size_t j = i;
    for (; j > 0 && f->t_capture_s < sorted_frames_[j - 1]->t_capture_s; --j)
      sorted_frames_[j] = sorted_frames_[j - 1];
    sorted_frames_[j] = f;
  }
  for (auto& team_tracks : robots_)
    for (auto& t : team_tracks) t.seen_this_update = false;
  ball_.seen_this_update = false;

  // Frames captured together (several cameras) form one observation.
  for (std::size_t i = 0; i < sorted_frames_.size();) {
    std::size_t j = i + 1;
    while (j < sorted_frames_.size() &&
           sorted_frames_[j]->t_capture_s - sorted_frames_[i]->t_capture_s <=
               config_.tracking.merge_window_s)
      ++j;
    const double t_group = std::max(sorted_frames_[j - 1]->t_capture_s, latest_capture_s_);
    process_group(std::span(sorted_frames_.data() + i, j - i), t_group);
    latest_capture_s_ = t_group;
    i = j;
  }
  if (!sorted_frames_.empty()) capture_lag_s_ = std::max(0.0, in.now_s - latest_capture_s_);

  // The time the tracks describe: the newest capture, or, while no frames come, the loop's clock
  // less the usual capture lag (so that tracks age and expire when the camera stops).
  if (std::isfinite(latest_capture_s_))
    t_ref_s_ = std::max(latest_capture_s_, in.now_s - capture_lag_s_);
  else
    t_ref_s_ = in.now_s;
  expire(t_ref_s_);
  track_chip(t_ref_s_);

  World& w = next_;
  predict_into(t_ref_s_ + config_.latency_s, w);

  std::optional<Vec2> ball_vision;
  if (ball_.live) ball_vision = ball_.filter.pos_m();
  referee_.update(in.now_s, ball_vision);
  w.game = referee_.state();
  if (w.game.placement_target_m)
    w.game.placement_target_m = flip_point(*w.game.placement_target_m, flipped());

  const double dt_s = have_world_ ? w.t_s - last_world_.t_s : 0.0;
  w.high_level = update_high_level(last_world_.high_level, w, dt_s, config_.predicates);
  std::swap(last_world_, next_);  // next_ keeps the old world's storage for the next update
  have_world_ = true;
  return last_world_;
}

void WorldModel::record_commands(const TeamCommands& commands) {
  if (commands.team != our_color_) {
    logger_.warn(kComponent, "ignoring commands for the {} team (we are {})",
                 to_string(commands.team), to_string(our_color_));
    return;
  }
  // The commands were made from the previous World, for its time: that is when they take effect.
  double effect_s;
  if (have_world_)
    effect_s = last_world_.t_s;
  else if (std::isfinite(latest_capture_s_))
    effect_s = latest_capture_s_ + config_.latency_s;
  else
    return;
  for (const RobotCommand& c : commands.robots) {
    if (c.id < 0 || c.id >= kMaxIds || !finite(c.vel_robot_mps) ||
        !std::isfinite(c.angular_radps)) {
      logger_.warn(kComponent, "ignoring a malformed command for robot {}", c.id);
      continue;
    }
    if (c.chip && c.kick_speed_mps > 0.0 && robot_model_.max_chip_speed_mps > 0.0)
      chip_commands_[static_cast<std::size_t>(c.id)] = {
          effect_s, std::min(c.kick_speed_mps, robot_model_.max_chip_speed_mps)};
    CommandHistory& h = commands_[static_cast<std::size_t>(c.id)];
    const CommandRecord rec{effect_s, {c.vel_robot_mps, c.angular_radps}};
    if (h.count > 0) {
      CommandRecord& newest =
          h.records[static_cast<std::size_t>((h.head + kCommandHistory - 1) % kCommandHistory)];
      if (effect_s < newest.effect_s) continue;  // out of order: keep what we have
      if (effect_s == newest.effect_s) {
        newest = rec;
        continue;
      }
    }
    h.records[static_cast<std::size_t>(h.head)] = rec;
    h.head = (h.head + 1) % kCommandHistory;
    h.count = std::min(h.count + 1, kCommandHistory);
  }
}

std::optional<MotionTarget> WorldModel::target_at(int id, double t_s) const {
  if (id < 0 || id >= kMaxIds) return std::nullopt;
  const CommandHistory& h = commands_[static_cast<std::size_t>(id)];
  for (int k = 0; k < h.count; ++k) {
    const auto& r =
        h.records[static_cast<std::size_t>((h.head + kCommandHistory - 1 - k) % kCommandHistory)];
    if (r.effect_s <= t_s) {
      if (t_s - r.effect_s > config_.robot.command_hold_s) return std::nullopt;
      return r.target;
    }
  }
  return std::nullopt;
}

double WorldModel::next_command_change(int id, double from_s, double to_s) const {
  double next = to_s;
  if (!PLAYMAKER_INVARIANT(id >= 0 && id < kMaxIds)) return next;  // no change to come
  const CommandHistory& h = commands_[static_cast<std::size_t>(id)];
  for (int k = 0; k < h.count; ++k) {
    const auto& r =
        h.records[static_cast<std::size_t>((h.head + kCommandHistory - 1 - k) % kCommandHistory)];
    if (r.effect_s > from_s) next = std::min(next, r.effect_s);
    const double end = r.effect_s + config_.robot.command_hold_s;
    if (end > from_s) next = std::min(next, end);
    if (r.effect_s <= from_s) break;  // older records cannot change anything after from_s
  }
  return next;
}

void WorldModel::predict_robot(int team, int id, RobotTrack& track, double t_s,
                               bool with_covariance) const {
  if (t_s <= track.t_s) return;
  // Callers walk robots_ by [team][id]; a bad pair would read another robot's commands.
  if (!PLAYMAKER_INVARIANT(team >= 0 && team < 2 && id >= 0 && id < kMaxIds)) return;
  if (team != our_team_index() || commands_[static_cast<std::size_t>(id)].count == 0) {
    track.filter.predict(t_s - track.t_s, std::nullopt, limits_, with_covariance);
    track.t_s = t_s;
    return;
  }
  // Through the commands, piece by piece (each command holds from its effect time).
  double cur = track.t_s;
  while (cur < t_s) {
    const double next = std::max(next_command_change(id, cur, t_s), cur + 1e-6);
    const double end = std::min(next, t_s);
    track.filter.predict(end - cur, target_at(id, cur), limits_, with_covariance);
    cur = end;
  }
  track.t_s = t_s;
}

bool WorldModel::in_dribbler_zone(const Vec2& ball_m, const Pose2& robot) const {
  const Vec2 front = robot.pos_m + (robot_model_.front_distance_m + config_.ball.radius_m) *
                                       unit_vector(robot.theta_rad);
  return (ball_m - front).norm() <= config_.tracking.dribbler_zone_m;
}

void WorldModel::place_held_ball(BallFilter& ball, int team, int id,
                                 const RobotFilter& robot) const {
  if (!PLAYMAKER_INVARIANT(team >= 0 && team < 2 && id >= 0 && id < kMaxIds)) return;
  const Pose2 pose = robot.pose();
  const Vec2 front = pose.pos_m + (robot_model_.front_distance_m + config_.ball.radius_m) *
                                      unit_vector(pose.theta_rad);
  // The ball moves with the robot's front: its centre's velocity plus the turn's.
  const Vec2 vel = robot.vel_mps() + robot.angular_radps() * perp(front - pose.pos_m);
  ball.reset(front, vel, robots_[static_cast<std::size_t>(team)][static_cast<std::size_t>(id)].t_s);
}

// The detections of each robot id in one group of camera frames, merged when they are the same
// robot seen by two cameras, else the one nearer the track.
std::array<std::array<WorldModel::RobotObs, WorldModel::kMaxIds>, 2>
WorldModel::merge_robot_detections(std::span<const DetectionFrame* const> group) const {
  std::array<std::array<RobotObs, kMaxIds>, 2> obs{};
  for (const DetectionFrame* f : group) {
    for (int team = 0; team < 2; ++team) {
      const auto& dets = team == kBlue ? f->robots_blue : f->robots_yellow;
      for (const RobotDetection& d : dets) {
        if (d.id < 0 || d.id >= kMaxIds) {
          if (d.id != -1)
            logger_.debug(kComponent, "camera {}: ignoring robot id {}", f->camera_id, d.id);
          continue;
        }
        if (!finite(d.pos_m) || !std::isfinite(d.orientation_rad)) {
          logger_.warn(kComponent, "camera {}: ignoring a non-finite robot detection",
                       f->camera_id);
          continue;
        }
        RobotObs& o = obs[static_cast<std::size_t>(team)][static_cast<std::size_t>(d.id)];
        const Vec2 h = unit_vector(d.orientation_rad);
        if (o.n == 0) {
          o = {d.pos_m, h, 1};
          continue;
        }
        const Vec2 mean = o.pos_m / o.n;
        if ((d.pos_m - mean).norm() <= config_.tracking.merge_radius_m) {
          o.pos_m += d.pos_m;
          o.heading_sum += h;
          ++o.n;
          continue;
        }
        const RobotTrack& tr =
            robots_[static_cast<std::size_t>(team)][static_cast<std::size_t>(d.id)];
        if (tr.live) {
          const Vec2 pred = tr.filter.pose().pos_m;
          if ((d.pos_m - pred).norm() < (mean - pred).norm()) o = {d.pos_m, h, 1};
        }
      }
    }
  }
  return obs;
}

void WorldModel::process_group(std::span<const DetectionFrame* const> group, double t_s) {
  for (int team = 0; team < 2; ++team)
    for (int id = 0; id < kMaxIds; ++id) {
      RobotTrack& tr = robots_[static_cast<std::size_t>(team)][static_cast<std::size_t>(id)];
      if (tr.live) predict_robot(team, id, tr, t_s, true);
    }
  if (ball_.live && ball_.held_team < 0 && t_s > ball_.t_s) {
    ball_.filter.predict(t_s - ball_.t_s);
    ball_.t_s = t_s;
  }

  const std::array<std::array<RobotObs, kMaxIds>, 2> obs = merge_robot_detections(group);
  for (int team = 0; team < 2; ++team)
    for (int id = 0; id < kMaxIds; ++id) {
      const RobotObs& o = obs[static_cast<std::size_t>(team)][static_cast<std::size_t>(id)];
      if (o.n == 0) continue;
      update_robot(team, id, robots_[static_cast<std::size_t>(team)][static_cast<std::size_t>(id)],
                   o.pos_m / o.n, angle_of(o.heading_sum), o.n, t_s);
    }

  // The ball.
  group_balls_.clear();
  for (const DetectionFrame* f : group)
    for (const BallDetection& b : f->balls) {
      if (!finite(b.pos_m) || !std::isfinite(b.confidence)) {
        logger_.warn(kComponent, "camera {}: ignoring a non-finite ball detection", f->camera_id);
        continue;
      }
      group_balls_.push_back(&b);
    }
  if (!group_balls_.empty()) {
    update_ball(group_balls_, t_s);
    return;
  }
  // Not seen: if it was on a dribbler, it is still there.
  if (!ball_.live) return;
  if (ball_.held_team < 0 && ball_.near_team >= 0 &&
      robots_[static_cast<std::size_t>(ball_.near_team)][static_cast<std::size_t>(ball_.near_id)]
          .live) {
    ball_.held_team = ball_.near_team;
    ball_.held_id = ball_.near_id;
  }
  if (ball_.held_team >= 0) {
    const RobotTrack& holder =
        robots_[static_cast<std::size_t>(ball_.held_team)][static_cast<std::size_t>(ball_.held_id)];
    if (holder.live) {
      place_held_ball(ball_.filter, ball_.held_team, ball_.held_id, holder.filter);
      ball_.t_s = holder.t_s;
    } else {
      ball_.held_team = ball_.held_id = -1;
    }
  }
}

void WorldModel::update_robot(int team, int id, RobotTrack& tr, const Vec2& pos_m, double theta_rad,
                              double weight, double t_s) {
  if (!tr.live) {
    tr.filter = RobotFilter(config_.robot);
    tr.filter.reset(pos_m, theta_rad);
    tr.live = true;
    tr.t_s = t_s;
    tr.last_seen_s = t_s;
    tr.seen_this_update = true;
    tr.outlier = {};
    logger_.debug(kComponent, "{} robot {} tracked", team == kBlue ? "blue" : "yellow", id);
    return;
  }
  const double since_s = std::max(0.0, t_s - tr.last_seen_s);
  const double gate_m = config_.tracking.robot_gate_m + robot_model_.max_speed_mps * since_s;
  if ((pos_m - tr.filter.pose().pos_m).norm() > gate_m) {
    // An outlier (a misread pattern, a reflection) unless it persists in one place: then the
    // robot really is there (moved by hand, or our track went wrong).
    Outlier& o = tr.outlier;
    const double reach_m =
        config_.tracking.outlier_cluster_m + robot_model_.max_speed_mps * (t_s - o.t_s);
    o.count = (o.count > 0 && (pos_m - o.pos_m).norm() <= reach_m) ? o.count + 1 : 1;
    o.pos_m = pos_m;
    o.t_s = t_s;
    if (o.count >= config_.tracking.outlier_persist_frames) {
      logger_.info(kComponent, "{} robot {} re-acquired {:.2f} m from its track",
                   team == kBlue ? "blue" : "yellow", id, (pos_m - tr.filter.pose().pos_m).norm());
      tr.filter.reset(pos_m, theta_rad);
      tr.t_s = t_s;
      tr.last_seen_s = t_s;
      tr.seen_this_update = true;
      o = {};
    }
    return;
  }
  tr.filter.update(pos_m, theta_rad, weight);
  tr.last_seen_s = t_s;
  tr.seen_this_update = true;
  tr.outlier.count = 0;
}

void WorldModel::update_ball(std::span<const BallDetection* const> balls, double t_s) {
  // The detection to use: nearest the track, or the most confident when there is none.
  const BallDetection* anchor = balls.front();
  if (ball_.live) {
    const Vec2 pred = ball_.filter.pos_m();
    for (const BallDetection* b : balls)
      if ((b->pos_m - pred).norm() < (anchor->pos_m - pred).norm()) anchor = b;
  } else {
    for (const BallDetection* b : balls)
      if (b->confidence > anchor->confidence) anchor = b;
  }
  Vec2 sum{0.0, 0.0};
  int n = 0;
  for (const BallDetection* b : balls)
    if ((b->pos_m - anchor->pos_m).norm() <= config_.tracking.merge_radius_m) {
      sum += b->pos_m;
      ++n;
    }
  const Vec2 z = sum / n;

  auto accept_new = [&](const Vec2& p) {
    ball_.filter = BallFilter(config_.ball);
    ball_.filter.reset(p, t_s);
    ball_.live = true;
    ball_.t_s = t_s;
    ball_.last_seen_s = t_s;
    ball_.seen_this_update = true;
    ball_.outlier = {};
    ball_.held_team = ball_.held_id = -1;
  };

  if (!ball_.live) {
    accept_new(z);
  } else {
    if (ball_.held_team >= 0 && t_s > ball_.t_s) {
      ball_.filter.predict(t_s - ball_.t_s);
      ball_.t_s = t_s;
    }
    const double since_s = std::max(0.0, t_s - ball_.last_seen_s);
    const double gate_m =
        config_.tracking.ball_gate_m + config_.tracking.max_ball_speed_mps * since_s;
    if ((z - ball_.filter.pos_m()).norm() > gate_m) {
      Outlier& o = ball_.outlier;
      const double reach_m =
          config_.tracking.outlier_cluster_m + config_.tracking.max_ball_speed_mps * (t_s - o.t_s);
      o.count = (o.count > 0 && (z - o.pos_m).norm() <= reach_m) ? o.count + 1 : 1;
      o.pos_m = z;
      o.t_s = t_s;
      if (o.count < config_.tracking.outlier_persist_frames) return;
      logger_.info(kComponent, "ball re-acquired {:.2f} m from its track",
                   (z - ball_.filter.pos_m()).norm());
      accept_new(z);
    } else {
      ball_.filter.update(z, t_s, n);
      ball_.last_seen_s = t_s;
      ball_.seen_this_update = true;
      ball_.outlier.count = 0;
      ball_.held_team = ball_.held_id = -1;
    }
  }

  // Which robot's dribbler it is on, if any (for when the camera loses it next).
  ball_.near_team = ball_.near_id = -1;
  double best = std::numeric_limits<double>::infinity();
  const Vec2 b = ball_.filter.pos_m();
  for (int team = 0; team < 2; ++team)
    for (int id = 0; id < kMaxIds; ++id) {
      const RobotTrack& tr = robots_[static_cast<std::size_t>(team)][static_cast<std::size_t>(id)];
      if (!tr.live) continue;
      const Pose2 pose = tr.filter.pose();
      if (!in_dribbler_zone(b, pose)) continue;
      const double d = (b - pose.pos_m).norm();
      if (d < best) {
        best = d;
        ball_.near_team = team;
        ball_.near_id = id;
      }
    }
}

void WorldModel::track_chip(double t_s) {
  if (robot_model_.max_chip_speed_mps <= 0.0) return;
  if (flight_.active) {
    if (!ball_.live || ball_.held_team >= 0 || t_s >= flight_.landing_s()) flight_.active = false;
    return;
  }
  if (!ball_.live || ball_.held_team >= 0) return;
  const Vec2 ball = ball_.filter.pos_m(), vel = ball_.filter.vel_mps();
  const double speed = vel.norm();
  if (speed < kChipMinSpeedMps) return;
  const int ours = our_team_index();
  for (int id = 0; id < kMaxIds; ++id) {
    ChipCommand& c = chip_commands_[static_cast<std::size_t>(id)];
    if (t_s - c.t_s > kChipCommandWindowS) continue;
    const RobotTrack& tr = robots_[static_cast<std::size_t>(ours)][static_cast<std::size_t>(id)];
    if (!tr.live) continue;
    const Pose2 pose = tr.filter.pose();
    const Vec2 dir = unit_vector(pose.theta_rad);
    const Vec2 front = pose.pos_m + (robot_model_.front_distance_m + config_.ball.radius_m) * dir;
    const double along_m = (ball - front).dot(dir);
    // Just left this robot's front, along its heading.
    if (along_m < 0.0 || (ball - front).norm() > kChipDetectReachM ||
        vel.dot(dir) < kChipDetectCos * speed)
      continue;
    const double a = chip_angle_rad(robot_model_);
    flight_ = {.active = true,
               .start_m = front,
               .dir = dir,
               .along_mps = c.speed_mps * std::cos(a),
               .up_mps = c.speed_mps * std::sin(a),
               .t0_s = 0.0};
    flight_.t0_s = t_s - along_m / flight_.along_mps;
    c.t_s = -1e9;  // one flight per command
    logger_.debug(kComponent, "robot {} chipped at {:.1f} m/s", id, c.speed_mps);
    return;
  }
}

void WorldModel::expire(double t_ref_s) {
  for (int team = 0; team < 2; ++team)
    for (int id = 0; id < kMaxIds; ++id) {
      RobotTrack& tr = robots_[static_cast<std::size_t>(team)][static_cast<std::size_t>(id)];
      if (tr.live && t_ref_s - tr.last_seen_s > config_.tracking.robot_expiry_s) {
        tr.live = false;
        logger_.debug(kComponent, "{} robot {} lost", team == kBlue ? "blue" : "yellow", id);
      }
    }
  if (!ball_.live) return;
  if (ball_.held_team >= 0 &&
      !robots_[static_cast<std::size_t>(ball_.held_team)][static_cast<std::size_t>(ball_.held_id)]
           .live)
    ball_.held_team = ball_.held_id = -1;
  if (ball_.held_team < 0 && t_ref_s - ball_.last_seen_s > config_.tracking.ball_expiry_s) {
    ball_.live = false;
    ball_.near_team = ball_.near_id = -1;
    logger_.debug(kComponent, "ball lost");
  }
}

World WorldModel::predict(double t_s) const {
  World w;
  predict_into(t_s, w);
  return w;
}

void WorldModel::predict_into(double t_s, World& w) const {
  // A fresh World, keeping the storage of its robot lists.
  std::vector<RobotState> us = std::move(w.us), them = std::move(w.them);
  us.clear();
  them.clear();
  w = World{};
  w.us = std::move(us);
  w.them = std::move(them);
  w.t_s = t_s;
  w.field = field_;
  w.our_color = our_color_;
  w.predicate_config = config_.predicates;
  w.game = last_world_.game;
  w.high_level = last_world_.high_level;
  const bool flip = flipped();
  const int ours = our_team_index();
  w.us.reserve(team_.robot_ids.size());
  w.them.reserve(kMaxIds);

  for (int team = 0; team < 2; ++team)
    for (int id = 0; id < kMaxIds; ++id) {
      const RobotTrack& src = robots_[static_cast<std::size_t>(team)][static_cast<std::size_t>(id)];
      if (!src.live) continue;
      RobotTrack tr = src;
      predict_robot(team, id, tr, t_s, false);
      const Pose2 pose = tr.filter.pose();
      if (team == ours &&
          std::find(team_.robot_ids.begin(), team_.robot_ids.end(), id) == team_.robot_ids.end())
        continue;
      RobotState r;
      r.id = id;
      r.pose = {flip_point(pose.pos_m, flip), flip_angle(pose.theta_rad, flip)};
      r.vel_mps = flip_point(tr.filter.vel_mps(), flip);
      r.angular_radps = tr.filter.angular_radps();
      r.visible = src.seen_this_update;
      r.age_s = std::max(0.0, t_ref_s_ - src.last_seen_s);
      (team == ours ? w.us : w.them).push_back(r);
      if (ball_.live && ball_.held_team == team && ball_.held_id == id) {
        BallFilter held = ball_.filter;
        place_held_ball(held, team, id, tr.filter);
        w.ball.pos_m = flip_point(held.pos_m(), flip);
        w.ball.vel_mps = flip_point(held.vel_mps(), flip);
      }
    }

  if (ball_.live) {
    w.ball.valid = true;
    w.ball.visible = ball_.seen_this_update;
    w.ball.age_s = std::max(0.0, t_ref_s_ - ball_.last_seen_s);
    if (ball_.held_team >= 0) {
      if (ball_.held_team == ours) w.ball.held_by_our_id = ball_.held_id;
    } else {
      BallFilter b = ball_.filter;
      b.predict(t_s - ball_.t_s, false);
      w.ball.pos_m = flip_point(b.pos_m(), flip);
      w.ball.vel_mps = flip_point(b.vel_mps(), flip);
    }
    const double tau = t_s - flight_.t0_s;
    if (flight_.active && ball_.held_team < 0 && tau >= 0.0 && t_s < flight_.landing_s()) {
      // The camera puts a ball in the air off its ground track: our own chip's is predicted.
      const double land_tau = flight_.landing_s() - flight_.t0_s;
      w.ball.pos_m = flip_point(flight_.start_m + flight_.dir * (flight_.along_mps * tau), flip);
      w.ball.vel_mps = flip_point(flight_.dir * flight_.along_mps, flip);
      w.ball.height_m = std::max(0.0, tau * (flight_.up_mps - 0.5 * kGravity_mps2 * tau));
      w.ball.chip_landing_m =
          flip_point(flight_.start_m + flight_.dir * (flight_.along_mps * land_tau), flip);
      w.ball.chip_landing_t_s = flight_.landing_s();
    }
    for (auto* team : {&w.us, &w.them})
      for (RobotState& r : *team)
        r.has_ball = w.ball.height_m <= kReachHeightM && in_dribbler_zone(w.ball.pos_m, r.pose);
  }
}

}  // namespace playmaker::world
