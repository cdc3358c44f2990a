#include "playmaker/world/world_config.h"
#include "playmaker/source_tree.h"

#include <gtest/gtest.h>

namespace playmaker::world {
namespace {

TEST(WorldConfig, ShippedFileHoldsTheDefaults) {
  auto node = config::Node::load_file(PLAYMAKER_SOURCE_DIR "/config/world.yaml");
  WorldConfig c;
  c.latency_s = 0.0;  // so that the file must set it
  read(node, c);
  EXPECT_EQ(c, WorldConfig{});
}

TEST(WorldConfig, ReadsNestedSections) {
  auto node = config::Node::load_string(
      "latency_s: 0.05\n"
      "predicates:\n"
      "  side_x_m: 1.5\n"
      "  possession_radius_m: 0.25\n"
      "tracking:\n"
      "  robot_expiry_s: 2.0\n");
  WorldConfig c;
  read(node, c);
  EXPECT_EQ(c.latency_s, 0.05);
  EXPECT_EQ(c.predicates.side_x_m, 1.5);
  EXPECT_EQ(c.predicates.possession_radius_m, 0.25);
  EXPECT_EQ(c.predicates.ball_dead_band_m, 0.1);  // untouched default
  EXPECT_EQ(c.tracking.robot_expiry_s, 2.0);
}

TEST(WorldConfig, ErrorsPointAtTheKey) {
  struct Bad {
    const char* text;
    int line;
    const char* says;
  };
  const Bad cases[] = {
      {"latency_s: 2.0\n", 1, "latency_s"},
      {"latency_s: 0.1\nball:\n  radius_mm: 21\n", 3, "radius_mm"},
      {"predicates:\n  side_x_m: far\n", 2, "side_x_m"},
      {"tracking:\n  outlier_persist_frames: 0\n", 2, "outlier_persist_frames"},
      {"referee: 5\n", 1, "referee"},
  };
  for (const auto& b : cases) {
    auto node = config::Node::load_string(b.text, "world.yaml");
    WorldConfig c;
    try {
      read(node, c);
      ADD_FAILURE() << "accepted: " << b.text;
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.line(), b.line) << e.what();
      EXPECT_NE(std::string(e.what()).find(b.says), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace playmaker::world
