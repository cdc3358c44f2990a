#include "playmaker/exec/strategy_config.h"
#include "playmaker/source_tree.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace playmaker::exec {
namespace {

TEST(StrategyConfig, TheShippedFileHoldsThe2002Defaults) {
  auto node = config::Node::load_file(std::filesystem::path(PLAYMAKER_SOURCE_DIR) / "config" /
                                      "strategy.yaml");
  StrategyConfig cfg;
  read(node, cfg);
  EXPECT_EQ(cfg, StrategyConfig{});
  EXPECT_DOUBLE_EQ(cfg.executor.role_switch_bias_s, 0.3);
  EXPECT_DOUBLE_EQ(cfg.executor.opportunism_time_s, 0.5);
  EXPECT_DOUBLE_EQ(cfg.executor.opportunism_bias_s, 0.2);
  EXPECT_DOUBLE_EQ(cfg.executor.default_timeout_s, 25.0);
  EXPECT_DOUBLE_EQ(cfg.credit.credit_min_runtime_s, 1.0);
  EXPECT_DOUBLE_EQ(cfg.credit.responsible_min_runtime_s, 2.0);
  EXPECT_DOUBLE_EQ(cfg.credit.responsible_max_runtime_s, 4.0);
  EXPECT_DOUBLE_EQ(cfg.adaptation.c_succeeded, 4.0);
  EXPECT_DOUBLE_EQ(cfg.adaptation.c_completed, 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(cfg.adaptation.c_aborted, 0.75);
  EXPECT_DOUBLE_EQ(cfg.adaptation.c_failed, 0.25);
}

TEST(StrategyConfig, ReadsChoicesAndRejectsUnknownKeys) {
  auto node = config::Node::load_string(
      "executor:\n  assignment: optimal\n  optimal_tier_ends: [1, 3]\n"
      "  opportunism_min_shot_lead_s: 0.1\n"
      "credit:\n  shot_on_target_completes: false\n  shot_min_speed_mps: 2\n"
      "adaptation:\n  rule: normalized\nweights_path: logs/blue.plb\n");
  StrategyConfig cfg;
  read(node, cfg);
  EXPECT_EQ(cfg.executor.assignment, AssignmentMethod::kOptimal);
  EXPECT_EQ(cfg.executor.optimal_tier_ends, (std::vector<int>{1, 3}));
  EXPECT_EQ(cfg.executor.opportunism_min_shot_lead_s, 0.1);
  EXPECT_FALSE(StrategyConfig{}.executor.opportunism_min_shot_lead_s) << "unset in 2002";
  EXPECT_EQ(cfg.adaptation.rule, play::AdaptationRule::kNormalized);
  EXPECT_FALSE(cfg.credit.shot_on_target_completes);
  EXPECT_DOUBLE_EQ(cfg.credit.shot_min_speed_mps, 2.0);
  EXPECT_EQ(cfg.weights_path, "logs/blue.plb");

  auto unknown = config::Node::load_string("credit:\n  credit_min_s: 1\n", "s.yaml");
  EXPECT_THROW(read(unknown, cfg), config::ConfigError);
}

TEST(StrategyConfig, ATacticTextThatDoesNotParseIsAnErrorAtItsKey) {
  auto node =
      config::Node::load_string("executor:\n  offense_opportunity: \"shoot X\"\n", "strategy.yaml");
  StrategyConfig cfg;
  try {
    read(node, cfg);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.file(), "strategy.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("shoot X"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace playmaker::exec
