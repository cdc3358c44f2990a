// The referee sources: the game controller on loopback multicast (127.0.0.1 only), the legacy
// serial box on a pseudo-terminal, the console on a pipe. Every wait is bounded (about a second).

#include "playmaker/io/referee_source.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <future>
#include <memory>
#include <string>
#include <thread>

#include "playmaker/io/console_referee.h"
#include "playmaker/io/referee_codec.h"
#include "playmaker/io/udp_multicast.h"

namespace playmaker::io {
namespace {

MulticastConfig loopback_referee() {
  MulticastConfig c;
  c.group = "224.5.23.1";
  // Away from the vision tests' ports (20000 + pid % 20000), so parallel runs do not mix.
  c.port = 40000 + static_cast<int>(::getpid() % 20000);
  c.interface_address = "127.0.0.1";
  c.loopback = true;
  c.ttl = 0;
  return c;
}

// Polls until `n` messages (or characters) arrived, or a second has passed.
RefereeInput poll_for(RefereeSource& source, std::size_t n) {
  RefereeInput in;
  for (int i = 0; i < 200 && in.messages.size() + in.legacy.size() < n; ++i) {
    source.poll(&in);
    if (in.messages.size() + in.legacy.size() < n)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return in;
}

TEST(GameControllerRefereeSource, DeliversPacketsAndDropsMalformedOnes) {
  SimClock clock(5.0);
  GameControllerConfig config;
  config.network = loopback_referee();
  GameControllerRefereeSource source(config, clock);
  UdpMulticastSender sender(config.network);

  RefereeMessage m;
  m.command = RefereeCommand::kPrepareKickoffBlue;
  m.command_counter = 3;
  m.score_blue = 1;
  ASSERT_TRUE(sender.send(encode_referee(m)));
  ASSERT_TRUE(sender.send(std::string_view("\x08\x01garbage that is not a Referee")));
  m.command = RefereeCommand::kNormalStart;
  m.command_counter = 4;
  ASSERT_TRUE(sender.send(encode_referee(m)));

  const RefereeInput in = poll_for(source, 2);
  ASSERT_EQ(in.messages.size(), 2U);
  EXPECT_EQ(in.messages[0].command, RefereeCommand::kPrepareKickoffBlue);
  EXPECT_EQ(in.messages[0].score_blue, 1);
  EXPECT_DOUBLE_EQ(in.messages[0].t_s, 5.0);  // stamped on our clock
  EXPECT_EQ(in.messages[1].command, RefereeCommand::kNormalStart);
  EXPECT_EQ(source.stats().received, 2U);
  EXPECT_EQ(source.stats().malformed, 1U);
}

TEST(GameControllerRefereeSource, PollWithNothingWaitingReturnsAtOnce) {
  SimClock clock;
  GameControllerConfig config;
  config.network = loopback_referee();
  GameControllerRefereeSource source(config, clock);
  RefereeInput in;
  // A blocking poll would wait for a packet that never comes. Not a timing bound (those flake on
  // a loaded machine or under the sanitizers): 5 s is "never" for a non-blocking read.
  auto polled = std::async(std::launch::async, [&] { source.poll(&in); });
  ASSERT_EQ(polled.wait_for(std::chrono::seconds(5)), std::future_status::ready)
      << "poll() blocked with nothing waiting";
  EXPECT_TRUE(in.messages.empty());
}

std::size_t count_containing(const std::vector<LogRecord>& records, const std::string& text) {
  std::size_t n = 0;
  for (const LogRecord& r : records) n += r.message.find(text) != std::string::npos;
  return n;
}

RefereeMessage named(RefereeCommand command, std::uint32_t counter, std::string blue,
                     std::string yellow) {
  RefereeMessage m;
  m.command = command;
  m.command_counter = counter;
  m.blue_team_name = std::move(blue);
  m.yellow_team_name = std::move(yellow);
  return m;
}

// Another field's game controller on a shared network: its messages name other teams. They are
// ignored, counted, and said once per pair of names; ours arrive whichever colour we play.
TEST(GameControllerRefereeSource, IgnoresMessagesThatDoNotNameOurTeam) {
  SimClock clock;
  GameControllerConfig config;
  config.network = loopback_referee();
  config.network.port += 1;
  config.team_name = "Playmaker";
  std::vector<LogRecord> records;
  GameControllerRefereeSource source(config, clock, Logger::capture(&records));
  UdpMulticastSender sender(config.network);
  ASSERT_TRUE(
      sender.send(encode_referee(named(RefereeCommand::kForceStart, 1, "TIGERs", "ER-Force"))));
  ASSERT_TRUE(
      sender.send(encode_referee(named(RefereeCommand::kForceStart, 2, "TIGERs", "ER-Force"))));
  ASSERT_TRUE(sender.send(encode_referee(named(RefereeCommand::kStop, 3, " playmaker", "KIKS"))));
  ASSERT_TRUE(sender.send(encode_referee(named(RefereeCommand::kNormalStart, 4, "", ""))));
  ASSERT_TRUE(sender.send(encode_referee(named(RefereeCommand::kHalt, 5, "KIKS", "PLAYMAKER"))));
  RefereeInput in;
  for (int i = 0; i < 200 && source.stats().received + source.stats().foreign_teams < 5; ++i) {
    source.poll(&in);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_EQ(in.messages.size(), 2u);
  EXPECT_EQ(in.messages[0].command, RefereeCommand::kStop);
  EXPECT_EQ(in.messages[0].blue_team_name, " playmaker");
  EXPECT_EQ(in.messages[1].command, RefereeCommand::kHalt);
  EXPECT_EQ(source.stats().received, 2u);
  EXPECT_EQ(source.stats().foreign_teams, 3u);
  EXPECT_EQ(count_containing(records,
                             "ignoring referee messages for blue 'TIGERs' and yellow "
                             "'ER-Force': neither is our team_name 'Playmaker'"),
            1u);
  EXPECT_EQ(count_containing(records, "for blue '' and yellow ''"), 1u);
  EXPECT_EQ(count_containing(records, "team_name is empty"), 0u);

  config.team_name = "";
  config.network.port += 10;
  records.clear();
  GameControllerRefereeSource any(config, clock, Logger::capture(&records));
  EXPECT_EQ(count_containing(records, "team_name is empty: referee messages for any teams"), 1u);
}

TEST(GameControllerRefereeSource, AnEmptyTeamNameAcceptsAnyTeams) {
  RefereeMessage m = named(RefereeCommand::kStop, 1, "TIGERs", "ER-Force");
  EXPECT_TRUE(names_our_team(m, ""));
  EXPECT_TRUE(names_our_team(m, "  "));
  EXPECT_TRUE(names_our_team(m, "er-force "));
  EXPECT_FALSE(names_our_team(m, "ER"));
  EXPECT_FALSE(names_our_team(RefereeMessage{}, "Playmaker"));
}

TEST(GameControllerRefereeSource, DropsAndCountsPacketsFromSendersNotAllowed) {
  SimClock clock;
  GameControllerConfig config;
  config.network = loopback_referee();
  config.network.port += 2;
  config.network.allowed_sources = {"10.1.2.3"};
  std::vector<LogRecord> records;
  GameControllerRefereeSource source(config, clock, Logger::capture(&records));
  UdpMulticastSender sender(config.network);
  for (std::uint32_t i = 0; i < 4; ++i)
    ASSERT_TRUE(sender.send(encode_referee(named(RefereeCommand::kHalt, i, "a", "b"))));
  RefereeInput in;
  for (int i = 0; i < 200 && source.stats().foreign_senders < 4; ++i) {
    source.poll(&in);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_TRUE(in.messages.empty());
  EXPECT_EQ(source.stats().foreign_senders, 4u);
  EXPECT_EQ(source.stats().received, 0u);
  EXPECT_EQ(source.stats().malformed, 0u);
  EXPECT_EQ(count_containing(records, "dropping datagrams from 127.0.0.1"), 1u);
}

TEST(GameControllerRefereeSource, RejoinsAfterSilenceOnItsClockAndWarnsOfNoInterface) {
  SimClock clock;
  GameControllerConfig config;
  config.network = loopback_referee();
  config.network.port += 3;
  config.network.rejoin_after_s = 0.5;
  std::vector<LogRecord> records;
  GameControllerRefereeSource source(config, clock, Logger::capture(&records));
  RefereeInput in;
  source.poll(&in);
  clock.advance(0.5);
  source.poll(&in);
  source.poll(&in);
  EXPECT_EQ(source.stats().rejoins, 1u);
  EXPECT_EQ(count_containing(records, "no network interface"), 0u) << "127.0.0.1 is named";

  config.network.port += 1;
  config.network.interface_address.clear();
  records.clear();
  try {
    GameControllerRefereeSource any(config, clock, Logger::capture(&records));
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << "no default multicast route here: " << e.what();
  }
  EXPECT_EQ(count_containing(records, "Set referee.game_controller.network.interface"), 1u);
}

TEST(GameControllerConfig, ReadsTeamNameAndNetworkFilters) {
  auto n = config::Node::load_string(
      "team_name: Playmaker\nnetwork: {allowed_sources: [10.0.0.7], rejoin_after_s: 3}\n",
      "gc.yaml");
  GameControllerConfig c;
  read(n, c);
  EXPECT_EQ(c.team_name, "Playmaker");
  EXPECT_EQ(c.network.allowed_sources, std::vector<std::string>{"10.0.0.7"});
  EXPECT_DOUBLE_EQ(c.network.rejoin_after_s, 3.0);
  EXPECT_EQ(c.network.group, "224.5.23.1") << "the game controller's defaults stay";
  EXPECT_TRUE(GameControllerConfig{}.team_name.empty());
}

// A pseudo-terminal: we write what the referee box would send to the master side, the source
// reads the slave side as its serial port.
struct Pty {
  int master = -1;
  std::string slave;
  Pty() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return;
    slave = ::ptsname(master);
  }
  ~Pty() {
    if (master >= 0) ::close(master);
  }
};

TEST(SerialRefereeSource, ReadsLegacyCharactersFromThePort) {
  Pty pty;
  if (pty.slave.empty()) GTEST_SKIP() << "no pseudo-terminals here";
  SimClock clock;
  SerialRefereeConfig config;
  config.device = pty.slave;
  SerialRefereeSource source(config, clock);
  RefereeInput in;
  source.poll(&in);  // opens the port
  ASSERT_TRUE(source.connected());
  ASSERT_EQ(::write(pty.master, "HSk ", 4), 4);
  in = poll_for(source, 4);
  EXPECT_EQ(std::string(in.legacy.begin(), in.legacy.end()), "HSk ");
}

TEST(SerialRefereeSource, ALostPortIsClosedReportedAndRetried) {
  auto pty = std::make_unique<Pty>();
  if (pty->slave.empty()) GTEST_SKIP() << "no pseudo-terminals here";
  SimClock clock;
  SerialRefereeConfig config;
  config.device = pty->slave;
  config.reopen_interval_s = 0.5;
  std::vector<LogRecord> records;
  SerialRefereeSource source(config, clock, Logger::capture(&records));
  RefereeInput in;
  source.poll(&in);
  ASSERT_TRUE(source.connected());
  pty.reset();  // the cable is pulled: the slave side reads EIO
  for (int i = 0; i < 3 && source.connected(); ++i) source.poll(&in);
  EXPECT_FALSE(source.connected());
  EXPECT_EQ(source.stats().failures, 1U);
  for (int i = 0; i < 4; ++i) {  // retried every 0.5 s, reported once
    clock.advance(0.6);
    source.poll(&in);
  }
  int errors = 0;
  for (const LogRecord& r : records) errors += r.level == LogLevel::kError ? 1 : 0;
  EXPECT_EQ(errors, 2);  // "lost", then "cannot open" once
}

TEST(SerialRefereeSource, AMissingPortIsRetriedAtTheInterval) {
  SimClock clock;
  SerialRefereeConfig config;
  config.device = "/dev/playmaker-no-such-port";
  config.reopen_interval_s = 1.0;
  SerialRefereeSource source(config, clock);
  RefereeInput in;
  source.poll(&in);
  EXPECT_FALSE(source.connected());
  clock.advance(0.5);
  source.poll(&in);  // too early to try again; no error, no wait
  clock.advance(0.6);
  source.poll(&in);
  EXPECT_FALSE(source.connected());
  EXPECT_TRUE(in.legacy.empty());
}

TEST(ConsoleRefereeSource, TurnsTypedLinesIntoMessagesWithCountersAndScore) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  SimClock clock(2.0);
  ConsoleRefereeSource source(clock, Logger::null(), fds[0]);
  const std::string typed = "halt\nkickoff blue\nbogus\ngoal yellow\nplacement blue 1000 -500\nsto";
  ASSERT_EQ(::write(fds[1], typed.data(), typed.size()), static_cast<ssize_t>(typed.size()));
  RefereeInput in;
  source.poll(&in);
  ASSERT_EQ(in.messages.size(), 4U);  // "sto" is not finished yet
  EXPECT_EQ(in.messages[0].command, RefereeCommand::kHalt);
  EXPECT_EQ(in.messages[1].command, RefereeCommand::kPrepareKickoffBlue);
  EXPECT_GT(in.messages[1].command_counter, in.messages[0].command_counter);
  EXPECT_EQ(in.messages[2].command, RefereeCommand::kStop);
  EXPECT_EQ(in.messages[2].score_yellow, 1);
  EXPECT_EQ(in.messages[3].command, RefereeCommand::kBallPlacementBlue);
  ASSERT_TRUE(in.messages[3].designated_position_m);
  EXPECT_NEAR(in.messages[3].designated_position_m->x(), 1.0, 1e-12);
  EXPECT_NEAR(in.messages[3].designated_position_m->y(), -0.5, 1e-12);
  EXPECT_EQ(in.messages[3].score_yellow, 1);  // the score stays
  EXPECT_EQ(source.stats().malformed, 1U);
  ASSERT_EQ(::write(fds[1], "p\n", 2), 2);
  in.clear();
  source.poll(&in);
  ASSERT_EQ(in.messages.size(), 1U);
  EXPECT_EQ(in.messages[0].command, RefereeCommand::kStop);
  ::close(fds[1]);
  source.poll(&in);  // end of input: no error, nothing more
  ::close(fds[0]);
}

struct ConsoleCase {
  std::string line;
  std::optional<RefereeCommand> command;  // nullopt: an error (or nothing, for blank lines)
  std::string error_contains;             // empty: no error expected
};

TEST(ConsoleRefereeParser, TableOfGoodAndBadLines) {
  const std::vector<ConsoleCase> cases{
      {"halt", RefereeCommand::kHalt, ""},
      {"  HALT  ", RefereeCommand::kHalt, ""},
      {"stop", RefereeCommand::kStop, ""},
      {"start", RefereeCommand::kNormalStart, ""},
      {"normal", RefereeCommand::kNormalStart, ""},
      {"force", RefereeCommand::kForceStart, ""},
      {"kickoff blue", RefereeCommand::kPrepareKickoffBlue, ""},
      {"kickoff yellow", RefereeCommand::kPrepareKickoffYellow, ""},
      {"Freekick Blue", RefereeCommand::kDirectFreeBlue, ""},
      {"freekick yellow", RefereeCommand::kDirectFreeYellow, ""},
      {"penalty blue", RefereeCommand::kPreparePenaltyBlue, ""},
      {"penalty yellow", RefereeCommand::kPreparePenaltyYellow, ""},
      {"timeout yellow", RefereeCommand::kTimeoutYellow, ""},
      {"goal blue", RefereeCommand::kStop, ""},
      {"placement yellow -1200 300.5", RefereeCommand::kBallPlacementYellow, ""},
      {"", std::nullopt, ""},
      {"   ", std::nullopt, ""},
      {"# a comment", std::nullopt, ""},
      {"hlat", std::nullopt, "unknown command 'hlat'"},
      {"halt now", std::nullopt, "takes no arguments"},
      {"kickoff", std::nullopt, "needs a team"},
      {"kickoff red", std::nullopt, "expected blue or yellow, saw 'red'"},
      {"kickoff blue yellow", std::nullopt, "takes nothing more"},
      {"placement blue", std::nullopt, "X Y in millimetres"},
      {"placement blue 1 two", std::nullopt, "expected X Y in millimetres, saw '1 two'"},
      {"placement blue 1e9 0", std::nullopt, "far outside"},
      {"placement blue nan 0", std::nullopt, "expected X Y"},
      {"goal", std::nullopt, "needs a team"},
  };
  for (const ConsoleCase& c : cases) {
    SCOPED_TRACE(c.line);
    const ConsoleParse p = parse_console_referee(c.line);
    if (c.command) {
      ASSERT_TRUE(p.command);
      EXPECT_EQ(p.command->command, *c.command);
      EXPECT_TRUE(p.error.empty()) << p.error;
    } else {
      EXPECT_FALSE(p.command);
      if (c.error_contains.empty()) {
        EXPECT_TRUE(p.error.empty()) << p.error;
      } else {
        EXPECT_NE(p.error.find(c.error_contains), std::string::npos) << p.error;
      }
    }
  }
  const ConsoleParse goal = parse_console_referee("goal yellow");
  ASSERT_TRUE(goal.command);
  EXPECT_EQ(goal.command->goal, TeamColor::kYellow);
  const ConsoleParse place = parse_console_referee("placement yellow -1200 300.5");
  ASSERT_TRUE(place.command && place.command->designated_position_m);
  EXPECT_NEAR(place.command->designated_position_m->x(), -1.2, 1e-12);
  EXPECT_NEAR(place.command->designated_position_m->y(), 0.3005, 1e-12);
}

}  // namespace
}  // namespace playmaker::io
