#include "support.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "playmaker/io/radio_packet.h"
#include "playmaker/io/referee_codec.h"
#include "playmaker/source_tree.h"
#include "playmaker/vision/ssl_vision_codec.h"

namespace playmaker::safety {
namespace fs = std::filesystem;

namespace {
const SteadyClock::time_point g_start = SteadyClock::now();
}  // namespace

double now_s() {
  return std::chrono::duration<double>(SteadyClock::now() - g_start).count();
}

// ---------------------------------------------------------------------------------- RadioPeer

RadioPeer::RadioPeer(fs::path link_path) : link_path_(std::move(link_path)) {
  plug();
  reader_ = std::thread([this] { read_loop(); });
}

RadioPeer::~RadioPeer() {
  stop_ = true;
  if (reader_.joinable()) reader_.join();
  unplug();
  std::error_code ec;
  fs::remove(link_path_, ec);
}

void RadioPeer::plug() {
  const int m = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (m < 0 || ::grantpt(m) != 0 || ::unlockpt(m) != 0)
    throw std::runtime_error("cannot make a pseudo-terminal");
  const std::string slave = ::ptsname(m);
  // Raw from the start, so that no line discipline rewrites the bytes before the process sets
  // the port up itself.
  const int s = ::open(slave.c_str(), O_RDWR | O_NOCTTY);
  if (s >= 0) {
    termios tio{};
    if (::tcgetattr(s, &tio) == 0) {
      ::cfmakeraw(&tio);
      (void)::tcsetattr(s, TCSANOW, &tio);
    }
    ::close(s);
  }
  // Repoint the symlink atomically: the process's next reopen finds the new pty.
  const fs::path tmp = link_path_.string() + ".new";
  std::error_code ec;
  fs::remove(tmp, ec);
  fs::create_symlink(slave, tmp);
  fs::rename(tmp, link_path_);
  const std::lock_guard lock(mutex_);
  master_ = m;
  pending_.clear();
}

void RadioPeer::unplug() {
  const std::lock_guard lock(mutex_);
  if (master_ >= 0) ::close(master_);
  master_ = -1;
  pending_.clear();
}

void RadioPeer::read_loop() {
  std::uint8_t buf[4096];
  while (!stop_) {
    int fd;
    {
      const std::lock_guard lock(mutex_);
      fd = master_;
    }
    if (fd < 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    pollfd p{fd, POLLIN, 0};
    (void)::poll(&p, 1, 5);
    const std::lock_guard lock(mutex_);
    if (master_ != fd) continue;  // unplugged meanwhile
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) {
      // EIO: nobody holds the slave open (before the process opens it, or between reopens).
      if (n < 0 && errno != EAGAIN && errno != EIO) break;
      continue;
    }
    const double t = now_s();
    pending_.insert(pending_.end(), buf, buf + n);
    std::size_t i = 0;
    while (pending_.size() - i >= io::kPacketSize) {
      const auto packet = io::decode_packet(std::span(pending_).subspan(i, io::kPacketSize));
      if (!packet) {
        ++garbage_;
        ++i;
        continue;
      }
      packets_.push_back({t, packet->command.id, packet->halt, packet->command.vel_robot_mps.x(),
                          packet->command.vel_robot_mps.y(), packet->command.angular_radps,
                          packet->command.kick_speed_mps, packet->command.dribbler});
      i += io::kPacketSize;
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

std::vector<Packet> RadioPeer::packets(double from_s, double to_s) const {
  const std::lock_guard lock(mutex_);
  std::vector<Packet> out;
  for (const Packet& p : packets_)
    if (p.t_s >= from_s && p.t_s < to_s) out.push_back(p);
  return out;
}

std::uint64_t RadioPeer::garbage_bytes() const {
  const std::lock_guard lock(mutex_);
  return garbage_;
}

std::uint64_t RadioPeer::total_packets() const {
  const std::lock_guard lock(mutex_);
  return packets_.size();
}

// ------------------------------------------------------------------------------- FieldSenders

FieldSenders::FieldSenders(const io::MulticastConfig& vision, const io::MulticastConfig& referee,
                           std::vector<int> our_ids)
    : vision_(vision), referee_(referee), garbage_(vision), our_ids_(std::move(our_ids)) {
  vision_thread_ = std::thread([this] { vision_loop(); });
  referee_thread_ = std::thread([this] { referee_loop(); });
  garbage_thread_ = std::thread([this] { garbage_loop(); });
}

FieldSenders::~FieldSenders() {
  stop_ = true;
  vision_thread_.join();
  referee_thread_.join();
  garbage_thread_.join();
}

void FieldSenders::set_scene(const Scene& scene) {
  const std::lock_guard lock(mutex_);
  scene_ = scene;
}

void FieldSenders::command(RefereeCommand command) {
  const std::lock_guard lock(mutex_);
  command_ = command;
  ++counter_;
  send_referee_locked();
}

void FieldSenders::set_garbage_rate(int per_second) {
  garbage_rate_ = per_second;
}

void FieldSenders::send_referee_locked() {
  RefereeMessage m;
  m.stage = RefereeStage::kNormalFirstHalf;
  m.command = command_;
  m.command_counter = counter_;
  m.goalie_blue = 4;
  m.goalie_yellow = 4;
  (void)referee_.send(io::encode_referee(m));
}

void FieldSenders::vision_loop() {
  const auto period = std::chrono::microseconds(16667);
  auto next = SteadyClock::now();
  while (!stop_) {
    std::vector<std::string> packets;
    {
      const std::lock_guard lock(mutex_);
      if (scene_.send) {
        for (const int camera : scene_.camera_ids) {
          DetectionFrame f;
          f.camera_id = camera;
          f.frame_number = frame_number_;
          f.t_capture_s = now_s();
          f.t_sent_s = f.t_capture_s + 0.003;
          if (!scene_.empty) {
            f.balls.push_back({{0.4, 0.2}, 0.95, Vec2(0.0, 0.0)});
            int k = 0;
            for (const int id : our_ids_) {
              const auto only = scene_.only_on_camera.find(id);
              const bool on_this_camera =
                  only == scene_.only_on_camera.end() || only->second == camera;
              if (!scene_.hidden_ids.count(id) && on_this_camera)
                f.robots_blue.push_back(
                    {id, {-1.1 + 0.2 * k, -0.8 + 0.35 * k}, 0.0, 0.9, Vec2(0.0, 0.0)});
              f.robots_yellow.push_back(
                  {id, {1.1 - 0.2 * k, 0.8 - 0.35 * k}, 3.14, 0.9, Vec2(0.0, 0.0)});
              ++k;
            }
          }
          packets.push_back(vision::encode_ssl_detection(f));
        }
        ++frame_number_;
      }
    }
    for (const std::string& p : packets) (void)vision_.send(p);
    next += period;
    std::this_thread::sleep_until(next);
  }
}

void FieldSenders::referee_loop() {
  while (!stop_) {
    {
      const std::lock_guard lock(mutex_);
      if (counter_ > 0) send_referee_locked();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

void FieldSenders::garbage_loop() {
  // Bursts every millisecond: `rate` a second in all. A mix of what a network delivers: random
  // bytes, a truncated real packet, an oversized datagram.
  DetectionFrame f;
  f.robots_blue.push_back({1, {0.0, 0.0}, 0.0, 0.9, Vec2(0.0, 0.0)});
  const std::string real = vision::encode_ssl_detection(f);
  std::uint32_t x = 12345;
  auto next = SteadyClock::now();
  double owed = 0.0;
  while (!stop_) {
    const int rate_per_s = garbage_rate_.load();
    next += std::chrono::milliseconds(1);
    if (rate_per_s > 0) {
      owed += rate_per_s / 1000.0;
      for (; owed >= 1.0; owed -= 1.0) {
        std::string p;
        switch (garbage_sent_ % 3) {
          case 0:
            p.resize(40);
            for (char& c : p) {
              x = x * 1664525U + 1013904223U;
              c = static_cast<char>(x >> 24);
            }
            break;
          case 1:
            p = real.substr(0, real.size() / 2);
            break;
          default:
            p.assign(2000, '\x0a');
        }
        (void)garbage_.send(p);
        ++garbage_sent_;
      }
    } else {
      owed = 0.0;
    }
    std::this_thread::sleep_until(next);
  }
}

// ------------------------------------------------------------------------------------ Process

Process::Process(const std::vector<std::string>& args, const fs::path& out, const fs::path& err,
                 int stderr_fd) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e =
        stderr_fd >= 0 ? stderr_fd : ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(in, 0);
    ::dup2(o, 1);
    ::dup2(e, 2);
    // Nothing else of the test's: a pty master or a socket held open by the child would hide
    // the very faults the test makes (an unplugged radio would stay plugged in).
    ::close_range(3, ~0U, 0);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  pid_ = pid;
}

Process::~Process() {
  if (running()) {
    ::kill(pid_, SIGKILL);
    (void)wait(5.0);
  }
}

void Process::signal(int sig) const {
  ::kill(pid_, sig);
}

bool Process::running() {
  if (status_) return false;
  int st = 0;
  const pid_t r = ::waitpid(pid_, &st, WNOHANG);
  if (r == pid_) {
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return false;
  }
  return true;
}

std::optional<int> Process::wait(double timeout_s) {
  const double end = now_s() + timeout_s;
  while (running()) {
    if (now_s() > end) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status_;
}

// -------------------------------------------------------------------------------------- files

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path playmaker_binary() {
  return fs::path(PLAYMAKER_BINARY);
}

RunFiles make_run_files(const std::string& name, const std::string& frame_log_path) {
  RunFiles f;
  f.dir = fs::temp_directory_path() / fmt::format("playmaker_safety_{}_{}", ::getpid(), name);
  fs::remove_all(f.dir);
  fs::create_directories(f.dir);
  f.radio = f.dir / "radio";
  f.weights = f.dir / "running.plb";
  f.frame_log =
      frame_log_path.empty() ? f.dir / "logs" / "frame_log.jsonl" : fs::path(frame_log_path);
  // Ports from the process id, apart from the io tests' and the app tests'.
  const int port = 42000 + static_cast<int>(::getpid() % 2000) * 2;
  for (auto* c : {&f.vision, &f.referee}) {
    c->interface_address = "127.0.0.1";
    c->loopback = true;
    c->ttl = 0;
  }
  f.vision.group = "224.5.23.2";
  f.vision.port = port;
  f.referee.group = "224.5.23.1";
  f.referee.port = port + 1;

  const fs::path config = fs::path(PLAYMAKER_SOURCE_DIR) / "config";
  const fs::path controller = f.dir / "playmaker.yaml";
  std::ofstream(controller) << fmt::format(
      "field: {0}/fields/f180_2002.yaml\n"
      "robot: {0}/robots/f180.yaml\n"
      "team:\n  color: blue\n  defends_positive_x: false\n  robot_ids: [0, 1, 2, 3, 4]\n"
      "  goalie_id: 4\n"
      "loop:\n  vision_timeout_s: 0.25\n  frame_period_s: 0.0166667\n"
      "world: {0}/world.yaml\nstrategy: {0}/strategy.yaml\nnav: {0}/nav.yaml\n"
      "motion: {0}/motion.yaml\nsim: {0}/sim.yaml\ntactics: {0}/../tactics\n"
      "playbook: {0}/../plays/main.plb\n"
      "radio:\n  device: {1}\n  baud: 115200\n  protocol: playmaker\n  reopen_interval_s: 0.1\n",
      config.string(), f.radio.string());
  f.competition = f.dir / "competition.yaml";
  std::ofstream(f.competition) << fmt::format(
      "controller: {0}\n"
      "vision: ssl_vision\n"
      "ssl_vision:\n  network:\n    group: {1}\n    port: {2}\n    interface: 127.0.0.1\n"
      "referee:\n  game_controller:\n    enabled: true\n    network:\n      group: {3}\n"
      "      port: {4}\n      interface: 127.0.0.1\n  console: false\n  reload_on_halt: true\n"
      "link: radio\n"
      "weights_path: {5}\n"
      "frame_log: {6}\n"
      "seed: 1\n",
      controller.string(), f.vision.group, f.vision.port, f.referee.group, f.referee.port,
      f.weights.string(), f.frame_log.string());
  return f;
}

// ------------------------------------------------------------------------------------ reading

std::optional<double> halted_since(const std::vector<Packet>& packets, int id, double from_s,
                                   double to_s) {
  std::optional<double> since;
  for (const Packet& p : packets) {
    if (p.id != id || p.t_s < from_s || p.t_s >= to_s) continue;
    if (!p.halt)
      since.reset();
    else if (!since)
      since = p.t_s;
  }
  return since;
}

double rate(const std::vector<Packet>& packets, int id, double from_s, double to_s) {
  int n = 0;
  for (const Packet& p : packets)
    if (p.id == id && p.t_s >= from_s && p.t_s < to_s) ++n;
  return n / (to_s - from_s);
}

}  // namespace playmaker::safety
