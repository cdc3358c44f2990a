#include "playmaker/vision/segmentation.h"

#include <algorithm>
#include <cstring>

namespace playmaker::vision {

Segmenter::Segmenter(int max_runs) : max_runs_(max_runs) {
  runs_.reserve(4096);
}

void Segmenter::classify_row(const ImageView& image, int y, const ColorTable& table) {
  const std::uint8_t* src = image.data + static_cast<std::ptrdiff_t>(y) * image.stride_bytes;
  std::uint8_t* out = row_.data();
  const int w = width_;
  constexpr int kB = ColorTable::kBits;
  constexpr int kShift = 8 - kB;
  switch (image.format) {
    case PixelFormat::kBgr: {
      const std::uint8_t* lut = table.bgr();
      for (int x = 0; x < w; ++x, src += 3) {
        const unsigned i = (static_cast<unsigned>(src[0] >> kShift) << (2 * kB)) |
                           (static_cast<unsigned>(src[1] >> kShift) << kB) |
                           static_cast<unsigned>(src[2] >> kShift);
        out[x] = lut[i];
      }
      break;
    }
    case PixelFormat::kUyvy:
    case PixelFormat::kYuyv: {
      // One 32-bit load per pixel pair; the chroma part of the index is shared by both pixels.
      const std::uint8_t* lut = table.yuv();
      const bool uyvy = image.format == PixelFormat::kUyvy;
      const int iy0 = uyvy ? 1 : 0, iu = uyvy ? 0 : 1, iy1 = uyvy ? 3 : 2, iv = uyvy ? 2 : 3;
      for (int x = 0; x < w; x += 2, src += 4) {
        const unsigned uv = (static_cast<unsigned>(src[iu] >> kShift) << kB) |
                            static_cast<unsigned>(src[iv] >> kShift);
        out[x] = lut[(static_cast<unsigned>(src[iy0] >> kShift) << (2 * kB)) | uv];
        out[x + 1] = lut[(static_cast<unsigned>(src[iy1] >> kShift) << (2 * kB)) | uv];
      }
      break;
    }
  }
}

void Segmenter::encode_row(int y) {
  // The row is padded with eight zero bytes, so the word loop may read past the end.
  const std::uint8_t* row = row_.data();
  const int w = width_;
  int x = 0;
  while (x < w) {
    // Skip background eight pixels at a time: most of a field image is class none.
    std::uint64_t word;
    std::memcpy(&word, row + x, 8);
    if (word == 0) {
      x += 8;
      continue;
    }
    const std::uint8_t c = row[x];
    if (c == 0) {
      ++x;
      continue;
    }
    const int x0 = x;
    while (x < w && row[x] == c) ++x;
    if (static_cast<int>(runs_.size()) >= max_runs_) {
      ++runs_dropped_;
      continue;
    }
    Run r;
    r.x0 = static_cast<std::int16_t>(x0);
    r.x1 = static_cast<std::int16_t>(x);
    r.y = static_cast<std::int16_t>(y);
    r.color = c;
    r.parent = static_cast<std::int32_t>(runs_.size());
    runs_.push_back(r);
  }
}

namespace {

inline std::int32_t find_root(std::vector<Run>& runs, std::int32_t i) {
  std::int32_t root = i;
  while (runs[root].parent != root) root = runs[root].parent;
  while (runs[i].parent != root) {  // path compression
    const std::int32_t next = runs[i].parent;
    runs[i].parent = root;
    i = next;
  }
  return root;
}

}  // namespace

void Segmenter::merge_rows(int prev_begin, int prev_end, int cur_begin, int cur_end) {
  int i = prev_begin, j = cur_begin;
  while (i < prev_end && j < cur_end) {
    const Run& a = runs_[i];
    const Run& b = runs_[j];
    if (a.x0 < b.x1 && b.x0 < a.x1 && a.color == b.color) {
      const std::int32_t ra = find_root(runs_, i);
      const std::int32_t rb = find_root(runs_, j);
      if (ra != rb) {
        // The smaller index is the root, so a region's root is its first run in scan order.
        if (ra < rb)
          runs_[rb].parent = ra;
        else
          runs_[ra].parent = rb;
      }
    }
    if (a.x1 < b.x1)
      ++i;
    else
      ++j;
  }
}

void Segmenter::collect_regions(const ColorConfig& config) {
  all_.clear();
  sums_.clear();
  const int n = static_cast<int>(runs_.size());
  region_of_run_.resize(n);
  for (int i = 0; i < n; ++i) {
    Run& r = runs_[i];
    int region;
    if (r.parent == i) {
      region = static_cast<int>(all_.size());
      Region g;
      g.color = static_cast<ColorClass>(r.color);
      g.x_min = r.x0;
      g.x_max = r.x1 - 1;
      g.y_min = g.y_max = r.y;
      all_.push_back(g);
      sums_.push_back({});
    } else {
      // Roots come first, so the parent's root already has its region.
      const std::int32_t root = find_root(runs_, i);
      region = region_of_run_[root];
    }
    region_of_run_[i] = region;
    Region& g = all_[region];
    Sums& s = sums_[region];
    const int len = r.x1 - r.x0;
    g.area_px += len;
    s.sum_x += static_cast<long long>(r.x0 + r.x1 - 1) * len;  // twice the sum of x
    s.sum_y += static_cast<long long>(r.y) * len;
    g.x_min = std::min<int>(g.x_min, r.x0);
    g.x_max = std::max<int>(g.x_max, r.x1 - 1);
    g.y_max = std::max<int>(g.y_max, r.y);
  }
  for (auto& v : by_class_) v.clear();
  for (std::size_t k = 0; k < all_.size(); ++k) {
    Region& g = all_[k];
    const int c = static_cast<int>(g.color);
    if (g.area_px < config.classes[c].min_area_px) continue;
    g.cx_px = 0.5 * static_cast<double>(sums_[k].sum_x) / g.area_px;
    g.cy_px = static_cast<double>(sums_[k].sum_y) / g.area_px;
    by_class_[c].push_back(g);
  }
  for (auto& v : by_class_)
    std::sort(v.begin(), v.end(), [](const Region& a, const Region& b) {
      return a.area_px != b.area_px ? a.area_px > b.area_px
                                    : (a.cy_px != b.cy_px ? a.cy_px < b.cy_px : a.cx_px < b.cx_px);
    });
}

void Segmenter::segment(const ImageView& image, const ColorTable& table) {
  runs_.clear();
  runs_dropped_ = 0;
  if (!image.valid() || image.width_px > 32000 || image.height_px > 32000) {
    width_ = height_ = 0;
    for (auto& v : by_class_) v.clear();
    return;
  }
  width_ = image.width_px;
  height_ = image.height_px;
  if (static_cast<int>(row_.size()) < width_ + 8) row_.assign(width_ + 8, 0);
  int prev_begin = 0, prev_end = 0;
  for (int y = 0; y < height_; ++y) {
    classify_row(image, y, table);
    const int cur_begin = static_cast<int>(runs_.size());
    encode_row(y);
    const int cur_end = static_cast<int>(runs_.size());
    merge_rows(prev_begin, prev_end, cur_begin, cur_end);
    prev_begin = cur_begin;
    prev_end = cur_end;
  }
  collect_regions(table.config());
}

}  // namespace playmaker::vision
