// The competition loop on loopback sockets (127.0.0.1 only) with a null link: SSL-Vision and
// referee packets go in, commands come out; malformed packets, a vanished camera and a broken
// playbook on reload do not stop it. Every loop is bounded in time (a few seconds at most).

#include "competition_loop.h"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "log_replay.h"
#include "playmaker/io/null_link.h"
#include "playmaker/io/referee_codec.h"
#include "playmaker/io/ssl_log.h"
#include "playmaker/io/udp_multicast.h"
#include "playmaker/play/parser.h"
#include "playmaker/source_tree.h"
#include "playmaker/vision/ssl_vision_codec.h"

namespace playmaker::app {
namespace {

namespace fs = std::filesystem;

// Ports apart from the io tests' (20000-59999), from the process id so parallel runs differ.
int test_port() {
  return 60000 + static_cast<int>(::getpid() % 5000);
}

io::MulticastConfig loopback(const std::string& group) {
  io::MulticastConfig c;
  c.group = group;
  c.port = test_port();
  c.interface_address = "127.0.0.1";
  c.loopback = true;
  c.ttl = 0;
  return c;
}

// A scratch folder with a copy of the team's plays, so that a test may break them.
fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / fmt::format("playmaker_app_{}_{}", ::getpid(), name);
  fs::remove_all(dir);
  fs::create_directories(dir / "plays");
  for (const auto& e : fs::directory_iterator(fs::path(PLAYMAKER_SOURCE_DIR) / "plays"))
    if (e.is_regular_file()) fs::copy_file(e.path(), dir / "plays" / e.path().filename());
  return dir;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::trunc) << text;
}

class CompetitionLoopTest : public ::testing::Test {
 protected:
  // `clock`: the loop's clock when not the fixture's own.
  void start(const std::string& name, Clock* clock = nullptr) {
    Clock& loop_clock = clock ? *clock : clock_;
    dir_ = scratch(name);
    app_ = load_app_config(default_config_path());
    app_.playbook = dir_ / "plays" / "main.plb";
    io::SslVisionSourceConfig vision;
    vision.network = loopback("224.5.23.2");
    io::GameControllerConfig referee;
    referee.network = loopback("224.5.23.1");
    LoopParts parts;
    parts.vision = make_ssl_vision_input(vision, loop_clock, app_.field, Logger::null());
    parts.referees.push_back(
        std::make_unique<io::GameControllerRefereeSource>(referee, loop_clock, Logger::null()));
    auto link = std::make_unique<io::NullRobotLink>();
    link_ = link.get();
    parts.link = std::move(link);
    vision_out_.emplace(vision.network);
    referee_out_.emplace(referee.network);
    LoopSettings settings;
    settings.weights_path = dir_ / "running.plb";
    settings.frame_log = dir_ / "logs" / "frames.jsonl";
    settings.ssl_log = ssl_log_;
    loop_ = std::make_unique<CompetitionLoop>(app_, settings, std::move(parts), loop_clock,
                                              Logger::null());
  }
  void TearDown() override {
    loop_.reset();
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  // Our five robots, theirs, and the ball, where SSL-Vision would see them.
  void send_vision() {
    DetectionFrame f;
    f.frame_number = frame_number_++;
    f.t_capture_s = clock_.now_s();
    f.t_sent_s = f.t_capture_s + 0.002;
    f.balls.push_back({{0.3, 0.1}, 0.95, Vec2(0.0, 0.0)});
    int k = 0;
    for (const int id : app_.team.robot_ids) {
      f.robots_blue.push_back({id, {-1.0 + 0.2 * k, -0.6 + 0.3 * k}, 0.0, 0.9, Vec2(0.0, 0.0)});
      f.robots_yellow.push_back({id, {1.0 - 0.2 * k, 0.6 - 0.3 * k}, 3.14, 0.9, Vec2(0.0, 0.0)});
      ++k;
    }
    ASSERT_TRUE(vision_out_->send(vision::encode_ssl_detection(f)));
  }
  void send_referee(RefereeCommand command, std::uint32_t counter) {
    RefereeMessage m;
    m.stage = RefereeStage::kNormalFirstHalf;
    m.command = command;
    m.command_counter = counter;
    m.goalie_blue = app_.team.goalie_id;
    m.goalie_yellow = 4;
    ASSERT_TRUE(referee_out_->send(io::encode_referee(m)));
  }
  // Steps the loop for `duration_s` of the simulated clock, a frame period at a time, sending
  // vision each frame (when `vision`) and the referee's command every sixth. The watchdogs and
  // timeouts see exactly `duration_s`, however loaded the machine: the short real wait is only for
  // the loopback packets to arrive (one that is late is read a frame later).
  void play_for(double duration_s, bool vision, RefereeCommand command, std::uint32_t counter) {
    const double period_s = app_.loop.frame_period_s;
    const int frames = static_cast<int>(std::lround(duration_s / period_s));
    for (int i = 0; i < frames; ++i) {
      if (vision) send_vision();
      if (i % 6 == 0) send_referee(command, counter);
      std::this_thread::sleep_for(std::chrono::milliseconds(3));  // loopback delivery
      loop_->step();
      check_frame();
      clock_.advance(period_s);
    }
  }
  void check_frame() {
    const TeamCommands& c = loop_->last_commands();
    std::set<int> ids;
    for (const RobotCommand& r : c.robots) {
      ids.insert(r.id);
      if (r.vel_robot_mps.norm() > 1e-3 || std::abs(r.angular_radps) > 1e-3) ++moving_;
    }
    const std::set<int> want(app_.team.robot_ids.begin(), app_.team.robot_ids.end());
    if (ids != want) ++frames_missing_robots_;
  }

  SimClock clock_;
  fs::path dir_;
  fs::path ssl_log_;  // LoopSettings::ssl_log for the next start()
  AppConfig app_;
  io::NullRobotLink* link_ = nullptr;
  std::optional<io::UdpMulticastSender> vision_out_;
  std::optional<io::UdpMulticastSender> referee_out_;
  std::unique_ptr<CompetitionLoop> loop_;
  std::uint64_t frame_number_ = 1;
  int moving_ = 0;
  int frames_missing_robots_ = 0;
};

TEST_F(CompetitionLoopTest, CommandsEveryRobotAndSurvivesMalformedPackets) {
  start("commands");
  play_for(1.0, true, RefereeCommand::kForceStart, 1);
  ASSERT_TRUE(referee_out_->send(std::string_view("\x12\x07not a referee packet")));
  ASSERT_TRUE(vision_out_->send(std::string_view("\xff\xff\xff not SSL-Vision")));
  play_for(1.0, true, RefereeCommand::kForceStart, 1);

  const LoopStats s = loop_->stats();
  EXPECT_GT(s.ticks, 60U);
  EXPECT_EQ(frames_missing_robots_, 0);
  EXPECT_GT(moving_, 0) << "FORCE_START with the ball loose: somebody should move";
  EXPECT_EQ(s.referee_malformed, 1U);
  EXPECT_GE(s.vision_malformed, 1U);
  EXPECT_GT(s.vision_frames, 60U);
  EXPECT_GT(s.referee_messages, 10U);
  EXPECT_FALSE(loop_->controller().trace().vision_stale);
  EXPECT_FALSE(link_->last_halt());
  EXPECT_EQ(link_->frames(), s.ticks);
}

TEST_F(CompetitionLoopTest, VanishedVisionMakesTheWatchdogStopTheRobots) {
  start("watchdog");
  play_for(0.5, true, RefereeCommand::kForceStart, 1);
  EXPECT_FALSE(loop_->controller().trace().vision_stale);
  // The camera goes away; the referee still speaks. Well past vision_timeout_s (0.25 s).
  play_for(0.2 + 2.0 * app_.loop.vision_timeout_s, false, RefereeCommand::kForceStart, 1);
  EXPECT_TRUE(loop_->controller().trace().vision_stale);
  EXPECT_TRUE(link_->last_halt());
  for (const RobotCommand& r : link_->last().robots) {
    EXPECT_EQ(r.vel_robot_mps.norm(), 0.0) << "robot " << r.id;
    EXPECT_EQ(r.angular_radps, 0.0) << "robot " << r.id;
  }
  EXPECT_EQ(frames_missing_robots_, 0);
  EXPECT_GT(loop_->stats().stale_ticks, 0U);
  // It comes back: the robots play again.
  play_for(0.3, true, RefereeCommand::kForceStart, 1);
  EXPECT_FALSE(loop_->controller().trace().vision_stale);
}

TEST_F(CompetitionLoopTest, ReloadWithABrokenPlaybookKeepsTheOldOne) {
  start("reload");
  play_for(0.2, true, RefereeCommand::kForceStart, 1);
  const int generation = loop_->reloader().generation();
  const std::size_t plays = loop_->controller().strategy().playbook().entries.size();
  ASSERT_GT(plays, 2U);

  write_text(dir_ / "plays" / "main.plb", "1 o_quick_shot\n1 no_such_play\nnot a weight\n");
  loop_->request_reload();
  play_for(0.1, true, RefereeCommand::kForceStart, 1);
  loop_->settle();  // the reload runs on the writer thread
  EXPECT_EQ(loop_->reloader().generation(), generation);
  EXPECT_EQ(loop_->controller().strategy().playbook().entries.size(), plays);
  EXPECT_EQ(loop_->stats().reloads_kept_old, 1U);
  EXPECT_EQ(frames_missing_robots_, 0);

  // Fixed between games, and the referee's HALT takes it.
  write_text(dir_ / "plays" / "main.plb", "1 o_quick_shot\n1 d_two_block\n");
  play_for(0.1, true, RefereeCommand::kHalt, 2);
  loop_->settle();
  EXPECT_EQ(loop_->reloader().generation(), generation + 1);
  EXPECT_EQ(loop_->controller().strategy().playbook().entries.size(), 2U);
  EXPECT_TRUE(link_->last_halt());
}

TEST_F(CompetitionLoopTest, GeometryPacketsUpdateTheField) {
  start("geometry");
  FieldGeometry field = app_.field;
  field.length_m = 9.0;
  field.width_m = 6.0;
  ASSERT_TRUE(vision_out_->send(vision::encode_ssl_geometry(field)));
  play_for(0.2, true, RefereeCommand::kStop, 1);
  EXPECT_EQ(loop_->stats().field_updates, 1U);
  // SSL-Vision repeats it: the same field is not applied again.
  ASSERT_TRUE(vision_out_->send(vision::encode_ssl_geometry(field)));
  play_for(0.2, true, RefereeCommand::kStop, 1);
  EXPECT_EQ(loop_->stats().field_updates, 1U);
  EXPECT_EQ(frames_missing_robots_, 0);
}

// `playmaker run --log`: the run's SSL log has the field, every frame's detections and referee
// messages and a frame record per tick, and replays to the same frame records (the controller at a
// competition is as deterministic given its input as in the simulator).
TEST_F(CompetitionLoopTest, AnSslLogOfTheRunReplaysToTheSameFrameRecords) {
  ssl_log_ = fs::temp_directory_path() / fmt::format("playmaker_run_{}.log.gz", ::getpid());
  start("ssl_log");
  play_for(1.0, true, RefereeCommand::kForceStart, 1);
  const LoopStats s = loop_->stats();
  const std::uint64_t ticks = s.ticks;
  loop_->shutdown();
  EXPECT_EQ(loop_->stats().ssl_log_dropped, 0U);
  EXPECT_TRUE(loop_->stats().ssl_log_error.empty());
  EXPECT_NE(to_text(loop_->stats()).find("SSL log"), std::string::npos);
  loop_.reset();

  std::map<std::int32_t, std::uint64_t> by_type;
  {
    io::LogReader reader(ssl_log_);
    vision::SslVisionDecoder decoder;
    bool first = true;
    while (auto r = reader.next()) {
      ++by_type[r->type];
      if (first) {  // the field comes first
        const auto p = decoder.decode(r->payload);
        EXPECT_TRUE(p && p->field && !p->detection);
        first = false;
      }
    }
    EXPECT_FALSE(reader.truncated());
  }
  EXPECT_EQ(by_type[static_cast<std::int32_t>(io::LogMessageType::kPlaymakerFrame)], ticks);
  EXPECT_GE(by_type[static_cast<std::int32_t>(io::LogMessageType::kVision2014)], s.vision_frames);
  EXPECT_EQ(by_type[static_cast<std::int32_t>(io::LogMessageType::kRefbox2013)],
            s.referee_messages);

  std::uint64_t replayed = 0, same = 0, moving = 0;
  (void)replay_log(ssl_log_,
                   {.config = app_,
                    .playbook = *play::load_playbook(app_.playbook).value,
                    .teams = {app_.team.color}},
                   [&](const ReplayTick& t) {
                     ++replayed;
                     RecordedFrame f = *t.frame;
                     f.tick_s = t.original->tick_s;
                     if (f == *t.original) ++same;
                     for (const RecordedRobot& r : f.us) moving += r.cmd_vel_mps.norm() > 0.0;
                   });
  EXPECT_EQ(replayed, ticks);
  EXPECT_EQ(same, ticks);
  EXPECT_GT(moving, 0U);
  fs::remove(ssl_log_);
}

// The clock run() paces itself by, simulated: its waits jump to the next frame, and once it reaches
// `stop_at_s` it raises the stop flag, as the signal handler would.
class StopAtClock final : public Clock {
 public:
  StopAtClock(double stop_at_s, std::atomic<bool>* stop) : stop_at_s_(stop_at_s), stop_(stop) {}
  [[nodiscard]] double now_s() const override { return now_s_; }
  void sleep_until(double t_s) override {
    now_s_ = std::max(now_s_, t_s);
    if (now_s_ >= stop_at_s_) stop_->store(true);
  }

 private:
  double now_s_ = 0.0;
  double stop_at_s_;
  std::atomic<bool>* stop_;
};

TEST_F(CompetitionLoopTest, RunStopsOnTheFlagHaltsTheRobotsSavesWeightsAndLogsEveryFrame) {
  std::atomic<bool> stop{false};
  std::atomic<bool> reload{false};
  // The "signal" 0.6 s in (a hair early, so that 36 periods' rounding cannot add a 37th frame).
  StopAtClock clock(0.6 - 1e-9, &stop);
  start("run", &clock);
  send_vision();
  send_referee(RefereeCommand::kForceStart, 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(3));  // loopback delivery
  loop_->run(stop, &reload, 5.0);                             // the duration is only a bound
  const LoopStats s = loop_->stats();
  EXPECT_EQ(s.ticks, 36U) << "0.6 s at 60 Hz";
  EXPECT_TRUE(link_->last_halt());
  for (const RobotCommand& r : link_->last().robots) EXPECT_EQ(r.vel_robot_mps.norm(), 0.0);
  EXPECT_TRUE(fs::exists(dir_ / "running.plb"));

  // One file for this run, with its start time in the name, read back by the frame log's reader.
  const fs::path written = loop_->frame_log_path();
  EXPECT_EQ(written.parent_path(), dir_ / "logs");
  EXPECT_EQ(written.extension(), ".jsonl");
  EXPECT_NE(written.filename().string().rfind("frames-", 0), std::string::npos) << written;
  loop_.reset();  // closes the log
  const io::FrameLogRead log = io::read_frame_log(written);
  ASSERT_TRUE(log.ok);
  EXPECT_TRUE(log.diagnostics.empty());
  EXPECT_EQ(log.records.size(), s.ticks);
  for (const io::FrameRecord& r : log.records)
    EXPECT_EQ(r.commands.size(), app_.team.robot_ids.size()) << "every robot in every frame";
  EXPECT_GT(s.tick_max_s, 0.0);
  EXPECT_FALSE(to_text(s).empty());
}

// grSim on this host: a UDP socket on 127.0.0.1 where grSim's command port would be.
TEST(CompetitionLoopGrSim, SendsEveryRobotsCommandsToGrSim) {
  const int rx = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(rx, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  socklen_t len = sizeof a;
  ::getsockname(rx, reinterpret_cast<sockaddr*>(&a), &len);

  MonotonicClock clock;
  AppConfig app = load_app_config(default_config_path());
  io::SslVisionSourceConfig vision;
  vision.network = loopback("224.5.23.2");
  vision.network.port = test_port() + 1;  // as grSim's 10020 differs from SSL-Vision's 10006
  LoopParts parts;
  parts.vision = make_ssl_vision_input(vision, clock, app.field, Logger::null());
  parts.link = std::make_unique<io::GrSimLink>(
      io::GrSimConfig{.address = "127.0.0.1", .port = ntohs(a.sin_port), .team_yellow = false});
  CompetitionLoop loop(app, LoopSettings{}, std::move(parts), clock, Logger::null());
  for (int i = 0; i < 5; ++i) loop.step();

  std::vector<std::uint8_t> buf(65536);
  int packets = 0;
  for (int i = 0; i < 100 && packets < 5; ++i) {
    const ssize_t n = ::recv(rx, buf.data(), buf.size(), 0);
    if (n < 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    ++packets;
    bool yellow = true;
    const auto got = io::decode_grsim_commands(std::span(buf.data(), static_cast<std::size_t>(n)),
                                               &yellow, nullptr);
    ASSERT_TRUE(got);
    EXPECT_FALSE(yellow);
    std::set<int> ids;
    for (const RobotCommand& r : got->robots) ids.insert(r.id);
    EXPECT_EQ(ids, std::set<int>(app.team.robot_ids.begin(), app.team.robot_ids.end()));
  }
  EXPECT_EQ(packets, 5);
  ::close(rx);
}

TEST(CompetitionConfig, TheShippedFileLoads) {
  const CompetitionConfig c =
      load_competition_config(fs::path(PLAYMAKER_SOURCE_DIR) / "config" / "competition.yaml");
  EXPECT_EQ(c.vision_input, VisionInput::kSslVision);
  EXPECT_EQ(c.ssl_vision.network.port, 10006);
  EXPECT_EQ(c.game_controller.network.group, "224.5.23.1");
  EXPECT_EQ(c.game_controller.network.port, 10003);
  EXPECT_EQ(c.link, LinkKind::kRadio);
  EXPECT_EQ(c.weights_path.filename(), "running.plb");
  EXPECT_TRUE(fs::exists(c.controller_config));
  (void)load_app_config(c.controller_config);
}

TEST(CompetitionConfig, AnUnknownKeyIsAnErrorWithItsLine) {
  const fs::path p = fs::temp_directory_path() / fmt::format("playmaker_comp_{}.yaml", ::getpid());
  write_text(p, "controller: playmaker.yaml\nlink: radio\nlinx: grsim\n");
  try {
    (void)load_competition_config(p);
    ADD_FAILURE() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line(), 3);
  }
  fs::remove(p);
}

}  // namespace
}  // namespace playmaker::app
