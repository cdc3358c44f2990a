#pragma once
// The competition loop (DESIGN.md §7, `playmaker run`): at the configured rate on a monotonic
// clock it polls the vision source and the referee sources, calls Controller::tick, sends the
// commands over the RobotLink and writes the frame log. Nothing in a frame blocks.
//
// The order in a frame is the safety case:
//   poll -> tick -> gate -> send      (the packets are out; nothing before this touches a disk)
//   -> then: start or take a playbook reload, hand weights and the frame record to writers.
// Every frame goes through the CommandGate (io/command_gate.h): one command for every configured
// robot id, finite and within the robot model's limits. The halt bit comes from one place, the
// world model's game state (game controller, legacy box and console alike) and the watchdogs:
// the team's (no accepted detection of any of our robots for loop.vision_timeout_s) and each
// robot's (a robot unseen for that long is halted on its own).
//
// Between games (a reload request from SIGHUP, or the referee's HALT) the playbook is read again
// through PlaybookReloader and the tactics through load_tactics_config, on a writer thread; the
// result is taken into use at the end of a later frame, and on any error the last good ones keep
// running. Weight saves on Stop/Halt go to the same thread. At the end the robots are halted
// (first), then the learned weights are saved. Pure wiring: the sources and the link are handed
// in, so tests run the loop on loopback sockets and a null link.
//
// The frame log (io/frame_log.h: JSON lines, one file per run with the start time in its name)
// gets one record a frame, handed to its writer thread after the send.

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "app_config.h"
#include "controller.h"
#include "frame_record.h"
#include "playmaker/core/background_worker.h"
#include "playmaker/core/clock.h"
#include "playmaker/core/detection.h"
#include "playmaker/core/field.h"
#include "playmaker/core/log.h"
#include "playmaker/io/command_gate.h"
#include "playmaker/io/frame_log.h"
#include "playmaker/io/grsim_link.h"
#include "playmaker/io/log_recorder.h"
#include "playmaker/io/referee_source.h"
#include "playmaker/io/robot_link.h"
#include "playmaker/io/ssl_vision_source.h"
#include "playmaker/play/playbook_reloader.h"
#include "playmaker/tactics/tactics_config.h"
#include "playmaker/vision/vision_config.h"
#include "tick_records.h"
#include "view/snapshot.h"
#include "view/view_server.h"

namespace playmaker::app {

// Where detection frames come from: our camera vision or SSL-Vision (or grSim's) multicast.
class LoopVisionSource {
 public:
  virtual ~LoopVisionSource() = default;
  // Every frame that arrived since the last call; never blocks.
  [[nodiscard]] virtual std::vector<DetectionFrame> poll() = 0;
  // A new field geometry (SSL-Vision geometry packets), at most once per change.
  [[nodiscard]] virtual std::optional<FieldGeometry> take_field_update() { return std::nullopt; }
  // Packets dropped as malformed so far (0 where the notion does not apply).
  [[nodiscard]] virtual std::uint64_t malformed() const { return 0; }
  // What the source refused from the network: geometries and cameras that fail validation,
  // datagrams from senders not allowed; and the multicast re-joins after silence.
  [[nodiscard]] virtual std::uint64_t refused() const { return 0; }
  [[nodiscard]] virtual std::uint64_t rejoins() const { return 0; }
};

// SSL-Vision multicast (224.5.23.2:10006; grSim: 10020).
[[nodiscard]] std::unique_ptr<LoopVisionSource> make_ssl_vision_input(
    const io::SslVisionSourceConfig& config, const Clock& clock, const FieldGeometry& field,
    Logger log);
// The overhead cameras through our own vision (devices, files; config/vision/vision.yaml).
[[nodiscard]] std::unique_ptr<LoopVisionSource> make_camera_input(
    const vision::VisionConfig& config, const Clock& clock, Logger log);

enum class VisionInput { kSslVision, kCamera };
enum class LinkKind { kRadio, kGrSim, kNone };

// config/competition.yaml: the controller's own configuration file plus the seams around it.
struct CompetitionConfig {
  std::filesystem::path controller_config;  // `controller`: a playmaker.yaml-style file
  VisionInput vision_input = VisionInput::kSslVision;
  io::SslVisionSourceConfig ssl_vision;  // `ssl_vision`
  std::filesystem::path camera_config;   // `camera`: a vision.yaml-style file
  bool use_game_controller = true;
  io::GameControllerConfig game_controller;  // `referee.game_controller`
  io::SerialRefereeConfig serial_referee;    // `referee.serial` (empty device: none)
  bool console_referee = true;               // `referee.console`
  LinkKind link = LinkKind::kRadio;          // `link`: radio | grsim | none
  io::GrSimConfig grsim;                     // `grsim`
  std::filesystem::path weights_path;        // learned weights (.plb); empty: not kept
  std::filesystem::path frame_log;           // JSON lines, appended; empty: no log
  bool reload_on_halt = true;                // the referee's HALT reloads the playbook
  std::uint64_t seed = 1;
};

// Relative paths are relative to the file's folder. Throws config::ConfigError.
[[nodiscard]] CompetitionConfig load_competition_config(const std::filesystem::path& path);

struct LoopSettings {
  std::filesystem::path weights_path;  // where the weights are saved at exit; empty: not saved
  std::filesystem::path frame_log;     // empty: no frame log
  // An SSL log of the run (io/ssl_log.h, `playmaker log`): every frame's detections and referee
  // messages as the controller got them, its frame record and the field when it changes, written
  // off the frame. Empty: none. Throws std::runtime_error at construction when it cannot be made.
  std::filesystem::path ssl_log;
  bool reload_on_halt = true;
  std::uint64_t seed = 1;
  // The frame log's writer calls the loop's Logger from its thread: give it a thread-safe one
  // (an AsyncLogSink's); Logger::null() is fine too.
  // Set once the shutdown's first halt frame is out (a second SIGINT may then exit at once).
  std::atomic<bool>* halt_sent = nullptr;
  // How long the shutdown waits for the weights to reach the disk.
  double shutdown_save_budget_s = 3.0;
  // The live view (`playmaker run --view`; owned by the caller, outliving the loop): after each
  // frame's send the loop fills its snapshot in place and swaps it into the server's slot.
  // nullptr: none.
  view::ViewServer* view = nullptr;
};

struct LoopParts {
  std::unique_ptr<LoopVisionSource> vision;
  std::vector<std::unique_ptr<io::RefereeSource>> referees;
  std::unique_ptr<io::RobotLink> link;
};

// The sources and the link that a CompetitionConfig names. Throws std::runtime_error when a
// socket cannot be set up; a serial port that is not there yet is retried by its owner.
[[nodiscard]] LoopParts make_loop_parts(const CompetitionConfig& competition, const AppConfig& app,
                                        const Clock& clock, Logger log);

struct LoopStats {
  std::uint64_t ticks = 0;
  std::uint64_t overruns = 0;  // frames whose processing took longer than the period
  std::uint64_t vision_frames = 0;
  std::uint64_t vision_malformed = 0;
  std::uint64_t referee_messages = 0;
  std::uint64_t referee_malformed = 0;
  std::uint64_t vision_refused = 0;      // geometry or cameras refused, foreign senders
  std::uint64_t referee_ignored = 0;     // foreign senders, messages not naming our team
  std::uint64_t rejoins = 0;             // multicast groups re-joined after silence
  std::uint64_t stale_ticks = 0;         // ticks the vision watchdog stopped the robots
  std::uint64_t halt_ticks = 0;          // ticks with the halt bit set (HALT or the watchdog)
  std::uint64_t unseen_robot_ticks = 0;  // robot-frames halted by the per-robot watchdog
  std::uint64_t reloads = 0;             // reload attempts
  std::uint64_t reloads_kept_old = 0;
  std::uint64_t weight_saves = 0;          // handed to the writer thread
  std::uint64_t weight_saves_refused = 0;  // the writer was still busy: the next one will do
  std::uint64_t field_updates = 0;
  std::uint64_t failed_frames = 0;  // an exception in the frame: every robot halted
  io::GateStats gate;               // what the command gate corrected
  io::FrameLogStats frame_log;      // records written, dropped, write errors
  // The SSL log (LoopSettings::ssl_log): records written and dropped, why it stopped if it did.
  std::string ssl_log_path;
  std::uint64_t ssl_log_written = 0;
  std::uint64_t ssl_log_dropped = 0;
  std::string ssl_log_error;
  // Per-frame processing time (poll, tick, send, log), seconds.
  double tick_mean_s = 0.0, tick_p50_s = 0.0, tick_p99_s = 0.0, tick_max_s = 0.0;
  double late_max_s = 0.0;  // how far behind its deadline a frame started, at worst
  double send_max_s = 0.0;  // from a frame's start to its packets handed to the link, at worst
};

[[nodiscard]] std::string to_text(const LoopStats& stats);

// Owns the controller, the reloader, the sources, the link and the frame log. Not copyable.
class CompetitionLoop {
 public:
  // Loads the playbook (throws std::runtime_error when not even a partial one loads). `clock`
  // stamps the frames and paces run() (not const: run() waits on it); it must outlive the loop.
  CompetitionLoop(AppConfig app, LoopSettings settings, LoopParts parts, Clock& clock, Logger log);
  ~CompetitionLoop();
  CompetitionLoop(const CompetitionLoop&) = delete;
  CompetitionLoop& operator=(const CompetitionLoop&) = delete;

  // One frame: poll, tick, gate, send; then reload, weights and log work. Never throws.
  void step();
  // Waits (at most `budget_s`) for the writer thread's work (a reload, a weight save) and takes
  // a finished reload into use: for tests and the shutdown, never in a frame.
  void settle(double budget_s = 5.0);
  // Steps at app.loop.frame_period_s until `stop` is set or `max_duration_s` (> 0) has passed;
  // a set `reload` flag is taken (cleared) and turned into a reload request. Then shutdown().
  void run(const std::atomic<bool>& stop, std::atomic<bool>* reload, double max_duration_s = 0.0);
  // Halts the robots, saves the weights and flushes the log; once (later calls do nothing).
  void shutdown();

  // Async-signal-safe: the next step reloads the playbook and the tactics.
  void request_reload() noexcept { reloader_.request_reload(); }

  [[nodiscard]] LoopStats stats() const;
  [[nodiscard]] const Controller& controller() const { return *controller_; }
  [[nodiscard]] Controller& controller() { return *controller_; }
  [[nodiscard]] const play::PlaybookReloader& reloader() const { return reloader_; }
  [[nodiscard]] const TeamCommands& last_commands() const { return last_commands_; }
  [[nodiscard]] bool last_halt() const { return last_halt_; }
  // The file this run's frame log writes (timestamped); empty when there is none.
  [[nodiscard]] std::filesystem::path frame_log_path() const {
    return frame_log_ ? frame_log_->path() : std::filesystem::path();
  }

 private:
  struct PendingReload {
    play::ReloadReport report;
    std::optional<play::Playbook> playbook;  // when replaced
    std::optional<tactics::TacticsConfig> tactics;
    std::string tactics_error;
  };
  // Through the gate to the link; what went out becomes last_commands_. Returns the gate's
  // corrections.
  int send(const TeamCommands& commands, bool halt);
  // After the send: start a requested reload on the writer thread, take a finished one.
  void background_work();
  void start_reload();
  void take_reload();
  void apply_reload(PendingReload& done);
  void save_weights_async(std::vector<play::WeightEntry> weights, std::string header);
  void write_log(std::vector<DetectionFrame> frames, const io::RefereeInput& referee,
                 int gate_corrections, double frame_time_s);
  void record_ssl_log(const TickInput& in, double now_s, double tick_s);
  // The live view's frame: the page's messages answered (a run takes none), the snapshot
  // published.
  void publish_view(double now_s);

  AppConfig app_;
  LoopSettings settings_;
  LoopParts parts_;
  Clock* clock_;
  Logger log_;
  play::PlaybookReloader reloader_;
  io::CommandGate gate_;
  // Declared after what its jobs use (reloader_, app_) and before the controller, whose
  // Strategy posts to it: destroyed after the controller and before the reloader.
  BackgroundWorker worker_;
  std::mutex reload_mutex_;
  std::optional<PendingReload> finished_reload_;  // guarded by reload_mutex_
  bool reload_in_flight_ = false;
  std::unique_ptr<Controller> controller_;
  std::optional<io::FrameLog> frame_log_;
  std::optional<io::LogRecorder> ssl_log_;
  std::optional<TickLogger> ssl_log_ticks_;  // into ssl_log_ (declared after it: goes first)
  bool ssl_log_field_due_ = true;  // the field goes into the log first and at every change
  FieldGeometry field_;            // the field in use (from the config, then from SSL-Vision)
  io::RefereeInput referee_;
  bool prev_referee_halt_ = true;  // the game state starts halted, before any referee message
  bool game_has_run_ = false;      // any state but HALT seen: a HALT after it is between games
  TeamCommands last_commands_;
  TeamCommands gated_;  // scratch
  bool last_halt_ = false;
  bool shut_down_ = false;
  LoopStats stats_;
  std::vector<float> tick_s_;         // processing times, for the percentiles at exit
  view::ViewSnapshot view_snapshot_;  // filled in place each frame when settings_.view is set
};

}  // namespace playmaker::app
