#include "view/sim_control.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace playmaker::app::view {
namespace {

SimControlResult refused(std::string why) {
  return {.ok = false, .error = std::move(why)};
}

std::optional<RefereeCommand> referee_command_named(std::string_view name) {
  for (int i = 0; i < kRefereeCommandCount; ++i) {
    const auto c = static_cast<RefereeCommand>(i);
    if (to_string(c) == name) return c;
  }
  return std::nullopt;
}

bool is_placement(RefereeCommand c) {
  return c == RefereeCommand::kBallPlacementBlue || c == RefereeCommand::kBallPlacementYellow;
}

}  // namespace

SimControlResult apply_sim_message(std::string_view message, sim::Simulator& sim) {
  const nlohmann::json j = nlohmann::json::parse(message, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return refused("not JSON");
  if (!j.is_object() || !j.contains("cmd") || !j["cmd"].is_string()) {
    return refused("expected an object with a string \"cmd\"");
  }
  const auto mm = [&j](const char* key) -> std::optional<double> {
    if (!j.contains(key) || !j[key].is_number()) return std::nullopt;
    const double v = j[key].get<double>();
    return std::isfinite(v) ? std::optional<double>(v / 1000.0) : std::nullopt;
  };
  const std::optional<double> x = mm("x");
  const std::optional<double> y = mm("y");
  const std::string cmd = j["cmd"].get<std::string>();
  if (cmd == "referee") {
    if (!j.contains("command") || !j["command"].is_string()) {
      return refused("expected a string \"command\", e.g. \"HALT\"");
    }
    const std::string name = j["command"].get<std::string>();
    const std::optional<RefereeCommand> command = referee_command_named(name);
    if (!command) return refused("no referee command is called '" + name + "'");
    std::optional<Vec2> target_m;
    if (is_placement(*command)) {
      if (!x || !y) return refused(name + " needs the placement's \"x\" and \"y\" (mm)");
      target_m = Vec2(*x, *y);
      if (!sim.field().playing_area().contains(*target_m)) {
        return refused("the placement's target is outside the field's lines");
      }
    }
    if (!sim.issue_referee_command(*command, target_m)) {
      return refused(sim.match_over() ? "the match is over"
                                      : name + " is not a command the view's referee gives");
    }
    return {.ok = true, .error = {}};
  }
  if (cmd != "place_ball" && cmd != "place_robot") return refused("unknown cmd '" + cmd + "'");
  if (!x || !y) return refused(cmd + " needs numbers \"x\" and \"y\" (mm)");
  const Vec2 pos_m{*x, *y};
  if (!sim.field().walled_area().contains(pos_m)) return refused("the place is outside the walls");
  if (cmd == "place_ball") {
    sim.place_ball(pos_m);
    return {.ok = true, .error = {}};
  }
  if (!j.contains("team") || !j["team"].is_string() || !j.contains("id") ||
      !j["id"].is_number_integer()) {
    return refused("place_robot needs a \"team\" and an integer \"id\"");
  }
  const std::string team = j["team"].get<std::string>();
  if (team != "blue" && team != "yellow")
    return refused("team is blue or yellow, not '" + team + "'");
  const TeamColor color = team == "blue" ? TeamColor::kBlue : TeamColor::kYellow;
  const int id = j["id"].get<int>();
  const std::optional<sim::RobotTruth> robot = sim.robot(color, id);
  if (!robot) return refused("no " + team + " robot " + std::to_string(id) + " on the field");
  sim.place_robot(color, id, {pos_m, robot->pose.theta_rad});
  return {.ok = true, .error = {}};
}
}  // namespace playmaker::app::view
