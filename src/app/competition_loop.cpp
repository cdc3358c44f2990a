#include "competition_loop.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <numeric>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "match.h"
#include "playmaker/io/console_referee.h"
#include "playmaker/io/null_link.h"
#include "playmaker/io/serial_radio.h"
#include "playmaker/io/ssl_log.h"
#include "playmaker/tactics/tactics_config.h"
#include "playmaker/vision/camera_source.h"

namespace playmaker::app {
namespace {

class SslVisionInput final : public LoopVisionSource {
 public:
  SslVisionInput(const io::SslVisionSourceConfig& config, const Clock& clock,
                 const FieldGeometry& field, Logger log)
      : source_(config, clock, field, std::move(log)) {}
  std::vector<DetectionFrame> poll() override { return source_.poll(); }
  std::optional<FieldGeometry> take_field_update() override { return source_.take_field_update(); }
  std::uint64_t malformed() const override {
    const auto& s = source_.stats();
    return s.malformed + source_.truncated();
  }
  std::uint64_t refused() const override {
    return source_.source_stats().geometries_refused + source_.source_stats().cameras_refused +
           source_.network_stats().foreign;
  }
  std::uint64_t rejoins() const override { return source_.network_stats().rejoins; }

 private:
  io::SslVisionSource source_;
};

class CameraInput final : public LoopVisionSource {
 public:
  CameraInput(const vision::VisionConfig& config, const Clock& clock, Logger log)
      : source_(config, clock, std::move(log)) {}
  std::vector<DetectionFrame> poll() override { return source_.poll(0.0); }

 private:
  vision::CameraVisionSource source_;
};

}  // namespace

std::unique_ptr<LoopVisionSource> make_ssl_vision_input(const io::SslVisionSourceConfig& config,
                                                        const Clock& clock,
                                                        const FieldGeometry& field, Logger log) {
  return std::make_unique<SslVisionInput>(config, clock, field, std::move(log));
}

std::unique_ptr<LoopVisionSource> make_camera_input(const vision::VisionConfig& config,
                                                    const Clock& clock, Logger log) {
  return std::make_unique<CameraInput>(config, clock, std::move(log));
}

CompetitionConfig load_competition_config(const std::filesystem::path& path) {
  CompetitionConfig c;
  config::Node root = config::Node::load_file(path);
  const std::filesystem::path folder = root.folder();
  std::string controller = "playmaker.yaml";
  root.get("controller", controller);
  c.controller_config = folder / controller;
  root.get_enum("vision", c.vision_input,
                {{"ssl_vision", VisionInput::kSslVision}, {"camera", VisionInput::kCamera}});
  if (auto n = root.child("ssl_vision")) read(*n, c.ssl_vision);
  std::string camera = "vision/vision.yaml";
  root.get("camera", camera);
  c.camera_config = folder / camera;
  if (auto r = root.child("referee")) {
    if (auto g = r->child("game_controller")) {
      g->get("enabled", c.use_game_controller);
      read(*g, c.game_controller);
    }
    if (auto s = r->child("serial")) read(*s, c.serial_referee);
    r->get("console", c.console_referee);
    r->get("reload_on_halt", c.reload_on_halt);
    r->finish();
  }
  root.get_enum(
      "link", c.link,
      {{"radio", LinkKind::kRadio}, {"grsim", LinkKind::kGrSim}, {"none", LinkKind::kNone}});
  if (auto n = root.child("grsim")) read(*n, c.grsim);
  std::string weights;
  root.get("weights_path", weights);
  if (!weights.empty()) c.weights_path = folder / weights;
  std::string frame_log;
  root.get("frame_log", frame_log);
  if (!frame_log.empty()) c.frame_log = folder / frame_log;
  int seed = 1;
  root.get("seed", seed, 0, 1 << 30);
  c.seed = static_cast<std::uint64_t>(seed);
  root.finish();
  return c;
}

LoopParts make_loop_parts(const CompetitionConfig& c, const AppConfig& app, const Clock& clock,
                          Logger log) {
  LoopParts parts;
  if (c.vision_input == VisionInput::kSslVision) {
    parts.vision = make_ssl_vision_input(c.ssl_vision, clock, app.field, log);
  } else {
    parts.vision = make_camera_input(vision::load_vision_config(c.camera_config), clock, log);
  }
  if (c.use_game_controller)
    parts.referees.push_back(
        std::make_unique<io::GameControllerRefereeSource>(c.game_controller, clock, log));
  if (!c.serial_referee.device.empty())
    parts.referees.push_back(
        std::make_unique<io::SerialRefereeSource>(c.serial_referee, clock, log));
  if (c.console_referee)
    parts.referees.push_back(std::make_unique<io::ConsoleRefereeSource>(clock, log));
  switch (c.link) {
    case LinkKind::kRadio:
      parts.link = std::make_unique<io::SerialRadioLink>(app.radio, clock, log);
      break;
    case LinkKind::kGrSim: {
      io::GrSimConfig g = c.grsim;
      g.team_yellow = app.team.color == TeamColor::kYellow;
      parts.link = std::make_unique<io::GrSimLink>(g, log);
      break;
    }
    case LinkKind::kNone:
      parts.link = std::make_unique<io::NullRobotLink>();
      break;
  }
  return parts;
}

std::string to_text(const LoopStats& s) {
  std::string out = fmt::format(
      "frames {}  overruns {}  failed {}  vision frames {} (malformed {}, refused {})  referee "
      "messages {} (malformed {}, ignored {})  multicast re-joins {}\n"
      "halted frames {}; the team watchdog stopped the robots for {} frames, the per-robot one "
      "{} robot-frames\n"
      "command gate: {} missing, {} foreign, {} non-finite, {} clamped, {} duplicate\n"
      "field updates {}; reloads {} ({} kept the old playbook); weight saves {} ({} refused: "
      "writer busy)\n"
      "frame log: {} records written, {} dropped (queue full {}, size cap {}, disk errors {}), "
      "{} write errors\n"
      "frame time: mean {:.3f} ms  p50 {:.3f} ms  p99 {:.3f} ms  max {:.3f} ms  worst start "
      "{:.3f} ms late  worst send {:.3f} ms after the start\n",
      s.ticks, s.overruns, s.failed_frames, s.vision_frames, s.vision_malformed, s.vision_refused,
      s.referee_messages, s.referee_malformed, s.referee_ignored, s.rejoins, s.halt_ticks,
      s.stale_ticks, s.unseen_robot_ticks, s.gate.missing, s.gate.foreign, s.gate.non_finite,
      s.gate.clamped, s.gate.duplicates, s.field_updates, s.reloads, s.reloads_kept_old,
      s.weight_saves, s.weight_saves_refused, s.frame_log.records_written,
      s.frame_log.dropped_full + s.frame_log.dropped_cap + s.frame_log.dropped_error +
          s.frame_log.dropped_closed,
      s.frame_log.dropped_full, s.frame_log.dropped_cap, s.frame_log.dropped_error,
      s.frame_log.write_errors, s.tick_mean_s * 1e3, s.tick_p50_s * 1e3, s.tick_p99_s * 1e3,
      s.tick_max_s * 1e3, s.late_max_s * 1e3, s.send_max_s * 1e3);
  if (!s.ssl_log_path.empty()) {
    out = fmt::format("SSL log {}: {} records written, {} dropped{}\n", s.ssl_log_path,
                      s.ssl_log_written, s.ssl_log_dropped,
                      s.ssl_log_error.empty() ? "" : "; stopped: " + s.ssl_log_error) +
          out;
  }
  return out;
}

CompetitionLoop::CompetitionLoop(AppConfig app, LoopSettings settings, LoopParts parts,
                                 Clock& clock, Logger log)
    : app_(std::move(app)),
      settings_(std::move(settings)),
      parts_(std::move(parts)),
      clock_(&clock),
      log_(log),
      reloader_(app_.playbook, log),
      gate_(app_.robot, app_.team.robot_ids, log) {
  if (!parts_.vision || !parts_.link)
    throw std::invalid_argument("CompetitionLoop: a vision source and a robot link are needed");
  const play::ReloadReport first = reloader_.reload();
  if (reloader_.current() == nullptr)
    throw std::runtime_error(fmt::format("{}: no playbook could be loaded ({} errors)",
                                         app_.playbook.string(), first.diagnostics.size()));
  warn_unless_fits_team(*reloader_.current(), static_cast<int>(app_.team.robot_ids.size()), log_);
  // The Strategy loads the weights at start; its saves on Stop/Halt go to the writer thread.
  if (!settings_.weights_path.empty()) app_.strategy.weights_path = settings_.weights_path.string();
  controller_ = std::make_unique<Controller>(app_, *reloader_.current(), log_, settings_.seed);
  if (!settings_.weights_path.empty())
    controller_->strategy().set_weights_sink(
        [this](std::vector<play::WeightEntry> w, std::string header) {
          save_weights_async(std::move(w), std::move(header));
        });
  if (!settings_.frame_log.empty()) {
    io::FrameLogConfig fl;
    fl.path = settings_.frame_log;
    frame_log_.emplace(fl, log_);
    if (frame_log_->is_open()) log_.info("run", "frame log {}", frame_log_->path().string());
  }
  if (!settings_.ssl_log.empty()) {
    ssl_log_.emplace(settings_.ssl_log);
    ssl_log_ticks_.emplace(*ssl_log_);
    log_.info("run", "SSL log {}", settings_.ssl_log.string());
  }
  last_commands_.team = app_.team.color;
  field_ = app_.field;
  tick_s_.reserve(1 << 16);
}

CompetitionLoop::~CompetitionLoop() {
  shutdown();
}

void CompetitionLoop::save_weights_async(std::vector<play::WeightEntry> weights,
                                         std::string header) {
  // Runs inside the frame (the Strategy calls it on entering Stop/Halt): only a queue push.
  ++stats_.weight_saves;
  const bool queued = worker_.post(
      [path = settings_.weights_path, w = std::move(weights), h = std::move(header), log = log_] {
        const play::WriteResult r = play::save_weights(path, w, h);
        if (r.ok)
          log.info("run", "weights saved to {}", path.string());
        else
          log.error("run", "weights not saved to {}: {}", path.string(), r.error);
      });
  if (!queued) {
    ++stats_.weight_saves_refused;
    log_.warn("run", "weights not saved now: the writer is still busy (the next save will do)");
  }
}

void CompetitionLoop::start_reload() {
  if (reload_in_flight_ || !reloader_.take_request()) return;
  ++stats_.reloads;
  reload_in_flight_ = true;
  const bool queued = worker_.post([this] {
    // On the writer thread: only reloader_ (untouched by the frame while a reload is in flight),
    // app_'s paths and the robot model, which nothing changes after construction.
    PendingReload p;
    try {
      p.report = reloader_.reload();
      if (p.report.replaced && reloader_.current()) p.playbook = *reloader_.current();
      p.tactics = tactics::load_tactics_config(app_.tactics_folder, app_.robot);
    } catch (const std::exception& e) {
      p.tactics_error = e.what();
    }
    const std::lock_guard lock(reload_mutex_);
    finished_reload_ = std::move(p);
  });
  if (!queued) {
    // The writer is busy with weights: try again next frame.
    --stats_.reloads;
    reload_in_flight_ = false;
    reloader_.request_reload();
  }
}

void CompetitionLoop::take_reload() {
  std::optional<PendingReload> done;
  {
    const std::lock_guard lock(reload_mutex_);
    done.swap(finished_reload_);
  }
  if (!done) return;
  reload_in_flight_ = false;
  apply_reload(*done);
}

void CompetitionLoop::apply_reload(PendingReload& r) {
  if (r.playbook) {
    controller_->replace_playbook(std::move(*r.playbook));
    log_.info("run", "playbook {} reloaded", reloader_.path().string());
  } else {
    ++stats_.reloads_kept_old;
    log_.error("run", "playbook {} has {} errors: the last good one keeps running",
               reloader_.path().string(), r.report.diagnostics.size());
  }
  if (r.tactics) {
    controller_->set_tactics_config(*r.tactics);
    log_.info("run", "tactics {} reloaded", app_.tactics_folder.string());
  } else {
    log_.error("run", "tactics not reloaded, the last good ones keep running: {}", r.tactics_error);
  }
}

void CompetitionLoop::settle(double budget_s) {
  start_reload();
  (void)worker_.drain(budget_s);
  take_reload();
}

int CompetitionLoop::send(const TeamCommands& commands, bool halt) {
  const int corrections = gate_.apply(commands, halt, &gated_);
  parts_.link->send(gated_, halt);
  last_commands_ = gated_;
  return corrections;
}

void CompetitionLoop::background_work() {
  start_reload();
  take_reload();
}

void CompetitionLoop::step() {
  const auto t0 = std::chrono::steady_clock::now();
  bool sent = false;
  try {
    std::vector<DetectionFrame> frames = parts_.vision->poll();
    stats_.vision_frames += frames.size();
    // SSL-Vision repeats its geometry every few seconds: only a change is applied (and logged).
    if (std::optional<FieldGeometry> f = parts_.vision->take_field_update(); f && *f != field_) {
      field_ = *f;
      controller_->set_field(*f);
      ssl_log_field_due_ = true;
      ++stats_.field_updates;
      log_.info("run", "field geometry from SSL-Vision: {:.2f} x {:.2f} m", f->length_m,
                f->width_m);
    }
    referee_.clear();
    for (auto& r : parts_.referees) r->poll(&referee_);

    const TickInput in{.now_s = clock_->now_s(),
                       .frames = frames,
                       .referee = referee_.messages,
                       .legacy_referee = referee_.legacy};
    const TeamCommands commands = controller_->tick(in);
    const TickTrace& trace = controller_->trace();
    if (trace.vision_stale) ++stats_.stale_ticks;
    stats_.unseen_robot_ticks += trace.vision_stale ? 0 : trace.unseen_ids.size();
    // One source of the halt bit: the world model's game state, whichever referee spoke.
    last_halt_ = trace.vision_stale || trace.referee_halt;
    if (last_halt_) ++stats_.halt_ticks;
    const int corrections = send(commands, last_halt_);
    sent = true;
    const double send_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats_.send_max_s = std::max(stats_.send_max_s, send_s);

    // After the send: nothing below delays this frame's packets.
    // A new HALT (one after the game ran, not the start of the program) is the time between
    // games to take an edited playbook.
    if (trace.referee_halt && !prev_referee_halt_ && game_has_run_ && settings_.reload_on_halt)
      reloader_.request_reload();
    if (!trace.referee_halt) game_has_run_ = true;
    prev_referee_halt_ = trace.referee_halt;
    background_work();
    if (settings_.view != nullptr) publish_view(in.now_s);
    if (ssl_log_) record_ssl_log(in, in.now_s, send_s);
    write_log(std::move(frames), referee_, corrections, send_s);
  } catch (const std::exception& e) {
    // Nothing outside input does may stop the loop; the robots stop for this frame.
    ++stats_.failed_frames;
    log_.error("run", "frame failed: {}", e.what());
    if (!sent) {
      last_halt_ = true;
      try {
        send(stopped_team(app_.team.color, app_.team.robot_ids, clock_->now_s()), true);
      } catch (const std::exception& e2) {
        log_.error("run", "the halt frame failed too: {}", e2.what());
      }
    }
  }
  ++stats_.ticks;
  const double dt_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (dt_s > app_.loop.frame_period_s) ++stats_.overruns;
  stats_.tick_max_s = std::max(stats_.tick_max_s, dt_s);
  if (tick_s_.size() < (1U << 22)) tick_s_.push_back(static_cast<float>(dt_s));
}

void CompetitionLoop::publish_view(double now_s) {
  view::ViewServer& server = *settings_.view;
  for (const view::ViewMessage& m : server.take_messages()) {
    server.reply(m.client, view::error_reply(m.text, "a competition run takes no commands"));
  }
  view::fill_snapshot(*controller_, now_s, tick_s_, view_snapshot_);
  server.publish(view_snapshot_);
}

void CompetitionLoop::write_log(std::vector<DetectionFrame> frames, const io::RefereeInput& referee,
                                int gate_corrections, double frame_time_s) {
  if (!frame_log_) return;
  // The record is handed over (moved) to the writer thread: no I/O and no formatting here.
  io::FrameRecord r;
  r.t_s = last_commands_.t_s;
  r.frames = std::move(frames);
  r.referee = referee.messages;
  r.legacy_referee.assign(referee.legacy.begin(), referee.legacy.end());
  r.halt = last_halt_;
  r.stale = controller_->trace().vision_stale;
  r.play = controller_->trace().play;
  r.play_step = controller_->trace().step;
  r.commands = last_commands_.robots;
  for (const RobotCommand& c : r.commands)
    if (c.halt) r.halted_ids.push_back(c.id);
  r.gate_corrections = gate_corrections;
  r.frame_time_s = frame_time_s;  // up to the send: what the robots waited for
  (void)frame_log_->push(std::move(r));
}

void CompetitionLoop::record_ssl_log(const TickInput& in, double now_s, double tick_s) {
  // Stamped with the wall clock's Unix time, as the SSL's recorder stamps what it receives; our
  // frame record keeps the loop's own clock (the frames are on it), which a replay ticks on.
  const auto t_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::system_clock::now().time_since_epoch())
                        .count();
  // Copied here, serialised on the recorder's thread (tick_records.h).
  TickRecords& tick = ssl_log_ticks_->begin(t_ns);
  if (ssl_log_field_due_) {
    tick.set_geometry(field_);
    ssl_log_field_due_ = false;
  }
  tick.set_input(in.frames, in.referee);
  ssl_log_ticks_->add_frame(0, *controller_, last_commands_, now_s, tick_s, in.referee);
  (void)ssl_log_ticks_->commit();
}

void CompetitionLoop::run(const std::atomic<bool>& stop, std::atomic<bool>* reload,
                          double max_duration_s) {
  const double period_s = app_.loop.frame_period_s;
  const double start_s = clock_->now_s();
  double next_s = start_s;
  while (!stop.load(std::memory_order_relaxed)) {
    const double now_s = clock_->now_s();
    if (max_duration_s > 0.0 && now_s - start_s >= max_duration_s) break;
    stats_.late_max_s = std::max(stats_.late_max_s, now_s - next_s);
    if (reload && reload->exchange(false)) request_reload();
    step();
    next_s += period_s;
    // Behind by more than a frame (a stall): start again from now rather than racing to catch
    // up with frames whose camera images are long gone.
    if (clock_->now_s() > next_s + period_s) next_s = clock_->now_s();
    clock_->sleep_until(next_s);
  }
  shutdown();
}

void CompetitionLoop::shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  // The halt first, before anything that may wait. A few halt frames: one radio packet can be
  // lost, and the serial link may be busy.
  for (int i = 0; i < 3; ++i) {
    send(stopped_team(app_.team.color, app_.team.robot_ids, clock_->now_s()), true);
    if (i == 0 && settings_.halt_sent) settings_.halt_sent->store(true);
    if (i < 2) clock_->sleep_until(clock_->now_s() + 0.02);
  }
  last_halt_ = true;
  // Then the disk: the weight save queued last (after any still running) and waited for.
  if (!settings_.weights_path.empty()) {
    save_weights_async(controller_->strategy().weight_entries(),
                       controller_->strategy().weights_header());
  }
  if (!worker_.drain(settings_.shutdown_save_budget_s))
    log_.error("run", "the writer did not finish in {:.1f} s (a stalled disk?)",
               settings_.shutdown_save_budget_s);
  if (frame_log_) frame_log_->close(1.0);
  if (ssl_log_) ssl_log_->sync();
}

LoopStats CompetitionLoop::stats() const {
  LoopStats s = stats_;
  s.gate = gate_.stats();
  if (frame_log_) s.frame_log = frame_log_->stats();
  if (ssl_log_) {
    s.ssl_log_path = ssl_log_->path().string();
    s.ssl_log_written = ssl_log_->written();
    s.ssl_log_dropped = ssl_log_->dropped();
    s.ssl_log_error = ssl_log_->error();
  }
  s.vision_malformed = parts_.vision->malformed();
  s.vision_refused = parts_.vision->refused();
  s.rejoins = parts_.vision->rejoins();
  for (const auto& r : parts_.referees) {
    s.referee_messages += r->stats().received;
    s.referee_malformed += r->stats().malformed;
    s.referee_ignored += r->stats().foreign_senders + r->stats().foreign_teams;
    s.rejoins += r->stats().rejoins;
  }
  if (!tick_s_.empty()) {
    std::vector<float> sorted = tick_s_;
    std::sort(sorted.begin(), sorted.end());
    s.tick_mean_s =
        std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
    s.tick_p50_s = sorted[sorted.size() / 2];
    s.tick_p99_s = sorted[std::min(sorted.size() - 1, sorted.size() * 99 / 100)];
  }
  return s;
}

}  // namespace playmaker::app
