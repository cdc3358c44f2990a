#include "harness.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "frame_record.h"
#include "playmaker/io/referee_codec.h"
#include "playmaker/sim/formation.h"
#include "playmaker/source_tree.h"
#include "playmaker/vision/ssl_vision_codec.h"
#include "playmaker/vision/vision_config.h"

namespace playmaker::app {
namespace {

sim::SimConfig harness_sim_config(const AppConfig& config, bool referee) {
  sim::SimConfig c = config.sim;
  if (!referee) {
    c.referee.enabled = false;
    c.referee.start_with_kickoff = false;
  }
  return c;
}

}  // namespace

AppConfig sim_team_config(const AppConfig& config, const SimTeam& team) {
  AppConfig c = config;
  c.team.color = team.color;
  c.team.defends_positive_x = team.defends_positive_x;
  c.team.robot_ids = team.robot_ids;
  c.team.goalie_id = team.goalie_id;
  // Learned weights are not persisted in a simulated game: the two teams would share the file.
  c.strategy.weights_path.clear();
  if (team.fixed_weights) c.strategy.adaptation.enabled = false;
  // The simulator's camera latency plus the frame the command needs to act (the commands of a
  // tick drive the robots during the next physics frame).
  c.world.latency_s = config.sim.camera.latency_s + config.sim.physics.frame_dt_s;
  return c;
}

Harness::Harness(const AppConfig& config, const HarnessSettings& settings, Logger log)
    : config_(config),
      settings_(settings),
      log_(std::move(log)),
      sim_(harness_sim_config(config, settings.referee), config.field, config.robot, settings.seed),
      safety_(config.robot),
      rules_(config.field, config.robot.radius_m) {
  // The rendered camera: every frame the truth is drawn and run through our vision; the frames
  // wait out the simulator camera's latency like the detection model's do.
  if (settings.camera_vision) {
    const auto path = settings.vision_config.empty() ? std::filesystem::path(PLAYMAKER_SOURCE_DIR) /
                                                           "config/vision/vision.yaml"
                                                     : settings.vision_config;
    camera_.emplace(vision::load_vision_config(path), config.field, sim::RenderConfig{},
                    settings.seed);
  }
}

Controller& Harness::add_team(const SimTeam& team, play::Playbook playbook) {
  // Independent seeded streams for the two teams' play selection and planners.
  rules_.set_team(team.color, {.robots = static_cast<int>(team.robot_ids.size()),
                               .goalie_id = team.goalie_id,
                               .defends_positive_x = team.defends_positive_x});
  const std::uint64_t stream = settings_.seed * 2 + (team.color == TeamColor::kBlue ? 1 : 2);
  if (team.fixed_weights)
    for (play::PlaybookEntry& entry : playbook.entries) entry.weight = 1.0;
  controllers_.push_back(std::make_unique<Controller>(
      sim_team_config(config_, team), std::move(playbook),
      log_.prefixed(team.color == TeamColor::kBlue ? "blue" : "yellow"), stream));
  return *controllers_.back();
}

void Harness::run_tactic(TeamColor team, int id, std::unique_ptr<tactics::Tactic> tactic,
                         int role_index) {
  controller(team).set_tactic(id, std::move(tactic), role_index);
}

const tactics::Result* Harness::tactic_result(TeamColor team, int id) const {
  return controller(team).tactic_result(id);
}

Controller& Harness::controller(TeamColor color) {
  for (auto& c : controllers_)
    if (c->color() == color) return *c;
  throw std::invalid_argument(std::string("Harness: no controller for team ") +
                              std::string(to_string(color)));
}

const Controller& Harness::controller(TeamColor color) const {
  return const_cast<Harness*>(this)->controller(color);
}

void Harness::take_frames() {
  frames_ = sim_.take_detections();
  if (camera_) {
    const sim::TruthState truth = sim_.truth();
    scene_.balls = {{truth.ball.pos_m, 0.0}};
    scene_.robots.clear();
    for (const auto& r : truth.robots) scene_.robots.push_back({r.team, r.id, r.pose});
    for (DetectionFrame& f : camera_->detect(scene_, sim_.frame_number(), truth.t_s)) {
      f.t_sent_s = f.t_capture_s + sim_.config().camera.latency_s;
      in_flight_.push_back(std::move(f));
    }
    frames_.clear();
    while (!in_flight_.empty() && in_flight_.front().t_sent_s <= sim_.time_s() + 1e-9) {
      frames_.push_back(std::move(in_flight_.front()));
      in_flight_.pop_front();
    }
  }
  // What the frames read back as from their packets (a real team only ever has those), so that a
  // replay of the log gives the controllers exactly what they had.
  for (DetectionFrame& f : frames_) vision::round_as_sent(f);
  referee_ = sim_.take_referee_messages();
  if (!settings_.referee && !started_) {
    RefereeMessage m;
    m.t_s = sim_.time_s();
    m.stage = RefereeStage::kNormalFirstHalf;
    m.stage_time_left_s = 300.0;
    m.command = RefereeCommand::kForceStart;
    m.command_counter = 1;
    referee_.push_back(m);
    started_ = true;
  }
  for (RefereeMessage& m : referee_) referee_as_sent(m);
}

void Harness::referee_as_sent(RefereeMessage& m) const {
  // The game controller names each team's goalkeeper in every message; the simulator's referee
  // leaves that to us. A team without a goalie stays unnamed (-1; the packet would say 0).
  int goalie[2] = {-1, -1};
  for (const auto& c : controllers_)
    goalie[c->color() == TeamColor::kBlue ? 0 : 1] = c->config().team.goalie_id;
  if (m.goalie_blue < 0) m.goalie_blue = goalie[0];
  if (m.goalie_yellow < 0) m.goalie_yellow = goalie[1];
  // Then as it reads back from its packet, arrived at this step (log_replay.h reads it so).
  std::string error;
  if (auto sent = io::decode_referee(io::encode_referee(m), sim_.time_s(), &error)) {
    if (m.goalie_blue < 0) sent->goalie_blue = -1;
    if (m.goalie_yellow < 0) sent->goalie_yellow = -1;
    m = std::move(*sent);
  }
}

void Harness::step() {
  take_frames();
  last_now_s_ = sim_.time_s();
  const TickInput input = last_input();
  if (recorder_) record_input();
  for (std::size_t i = 0; i < controllers_.size(); ++i) {
    Controller* c = controllers_[i].get();
    const auto start = std::chrono::steady_clock::now();
    const TeamCommands& commands = c->tick(input);
    const double tick_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    tick_s_.push_back(tick_s);
    safety_.observe(commands);
    sim_.set_commands(commands);
    if (recorder_) recorder_->add_frame(i, *c, commands, last_now_s_, tick_s, referee_);
  }
  if (recorder_) (void)recorder_->commit();
  sim_.step();
  const sim::TruthState truth = sim_.truth();
  safety_.observe(truth);
  rules_.observe(truth, sim_.referee(), sim_.last_touch());
}

std::int64_t Harness::log_time_ns() const {
  return static_cast<std::int64_t>(std::llround(last_now_s_ * 1e9));
}

void Harness::record_to(io::LogRecorder* recorder) {
  recorder_.reset();
  if (recorder != nullptr) recorder_.emplace(*recorder);
  next_geometry_s_ = -1e9;
}

void Harness::record_input() {
  TickRecords& tick = recorder_->begin(log_time_ns());
  // The field, as SSL-Vision sends it now and then, so that a log says what it was played on.
  if (last_now_s_ >= next_geometry_s_) {
    tick.set_geometry(config_.field);
    next_geometry_s_ = last_now_s_ + kGeometryPeriodS;
  }
  // As they arrived at the controllers, in the standard encodings (ssl-protocols.md §1, §2).
  tick.set_input(frames_, referee_);
}

void Harness::run(double seconds) {
  const auto frames = static_cast<int>(std::ceil(seconds / sim_.config().physics.frame_dt_s));
  for (int i = 0; i < frames; ++i) step();
}

SimTeam match_team(const Harness& h, TeamColor color, int robots_per_team) {
  SimTeam t;
  t.color = color;
  for (int i = 0; i < robots_per_team; ++i) t.robot_ids.push_back(i);
  t.goalie_id = robots_per_team > 1 ? robots_per_team - 1 : -1;
  const bool blue_positive = h.sim().config().referee.blue_defends_positive_x;
  t.defends_positive_x = color == TeamColor::kBlue ? blue_positive : !blue_positive;
  return t;
}

void place_match_formation(Harness& h, int robots_per_team) {
  const bool blue_kicks = h.sim().config().referee.first_kickoff == TeamColor::kBlue;
  for (const TeamColor color : {TeamColor::kBlue, TeamColor::kYellow}) {
    const SimTeam t = match_team(h, color, robots_per_team);
    const bool kicking = (color == TeamColor::kBlue) == blue_kicks;
    sim::place_kickoff_formation(h.sim(), color, t.robot_ids, t.goalie_id, t.defends_positive_x,
                                 kicking);
  }
  h.sim().place_ball({0.0, 0.0});
}

}  // namespace playmaker::app
