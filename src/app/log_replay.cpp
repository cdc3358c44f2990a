#include "log_replay.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>

#include "controller.h"
#include "harness.h"
#include "playmaker/io/referee_codec.h"
#include "playmaker/vision/ssl_vision_codec.h"

namespace playmaker::app {
namespace {

constexpr auto kVision2010 = static_cast<std::int32_t>(io::LogMessageType::kVision2010);
constexpr auto kVision2014 = static_cast<std::int32_t>(io::LogMessageType::kVision2014);
constexpr auto kReferee = static_cast<std::int32_t>(io::LogMessageType::kRefbox2013);
constexpr auto kFrame = static_cast<std::int32_t>(io::LogMessageType::kPlaymakerFrame);

bool is_vision(std::int32_t type) {
  return type == kVision2010 || type == kVision2014;
}

std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// What a first pass over the log says of each team.
struct TeamScan {
  std::optional<RecordedFrame> first;  // its first frame record (ours)
  std::set<int> seen_ids;              // ids vision saw of that colour
};

struct Scan {
  std::map<TeamColor, TeamScan> teams;
  std::optional<RefereeMessage> referee;  // the first that decodes
};

Scan scan(const std::filesystem::path& path) {
  Scan s;
  io::LogReader reader(path);
  FrameRecordDecoder frames;
  vision::SslVisionDecoder vision;
  while (auto r = reader.next()) {
    if (r->type == kFrame) {
      if (auto f = frames.decode(r->payload); f && !s.teams[f->team].first)
        s.teams[f->team].first = std::move(*f);
    } else if (is_vision(r->type)) {
      const auto p = vision.decode(r->payload);
      if (!p || !p->detection) continue;
      for (const auto& d : p->detection->robots_blue)
        if (d.id >= 0) s.teams[TeamColor::kBlue].seen_ids.insert(d.id);
      for (const auto& d : p->detection->robots_yellow)
        if (d.id >= 0) s.teams[TeamColor::kYellow].seen_ids.insert(d.id);
    } else if (r->type == kReferee && !s.referee) {
      std::string error;
      s.referee = io::decode_referee(bytes_of(r->payload), 0.0, &error);
    }
  }
  return s;
}

// The replayed team's configuration: the recorded controller's (ours, as the harness made it),
// or from what vision and the referee say (another team's log).
AppConfig team_config(const ReplayOptions& o, TeamColor color, const Scan& s) {
  const TeamScan& t = s.teams.count(color) ? s.teams.at(color) : TeamScan{};
  if (t.first && !t.first->robot_ids.empty()) {
    // As the recorded controller was configured: its team, and the latency its world model
    // compensated (the simulator's camera and frame in a simulated match, the configuration's at
    // a competition).
    AppConfig c =
        sim_team_config(o.config, {.color = color,
                                   .robot_ids = t.first->robot_ids,
                                   .goalie_id = t.first->goalie_id,
                                   .defends_positive_x = t.first->team_defends_positive_x});
    if (t.first->world_latency_s) c.world.latency_s = *t.first->world_latency_s;
    return c;
  }
  AppConfig c = o.config;
  c.team.color = color;
  c.team.robot_ids.assign(t.seen_ids.begin(), t.seen_ids.end());
  c.team.goalie_id = -1;
  if (s.referee) {
    const int goalie =
        color == TeamColor::kBlue ? s.referee->goalie_blue : s.referee->goalie_yellow;
    if (goalie >= 0 && t.seen_ids.count(goalie)) c.team.goalie_id = goalie;
    if (s.referee->blue_on_positive_half)
      c.team.defends_positive_x = (color == TeamColor::kBlue) == *s.referee->blue_on_positive_half;
  }
  c.strategy.weights_path.clear();
  return c;
}

struct Replayed {
  TeamColor color = TeamColor::kBlue;
  bool ours = false;  // ticks at the log's frame records of this team
  std::unique_ptr<Controller> controller;
  FrameRecordEncoder encoder;
  FrameRecordDecoder decoder;
  // The input since this team's last tick.
  std::vector<DetectionFrame> frames;
  std::vector<std::string> referee;  // undecoded: decoded at the tick, on its clock
};

class Replay {
 public:
  Replay(const std::filesystem::path& log, const ReplayOptions& o,
         const std::function<void(const ReplayTick&)>& on_tick)
      : on_tick_(on_tick) {
    const Scan s = scan(log);
    for (const auto& [color, team] : s.teams)
      if (team.first && team.first->goalie_id < 0)
        no_goalie_[color == TeamColor::kBlue ? 0 : 1] = true;
    for (const TeamColor color : o.teams) {
      Replayed r;
      r.color = color;
      const auto it = s.teams.find(color);
      r.ours = it != s.teams.end() && it->second.first.has_value();
      summary_.ours = summary_.ours || r.ours;
      const AppConfig c = team_config(o, color, s);
      const std::uint64_t seed =
          o.seed ? *o.seed : (r.ours && it->second.first->seed ? *it->second.first->seed : 1);
      r.controller = std::make_unique<Controller>(c, o.playbook, Logger::null(), seed);
      // The weights the recorded controller started with (a competition run loads its learned
      // weights from a file the replay does not have).
      if (r.ours) {
        std::vector<play::WeightEntry> weights;
        for (const exec::PlayStats& p : it->second.first->plays)
          weights.push_back({.name = p.name, .weight = p.weight});
        (void)r.controller->strategy().set_weights(weights);
      }
      teams_.push_back(std::move(r));
    }
    if (!o.out.empty()) out_.emplace(o.out);
  }

  ReplaySummary run(const std::filesystem::path& log) {
    io::LogReader reader(log);
    FrameRecordDecoder originals;
    while (auto r = reader.next()) {
      ++summary_.records;
      if (!t0_ns_) t0_ns_ = r->timestamp_ns;
      if (r->type == kFrame) {
        frame_record(*r, originals);
      } else {
        if (out_) out_->write(*r);
        if (is_vision(r->type)) vision(*r);
        if (r->type == kReferee)
          for (Replayed& t : teams_) t.referee.push_back(r->payload);
      }
    }
    summary_.truncated = reader.truncated();
    if (out_) out_->flush();
    return summary_;
  }

 private:
  void frame_record(const io::LogRecord& r, FrameRecordDecoder& originals) {
    const auto original = originals.decode(r.payload);
    Replayed* team = nullptr;
    for (Replayed& t : teams_)
      if (original && t.color == original->team && t.ours) team = &t;
    if (team == nullptr) {
      if (out_) out_->write(r);  // a team not replayed keeps its own records
      return;
    }
    tick(*team, r.timestamp_ns, original->now_s, &*original);
  }

  void vision(const io::LogRecord& r) {
    auto packet = decoder_.decode(r.payload);
    if (!packet) {
      ++summary_.undecodable;
      return;
    }
    for (Replayed& t : teams_) {
      // Another team's log: the field as its vision says (ours was played on the configuration's).
      if (packet->field && !t.ours) t.controller->set_field(*packet->field);
      if (!packet->detection) continue;
      DetectionFrame f = *packet->detection;
      if (t.ours) {
        t.frames.push_back(std::move(f));
        continue;
      }
      // As the SSL-Vision source restamps a packet: on our clock, its latency kept.
      const double now_s = 1e-9 * static_cast<double>(r.timestamp_ns - *t0_ns_);
      double latency = f.t_sent_s - f.t_capture_s;
      if (!std::isfinite(latency)) latency = 0.0;
      latency = std::clamp(latency, 0.0, 1.0);
      f.t_sent_s = now_s;
      f.t_capture_s = now_s - latency;
      t.frames.push_back(std::move(f));
      tick(t, r.timestamp_ns, now_s, nullptr);
    }
  }

  void tick(Replayed& t, std::int64_t timestamp_ns, double now_s, const RecordedFrame* original) {
    referee_.clear();
    for (std::size_t k = 0; k < t.referee.size(); ++k) {
      // When it arrived, as the log's frame record has it (else in this tick).
      const double arrived_s =
          original && k < original->referee_t_s.size() ? original->referee_t_s[k] : now_s;
      std::string error;
      auto m = io::decode_referee(bytes_of(t.referee[k]), arrived_s, &error);
      if (!m) {
        ++summary_.undecodable;
        continue;
      }
      // A team of ours that played without a goalie: its game named none (the packet says 0).
      if (no_goalie_[0]) m->goalie_blue = -1;
      if (no_goalie_[1]) m->goalie_yellow = -1;
      referee_.push_back(std::move(*m));
    }
    const TeamCommands& commands = t.controller->tick(
        {.now_s = now_s, .frames = t.frames, .referee = referee_, .legacy_referee = {}});
    std::string record = t.encoder.encode(*t.controller, commands, now_s, 0.0, referee_);
    const auto frame = t.decoder.decode(record);
    if (out_) out_->write({.timestamp_ns = timestamp_ns, .type = kFrame, .payload = record});
    t.frames.clear();
    t.referee.clear();
    ++summary_.ticks;
    if (on_tick_ && frame) {
      on_tick_(
          {.team = t.color, .timestamp_ns = timestamp_ns, .frame = &*frame, .original = original});
    }
  }

  std::function<void(const ReplayTick&)> on_tick_;
  std::vector<Replayed> teams_;
  vision::SslVisionDecoder decoder_;
  std::vector<RefereeMessage> referee_;
  std::optional<io::LogWriter> out_;
  std::optional<std::int64_t> t0_ns_;
  bool no_goalie_[2] = {false, false};  // blue, yellow
  ReplaySummary summary_;
};

}  // namespace

ReplaySummary replay_log(const std::filesystem::path& log, const ReplayOptions& options,
                         const std::function<void(const ReplayTick&)>& on_tick) {
  Replay replay(log, options, on_tick);
  return replay.run(log);
}

}  // namespace playmaker::app
