#pragma once
// Reloads a playbook between games (DESIGN.md §6): on request (a signal, the referee's HALT) it
// reads the playbook and its plays again; when they have any error, every diagnostic is logged and
// the last good playbook keeps running. Pure logic over load_playbook; the integrator wires the
// request.

#include <atomic>
#include <filesystem>
#include <optional>
#include <vector>

#include "playmaker/core/log.h"
#include "playmaker/play/ast.h"
#include "playmaker/play/parser.h"

namespace playmaker::play {

struct ReloadReport {
  bool replaced = false;  // the current playbook is the one just read
  std::vector<Diagnostic> diagnostics;
};

// Not copyable or movable (it holds the request flag a signal handler may set).
class PlaybookReloader {
 public:
  struct Options {
    // When no good playbook has been loaded yet, take one with errors if at least one of its
    // plays loaded (as CMDragons did with advanced.plb's two missing plays), rather than none.
    bool accept_partial_when_empty = true;
  };

  PlaybookReloader(std::filesystem::path path, Logger logger, Options options);
  PlaybookReloader(std::filesystem::path path, Logger logger)
      : PlaybookReloader(std::move(path), std::move(logger), Options{}) {}
  PlaybookReloader(const PlaybookReloader&) = delete;
  PlaybookReloader& operator=(const PlaybookReloader&) = delete;

  // Reads the playbook now.
  ReloadReport reload();
  // Async-signal-safe: marks a reload for the next reload_if_requested().
  void request_reload() noexcept { requested_.store(true, std::memory_order_relaxed); }
  // Reloads when requested since the last call; nullopt when nothing was requested.
  std::optional<ReloadReport> reload_if_requested();
  // Whether a reload was requested since the last call, clearing the request (for a caller that
  // runs reload() on another thread).
  [[nodiscard]] bool take_request() noexcept {
    return requested_.exchange(false, std::memory_order_relaxed);
  }

  // The playbook in use (nullptr before any load succeeded).
  [[nodiscard]] const Playbook* current() const { return current_ ? &*current_ : nullptr; }
  // Counts the playbooks taken into use, so that users of current() notice a change.
  [[nodiscard]] int generation() const { return generation_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  Logger logger_;
  Options options_;
  std::optional<Playbook> current_;
  bool current_has_errors_ = false;
  int generation_ = 0;
  std::atomic<bool> requested_{false};
  static_assert(std::atomic<bool>::is_always_lock_free);
};

}  // namespace playmaker::play
