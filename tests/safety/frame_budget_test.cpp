// The frame-time budget of the real `playmaker run` process under faults that a venue brings:
// the frame log on a filesystem that is full, stderr into a pipe nobody reads (a stalled
// terminal), and 10,000 malformed packets a second on the vision port. The loop's own frame
// timing (printed at exit) must stay within budget, and a HALT in the middle must still stop
// every robot in the next frames.

#include <fcntl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <regex>

#include "support.h"

namespace playmaker::safety {
namespace {

namespace fs = std::filesystem;

#if defined(__SANITIZE_ADDRESS__)
constexpr double kTimingScale = 4.0;  // the sanitizers' own cost
#else
constexpr double kTimingScale = 1.0;
#endif

void sleep_s(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

struct FrameTimes {
  double p50_ms = 0.0, p99_ms = 0.0, max_ms = 0.0;
};
std::optional<FrameTimes> parse_times(const std::string& out) {
  const std::regex re(R"(p50 ([0-9.]+) ms\s+p99 ([0-9.]+) ms\s+max ([0-9.]+) ms)");
  std::smatch m;
  if (!std::regex_search(out, m, re)) return std::nullopt;
  return FrameTimes{std::stod(m[1]), std::stod(m[2]), std::stod(m[3])};
}

// A filesystem of 64 KiB, filled: every write to it fails with ENOSPC. Needs the right to
// mount (root, as CI runs); without it the log goes to /dev/full, which fails the same way.
class FullFilesystem {
 public:
  explicit FullFilesystem(const fs::path& dir) : dir_(dir) {
    fs::create_directories(dir_);
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, "size=64k") == 0;
    if (mounted_) {
      std::FILE* f = std::fopen((dir_ / "filler").c_str(), "w");
      std::string block(4096, 'x');
      while (f && std::fwrite(block.data(), 1, block.size(), f) == block.size() &&
             std::fflush(f) == 0) {
      }
      if (f) std::fclose(f);
    }
  }
  ~FullFilesystem() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  [[nodiscard]] fs::path log_path() const {
    return mounted_ ? dir_ / "logs" / "frame_log.jsonl" : fs::path("/dev/full");
  }
  [[nodiscard]] bool mounted() const { return mounted_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

// A pipe whose write end is full and whose read end nobody reads: a write to it blocks.
struct StalledPipe {
  int read_fd = -1, write_fd = -1;
  StalledPipe() {
    int p[2];
    if (::pipe(p) != 0) return;
    read_fd = p[0];
    write_fd = p[1];
    const int flags = ::fcntl(write_fd, F_GETFL);
    ::fcntl(write_fd, F_SETFL, flags | O_NONBLOCK);
    const std::string block(4096, 'x');
    while (::write(write_fd, block.data(), block.size()) > 0) {
    }
    ::fcntl(write_fd, F_SETFL, flags);  // the process gets a blocking, full pipe
  }
  ~StalledPipe() {
    if (read_fd >= 0) ::close(read_fd);
    if (write_fd >= 0) ::close(write_fd);
  }
};

TEST(FrameBudget, FullDiskStalledStderrAndAFloodOfBadPacketsKeepTheFramesShort) {
  const std::vector<int> ids{0, 1, 2, 3, 4};
  const fs::path scratch =
      fs::temp_directory_path() / fmt::format("playmaker_budget_{}", ::getpid());
  fs::remove_all(scratch);
  FullFilesystem full(scratch / "full");
  if (!full.mounted()) std::printf("no tmpfs mount here: the frame log goes to /dev/full\n");
  RunFiles files = make_run_files("budget", full.log_path().string());
  RadioPeer radio(files.radio);
  FieldSenders senders(files.vision, files.referee, ids);
  senders.command(RefereeCommand::kForceStart);
  StalledPipe pipe;
  ASSERT_GE(pipe.write_fd, 0);
  Process process({playmaker_binary().string(), "run", "--config", files.competition.string(),
                   "--no-console", "--log-level", "debug"},
                  files.dir / "stdout.txt", files.dir / "stderr.txt", pipe.write_fd);

  // Up and playing.
  const double up_by = now_s() + 20.0;
  while (radio.total_packets() < 100 && now_s() < up_by) sleep_s(0.05);
  ASSERT_GE(radio.total_packets(), 100U) << "no packets from the process";

  // The flood, with robots vanishing and coming back (log lines on the stalled stderr).
  senders.set_garbage_rate(10000);
  for (int i = 0; i < 6; ++i) {
    Scene scene;
    if (i % 2 == 0) scene.hidden_ids = {1, 3};
    senders.set_scene(scene);
    sleep_s(0.5);
  }
  senders.set_scene(Scene{});
  sleep_s(0.5);
  // A HALT in the middle of it all: every robot stops in the next frames.
  const double t_halt = now_s();
  senders.command(RefereeCommand::kHalt);
  sleep_s(0.5);
  const auto packets = radio.packets(t_halt, now_s());
  double worst_halt_s = 0.0;
  for (const int id : ids) {
    const auto since = halted_since(packets, id, t_halt, now_s());
    ASSERT_TRUE(since) << "HALT under the faults: robot " << id << " not halted";
    worst_halt_s = std::max(worst_halt_s, *since - t_halt);
  }
  senders.set_garbage_rate(0);
  const std::uint64_t garbage = senders.garbage_sent();

  process.signal(SIGINT);
  const std::optional<int> code = process.wait(15.0);
  ASSERT_TRUE(code) << "the process did not exit after SIGINT (blocked on stderr or the disk?)";
  EXPECT_EQ(*code, 0);
  const std::string out = read_text(files.dir / "stdout.txt");
  const std::optional<FrameTimes> times = parse_times(out);
  ASSERT_TRUE(times) << out;
  std::printf("%llu malformed packets sent; HALT to all halted %.1f ms\n",
              static_cast<unsigned long long>(garbage), worst_halt_s * 1e3);
  std::printf("frame time under the faults: p50 %.3f ms  p99 %.3f ms  max %.3f ms\n", times->p50_ms,
              times->p99_ms, times->max_ms);
  std::printf("%s", out.c_str());
  EXPECT_GT(garbage, 30000U) << "the flood did not reach 10,000 a second";
  EXPECT_LE(worst_halt_s, (2.0 + 4.0) / 60.0);
  // The targets are p99 under 2 ms and the worst frame under 5 ms: figures this test prints
  // (quiet machine: p99 0.8-1.3 ms, max 0.9-2.1 ms) to be quoted, not bounds a shared 2-core
  // machine can hold (with a compile beside it p99 reached 2.5 ms, with another test 9 ms).
  // What it holds is what blocking would break: a frame that waited on stderr or the disk takes
  // tens of milliseconds or never ends.
  EXPECT_LT(times->p99_ms, 10.0 * kTimingScale);
  EXPECT_LT(times->max_ms, 50.0 * kTimingScale);
  fs::remove_all(files.dir);
}

}  // namespace
}  // namespace playmaker::safety
