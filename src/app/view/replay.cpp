#include "view/replay.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

namespace playmaker::app::view {

Replay::Replay(std::filesystem::path path, FieldGeometry field)
    : path_(std::move(path)), field_(std::move(field)) {
  // The first read: the length, and the goals and play changes at kTimelineStepS.
  LogPlayer scan(path_, field_);
  int blue_goals = 0;
  int yellow_goals = 0;
  std::string plays[2];
  for (double t = 0.0;; t += kTimelineStepS) {
    const bool more = scan.advance_to(t);
    const LogMoment& m = scan.moment();
    if (m.referee) {
      if (m.referee->score_blue > blue_goals) timeline_.push_back({m.t_s, TeamColor::kBlue, ""});
      if (m.referee->score_yellow > yellow_goals) {
        timeline_.push_back({m.t_s, TeamColor::kYellow, ""});
      }
      blue_goals = m.referee->score_blue;
      yellow_goals = m.referee->score_yellow;
    }
    for (const TeamColor c : {TeamColor::kBlue, TeamColor::kYellow}) {
      const std::optional<RecordedFrame>& f = m.team(c);
      std::string& last = plays[c == TeamColor::kBlue ? 0 : 1];
      if (f && !f->play.empty() && f->play != last) timeline_.push_back({m.t_s, c, f->play});
      if (f) last = f->play;
    }
    if (!more) {
      duration_s_ = m.t_s;
      break;
    }
  }
  player_ = std::make_unique<LogPlayer>(path_, field_);
}

bool Replay::handle(std::string_view message) {
  const nlohmann::json j = nlohmann::json::parse(message, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("cmd") || !j["cmd"].is_string()) return false;
  const std::string cmd = j["cmd"].get<std::string>();
  const auto number = [&j](const char* key) -> std::optional<double> {
    if (!j.contains(key) || !j[key].is_number()) return std::nullopt;
    const double x = j[key].get<double>();
    return std::isfinite(x) ? std::optional<double>(x) : std::nullopt;
  };
  if (cmd == "play") {
    if (t_s_ >= duration_s_) seek(0.0);  // play at the end: from the start again
    playing_ = true;
  } else if (cmd == "pause") {
    playing_ = false;
  } else if (cmd == "toggle") {
    return handle(playing_ ? R"({"cmd":"pause"})" : R"({"cmd":"play"})");
  } else if (cmd == "seek") {
    const std::optional<double> t = number("t_s");
    if (!t) return false;
    seek(*t);
  } else if (cmd == "step") {
    const std::optional<double> frames = number("frames");
    if (!frames) return false;
    playing_ = false;
    seek(t_s_ + std::round(*frames) * kFrameS);
  } else if (cmd == "speed") {
    const std::optional<double> x = number("x");
    if (!x || !(*x > 0.0) || *x > 1000.0) return false;
    speed_x_ = *x;
  } else {
    return false;
  }
  return true;
}

void Replay::advance(double wall_dt_s) {
  if (!playing_) return;
  t_s_ = std::min(duration_s_, t_s_ + wall_dt_s * speed_x_);
  if (t_s_ >= duration_s_) playing_ = false;
}

void Replay::seek(double t_s) {
  t_s_ = std::clamp(t_s, 0.0, duration_s_);
}

const LogMoment& Replay::moment() {
  if (t_s_ < read_to_s_) {
    player_ = std::make_unique<LogPlayer>(path_, field_);
    read_to_s_ = 0.0;
  }
  player_->advance_to(t_s_);
  read_to_s_ = t_s_;
  return player_->moment();
}

void Replay::describe(ViewReplay& r) const {
  r.active = true;
  r.duration_s = duration_s_;
  r.playing = playing_;
  r.speed_x = speed_x_;
}

std::string Replay::timeline_json() const {
  nlohmann::json marks = nlohmann::json::array();
  for (const TimelineMark& m : timeline_) {
    nlohmann::json j = {{"t_s", std::round(m.t_s * 1000.0) / 1000.0}, {"team", to_string(m.team)}};
    if (m.play.empty()) {
      j["goal"] = true;
    } else {
      j["play"] = m.play;
    }
    marks.push_back(std::move(j));
  }
  return nlohmann::json({{"duration_s", duration_s_}, {"marks", marks}}).dump();
}

}  // namespace playmaker::app::view
