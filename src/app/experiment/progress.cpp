#include "experiment/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <utility>

namespace playmaker::app::experiment {

ProgressBar::ProgressBar(std::string label, std::FILE* out)
    : label_(std::move(label)), out_(out), tty_(out != nullptr && isatty(fileno(out)) != 0) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fputc('\n', out_);
}

std::string ProgressBar::render(const std::string& label, std::size_t done, std::size_t total,
                                double elapsed_s) {
  constexpr int kWidth = 24;
  const double frac = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  const auto filled = static_cast<std::size_t>(std::lround(frac * kWidth));
  const double rate = elapsed_s > 0.0 ? static_cast<double>(done) / elapsed_s : 0.0;
  std::string left = "--:--";
  if (rate > 0.0) {
    const auto s = static_cast<long>(std::lround(static_cast<double>(total - done) / rate));
    left = fmt::format("{}:{:02}", s / 60, s % 60);
  }
  return fmt::format("{}  [{}{}]  {}/{}  {:.1f}/s  {} left", label, std::string(filled, '#'),
                     std::string(kWidth - filled, '-'), done, total, rate, left);
}

void ProgressBar::update(std::size_t done, std::size_t total) {
  if (!tty_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(out_, "\r%s\x1b[K", render(label_, done, total, elapsed).c_str());
  std::fflush(out_);
  drawn_ = true;
}

}  // namespace playmaker::app::experiment
