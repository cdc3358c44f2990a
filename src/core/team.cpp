#include "playmaker/core/team.h"

#include <algorithm>

namespace playmaker {

std::string_view to_string(TeamColor c) {
  return c == TeamColor::kBlue ? "blue" : "yellow";
}

void read(config::Node& n, TeamConfig& t) {
  n.get_enum("color", t.color, {{"blue", TeamColor::kBlue}, {"yellow", TeamColor::kYellow}});
  n.get("defends_positive_x", t.defends_positive_x);
  n.get("robot_ids", t.robot_ids);
  n.get("goalie_id", t.goalie_id, -1, 15);
  n.finish();
  if (t.robot_ids.empty() || t.robot_ids.size() > 16)
    throw n.error("robot_ids", "expected 1 to 16 robot ids");
  for (const int id : t.robot_ids) {
    if (id < 0 || id > 15) throw n.error("robot_ids", "robot ids are pattern ids 0 to 15");
    if (std::count(t.robot_ids.begin(), t.robot_ids.end(), id) > 1)
      throw n.error("robot_ids", "robot id " + std::to_string(id) + " is listed twice");
  }
  if (t.goalie_id >= 0 &&
      std::find(t.robot_ids.begin(), t.robot_ids.end(), t.goalie_id) == t.robot_ids.end())
    throw n.error("goalie_id", "the goalie is not one of robot_ids");
}

}  // namespace playmaker
