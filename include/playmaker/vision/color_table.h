#pragma once
// Colour classes and their lookup tables. A class is a box in YUV (BT.601 YCbCr, full range: the
// JPEG convention, OpenCV's COLOR_BGR2YCrCb with U = Cb, V = Cr); the boxes are compiled into two
// tables, one indexed by YUV and one by BGR (6 bits per channel each, 256 KiB), so that classifying
// a pixel is one load whatever the input. When boxes overlap the class listed first in
// kColorClassNames wins.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "playmaker/core/config.h"

namespace playmaker::vision {

// The classes the detector uses. kNone (0) is everything else (field, lines, robot tops).
enum class ColorClass : std::uint8_t { kNone = 0, kOrange, kYellow, kBlue, kPink, kGreen };
inline constexpr int kColorClassCount = 6;
inline constexpr std::array<std::string_view, kColorClassCount> kColorClassNames{
    "none", "orange", "yellow", "blue", "pink", "green"};

[[nodiscard]] inline std::string_view to_string(ColorClass c) {
  return kColorClassNames[static_cast<int>(c)];
}

// Thresholds of one class, inclusive, 0..255 per channel.
struct ColorThresholds {
  bool enabled = true;
  std::array<int, 2> y{0, 255};
  std::array<int, 2> u{0, 255};
  std::array<int, 2> v{0, 255};
  int min_area_px = 6;  // regions smaller than this are dropped as noise

  [[nodiscard]] bool contains(int y_, int u_, int v_) const {
    return enabled && y_ >= y[0] && y_ <= y[1] && u_ >= u[0] && u_ <= u[1] && v_ >= v[0] &&
           v_ <= v[1];
  }
  bool operator==(const ColorThresholds&) const = default;
};

// Defaults match the standard 2010 colours (ssl-protocols.md §4) as the renderer draws them under
// a ±15 % lighting gradient, 10 % vignette and noise of σ = 4; a venue calibrates its own with
// `playmaker calibrate-colors`.
struct ColorConfig {
  // Index = ColorClass; [0] (none) is unused.
  std::array<ColorThresholds, kColorClassCount> classes{
      ColorThresholds{false, {0, 0}, {0, 0}, {0, 0}, 0},
      ColorThresholds{true, {70, 235}, {0, 100}, {162, 255}, 6},    // orange
      ColorThresholds{true, {150, 255}, {0, 90}, {120, 160}, 6},    // yellow
      ColorThresholds{true, {8, 120}, {180, 255}, {60, 150}, 6},    // blue
      ColorThresholds{true, {50, 200}, {165, 255}, {175, 255}, 5},  // pink
      ColorThresholds{true, {95, 230}, {0, 95}, {0, 60}, 5},        // green (dots, not the field)
  };

  bool operator==(const ColorConfig&) const = default;
};

// `orange: {y: [lo, hi], u: [lo, hi], v: [lo, hi], min_area_px: n, enabled: true}`, ... for each
// class name; unknown names are errors.
void read(config::Node& node, ColorConfig& colors);
// The YAML text of a ColorConfig (for calibrate-colors), readable by read().
[[nodiscard]] std::string to_yaml(const ColorConfig& colors, int indent = 0);

// Two enabled classes whose boxes share YUV values. A pixel in the shared box is classified as the
// class listed first (kColorClassNames order: orange, yellow, blue, pink, green), the winner; the
// loser never sees those values (the orange ball's box over the pink dots' is the classic case).
struct BoxOverlap {
  ColorClass winner = ColorClass::kNone;
  ColorClass loser = ColorClass::kNone;
  ColorThresholds shared;  // the box both hold
};
[[nodiscard]] std::vector<BoxOverlap> box_overlaps(const ColorConfig& colors);

// BT.601 full range, the same integer arithmetic everywhere (tables, calibration, renderer tests).
struct Yuv {
  int y = 0, u = 0, v = 0;
};
[[nodiscard]] Yuv bgr_to_yuv(int b, int g, int r);

// The compiled tables. Copyable (512 KiB); build once per configuration.
class ColorTable {
 public:
  static constexpr int kBits = 6;
  static constexpr int kSize = 1 << (3 * kBits);

  explicit ColorTable(const ColorConfig& config = {});

  // a, b, c in 0..255 (channel values; the top kBits of each make the cell).
  [[nodiscard]] static std::size_t index(int a, int b, int c) {
    return static_cast<std::size_t>(((a >> (8 - kBits)) << (2 * kBits)) |
                                    ((b >> (8 - kBits)) << kBits) | (c >> (8 - kBits)));
  }
  // Indexed by index(y, u, v).
  [[nodiscard]] const std::uint8_t* yuv() const { return yuv_.data(); }
  // Indexed by index(b, g, r).
  [[nodiscard]] const std::uint8_t* bgr() const { return bgr_.data(); }
  // Indexed by the chroma part of index() ((u >> 2) << 6 | v >> 2): 1 when some luma gives a
  // class there. Most of a field image (green carpet, white lines, dark tops) has chroma where no
  // class lives, and a YUV 4:2:2 pixel pair is then settled with one lookup.
  [[nodiscard]] const std::uint8_t* yuv_chroma_any() const { return chroma_any_.data(); }
  [[nodiscard]] ColorClass classify_yuv(int y, int u, int v) const {
    return static_cast<ColorClass>(yuv_[index(y, u, v)]);
  }
  [[nodiscard]] ColorClass classify_bgr(int b, int g, int r) const {
    return static_cast<ColorClass>(bgr_[index(b, g, r)]);
  }
  [[nodiscard]] const ColorConfig& config() const { return config_; }

 private:
  ColorConfig config_;
  std::vector<std::uint8_t> yuv_;
  std::vector<std::uint8_t> bgr_;
  std::vector<std::uint8_t> chroma_any_;
};

}  // namespace playmaker::vision
