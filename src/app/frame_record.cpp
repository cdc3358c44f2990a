#include "frame_record.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "playmaker/core/geometry.h"
#include "playmaker/world/predicates.h"
#include "playmaker_frame.pb.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/wire_format_lite.h>

namespace playmaker::app {
namespace {

namespace pb = playmaker::log;

// Metres (or m/s, rad, rad/s) to the record's thousandths (or hundredths), saturated.
std::int32_t scaled(double v, double scale) {
  const double x = std::round(v * scale);
  if (!(x > -2e9)) return -2'000'000'000;  // also NaN
  if (x > 2e9) return 2'000'000'000;
  return static_cast<std::int32_t>(x);
}

std::int32_t centi(double v) {
  return scaled(v, 100.0);
}

// A velocity in cm/s (or a position in cm).
void set_cm(pb::Point* p, const Vec2& v) {
  if (const std::int32_t x = centi(v.x()); x != 0) p->set_x(x);
  if (const std::int32_t y = centi(v.y()); y != 0) p->set_y(y);
}

Vec2 from_cm(const pb::Point& p) {
  return {1e-2 * p.x(), 1e-2 * p.y()};
}

RecordPoint to_units(const Vec2& v, double scale) {
  return {scaled(v.x(), scale), scaled(v.y(), scale)};
}

void set_units(pb::Point* p, std::int32_t x, std::int32_t y) {
  if (x != 0) p->set_x(x);
  if (y != 0) p->set_y(y);
}

// `now` into message `m`: into its absolute field the first time, else as the change since
// `last` into its delta field, nothing when unchanged. `last` follows.
template <typename Message>
void put_point(Message& m, pb::Point* (Message::*absolute)(), pb::Point* (Message::*delta)(),
               const RecordPoint& now, std::optional<RecordPoint>& last) {
  if (!last) {
    set_units((m.*absolute)(), now.x, now.y);
  } else if (now != *last) {
    set_units((m.*delta)(), now.x - last->x, now.y - last->y);
  }
  last = now;
}

// The inverse: the point a record's absolute or delta field (or neither: unchanged) gives.
RecordPoint get_point(bool has_absolute, const pb::Point& absolute, bool has_delta,
                      const pb::Point& delta, std::optional<RecordPoint>& last) {
  if (has_absolute || !last) {
    last = RecordPoint{absolute.x(), absolute.y()};
  } else if (has_delta) {
    last = RecordPoint{last->x + delta.x(), last->y + delta.y()};
  }
  return *last;
}

// A record's mm position in its whole cm (where a path starts), the same on both sides.
RecordPoint cm_of(const RecordPoint& mm) {
  return {static_cast<std::int32_t>(std::lround(mm.x / 10.0)),
          static_cast<std::int32_t>(std::lround(mm.y / 10.0))};
}

// The planned path as a drawing needs it: the planner's dense, smoothed path (up to 32 points,
// most of them a few cm apart) cut to the points a polyline through which stays within
// kPathToleranceM of it (Ramer-Douglas-Peucker), which keeps a 10-minute log under 15 MB gzipped.
constexpr double kPathToleranceM = 0.02;

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Marks in `keep` the points of path[first..last] that the simplified polyline goes through.
void simplify(const std::vector<Vec2>& path, std::size_t first, std::size_t last,
              std::vector<bool>& keep) {
  if (last <= first + 1) return;
  double worst = 0.0;
  std::size_t at = first;
  for (std::size_t i = first + 1; i < last; ++i) {
    const double d = distance_to_segment(path[i], path[first], path[last]);
    if (d > worst) {
      worst = d;
      at = i;
    }
  }
  if (worst <= kPathToleranceM) return;
  keep[at] = true;
  simplify(path, first, at, keep);
  simplify(path, at, last, keep);
}

// The path in cm, each point relative to the one before (the first to the robot), so that the
// numbers stay small. Deltas of the rounded points: no error accumulates along the path.
void set_path(pb::RobotFrame* rf, const Vec2& from, const RecordPoint& from_mm,
              const std::vector<Vec2>& path) {
  if (path.empty()) return;
  // Scratch kept from record to record (encoding allocates nothing it does not hand over).
  thread_local std::vector<Vec2> points;
  thread_local std::vector<bool> keep;
  points.clear();
  points.push_back(from);
  points.insert(points.end(), path.begin(), path.end());
  keep.assign(points.size(), false);
  keep.back() = true;
  simplify(points, 0, points.size() - 1, keep);
  auto [px, py] = cm_of(from_mm);
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!keep[i]) continue;
    const std::int32_t x = centi(points[i].x()), y = centi(points[i].y());
    rf->add_path_cm(x - px);
    rf->add_path_cm(y - py);
    px = x;
    py = y;
  }
}

void record_robot(pb::RobotFrame* rf, const world::RobotState& r, const TickTrace& trace,
                  const TeamCommands& commands, std::map<int, RecordedRobotState>& robots,
                  bool first) {
  rf->set_id(r.id);
  auto [it, inserted] = robots.try_emplace(r.id);
  RecordedRobotState& last = it->second;
  if (first) last = {};
  const bool fresh = first || inserted;
  const bool had_pose = last.pos_mm.has_value();
  const RecordPoint pos_mm = to_units(r.pose.pos_m, 1000.0);
  put_point(*rf, &pb::RobotFrame::mutable_pos, &pb::RobotFrame::mutable_pos_delta, pos_mm,
            last.pos_mm);
  const std::int32_t theta = centi(r.pose.theta_rad);
  if (!had_pose) {
    rf->set_theta_crad(theta);
  } else if (theta != last.theta_crad) {
    rf->set_theta_delta_crad(theta - last.theta_crad);
  }
  last.theta_crad = theta;
  set_cm(rf->mutable_vel_cmps(), r.vel_mps);
  if (!r.visible) rf->set_unseen(true);
  std::string_view tactic;
  Vec2 target{0.0, 0.0};
  for (const RobotTrace& t : trace.robots) {
    if (t.id != r.id) continue;
    if (t.role_index >= 0) rf->set_role_index(t.role_index);
    tactic = t.tactic;
    target = t.intent.target.pos_m;
    set_path(rf, r.pose.pos_m, pos_mm, t.path_m);
  }
  if (fresh || last.tactic != tactic) {
    last.tactic = tactic;
    rf->set_tactic(last.tactic);
  }
  const RecordPoint t = to_units(target, 100.0);
  if (fresh || last.target_cm != t) {
    set_units(rf->mutable_target_cm(), t.x, t.y);
    last.target_cm = t;
  }
  for (const RobotCommand& c : commands.robots) {
    if (c.id != r.id) continue;
    if (const auto v = centi(c.vel_robot_mps.x()); v != 0) rf->set_cmd_vx_cmps(v);
    if (const auto v = centi(c.vel_robot_mps.y()); v != 0) rf->set_cmd_vy_cmps(v);
    if (const auto v = centi(c.angular_radps); v != 0) rf->set_cmd_w_cradps(v);
    if (const auto v = centi(c.kick_speed_mps); v != 0) rf->set_kick_cmps(v);
    if (const auto v = static_cast<std::int32_t>(std::lround(100.0 * c.dribbler)); v != 0)
      rf->set_dribbler_percent(v);
    if (c.halt) rf->set_halt(true);
  }
}

void set_stats(pb::PlayStats* out, const exec::PlayStats& s) {
  out->set_play(s.name);
  if (s.selections != 0) out->set_selections(s.selections);
  if (s.succeeded != 0) out->set_succeeded(s.succeeded);
  if (s.completed != 0) out->set_completed(s.completed);
  if (s.aborted != 0) out->set_aborted(s.aborted);
  if (s.failed != 0) out->set_failed(s.failed);
  if (s.uncredited != 0) out->set_uncredited(s.uncredited);
  if (s.shots_on_target != 0) out->set_shots_on_target(s.shots_on_target);
  if (s.floored != 0) out->set_floored(s.floored);
  out->set_weight(s.weight);
}

exec::PlayStats stats_from(const pb::PlayStats& s) {
  return {.name = s.play(),
          .selections = s.selections(),
          .succeeded = s.succeeded(),
          .completed = s.completed(),
          .aborted = s.aborted(),
          .failed = s.failed(),
          .uncredited = s.uncredited(),
          .shots_on_target = s.shots_on_target(),
          .floored = s.floored(),
          .weight = s.weight()};
}

// A string field written only when it changed: `state` follows it.
void set_on_change(bool first, std::string& state, std::string_view now,
                   std::string* (pb::TeamFrame::*mutable_field)(), pb::TeamFrame& f) {
  if (!first && state == now) return;
  state = now;
  *(f.*mutable_field)() = state;
}

void robot_from(const pb::RobotFrame& rf, std::map<int, RecordedRobotState>& robots,
                RecordedRobot& r) {
  r.id = rf.id();
  RecordedRobotState& last = robots[r.id];
  const bool had_pose = last.pos_mm.has_value();
  const RecordPoint pos =
      get_point(rf.has_pos(), rf.pos(), rf.has_pos_delta(), rf.pos_delta(), last.pos_mm);
  r.pos_m = {1e-3 * pos.x, 1e-3 * pos.y};
  if (rf.has_theta_crad() || !had_pose) {
    last.theta_crad = rf.theta_crad();
  } else {
    last.theta_crad += rf.theta_delta_crad();
  }
  r.theta_rad = 1e-2 * last.theta_crad;
  r.vel_mps = from_cm(rf.vel_cmps());
  r.seen = !rf.unseen();
  r.role_index = rf.has_role_index() ? rf.role_index() : -1;
  if (rf.has_tactic()) last.tactic = rf.tactic();
  r.tactic = last.tactic;
  if (rf.has_target_cm()) last.target_cm = RecordPoint{rf.target_cm().x(), rf.target_cm().y()};
  r.target_m =
      last.target_cm ? Vec2(1e-2 * last.target_cm->x, 1e-2 * last.target_cm->y) : Vec2(0.0, 0.0);
  auto [x, y] = cm_of(pos);
  r.path_m.clear();
  for (int i = 0; i + 1 < rf.path_cm_size(); i += 2) {
    x += rf.path_cm(i);
    y += rf.path_cm(i + 1);
    r.path_m.emplace_back(1e-2 * x, 1e-2 * y);
  }
  r.cmd_vel_mps = {1e-2 * rf.cmd_vx_cmps(), 1e-2 * rf.cmd_vy_cmps()};
  r.cmd_angular_radps = 1e-2 * rf.cmd_w_cradps();
  r.kick_mps = 1e-2 * rf.kick_cmps();
  r.dribbler = 1e-2 * rf.dribbler_percent();
  r.halt = rf.halt();
}

}  // namespace

double RecordedFrame::angle_to_vision(double a) const {
  return defends_positive_x ? wrap_angle(a + kPi) : a;
}

FrameRecordEncoder::FrameRecordEncoder() : message_(std::make_unique<pb::TeamFrame>()) {}
FrameRecordEncoder::~FrameRecordEncoder() = default;
FrameRecordEncoder::FrameRecordEncoder(FrameRecordEncoder&&) noexcept = default;
FrameRecordEncoder& FrameRecordEncoder::operator=(FrameRecordEncoder&&) noexcept = default;

void FrameSnapshot::take(const Controller& controller, const TeamCommands& sent, double now,
                         double tick, std::span<const RefereeMessage> referee) {
  world = controller.world();
  trace = controller.trace();
  commands = sent;
  flipped = controller.flipped();
  now_s = now;
  tick_s = tick;
  referee_t_s.clear();
  for (const RefereeMessage& m : referee) referee_t_s.push_back(m.t_s);
  const AppConfig& config = controller.config();
  seed = controller.seed();
  robot_ids = config.team.robot_ids;
  goalie_id = config.team.goalie_id;
  team_defends_positive_x = config.team.defends_positive_x;
  world_latency_s = config.world.latency_s;
  const exec::Strategy& strategy = controller.strategy();
  if (strategy.stats_version() != stats_version || stats.empty()) {
    stats_version = strategy.stats_version();
    stats = strategy.stats();
  }
}

std::string FrameRecordEncoder::encode(const Controller& controller, const TeamCommands& commands,
                                       double now_s, double tick_s,
                                       std::span<const RefereeMessage> referee) {
  if (!snapshot_) snapshot_ = std::make_unique<FrameSnapshot>();
  snapshot_->take(controller, commands, now_s, tick_s, referee);
  return encode(*snapshot_);
}

std::string FrameRecordEncoder::encode(const FrameSnapshot& s) {
  const world::World& w = s.world;
  const TickTrace& trace = s.trace;
  const TeamCommands& commands = s.commands;
  const double now_s = s.now_s;
  const double tick_s = s.tick_s;
  pb::TeamFrame& f = *message_;  // cleared and refilled: its sub-messages are kept
  f.Clear();
  // A key record (the first, then one a kKeyRecordPeriodS) has everything: a reader may start
  // at any key record, which is how `playmaker render --at` seeks far into a log.
  // (Also when the loop's clock went back, as in a replay started over.)
  const bool key = first_ || now_s >= next_key_s_ || now_s < next_key_s_ - 2.0 * kKeyRecordPeriodS;
  if (key) next_key_s_ = now_s + kKeyRecordPeriodS;
  f.set_team(std::string(to_string(w.our_color)));
  const auto now_bits = std::bit_cast<std::uint64_t>(now_s);
  if (key) {
    f.set_now_s(now_s);
  } else {
    f.set_now_bits_delta(static_cast<std::int64_t>(now_bits - now_bits_));
  }
  now_bits_ = now_bits;
  if (const auto lag =
          static_cast<std::int32_t>(std::llround(std::clamp(now_s - w.t_s, -1e3, 1e3) * 1e6));
      lag != 0)
    f.set_world_lag_us(lag);
  f.set_tick_10us(static_cast<std::int32_t>(std::lround(std::min(tick_s, 1000.0) * 1e5)));
  for (const double t : s.referee_t_s) f.add_referee_t_s(t);
  set_on_change(key, phase_, world::to_string(w.game.phase), &pb::TeamFrame::mutable_game_phase, f);
  if (w.game.our_score != 0) f.set_our_score(w.game.our_score);
  if (w.game.their_score != 0) f.set_their_score(w.game.their_score);
  std::uint32_t holds = 0;
  for (std::size_t i = 0; i < world::kPredicates.size() && i < 32; ++i) {
    const world::PredicateInfo& p = world::kPredicates[i];
    if (p.arg == world::PredicateArg::kNone && world::evaluate(p.predicate, w)) holds |= 1u << i;
  }
  f.set_predicates(holds);
  set_on_change(key, play_, trace.play, &pb::TeamFrame::mutable_play, f);
  if (trace.step != 0) f.set_step(trace.step);
  if (trace.vision_stale) f.set_vision_stale(true);
  if (s.flipped) f.set_defends_positive_x(true);
  if (key) {
    ball_mm_.reset();
    them_cm_.clear();
  }
  if (w.ball.valid) {
    put_point(f, &pb::TeamFrame::mutable_ball, &pb::TeamFrame::mutable_ball_delta,
              to_units(w.ball.pos_m, 1000.0), ball_mm_);
    set_cm(f.mutable_ball_vel_cmps(), w.ball.vel_mps);
  } else {
    f.set_ball_untracked(true);
    ball_mm_.reset();
  }
  for (const world::RobotState& r : w.us)
    record_robot(f.add_us(), r, trace, commands, robots_, key);
  for (const world::RobotState& r : w.them) {
    pb::OpponentFrame* of = f.add_them();
    of->set_id(r.id);
    put_point(*of, &pb::OpponentFrame::mutable_pos_cm, &pb::OpponentFrame::mutable_pos_delta_cm,
              to_units(r.pose.pos_m, 100.0), them_cm_[r.id]);
  }
  if (first_) {
    f.set_seed(s.seed);
    for (const int id : s.robot_ids) f.add_robot_ids(id);
    f.set_goalie_id(s.goalie_id);
    if (s.team_defends_positive_x) f.set_team_defends_positive_x(true);
    f.set_world_latency_s(s.world_latency_s);
  }
  if (key || s.stats_version != stats_version_) {
    stats_version_ = s.stats_version;
    for (std::size_t i = 0; i < s.stats.size(); ++i) {
      if (key || i >= stats_.size() || !(stats_[i] == s.stats[i]))
        set_stats(f.add_plays(), s.stats[i]);
    }
    stats_ = s.stats;
  }
  first_ = false;
  return f.SerializeAsString();
}

std::optional<FrameRecordKind> frame_record_kind(std::string_view payload) {
  namespace wire = google::protobuf::internal;
  google::protobuf::io::CodedInputStream in(reinterpret_cast<const std::uint8_t*>(payload.data()),
                                            static_cast<int>(payload.size()));
  // Field numbers of playmaker.log.TeamFrame: the team, and the absolute time only key records
  // carry (the others have now_bits_delta).
  constexpr int kTeam = 1, kNow = 16;
  FrameRecordKind out;
  std::string team;
  bool named = false;
  while (const std::uint32_t tag = in.ReadTag()) {
    const int field = static_cast<int>(wire::WireFormatLite::GetTagFieldNumber(tag));
    const auto type = wire::WireFormatLite::GetTagWireType(tag);
    if (field == kTeam && type == wire::WireFormatLite::WIRETYPE_LENGTH_DELIMITED) {
      std::uint32_t size = 0;
      if (!in.ReadVarint32(&size) || !in.ReadString(&team, static_cast<int>(size)))
        return std::nullopt;
      named = true;
      continue;
    }
    if (field == kNow && type == wire::WireFormatLite::WIRETYPE_FIXED64) out.key = true;
    if (!wire::WireFormatLite::SkipField(&in, tag)) return std::nullopt;
  }
  if (!in.ConsumedEntireMessage() || !named) return std::nullopt;
  if (team == "blue") {
    out.team = TeamColor::kBlue;
  } else if (team == "yellow") {
    out.team = TeamColor::kYellow;
  } else {
    return std::nullopt;
  }
  return out;
}

std::optional<FrameRecordSummary> summarise_frame_record(std::string_view payload) {
  namespace wire = google::protobuf::internal;
  google::protobuf::io::CodedInputStream in(reinterpret_cast<const std::uint8_t*>(payload.data()),
                                            static_cast<int>(payload.size()));
  FrameRecordSummary out;
  std::optional<std::string> team;
  std::string bytes;
  // Field numbers of playmaker.log.TeamFrame (proto/playmaker_frame.proto).
  constexpr int kTeam = 1, kTick = 3, kPlay = 8, kPlays = 18;
  while (const std::uint32_t tag = in.ReadTag()) {
    const int field = static_cast<int>(wire::WireFormatLite::GetTagFieldNumber(tag));
    const auto type = wire::WireFormatLite::GetTagWireType(tag);
    const bool len = type == wire::WireFormatLite::WIRETYPE_LENGTH_DELIMITED;
    if ((field == kTeam || field == kPlay || field == kPlays) && len) {
      std::uint32_t size = 0;
      if (!in.ReadVarint32(&size) || !in.ReadString(&bytes, static_cast<int>(size)))
        return std::nullopt;
      if (field == kTeam) team = bytes;
      if (field == kPlay) out.play = bytes;
      if (field == kPlays) {
        pb::PlayStats stats;
        if (!stats.ParseFromString(bytes)) return std::nullopt;
        out.plays.push_back(stats_from(stats));
      }
    } else if (field == kTick && type == wire::WireFormatLite::WIRETYPE_VARINT) {
      std::uint64_t v = 0;
      if (!in.ReadVarint64(&v)) return std::nullopt;
      out.tick_s = 1e-5 * static_cast<double>(static_cast<std::int32_t>(v));
    } else if (!wire::WireFormatLite::SkipField(&in, tag)) {
      return std::nullopt;
    }
  }
  if (!in.ConsumedEntireMessage() || !team) return std::nullopt;
  if (*team == "blue") {
    out.team = TeamColor::kBlue;
  } else if (*team == "yellow") {
    out.team = TeamColor::kYellow;
  } else {
    return std::nullopt;
  }
  return out;
}

FrameRecordDecoder::FrameRecordDecoder() : message_(std::make_unique<pb::TeamFrame>()) {}
FrameRecordDecoder::~FrameRecordDecoder() = default;
FrameRecordDecoder::FrameRecordDecoder(FrameRecordDecoder&&) noexcept = default;
FrameRecordDecoder& FrameRecordDecoder::operator=(FrameRecordDecoder&&) noexcept = default;

std::optional<RecordedFrame> FrameRecordDecoder::decode(std::string_view payload) {
  RecordedFrame out;
  if (!decode(payload, out)) return std::nullopt;
  return out;
}

bool FrameRecordDecoder::decode(std::string_view payload, RecordedFrame& out) {
  pb::TeamFrame& f = *message_;
  if (!f.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) return false;
  if (f.team() == "blue") {
    out.team = TeamColor::kBlue;
  } else if (f.team() == "yellow") {
    out.team = TeamColor::kYellow;
  } else {
    return false;
  }
  TeamState& state = teams_[out.team];
  if (f.has_play()) state.play = f.play();
  if (f.has_game_phase()) state.phase = f.game_phase();
  if (f.has_now_s()) {
    state.now_bits = std::bit_cast<std::uint64_t>(f.now_s());
  } else {
    state.now_bits += static_cast<std::uint64_t>(f.now_bits_delta());
  }
  out.now_s = std::bit_cast<double>(state.now_bits);
  out.world_t_s = out.now_s - 1e-6 * f.world_lag_us();
  out.tick_s = 1e-5 * f.tick_10us();
  out.game_phase = state.phase;
  out.our_score = f.our_score();
  out.their_score = f.their_score();
  out.predicates = f.predicates();
  out.play = state.play;
  out.step = f.step();
  out.ball_m.reset();
  if (f.ball_untracked() || (!f.has_ball() && !state.ball_mm)) {
    state.ball_mm.reset();
  } else {
    const RecordPoint b =
        get_point(f.has_ball(), f.ball(), f.has_ball_delta(), f.ball_delta(), state.ball_mm);
    out.ball_m = Vec2(1e-3 * b.x, 1e-3 * b.y);
  }
  out.ball_vel_mps = from_cm(f.ball_vel_cmps());
  out.us.resize(static_cast<std::size_t>(f.us_size()));  // its robots' storage kept
  for (int i = 0; i < f.us_size(); ++i)
    robot_from(f.us(i), state.robots, out.us[static_cast<std::size_t>(i)]);
  out.them.clear();
  for (const pb::OpponentFrame& of : f.them()) {
    const RecordPoint p = get_point(of.has_pos_cm(), of.pos_cm(), of.has_pos_delta_cm(),
                                    of.pos_delta_cm(), state.them_cm[of.id()]);
    out.them.push_back({.id = of.id(), .pos_m = {1e-2 * p.x, 1e-2 * p.y}});
  }
  out.vision_stale = f.vision_stale();
  out.defends_positive_x = f.defends_positive_x();
  out.seed = f.has_seed() ? std::optional<std::uint64_t>(f.seed()) : std::nullopt;
  out.robot_ids.assign(f.robot_ids().begin(), f.robot_ids().end());
  out.goalie_id = f.has_goalie_id() ? f.goalie_id() : -1;
  out.team_defends_positive_x = f.team_defends_positive_x();
  out.world_latency_s =
      f.has_world_latency_s() ? std::optional<double>(f.world_latency_s()) : std::nullopt;
  out.referee_t_s.assign(f.referee_t_s().begin(), f.referee_t_s().end());
  out.plays.clear();
  for (const pb::PlayStats& s : f.plays()) out.plays.push_back(stats_from(s));
  return true;
}

}  // namespace playmaker::app
