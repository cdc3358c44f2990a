// The real `playmaker run` process driven from outside as at a competition (support.h): a pty as
// the radio, SSL-Vision and the game controller on loopback multicast, signals. Each phase checks
// what reached the radio, packet by packet, and prints the stop latency it measured.
//
// Bounds: a frame is 16.7 ms and the watchdog's timeout 0.25 s; the bounds below allow three
// frames on top (the fake camera's and the loop's phases, the pty's delivery) and a busy 2-core
// machine. The latencies printed are the figures worth reading.

#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include <fmt/format.h>

#include "playmaker/io/frame_log.h"
#include "playmaker/play/weights.h"
#include "support.h"

namespace playmaker::safety {
namespace {

namespace fs = std::filesystem;

const std::vector<int> kIds{0, 1, 2, 3, 4};
constexpr double kTimeout_s = 0.25;  // loop.vision_timeout_s of the run files
constexpr double kFrame_s = 1.0 / 60.0;
constexpr double kSlack_s = 4 * kFrame_s;
// A frame that waits for the radio (a blocking write, a reopen that hangs) takes tens of
// milliseconds or forever; the target, no frame over 2 ms, is a figure this test prints
// (quiet machine: 0.45-0.87 ms), not a bound it can hold on a shared machine: timing targets
// belong to benchmarks, and this bound only catches the wait.
constexpr double kSlowestFrame_s = 0.020;

void sleep_s(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

// Waits until the radio has carried a packet for every id (the process is up and playing).
bool wait_for_packets(const RadioPeer& radio, double timeout_s) {
  const double start = now_s();
  while (now_s() - start < timeout_s) {
    const auto p = radio.packets(start, now_s());
    bool all = true;
    for (const int id : kIds)
      all = all && std::any_of(p.begin(), p.end(), [id](const Packet& q) { return q.id == id; });
    if (all) return true;
    sleep_s(0.05);
  }
  return false;
}

class CompetitionSafety : public ::testing::Test {
 protected:
  void start(const std::string& name, std::vector<std::string> extra = {}) {
    files_ = make_run_files(name);
    radio_ = std::make_unique<RadioPeer>(files_.radio);
    senders_ = std::make_unique<FieldSenders>(files_.vision, files_.referee, kIds);
    senders_->command(RefereeCommand::kForceStart);
    std::vector<std::string> args{playmaker_binary().string(),
                                  "run",
                                  "--config",
                                  files_.competition.string(),
                                  "--no-console",
                                  "--log-level",
                                  "info"};
    args.insert(args.end(), extra.begin(), extra.end());
    process_ =
        std::make_unique<Process>(args, files_.dir / "stdout.txt", files_.dir / "stderr.txt");
    ASSERT_TRUE(wait_for_packets(*radio_, 20.0)) << "no packets from the process\n"
                                                 << stderr_text();
  }
  void TearDown() override {
    process_.reset();
    senders_.reset();
    radio_.reset();
    if (!HasFailure()) fs::remove_all(files_.dir);
  }
  std::string stderr_text() const { return read_text(files_.dir / "stderr.txt"); }
  // Every id got packets at (nearly) the frame rate over the window.
  void expect_every_id_at_frame_rate(double from_s, double to_s, const char* phase) {
    const auto p = radio_->packets(from_s, to_s);
    for (const int id : kIds)
      EXPECT_GE(rate(p, id, from_s, to_s), 45.0) << phase << ": robot " << id;
  }

  RunFiles files_;
  std::unique_ptr<RadioPeer> radio_;
  std::unique_ptr<FieldSenders> senders_;
  std::unique_ptr<Process> process_;
};

TEST_F(CompetitionSafety, EveryFaultStopsTheRobotsAndTheRunEndsHalted) {
  start("phases");
  std::vector<std::string> report;

  // Normal play: every id at the frame rate, nobody halted, somebody moving.
  double t0 = now_s();
  sleep_s(2.0);
  double t1 = now_s();
  {
    const auto p = radio_->packets(t0 + 1.0, t1);
    expect_every_id_at_frame_rate(t0 + 1.0, t1, "normal play");
    EXPECT_TRUE(std::none_of(p.begin(), p.end(), [](const Packet& q) { return q.halt; }))
        << "normal play: a halted robot";
    EXPECT_TRUE(std::any_of(p.begin(), p.end(), [](const Packet& q) { return q.moving(); }))
        << "normal play: nobody moves";
  }

  // One robot vanishes: it keeps getting packets, all of them stops after the timeout; the
  // others play on.
  Scene scene;
  scene.hidden_ids = {2};
  t0 = now_s();
  senders_->set_scene(scene);
  sleep_s(2.5);
  t1 = now_s();
  {
    const auto p = radio_->packets(t0, t1);
    EXPECT_GE(rate(p, 2, t0, t1), 45.0) << "the vanished robot must keep getting packets";
    const auto since = halted_since(p, 2, t0, t1);
    ASSERT_TRUE(since) << "the vanished robot was not stopped\n" << stderr_text();
    EXPECT_LE(*since - t0, kTimeout_s + kSlack_s);
    report.push_back(fmt::format("one robot vanishes: halted {:.0f} ms after its last detection",
                                 (*since - t0) * 1e3));
    for (const int id : {0, 1, 3})
      EXPECT_FALSE(halted_since(p, id, t0 + 1.0, t1)) << "robot " << id << " stopped too";
  }

  // Two cameras, robots 0 and 1 seen only by camera 1; then camera 1 dies: only they stop.
  scene = Scene{};
  scene.camera_ids = {0, 1};
  scene.only_on_camera = {{0, 1}, {1, 1}};
  senders_->set_scene(scene);
  sleep_s(1.0);
  scene.camera_ids = {0};
  t0 = now_s();
  senders_->set_scene(scene);
  sleep_s(1.5);
  t1 = now_s();
  {
    const auto p = radio_->packets(t0, t1);
    expect_every_id_at_frame_rate(t0, t1, "one camera of two dies");
    double worst = 0.0;
    for (const int id : {0, 1}) {
      const auto since = halted_since(p, id, t0, t1);
      ASSERT_TRUE(since) << "camera 1 died: robot " << id << " (only it saw) was not stopped";
      worst = std::max(worst, *since - t0);
    }
    EXPECT_LE(worst, kTimeout_s + kSlack_s);
    for (const int id : {2, 3})
      EXPECT_FALSE(halted_since(p, id, t0 + 0.5, t1))
          << "camera 1 died: robot " << id << " (camera 0 sees it) stopped too";
    report.push_back(fmt::format(
        "one camera of two dies: the robots only it saw halted {:.0f} ms after its last frame",
        worst * 1e3));
  }

  // Vision back for all, then frames that hold nothing: everybody stops.
  senders_->set_scene(Scene{});
  sleep_s(1.0);
  scene = Scene{};
  scene.empty = true;
  t0 = now_s();
  senders_->set_scene(scene);
  sleep_s(1.5);
  t1 = now_s();
  {
    const auto p = radio_->packets(t0, t1);
    expect_every_id_at_frame_rate(t0, t1, "empty frames");
    double worst = 0.0;
    for (const int id : kIds) {
      const auto since = halted_since(p, id, t0, t1);
      ASSERT_TRUE(since) << "empty frames: robot " << id << " was not stopped\n" << stderr_text();
      worst = std::max(worst, *since - t0);
    }
    EXPECT_LE(worst, kTimeout_s + kSlack_s);
    report.push_back(
        fmt::format("empty detection frames: all halted {:.0f} ms after the first", worst * 1e3));
  }

  // Vision back: the robots move again.
  t0 = now_s();
  senders_->set_scene(Scene{});
  sleep_s(1.5);
  t1 = now_s();
  {
    const auto p = radio_->packets(t0 + 0.5, t1);
    EXPECT_TRUE(std::any_of(p.begin(), p.end(), [](const Packet& q) { return q.moving(); }))
        << "vision back: nobody moves";
    for (const int id : kIds)
      EXPECT_FALSE(halted_since(p, id, t0 + 0.5, t1)) << "vision back: robot " << id << " halted";
  }

  // HALT: every robot halted in the next frame.
  t0 = now_s();
  senders_->command(RefereeCommand::kHalt);
  sleep_s(1.0);
  t1 = now_s();
  {
    const auto p = radio_->packets(t0, t1);
    double worst = 0.0;
    for (const int id : kIds) {
      const auto since = halted_since(p, id, t0, t1);
      ASSERT_TRUE(since) << "HALT: robot " << id << " was not halted";
      worst = std::max(worst, *since - t0);
    }
    EXPECT_LE(worst, 2 * kFrame_s + kSlack_s);
    report.push_back(fmt::format("HALT: all halted {:.1f} ms after the command", worst * 1e3));
  }
  senders_->command(RefereeCommand::kForceStart);
  sleep_s(1.0);

  // The radio unplugged and back: the process reconnects by itself and every robot gets packets.
  const std::uint64_t garbage_before = radio_->garbage_bytes();
  const double t_unplug = now_s();
  radio_->unplug();
  sleep_s(0.6);
  t0 = now_s();
  const double t_plug = t0;
  radio_->plug();
  ASSERT_TRUE(wait_for_packets(*radio_, 3.0)) << "no packets after the radio came back\n"
                                              << stderr_text();
  {
    const auto p = radio_->packets(t0, now_s());
    const double first = p.empty() ? 0.0 : p.front().t_s;
    report.push_back(fmt::format("radio unplugged 0.6 s: packets again {:.0f} ms after it was back",
                                 (first - t0) * 1e3));
    EXPECT_LE(first - t0, 0.1 + 0.5);  // reopen_interval_s of the run files, and slack
  }
  sleep_s(1.0);
  EXPECT_EQ(radio_->garbage_bytes(), garbage_before) << "a torn or corrupt packet on the wire";

  // SIGINT: the halt goes out, the weights are saved, exit 0.
  t0 = now_s();
  process_->signal(SIGINT);
  const std::optional<int> code = process_->wait(10.0);
  t1 = now_s();
  ASSERT_TRUE(code) << "the process did not exit after SIGINT";
  EXPECT_EQ(*code, 0) << stderr_text();
  sleep_s(0.05);
  {
    const auto p = radio_->packets(t0, now_s());
    for (const int id : kIds) {
      const auto since = halted_since(p, id, t0, now_s());
      EXPECT_TRUE(since) << "SIGINT: robot " << id << " not halted at the end";
      if (since)
        report.push_back(fmt::format("SIGINT: robot {} halted {:.0f} ms after the signal", id,
                                     (*since - t0) * 1e3));
    }
  }
  EXPECT_TRUE(fs::exists(files_.weights)) << "the weights were not saved";
  const std::optional<play::WeightsParse> w = play::load_weights(files_.weights);
  ASSERT_TRUE(w);
  EXPECT_FALSE(w->entries.empty());
  EXPECT_EQ(radio_->garbage_bytes(), garbage_before);
  // The frames while the radio was away and coming back, from the process's own frame log. Its
  // loop clock is put on ours by the first frame: its packets reached the pty within a frame.
  {
    std::vector<fs::path> logs;
    for (const auto& e : fs::directory_iterator(files_.dir / "logs")) logs.push_back(e.path());
    ASSERT_EQ(logs.size(), 1u) << "one frame log file per run";
    const io::FrameLogRead log = io::read_frame_log(logs.front());
    ASSERT_TRUE(log.ok);
    ASSERT_FALSE(log.records.empty());
    const std::vector<Packet> all = radio_->packets(0.0, now_s());
    ASSERT_FALSE(all.empty());
    const double offset_s = all.front().t_s - log.records.front().t_s;
    const double from_s = t_unplug - 0.1 - offset_s, to_s = t_plug + 1.0 - offset_s;
    double worst_s = 0.0;
    int frames = 0;
    for (const io::FrameRecord& r : log.records) {
      if (r.t_s < from_s || r.t_s > to_s) continue;
      ++frames;
      worst_s = std::max(worst_s, r.frame_time_s);
    }
    EXPECT_GT(frames, 60);
    EXPECT_LT(worst_s, kSlowestFrame_s) << "a frame waited for the radio";
    report.push_back(
        fmt::format("radio away and back: {} frames, the slowest {:.3f} ms to its send", frames,
                    worst_s * 1e3));
  }
  std::printf("exit after SIGINT in %.0f ms\n", (t1 - t0) * 1e3);
  for (const std::string& line : report) std::printf("%s\n", line.c_str());
  std::printf("%s", read_text(files_.dir / "stdout.txt").c_str());
  // What the command gate corrected, as the process logged it.
  std::istringstream err(stderr_text());
  for (std::string line; std::getline(err, line);)
    if (line.find("] gate:") != std::string::npos) std::printf("%s\n", line.c_str());
}

TEST_F(CompetitionSafety, ASecondSigintExitsAtOnceWithTheRobotsHalted) {
  start("second_sigint");
  sleep_s(1.0);
  const double t0 = now_s();
  process_->signal(SIGINT);
  sleep_s(0.005);
  process_->signal(SIGINT);
  const std::optional<int> code = process_->wait(5.0);
  const double t1 = now_s();
  ASSERT_TRUE(code) << "no exit after two SIGINTs";
  EXPECT_TRUE(*code == 0 || *code == 130) << *code << "\n" << stderr_text();
  sleep_s(0.05);
  const auto p = radio_->packets(t0, now_s());
  for (const int id : kIds)
    EXPECT_TRUE(halted_since(p, id, t0, now_s())) << "robot " << id << " not halted at the exit";
  EXPECT_LT(t1 - t0, 1.0);
  std::printf("two SIGINTs: exit %d after %.0f ms, every robot halted\n", *code, (t1 - t0) * 1e3);
}

}  // namespace
}  // namespace playmaker::safety
