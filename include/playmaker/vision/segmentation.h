#pragma once
// CMVision-style colour segmentation (Bruce, Balch and Veloso 2000; the core of ssl-vision):
// one table lookup per pixel, run-length encoding of each row, union-find merging of touching runs
// of the same class (4-connected), and region statistics. Every buffer is kept between frames:
// after the first frame of a size, segment() does not allocate.
//
// Pixel coordinates are OpenCV's: the centre of pixel (i, j) is at (i, j).

#include <array>
#include <cstdint>
#include <vector>

#include "playmaker/vision/color_table.h"
#include "playmaker/vision/image.h"

namespace playmaker::vision {

struct Run {
  std::int16_t x0 = 0;  // first pixel
  std::int16_t x1 = 0;  // one past the last pixel
  std::int16_t y = 0;
  std::uint8_t color = 0;
  std::int32_t parent = 0;  // union-find; the root is the run with the smallest index
};

struct Region {
  ColorClass color = ColorClass::kNone;
  int area_px = 0;
  double cx_px = 0.0;  // centroid
  double cy_px = 0.0;
  int x_min = 0, y_min = 0, x_max = 0, y_max = 0;  // bounding box, inclusive

  [[nodiscard]] int width_px() const { return x_max - x_min + 1; }
  [[nodiscard]] int height_px() const { return y_max - y_min + 1; }
};

// Not copyable cheaply (large buffers); movable.
class Segmenter {
 public:
  // Caps that bound the work on a pathological frame (a flood of one colour): runs beyond
  // max_runs are dropped (counted in runs_dropped()).
  explicit Segmenter(int max_runs = 200000);

  // Classifies, encodes and merges one image. An invalid view gives no regions.
  void segment(const ImageView& image, const ColorTable& table);

  // Regions of one class with at least the class's min_area_px, largest first.
  [[nodiscard]] const std::vector<Region>& regions(ColorClass c) const {
    return by_class_[static_cast<std::size_t>(c)];
  }
  [[nodiscard]] const std::vector<Run>& runs() const { return runs_; }
  [[nodiscard]] int runs_dropped() const { return runs_dropped_; }
  [[nodiscard]] int width_px() const { return width_; }
  [[nodiscard]] int height_px() const { return height_; }

 private:
  void classify_row(const ImageView& image, int y, const ColorTable& table);
  void encode_row(int y);
  void merge_rows(int prev_begin, int prev_end, int cur_begin, int cur_end);
  void collect_regions(const ColorConfig& config);

  int max_runs_;
  int width_ = 0, height_ = 0;
  int runs_dropped_ = 0;
  std::vector<std::uint8_t> row_;  // class per pixel of the current row, padded
  std::vector<Run> runs_;
  std::vector<std::int32_t> region_of_run_;
  std::vector<Region> all_;
  struct Sums {
    long long sum_x = 0, sum_y = 0;
  };
  std::vector<Sums> sums_;
  std::array<std::vector<Region>, kColorClassCount> by_class_;
};

}  // namespace playmaker::vision
