#include "playmaker/play/playbook_reloader.h"

namespace playmaker::play {

PlaybookReloader::PlaybookReloader(std::filesystem::path path, Logger logger, Options options)
    : path_(std::move(path)), logger_(std::move(logger)), options_(options) {}

ReloadReport PlaybookReloader::reload() {
  ParseResult<Playbook> r = load_playbook(path_);
  ReloadReport report;
  report.diagnostics = std::move(r.diagnostics);
  for (const Diagnostic& d : report.diagnostics) logger_.error("play", "{}", d.to_string());
  const bool clean = r.value.has_value() && report.diagnostics.empty();
  // A playbook with errors replaces nothing good; it may stand in for nothing, or for another
  // playbook that had errors too.
  const bool usable = r.value.has_value() && !r.value->entries.empty();
  const bool take =
      clean || (usable && options_.accept_partial_when_empty && (!current_ || current_has_errors_));
  if (take) {
    current_ = std::move(r.value);
    current_has_errors_ = !clean;
    ++generation_;
    report.replaced = true;
    logger_.info("play", "playbook {}: {} plays{}", path_.string(), current_->entries.size(),
                 clean ? "" : " (with errors: the plays that failed are left out)");
  } else if (current_) {
    logger_.warn("play", "playbook {} has {} errors: keeping the last good playbook ({} plays)",
                 path_.string(), report.diagnostics.size(), current_->entries.size());
  } else {
    logger_.error("play", "playbook {} has no usable play", path_.string());
  }
  return report;
}

std::optional<ReloadReport> PlaybookReloader::reload_if_requested() {
  if (!requested_.exchange(false, std::memory_order_relaxed)) return std::nullopt;
  return reload();
}

}  // namespace playmaker::play
