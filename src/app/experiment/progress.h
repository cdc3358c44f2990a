#pragma once
// A progress bar for long runs, on stderr when it is a terminal and silent otherwise (a pipe, a
// log file, CI): "plays  [########------------]  3120/9000  41.2/s  2:23 left", redrawn in place.

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace playmaker::app::experiment {

class ProgressBar {
 public:
  // `out` is drawn on only when it is a terminal (isatty).
  explicit ProgressBar(std::string label, std::FILE* out = stderr);
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  // Ends the line if anything was drawn.
  ~ProgressBar();

  void update(std::size_t done, std::size_t total);
  [[nodiscard]] bool shown() const { return tty_; }

  // The bar's text (no carriage return), for the tests.
  [[nodiscard]] static std::string render(const std::string& label, std::size_t done,
                                          std::size_t total, double elapsed_s);

 private:
  std::string label_;
  std::FILE* out_;
  bool tty_ = false;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace playmaker::app::experiment
