#include "view/sim_control.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace playmaker::app::view {

bool apply_sim_message(std::string_view message, sim::Simulator& sim) {
  const nlohmann::json j = nlohmann::json::parse(message, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("cmd") || !j["cmd"].is_string()) return false;
  const auto mm = [&j](const char* key) -> std::optional<double> {
    if (!j.contains(key) || !j[key].is_number()) return std::nullopt;
    const double v = j[key].get<double>();
    return std::isfinite(v) ? std::optional<double>(v / 1000.0) : std::nullopt;
  };
  const std::optional<double> x = mm("x");
  const std::optional<double> y = mm("y");
  if (!x || !y) return false;
  const Vec2 pos_m{*x, *y};
  if (!sim.field().walled_area().contains(pos_m)) return false;
  const std::string cmd = j["cmd"].get<std::string>();
  if (cmd == "place_ball") {
    sim.place_ball(pos_m);
    return true;
  }
  if (cmd == "place_robot") {
    if (!j.contains("team") || !j["team"].is_string() || !j.contains("id") ||
        !j["id"].is_number_integer()) {
      return false;
    }
    const std::string team = j["team"].get<std::string>();
    if (team != "blue" && team != "yellow") return false;
    const TeamColor color = team == "blue" ? TeamColor::kBlue : TeamColor::kYellow;
    const int id = j["id"].get<int>();
    const std::optional<sim::RobotTruth> robot = sim.robot(color, id);
    if (!robot) return false;
    sim.place_robot(color, id, {pos_m, robot->pose.theta_rad});
    return true;
  }
  return false;
}

}  // namespace playmaker::app::view
