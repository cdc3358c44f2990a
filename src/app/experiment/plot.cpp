#include "experiment/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "playmaker/vision/media.h"

namespace playmaker::app::experiment {
namespace {

constexpr int kPanelW = 520, kPanelH = 380;
constexpr int kLeft = 62, kRight = 16, kTop = 34, kBottom = 48;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTextScale = 0.42;

cv::Point px(cv::Point2d p) {
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}
void draw_line(cv::Mat& m, cv::Point2d a, cv::Point2d b, const cv::Scalar& colour, int thickness) {
  cv::line(m, px(a), px(b), colour, thickness, cv::LINE_AA);
}

cv::Scalar bgr(Rgb c) {
  return {double(c.b), double(c.g), double(c.r)};
}
const cv::Scalar kBlack{0, 0, 0}, kGrey{150, 150, 150}, kLight{228, 228, 228};

void text(cv::Mat& m, const std::string& s, cv::Point at, double scale = kTextScale,
          cv::Scalar colour = kBlack, bool centred = false) {
  int base = 0;
  const cv::Size size = cv::getTextSize(s, kFont, scale, 1, &base);
  if (centred) at.x -= size.width / 2;
  cv::putText(m, s, at, kFont, scale, colour, 1, cv::LINE_AA);
}

// A rotated y-axis label: drawn on its own image, turned, pasted.
void vertical_text(cv::Mat& m, const std::string& s, cv::Point centre) {
  int base = 0;
  const cv::Size size = cv::getTextSize(s, kFont, kTextScale, 1, &base);
  cv::Mat label(size.height + base + 4, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(label, s, {2, size.height + 1}, kFont, kTextScale, kBlack, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(label, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x = std::clamp(centre.x - turned.cols / 2, 0, m.cols - turned.cols);
  const int y = std::clamp(centre.y - turned.rows / 2, 0, m.rows - turned.rows);
  turned.copyTo(m(cv::Rect(x, y, turned.cols, turned.rows)));
}

// Ticks at a "nice" step: 1, 2 or 5 times a power of ten, about `n` of them.
double nice_step(double span, int n) {
  const double raw = span / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double f : {1.0, 2.0, 5.0})
    if (raw <= f * p) return f * p;
  return 10.0 * p;
}

std::string tick_label(double v, double step) {
  return step >= 1.0 ? fmt::format("{:.0f}", v) : fmt::format("{:.{}f}", v, step >= 0.1 ? 1 : 2);
}

struct Frame {
  cv::Rect area;  // the plot area inside the panel
  double x0, x1, y0, y1;
  [[nodiscard]] cv::Point2d at(double x, double y) const {
    return {area.x + (x - x0) / (x1 - x0) * area.width,
            area.y + area.height - (y - y0) / (y1 - y0) * area.height};
  }
};

// Axes, grid, ticks and labels; returns the mapping into the plot area.
Frame axes(cv::Mat& m, cv::Point origin, const std::string& title, const std::string& x_label,
           const std::string& y_label, double x0, double x1, double y0, double y1, bool x_ticks) {
  Frame f{{origin.x + kLeft, origin.y + kTop, kPanelW - kLeft - kRight, kPanelH - kTop - kBottom},
          x0,
          x1,
          y0,
          y1};
  const double ys = nice_step(y1 - y0, 5);
  for (double v = std::ceil(y0 / ys) * ys; v <= y1 + 1e-9; v += ys) {
    const cv::Point2d p = f.at(x0, v);
    draw_line(m, p, cv::Point2d(double(f.area.x + f.area.width), p.y), kLight, 1);
    text(m, tick_label(v, ys), {f.area.x - 40, int(p.y) + 4});
  }
  if (x_ticks) {
    const double xs = nice_step(x1 - x0, 5);
    for (double v = std::ceil(x0 / xs) * xs; v <= x1 + 1e-9; v += xs) {
      const cv::Point2d p = f.at(v, y0);
      draw_line(m, p, cv::Point2d(p.x, p.y + 4), kBlack, 1);
      text(m, tick_label(v, xs), {int(p.x), int(p.y) + 18}, kTextScale, kBlack, true);
    }
  }
  cv::rectangle(m, f.area, kBlack, 1);
  text(m, title, {origin.x + kPanelW / 2, origin.y + 20}, 0.5, kBlack, true);
  text(m, x_label, {f.area.x + f.area.width / 2, origin.y + kPanelH - 10}, kTextScale, kBlack,
       true);
  vertical_text(m, y_label, {origin.x + 12, f.area.y + f.area.height / 2});
  return f;
}

void legend(cv::Mat& m, cv::Point at, const std::vector<std::pair<std::string, Rgb>>& entries,
            bool boxes) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int y = at.y + static_cast<int>(i) * 16;
    if (boxes) {
      cv::rectangle(m, cv::Rect(at.x, y - 9, 14, 10), bgr(entries[i].second), cv::FILLED);
    } else {
      draw_line(m, cv::Point2d(at.x, y - 4), cv::Point2d(at.x + 16, y - 4), bgr(entries[i].second),
                2);
    }
    text(m, entries[i].first, {at.x + 22, y});
  }
}

void save(const std::filesystem::path& path, const cv::Mat& m) {
  bool ok = false;
  try {
    ok = vision::media::write_image(path.string(), m);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path.string() + ": cannot be written: " + e.what());
  }
  if (!ok) throw std::runtime_error(path.string() + ": cannot be written");
}

void draw_series(cv::Mat& m, const Frame& f, const Series& s, double x_start, double x_step) {
  for (std::size_t i = 1; i < s.y.size(); ++i) {
    if (s.dashed && i % 4 >= 2) continue;
    const cv::Point2d a =
        f.at(x_start + x_step * double(i - 1), std::clamp(s.y[i - 1], f.y0, f.y1));
    const cv::Point2d b = f.at(x_start + x_step * double(i), std::clamp(s.y[i], f.y0, f.y1));
    draw_line(m, a, b, bgr(s.colour), 2);
  }
}

// One bar of a stacked chart at [x0, x1]: its values bottom up, in the palette's order.
void draw_stack(cv::Mat& m, const Frame& f, double x0, double x1, const std::vector<double>& v,
                double y_max) {
  double below = 0.0;
  for (std::size_t b = 0; b < v.size(); ++b) {
    if (!(v[b] > 0.0)) continue;
    const cv::Point2d top = f.at(x0, std::min(below + v[b], y_max));
    const cv::Point2d base = f.at(x1, std::min(below, y_max));
    cv::rectangle(m, cv::Point(int(top.x), int(top.y)), cv::Point(int(base.x), int(base.y)),
                  bgr(palette(b)), cv::FILLED);
    below += v[b];
  }
}

}  // namespace

Rgb palette(std::size_t i) {
  static const Rgb colours[] = {{0, 114, 178}, {213, 94, 0},   {0, 158, 115}, {204, 121, 167},
                                {230, 159, 0}, {86, 180, 233}, {0, 0, 0},     {240, 228, 66}};
  return colours[i % std::size(colours)];
}

void write_line_charts(const std::filesystem::path& path, const std::vector<LineChart>& panels) {
  if (panels.empty()) throw std::invalid_argument("no panels to draw");
  cv::Mat m(kPanelH, kPanelW * static_cast<int>(panels.size()), CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const LineChart& c = panels[k];
    std::size_t n = 1;
    for (const Series& s : c.series) n = std::max(n, s.y.size());
    const double x_end = c.x_start + c.x_step * std::max(1.0, double(n) - 1.0);
    const Frame f = axes(m, {kPanelW * static_cast<int>(k), 0}, c.title, c.x_label, c.y_label,
                         c.x_start, x_end, c.y_min, c.y_max, true);
    for (const auto& [y, label] : c.reference_lines) {
      const cv::Point2d p = f.at(c.x_start, y);
      draw_line(m, p, cv::Point2d(double(f.area.x + f.area.width), p.y), kGrey, 1);
      text(m, label, {f.area.x + 4, int(p.y) - 4}, 0.38, {110, 110, 110});
    }
    for (const Series& s : c.series) draw_series(m, f, s, c.x_start, c.x_step);
    std::vector<std::pair<std::string, Rgb>> entries;
    for (const Series& s : c.series)
      if (!s.label.empty()) entries.emplace_back(s.label, s.colour);
    legend(m,
           {f.area.x + f.area.width - 190,
            f.area.y + f.area.height - 10 - 16 * (static_cast<int>(entries.size()) - 1)},
           entries, false);
  }
  save(path, m);
}

void write_bar_chart(const std::filesystem::path& path, const BarChart& c) {
  const int width = std::max(kPanelW, 120 + 170 * static_cast<int>(c.groups.size())) + 240;
  cv::Mat m(kPanelH, width, CV_8UC3, cv::Scalar(255, 255, 255));
  Frame f = axes(m, {0, 0}, "", "", c.y_label, 0.0, double(c.groups.size()), 0.0, c.y_max, false);
  f.area.width = width - 240 - kLeft;  // the legend takes the right
  cv::rectangle(m, cv::Rect(0, 0, width, kTop - 2), cv::Scalar(255, 255, 255), cv::FILLED);
  m(cv::Rect(f.area.x + f.area.width + 1, 0, width - f.area.x - f.area.width - 1, kPanelH))
      .setTo(cv::Scalar(255, 255, 255));
  cv::rectangle(m, f.area, kBlack, 1);
  text(m, c.title, {width / 2, 20}, 0.5, kBlack, true);
  const std::size_t bars = c.bar_labels.size();
  const double group_w = 1.0 / (double(bars) + 1.0);
  for (std::size_t g = 0; g < c.groups.size(); ++g) {
    text(m, c.groups[g], {int(f.at(double(g) + 0.5, 0.0).x), f.area.y + f.area.height + 18},
         kTextScale, kBlack, true);
    if (c.stacked) {
      if (g < c.values.size())
        draw_stack(m, f, double(g) + 0.2, double(g) + 0.8, c.values[g], c.y_max);
      continue;
    }
    for (std::size_t b = 0; b < bars && b < c.values[g].size(); ++b) {
      const double x0 = double(g) + group_w * (double(b) + 0.5);
      const cv::Point2d top = f.at(x0, std::min(c.values[g][b], c.y_max));
      const cv::Point2d base = f.at(x0 + group_w * 0.9, 0.0);
      cv::rectangle(m, cv::Point(int(top.x), int(top.y)), cv::Point(int(base.x), int(base.y)),
                    bgr(palette(b)), cv::FILLED);
      const double xc = (top.x + base.x) / 2.0;
      if (g < c.lo.size() && b < c.lo[g].size()) {
        const cv::Point2d lo = f.at(0.0, c.lo[g][b]), hi = f.at(0.0, c.hi[g][b]);
        draw_line(m, cv::Point2d(xc, lo.y), cv::Point2d(xc, hi.y), kBlack, 1);
        draw_line(m, cv::Point2d(xc - 4, lo.y), cv::Point2d(xc + 4, lo.y), kBlack, 1);
        draw_line(m, cv::Point2d(xc - 4, hi.y), cv::Point2d(xc + 4, hi.y), kBlack, 1);
      }
      if (g < c.markers.size() && b < c.markers[g].size()) {
        const cv::Point2d p = f.at(0.0, c.markers[g][b]);
        cv::drawMarker(m, {int(xc), int(p.y)}, kBlack, cv::MARKER_DIAMOND, 9, 2, cv::LINE_AA);
      }
    }
  }
  std::vector<std::pair<std::string, Rgb>> entries;
  for (std::size_t b = 0; b < bars; ++b) entries.emplace_back(c.bar_labels[b], palette(b));
  legend(m, {f.area.x + f.area.width + 14, f.area.y + 14}, entries, true);
  if (!c.marker_label.empty()) {
    const int y = f.area.y + 14 + 16 * static_cast<int>(bars) + 6;
    cv::drawMarker(m, {f.area.x + f.area.width + 21, y - 4}, kBlack, cv::MARKER_DIAMOND, 9, 2,
                   cv::LINE_AA);
    text(m, c.marker_label, {f.area.x + f.area.width + 36, y});
  }
  save(path, m);
}

}  // namespace playmaker::app::experiment
