#pragma once
// Black-box support for driving the real `playmaker run` process from outside, as a competition
// drives it: a pseudo-terminal as the radio (the transmitter's serial port), SSL-Vision and
// game-controller packets on loopback multicast (127.0.0.1 only), signals. Nothing of the
// process is linked in: it is spawned from the build's `playmaker` binary, and what it sends is
// read back from the pty and decoded by the packet layout of io/radio_packet.h.

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "playmaker/core/detection.h"
#include "playmaker/core/referee.h"
#include "playmaker/io/udp_multicast.h"

namespace playmaker::safety {

using SteadyClock = std::chrono::steady_clock;
// Seconds since the test's start, on the monotonic clock.
[[nodiscard]] double now_s();

// One decoded radio packet and when the peer read it.
struct Packet {
  double t_s = 0.0;
  int id = -1;
  bool halt = false;
  double vx_mps = 0.0, vy_mps = 0.0, w_radps = 0.0;
  double kick_mps = 0.0, dribbler = 0.0;
  [[nodiscard]] bool moving() const {
    return !halt &&
           (std::abs(vx_mps) > 1e-3 || std::abs(vy_mps) > 1e-3 || std::abs(w_radps) > 1e-3);
  }
};

// The transmitter's end of the radio: a pty master whose slave is reached through a symlink at
// `link_path` (what the process's radio.device names), read on a thread of its own. unplug()
// closes the master (the process's writes fail as when a USB transmitter is pulled out); plug()
// makes a new pty and points the symlink at it (the transmitter is back).
class RadioPeer {
 public:
  explicit RadioPeer(std::filesystem::path link_path);
  ~RadioPeer();
  RadioPeer(const RadioPeer&) = delete;
  RadioPeer& operator=(const RadioPeer&) = delete;

  void plug();
  void unplug();

  // Packets read in [from_s, to_s).
  [[nodiscard]] std::vector<Packet> packets(double from_s, double to_s) const;
  // Bytes that were not part of a whole, valid packet (a torn packet, garbage).
  [[nodiscard]] std::uint64_t garbage_bytes() const;
  [[nodiscard]] std::uint64_t total_packets() const;

 private:
  void read_loop();

  std::filesystem::path link_path_;
  mutable std::mutex mutex_;
  int master_ = -1;  // guarded by mutex_
  std::vector<std::uint8_t> pending_;
  std::vector<Packet> packets_;
  std::uint64_t garbage_ = 0;
  std::atomic<bool> stop_{false};
  std::thread reader_;
};

// What the fake SSL-Vision shows, changed by the test between phases.
struct Scene {
  bool send = true;                // frames at all (false: the camera is gone)
  bool empty = false;              // frames that hold no robots and no ball
  std::set<int> hidden_ids;        // our robots left out of the detections
  std::vector<int> camera_ids{0};  // each frame is sent once per camera id
  // Robots that only one camera sees (id -> camera id); the others are seen by every camera.
  std::map<int, int> only_on_camera;
};

// SSL-Vision at 60 Hz and the game controller at 10 Hz, each on a thread of its own.
class FieldSenders {
 public:
  FieldSenders(const io::MulticastConfig& vision, const io::MulticastConfig& referee,
               std::vector<int> our_ids);
  ~FieldSenders();
  FieldSenders(const FieldSenders&) = delete;
  FieldSenders& operator=(const FieldSenders&) = delete;

  void set_scene(const Scene& scene);
  // A new command (a new counter): sent at once and then repeated.
  void command(RefereeCommand command);
  // Malformed packets on the vision port, `per_second` of them, until set to 0.
  void set_garbage_rate(int per_second);
  [[nodiscard]] std::uint64_t garbage_sent() const { return garbage_sent_.load(); }

 private:
  void vision_loop();
  void referee_loop();
  void garbage_loop();
  void send_referee_locked();

  io::UdpMulticastSender vision_;
  io::UdpMulticastSender referee_;
  io::UdpMulticastSender garbage_;
  std::vector<int> our_ids_;
  std::mutex mutex_;
  Scene scene_;
  RefereeCommand command_ = RefereeCommand::kHalt;
  std::uint32_t counter_ = 0;
  std::atomic<int> garbage_rate_{0};
  std::atomic<std::uint64_t> garbage_sent_{0};
  std::atomic<bool> stop_{false};
  std::uint64_t frame_number_ = 1;
  std::thread vision_thread_, referee_thread_, garbage_thread_;
};

// The spawned `playmaker` process; stdout and stderr go to files.
class Process {
 public:
  Process(const std::vector<std::string>& args, const std::filesystem::path& out,
          const std::filesystem::path& err, int stderr_fd = -1);
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  void signal(int sig) const;
  // The exit code (or 128 + signal), or nullopt when it has not exited within `timeout_s`.
  [[nodiscard]] std::optional<int> wait(double timeout_s);
  [[nodiscard]] bool running();

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// A scratch folder for one test, with a controller config whose radio is `radio` and whose
// sections point into the source tree, and a competition config for the loopback networks.
struct RunFiles {
  std::filesystem::path dir;
  std::filesystem::path radio;          // the symlink the process opens as its serial port
  std::filesystem::path competition;    // competition.yaml
  std::filesystem::path weights;        // where the weights are saved
  std::filesystem::path frame_log;      // the configured frame log path
  io::MulticastConfig vision, referee;  // loopback groups on this test's ports
};
[[nodiscard]] RunFiles make_run_files(const std::string& name,
                                      const std::string& frame_log_path = "");

[[nodiscard]] std::string read_text(const std::filesystem::path& path);
[[nodiscard]] std::filesystem::path playmaker_binary();

// For each id: the time of the first packet at or after `from_s` from which every packet up to
// `to_s` is a halt; nullopt for an id that is not halted by then (or got no packets).
[[nodiscard]] std::optional<double> halted_since(const std::vector<Packet>& packets, int id,
                                                 double from_s, double to_s);
// Packets a second for `id` in the window.
[[nodiscard]] double rate(const std::vector<Packet>& packets, int id, double from_s, double to_s);

}  // namespace playmaker::safety
