// `playmaker run --view` from outside: the real competition loop, with SSL-Vision and the game
// controller on loopback multicast (support.h) and no radio (--dry-run), serves the live view;
// a WebSocket client as the page is gets the run's snapshots, frame after frame, of what the
// controller sees and does.

#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>

#include "../ws_test_client.h"
#include "view_process.h"

namespace playmaker::safety {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

const std::vector<int> kIds{0, 1, 2, 3, 4};

TEST(CompetitionView, ThePageGetsTheRunsSnapshotsOverItsWebSocket) {
  const RunFiles files = make_run_files("view");
  FieldSenders senders(files.vision, files.referee, kIds);
  senders.command(RefereeCommand::kForceStart);
  Process process({playmaker_binary().string(), "run", "--config", files.competition.string(),
                   "--no-console", "--dry-run", "--view", "0"},
                  files.dir / "stdout.txt", files.dir / "stderr.txt");
  const std::optional<int> port = wait_for_view_port(files.dir / "stderr.txt", 20.0);
  ASSERT_TRUE(port.has_value()) << read_text(files.dir / "stderr.txt");
  EXPECT_NE(testing_ws::http_body(*port, "/").find("view.js"), std::string::npos);

  testing_ws::WsClient page(*port);
  ASSERT_TRUE(page.upgraded());
  // Snapshots keep coming, each a later frame of the loop; wait for one in which the controller
  // sees its robots (the first frames may come before the first camera frame).
  std::optional<nlohmann::json> first;
  std::optional<nlohmann::json> seen;
  int received = 0;
  const double start = now_s();
  while (now_s() - start < 10.0 && !(seen && received >= 10)) {
    const std::optional<std::string> m = page.next(milliseconds(2000));
    ASSERT_TRUE(m.has_value()) << "no snapshot within 2 s\n" << read_text(files.dir / "stderr.txt");
    nlohmann::json j = nlohmann::json::parse(*m);
    ++received;
    if (!first) first = j;
    if (j.at("robots").size() >= kIds.size()) seen = std::move(j);
  }
  ASSERT_TRUE(seen.has_value()) << "no snapshot with our robots in 10 s";
  EXPECT_GT(seen->at("frame").get<std::uint64_t>(), first->at("frame").get<std::uint64_t>());
  EXPECT_GT(seen->at("t_s").get<double>(), first->at("t_s").get<double>());
  const nlohmann::json& team = seen->at("teams").at(0);
  EXPECT_EQ(team.at("color"), "blue");
  EXPECT_EQ(team.at("robots").size(), kIds.size());
  EXPECT_EQ(seen->at("referee").at("command"), "FORCE_START");
  EXPECT_EQ(seen->at("sim_control"), false);
  EXPECT_FALSE(team.at("play").get<std::string>().empty());

  // The page may not steer a competition run: told so, and nothing changes.
  page.send_raw(testing_ws::masked_text(R"({"cmd":"referee","command":"HALT"})"));
  bool refused = false;
  for (int i = 0; i < 200 && !refused; ++i) {
    const std::optional<std::string> m = page.next(milliseconds(2000));
    ASSERT_TRUE(m.has_value());
    refused = nlohmann::json::parse(*m).value("reply", "") == "error";
  }
  EXPECT_TRUE(refused);

  process.signal(SIGINT);
  EXPECT_EQ(process.wait(10.0), std::optional<int>(0)) << read_text(files.dir / "stderr.txt");
  if (!HasFailure()) fs::remove_all(files.dir);
}

}  // namespace
}  // namespace playmaker::safety
