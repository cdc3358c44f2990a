#pragma once
// Charts as PNG files, drawn with OpenCV (anti-aliased lines, its Hershey font): line charts in
// panels side by side (the paper's Figure 1) and grouped bar charts with error bars (Table 2).
// Small on purpose: what the experiments need, axes with ticks, a legend, reference lines.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace playmaker::app::experiment {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};
// A palette that stays apart for colour-blind readers (Okabe and Ito).
[[nodiscard]] Rgb palette(std::size_t i);

struct Series {
  std::string label;
  std::vector<double> y;  // at x = x_start, x_start + x_step, ... of its chart (trials: 1, 2, ...)
  Rgb colour{};
  bool dashed = false;
};

struct LineChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  double y_min = 0.0;
  double y_max = 1.0;
  std::vector<Series> series;
  std::vector<std::pair<double, std::string>> reference_lines;  // horizontal, grey, labelled
  double x_start = 1.0;
  double x_step = 1.0;
};

struct BarChart {
  std::string title;
  std::string y_label;
  double y_max = 1.0;
  std::vector<std::string> groups;      // along x (the defenders)
  std::vector<std::string> bar_labels;  // within a group (the plays), the legend
  // values[group][bar], and the error bar's ends (may be empty: none).
  std::vector<std::vector<double>> values, lo, hi;
  std::vector<std::vector<double>> markers;  // optional: a black tick per bar (the paper's value)
  std::string marker_label;
  // One bar per group, its values stacked in the order of bar_labels (no error bars, markers).
  bool stacked = false;
};

// Writes the panels side by side into one PNG (each 520 x 380 pixels). Throws std::runtime_error
// naming the file when it cannot be written.
void write_line_charts(const std::filesystem::path& path, const std::vector<LineChart>& panels);
void write_bar_chart(const std::filesystem::path& path, const BarChart& chart);

}  // namespace playmaker::app::experiment
