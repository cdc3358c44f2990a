#include "support/controller_loop.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "match.h"
#include "playmaker/play/parser.h"
#include "playmaker/source_tree.h"

namespace playmaker::scenarios {

app::AppConfig default_app_config() {
  return app::load_app_config(app::default_config_path());
}

app::AppConfig realistic_app_config() {
  app::AppConfig c = default_app_config();
  c.sim = sim::load_sim_config(app::realistic_sim_config_path(), c.sim);
  return c;
}

play::Playbook playbook_from_text(const std::vector<std::string>& play_texts) {
  play::Playbook book;
  book.file = "<test>";
  for (std::size_t i = 0; i < play_texts.size(); ++i) {
    auto result = play::parse_play(play_texts[i], "<test play " + std::to_string(i) + ">");
    for (const auto& d : result.diagnostics) ADD_FAILURE() << d.to_string();
    if (!result.value) continue;
    play::PlaybookEntry entry;
    entry.name = "test_play_" + std::to_string(i);
    entry.play = std::move(*result.value);
    book.entries.push_back(std::move(entry));
  }
  return book;
}

play::Playbook playbook_from_file(const std::string& relative_path) {
  auto result = play::load_playbook(std::filesystem::path(PLAYMAKER_SOURCE_DIR) / relative_path);
  for (const auto& d : result.diagnostics) ADD_FAILURE() << d.to_string();
  return result.value ? std::move(*result.value) : play::Playbook{};
}

namespace {

sim::SimConfig sim_config(const app::AppConfig& config, bool referee) {
  sim::SimConfig c = config.sim;
  if (!referee) {
    c.referee.enabled = false;
    c.referee.start_with_kickoff = false;
  }
  return c;
}

}  // namespace

ControllerLoop::ControllerLoop(const app::AppConfig& config, std::uint64_t seed, bool referee)
    : config_(config),
      seed_(seed),
      referee_(referee),
      sim_(sim_config(config, referee), config.field, config.robot, seed),
      safety_(config.robot) {}

void ControllerLoop::add_team(TeamSetup team) {
  app::AppConfig c = config_;
  c.team.color = team.color;
  c.team.defends_positive_x = team.defends_positive_x;
  c.team.robot_ids = team.ids;
  c.team.goalie_id = team.goalie_id;
  c.strategy.weights_path.clear();
  // As run_match: the camera's latency plus the frame a command needs to act.
  c.world.latency_s = config_.sim.camera.latency_s + config_.sim.physics.frame_dt_s;
  const std::uint64_t stream = seed_ * 2 + (team.color == TeamColor::kBlue ? 1 : 2);
  controllers_.push_back(
      std::make_unique<app::Controller>(c, std::move(team.playbook), Logger::null(), stream));
}

app::Controller& ControllerLoop::controller(TeamColor color) {
  for (auto& c : controllers_)
    if (c->color() == color) return *c;
  throw std::invalid_argument("no controller for that team");
}

void ControllerLoop::step() {
  const std::vector<DetectionFrame> frames = sim_.take_detections();
  std::vector<RefereeMessage> referee = sim_.take_referee_messages();
  if (!referee_ && !started_) {
    RefereeMessage m;
    m.t_s = sim_.time_s();
    m.stage = RefereeStage::kNormalFirstHalf;
    m.stage_time_left_s = 300.0;
    m.command = RefereeCommand::kForceStart;
    m.command_counter = 1;
    referee.push_back(m);
    started_ = true;
  }
  const app::TickInput input{
      .now_s = sim_.time_s(), .frames = frames, .referee = referee, .legacy_referee = {}};
  for (auto& c : controllers_) {
    const TeamCommands commands = c->tick(input);
    safety_.observe(commands);
    sim_.set_commands(commands);
  }
  sim_.step();
  safety_.observe(sim_.truth());
}

int goals(const sim::Simulator& sim, TeamColor team, bool positive_x_goal) {
  int n = 0;
  for (const auto& g : sim.goals())
    if (g.scored_by == team && g.in_positive_x_goal == positive_x_goal) ++n;
  return n;
}

}  // namespace playmaker::scenarios

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

#include "playmaker/sim/formation.h"

namespace playmaker::scenarios {

CheckedMatch run_checked_match(const app::AppConfig& config, const std::string& blue_playbook,
                               const std::string& yellow_playbook, std::uint64_t seed,
                               double duration_s) {
  ControllerLoop loop(config, seed, /*referee=*/true);
  sim::Simulator& sim = loop.sim();
  const bool blue_positive = config.sim.referee.blue_defends_positive_x;
  const bool blue_kicks = config.sim.referee.first_kickoff == TeamColor::kBlue;
  const std::vector<int> ids{0, 1, 2, 3, 4};
  const int goalie = 4;
  sim::place_kickoff_formation(sim, TeamColor::kBlue, ids, goalie, blue_positive, blue_kicks);
  sim::place_kickoff_formation(sim, TeamColor::kYellow, ids, goalie, !blue_positive, !blue_kicks);
  sim.place_ball({0.0, 0.0});
  loop.add_team({.color = TeamColor::kBlue,
                 .ids = ids,
                 .goalie_id = goalie,
                 .defends_positive_x = blue_positive,
                 .playbook = playbook_from_file(blue_playbook)});
  loop.add_team({.color = TeamColor::kYellow,
                 .ids = ids,
                 .goalie_id = goalie,
                 .defends_positive_x = !blue_positive,
                 .playbook = playbook_from_file(yellow_playbook)});

  const FieldGeometry& f = config.field;
  const Rect negative_area = f.our_defense_area();
  const Rect positive_area = f.their_defense_area();
  CheckedMatch m;
  auto tactic_of = [&](TeamColor team, int id) -> std::string {
    for (const auto& rt : loop.controller(team).trace().robots)
      if (rt.id == id)
        return fmt::format("{} target ({:.2f}, {:.2f}) waypoint ({:.2f}, {:.2f}) plan {}",
                           rt.tactic, rt.intent.target.pos_m.x(), rt.intent.target.pos_m.y(),
                           rt.waypoint_m.x(), rt.waypoint_m.y(), static_cast<int>(rt.plan));
    return "?";
  };
  auto note = [&](const std::string& what) {
    if (m.first_violation.empty()) m.first_violation = what;
    if (std::getenv("PLAYMAKER_SCENARIO_VERBOSE")) std::fprintf(stderr, "%s\n", what.c_str());
  };
  while (!sim.match_over() && (duration_s <= 0.0 || sim.time_s() < duration_s)) {
    loop.step();
    // The ends change at half time (the simulator carries the robots over).
    const bool blue_positive_now = sim.referee().blue_on_positive_half.value_or(blue_positive);
    const sim::TruthState truth = sim.truth();
    for (const auto& r : truth.robots) {
      const bool blue = r.team == TeamColor::kBlue;
      const bool positive = blue ? blue_positive_now : !blue_positive_now;
      const Rect& own = positive ? positive_area : negative_area;
      const bool inside = own.contains(r.pose.pos_m);
      if (r.id == goalie && !inside) {
        ++(blue ? m.goalie_outside_frames_blue : m.goalie_outside_frames_yellow);
        note(fmt::format("{:.2f} s: {} goalie ({}) outside at ({:.3f}, {:.3f}), referee {}",
                         truth.t_s, to_string(r.team), tactic_of(r.team, r.id), r.pose.pos_m.x(),
                         r.pose.pos_m.y(), to_string(sim.referee().command)));
      } else if (r.id != goalie && inside) {
        ++(blue ? m.field_in_own_area_frames_blue : m.field_in_own_area_frames_yellow);
        note(
            fmt::format("{:.2f} s: {} robot {} ({}) inside its defense area at ({:.3f}, {:.3f}), "
                        "referee {}",
                        truth.t_s, to_string(r.team), r.id, tactic_of(r.team, r.id),
                        r.pose.pos_m.x(), r.pose.pos_m.y(), to_string(sim.referee().command)));
      }
    }
  }
  m.score_blue = sim.referee().score_blue;
  m.score_yellow = sim.referee().score_yellow;
  m.sim_seconds = sim.time_s();
  m.safety = loop.safety();
  m.lost_commands = sim.lost_commands();
  return m;
}

}  // namespace playmaker::scenarios
