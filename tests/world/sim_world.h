#pragma once
// Test support: the world model on the real simulator (sim::Simulator: Box2D bodies, its camera
// model's noise, missed detections, occlusion and latency), one control frame a step in the match
// runner's order — camera frames -> WorldModel::update -> the test's commands -> simulator step —
// with the truth of every frame kept, so that an estimate can be checked against the truth at its
// capture time. The test's hands are on the camera seam only: it may hide a robot or the ball
// from the camera, tamper with a frame, or stop the camera; everything else is the simulator's.

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "playmaker/core/detection.h"
#include "playmaker/core/robot_command.h"
#include "playmaker/sim/simulator.h"
#include "playmaker/world/world_model.h"

namespace playmaker::world::testing {

inline constexpr double kFrameS = 1.0 / 60.0;

// The simulator for a world-model test: no referee (the test sends its own messages), the camera
// `latency_frames` control frames late, with its usual 2 mm / 0.01 rad noise.
inline sim::SimConfig quiet_sim(int latency_frames) {
  sim::SimConfig c;
  c.referee.enabled = false;
  c.referee.start_with_kickoff = false;
  c.camera.latency_s = latency_frames * kFrameS;
  return c;
}

class SimWorld {
 public:
  // Our commands reach the simulator `command_delay_frames` frames after they are made (a radio's
  // latency); the world model's latency is the camera's, the frame a command needs to act (as
  // app::sim_team_config sets it) and that delay.
  SimWorld(const sim::SimConfig& sim_config, std::uint64_t seed, WorldConfig config = {},
           TeamConfig team = {}, int command_delay_frames = 0, FieldGeometry field = {},
           Logger log = Logger::null())
      : sim(sim_config, field, RobotModel{}, seed),
        team_(team),
        delay_frames_(command_delay_frames),
        model_(with_latency(config,
                            sim_config.camera.latency_s + (1 + command_delay_frames) * kFrameS),
               field, team, RobotModel{}, log) {
    history_[0] = sim.truth();
  }

  sim::Simulator sim;
  // Our team's controller: the commands for this frame from the World it saw.
  std::function<TeamCommands(const World&, double now_s)> controller;
  // Their team: commands as a function of time (robots without one brake).
  std::function<TeamCommands(double now_s)> opponents;
  // Called on each delivered frame before the world model sees it.
  std::function<void(DetectionFrame&)> tamper;
  std::set<std::pair<TeamColor, int>> hidden_robots;  // the camera does not see these ...
  bool ball_hidden = false;                           // ... nor, when set, the ball
  // false: the camera captures nothing from now on (frames already in the pipe still arrive).
  bool camera_on = true;
  std::vector<DetectionFrame> last_delivered;
  std::vector<RefereeMessage> referee;  // sent with the next step, then cleared

  WorldModel& model() { return model_; }
  [[nodiscard]] double now_s() const { return sim.time_s(); }

  // The truth at t_s (a frame's time; the nearest frame otherwise, the last one if later).
  [[nodiscard]] const sim::TruthState& truth_at(double t_s) const {
    auto it = history_.lower_bound(std::llround(t_s / kFrameS));
    if (it == history_.end()) --it;
    return it->second;
  }
  [[nodiscard]] const sim::RobotTruth& robot_at(double t_s, TeamColor team, int id) const {
    for (const auto& r : truth_at(t_s).robots)
      if (r.team == team && r.id == id) return r;
    return missing_;
  }

  World step() {
    if (!camera_on && camera_off_s_ < 0.0) camera_off_s_ = sim.time_s();
    last_delivered = sim.take_detections();
    std::erase_if(last_delivered, [&](const DetectionFrame& f) {
      return camera_off_s_ >= 0.0 && f.t_capture_s > camera_off_s_ + 1e-9;
    });
    for (DetectionFrame& f : last_delivered) {
      for (auto* dets : {&f.robots_blue, &f.robots_yellow}) {
        const TeamColor team = dets == &f.robots_blue ? TeamColor::kBlue : TeamColor::kYellow;
        std::erase_if(*dets, [&](const RobotDetection& d) {
          return hidden_robots.contains({team, d.id});
        });
      }
      if (ball_hidden) f.balls.clear();
      if (tamper) tamper(f);
    }
    WorldInput in;
    in.now_s = sim.time_s();
    in.frames = last_delivered;
    in.referee = referee;
    in.last_commands = have_commands_ ? &commands_ : nullptr;
    const World w = model_.update(in);
    referee.clear();
    if (controller) {
      commands_ = controller(w, sim.time_s());
      commands_.team = team_.color;
      commands_.t_s = sim.time_s();
      have_commands_ = true;
      in_flight_.push_back(commands_);
    }
    if (static_cast<int>(in_flight_.size()) > delay_frames_) {
      sim.set_commands(in_flight_.front());
      in_flight_.erase(in_flight_.begin());
    }
    if (opponents) {
      TeamCommands theirs = opponents(sim.time_s());
      theirs.team = team_.color == TeamColor::kBlue ? TeamColor::kYellow : TeamColor::kBlue;
      sim.set_commands(theirs);
    }
    sim.step();
    history_[std::llround(sim.time_s() / kFrameS)] = sim.truth();
    return w;
  }

 private:
  static WorldConfig with_latency(WorldConfig c, double latency_s) {
    c.latency_s = latency_s;
    return c;
  }

  TeamConfig team_;
  int delay_frames_;
  WorldModel model_;
  std::map<long long, sim::TruthState> history_;  // by frame
  sim::RobotTruth missing_;
  double camera_off_s_ = -1.0;
  TeamCommands commands_;
  bool have_commands_ = false;
  std::vector<TeamCommands> in_flight_;
};

}  // namespace playmaker::world::testing
