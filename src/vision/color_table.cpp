#include "playmaker/vision/color_table.h"

#include <fmt/format.h>

#include <algorithm>

namespace playmaker::vision {

Yuv bgr_to_yuv(int b, int g, int r) {
  // BT.601 full range in 14-bit fixed point (OpenCV's COLOR_BGR2YUV to within one level).
  const int y = (4899 * r + 9617 * g + 1868 * b + 8192) >> 14;
  const int u = std::clamp(((b - y) * 9241 + (128 << 14) + 8192) >> 14, 0, 255);
  const int v = std::clamp(((r - y) * 11682 + (128 << 14) + 8192) >> 14, 0, 255);
  return {std::clamp(y, 0, 255), u, v};
}

std::vector<BoxOverlap> box_overlaps(const ColorConfig& colors) {
  std::vector<BoxOverlap> out;
  const auto intersect = [](const std::array<int, 2>& a, const std::array<int, 2>& b) {
    return std::array<int, 2>{std::max(a[0], b[0]), std::min(a[1], b[1])};
  };
  for (std::size_t a = 1; a < colors.classes.size(); ++a) {
    for (std::size_t b = a + 1; b < colors.classes.size(); ++b) {
      const ColorThresholds& ta = colors.classes[a];
      const ColorThresholds& tb = colors.classes[b];
      if (!ta.enabled || !tb.enabled) continue;
      ColorThresholds shared;
      shared.y = intersect(ta.y, tb.y);
      shared.u = intersect(ta.u, tb.u);
      shared.v = intersect(ta.v, tb.v);
      if (shared.y[0] > shared.y[1] || shared.u[0] > shared.u[1] || shared.v[0] > shared.v[1])
        continue;
      shared.min_area_px = 0;
      out.push_back({static_cast<ColorClass>(a), static_cast<ColorClass>(b), shared});
    }
  }
  return out;
}

ColorTable::ColorTable(const ColorConfig& config)
    : config_(config),
      yuv_(kSize, 0),
      bgr_(kSize, 0),
      chroma_any_(std::size_t{1} << (2 * kBits), 0) {
  const int step = 1 << (8 - kBits);
  const int half = step / 2;
  auto classify = [&](int y, int u, int v) -> std::uint8_t {
    for (std::size_t c = 1; c < config_.classes.size(); ++c)
      if (config_.classes[c].contains(y, u, v)) return static_cast<std::uint8_t>(c);
    return 0;
  };
  // Each cell is classified at its centre.
  for (int a = 0; a < 256; a += step) {
    for (int b = 0; b < 256; b += step) {
      for (int c = 0; c < 256; c += step) {
        const std::size_t i = index(a, b, c);
        yuv_[i] = classify(a + half, b + half, c + half);
        if (yuv_[i] != 0) chroma_any_[i & ((std::size_t{1} << (2 * kBits)) - 1)] = 1;
        const Yuv yuv = bgr_to_yuv(a + half, b + half, c + half);
        bgr_[i] = classify(yuv.y, yuv.u, yuv.v);
      }
    }
  }
}

namespace {

std::array<int, 2> read_range(config::Node& n, std::string_view key, std::array<int, 2> range) {
  std::vector<int> v;
  n.get(key, v);
  if (v.empty()) return range;
  if (v.size() != 2 || v[0] < 0 || v[1] > 255 || v[0] > v[1])
    throw n.error(key, "expected [lo, hi] with 0 <= lo <= hi <= 255");
  return {v[0], v[1]};
}

}  // namespace

void read(config::Node& n, ColorConfig& colors) {
  for (std::size_t c = 1; c < colors.classes.size(); ++c) {
    const std::string_view name = kColorClassNames[c];
    auto child = n.child(name);
    if (!child) continue;
    ColorThresholds& t = colors.classes[c];
    child->get("enabled", t.enabled);
    t.y = read_range(*child, "y", t.y);
    t.u = read_range(*child, "u", t.u);
    t.v = read_range(*child, "v", t.v);
    child->get("min_area_px", t.min_area_px, 1, 1000000);
    child->finish();
  }
  n.finish();
}

std::string to_yaml(const ColorConfig& colors, int indent) {
  const std::string pad(static_cast<std::size_t>(std::max(indent, 0)), ' ');
  std::string out;
  for (std::size_t c = 1; c < colors.classes.size(); ++c) {
    const ColorThresholds& t = colors.classes[c];
    out += fmt::format(
        "{}{}: {{enabled: {}, y: [{}, {}], u: [{}, {}], v: [{}, {}], min_area_px: {}}}\n", pad,
        kColorClassNames[c], t.enabled ? "true" : "false", t.y[0], t.y[1], t.u[0], t.u[1], t.v[0],
        t.v[1], t.min_area_px);
  }
  return out;
}

}  // namespace playmaker::vision
