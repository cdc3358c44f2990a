#pragma once
// The competition loop (DESIGN.md §7, `playmaker run`): at the configured rate on a monotonic
// clock it polls the vision source and the referee sources, calls Controller::tick, sends the
// commands over the RobotLink and writes the frame log. Nothing in a frame blocks.
//
// Between games (a reload request from SIGHUP, or the referee's HALT) the playbook is read again
// through PlaybookReloader and the tactics through load_tactics_config; on any error the last
// good ones keep running. At the end the robots are halted and the learned weights are saved
// atomically. Pure wiring: the sources and the link are handed in, so tests run the loop on
// loopback sockets and a null link.
//
// The frame log (for replay) is JSON lines, one a frame, appended and flushed as it goes:
//   {"t": loop time s, "frames": [{"camera", "frame", "t_capture", "balls": [[x, y, conf]],
//    "blue"/"yellow": [[id, x, y, orientation, conf]]}] (metres, radians, vision frame),
//    "referee": [{"command", "counter", "stage", "blue", "yellow"}], "legacy": "chars",
//    "halt", "stale", "play", "commands": [[id, vx, vy, w, kick, chip, dribbler]] (robot frame)}

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app_config.h"
#include "controller.h"
#include "playmaker/core/clock.h"
#include "playmaker/core/detection.h"
#include "playmaker/core/field.h"
#include "playmaker/core/log.h"
#include "playmaker/io/grsim_link.h"
#include "playmaker/io/referee_source.h"
#include "playmaker/io/robot_link.h"
#include "playmaker/io/ssl_vision_source.h"
#include "playmaker/play/playbook_reloader.h"
#include "playmaker/vision/vision_config.h"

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
  bool reload_on_halt = true;
  std::uint64_t seed = 1;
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
  std::uint64_t stale_ticks = 0;  // ticks the vision watchdog stopped the robots
  std::uint64_t reloads = 0;      // reload attempts
  std::uint64_t reloads_kept_old = 0;
  std::uint64_t field_updates = 0;
  // Per-frame processing time (poll, tick, send, log), seconds.
  double tick_mean_s = 0.0, tick_p50_s = 0.0, tick_p99_s = 0.0, tick_max_s = 0.0;
  double late_max_s = 0.0;  // how far behind its deadline a frame started, at worst
};

[[nodiscard]] std::string to_text(const LoopStats& stats);

// Owns the controller, the reloader, the sources, the link and the frame log. Not copyable.
class CompetitionLoop {
 public:
  // Loads the playbook (throws std::runtime_error when not even a partial one loads).
  CompetitionLoop(AppConfig app, LoopSettings settings, LoopParts parts, const Clock& clock,
                  Logger log);
  ~CompetitionLoop();
  CompetitionLoop(const CompetitionLoop&) = delete;
  CompetitionLoop& operator=(const CompetitionLoop&) = delete;

  // One frame: poll, (reload), tick, send, log. Never throws.
  void step();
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

 private:
  void reload_now(const play::ReloadReport& report);
  void write_log(const std::vector<DetectionFrame>& frames, const io::RefereeInput& referee,
                 const TeamCommands& commands, bool halt);

  AppConfig app_;
  LoopSettings settings_;
  LoopParts parts_;
  const Clock* clock_;
  Logger log_;
  play::PlaybookReloader reloader_;
  std::unique_ptr<Controller> controller_;
  std::FILE* frame_log_ = nullptr;
  FieldGeometry field_;  // the field in use (from the config, then from SSL-Vision)
  io::RefereeInput referee_;
  std::optional<RefereeCommand> last_referee_command_;
  TeamCommands last_commands_;
  bool last_halt_ = false;
  bool shut_down_ = false;
  LoopStats stats_;
  std::vector<float> tick_s_;  // processing times, for the percentiles at exit
};

}  // namespace playmaker::app
