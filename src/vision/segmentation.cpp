#include "playmaker/vision/segmentation.h"

#include <algorithm>
#include <cstring>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace playmaker::vision {

Segmenter::Segmenter(int max_runs) : max_runs_(max_runs) {
  runs_.reserve(4096);
}

namespace {

// One 32-bit load per pixel pair; the chroma part of the index is shared by both pixels, and a
// pair whose chroma no class has is settled with one lookup of a 4 KiB table.
template <bool kUyvy>
inline void classify_yuv422(const std::uint8_t* src, std::uint8_t* out, int w,
                            const ColorTable& table) {
  constexpr int kB = ColorTable::kBits;
  constexpr int kShift = 8 - kB;
  constexpr int kY0 = kUyvy ? 8 : 0, kU = kUyvy ? 0 : 8, kY1 = kUyvy ? 24 : 16,
                kV = kUyvy ? 16 : 24;
  const std::uint8_t* lut = table.yuv();
  const std::uint8_t* any = table.yuv_chroma_any();
  constexpr unsigned kMask = (1u << kB) - 1;
  int x = 0;
#ifdef __SSE2__
  // Four pairs at a time: their chroma indices in one vector, four lookups, and when all four say
  // "no class here" (most of the image) eight zero bytes in one store.
  const __m128i mask = _mm_set1_epi32(static_cast<int>(kMask));
  for (; x + 8 <= w; x += 8, src += 16) {
    const __m128i p = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src));
    const __m128i u = _mm_and_si128(_mm_srli_epi32(p, kU + kShift), mask);
    const __m128i v = _mm_and_si128(_mm_srli_epi32(p, kV + kShift), mask);
    const __m128i uv = _mm_or_si128(_mm_slli_epi32(u, kB), v);
    const unsigned i0 = static_cast<unsigned>(_mm_extract_epi16(uv, 0));
    const unsigned i1 = static_cast<unsigned>(_mm_extract_epi16(uv, 2));
    const unsigned i2 = static_cast<unsigned>(_mm_extract_epi16(uv, 4));
    const unsigned i3 = static_cast<unsigned>(_mm_extract_epi16(uv, 6));
    if ((any[i0] | any[i1] | any[i2] | any[i3]) == 0) {
      std::memset(out + x, 0, 8);
      continue;
    }
    const unsigned idx[4] = {i0, i1, i2, i3};
    for (int k = 0; k < 4; ++k) {
      std::uint32_t q;
      std::memcpy(&q, src + 4 * k, 4);
      out[x + 2 * k] = lut[(((q >> (kY0 + kShift)) & kMask) << (2 * kB)) | idx[k]];
      out[x + 2 * k + 1] = lut[(((q >> (kY1 + kShift)) & kMask) << (2 * kB)) | idx[k]];
    }
  }
#endif
  for (; x < w; x += 2, src += 4) {
    std::uint32_t p;
    std::memcpy(&p, src, 4);  // little-endian: byte 0 in the low bits
    const unsigned uv = (((p >> (kU + kShift)) & kMask) << kB) | ((p >> (kV + kShift)) & kMask);
    if (!any[uv]) {
      out[x] = out[x + 1] = 0;
      continue;
    }
    out[x] = lut[(((p >> (kY0 + kShift)) & kMask) << (2 * kB)) | uv];
    out[x + 1] = lut[(((p >> (kY1 + kShift)) & kMask) << (2 * kB)) | uv];
  }
}

}  // namespace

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
      classify_yuv422<true>(src, out, w, table);
      break;
    case PixelFormat::kYuyv:
      classify_yuv422<false>(src, out, w, table);
      break;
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

// Run and region numbers are int32 (they are stored in Run::parent); as an index, unsigned.
inline std::size_t ix(std::int32_t i) {
  return static_cast<std::size_t>(i);
}

inline std::int32_t find_root(std::vector<Run>& runs, std::int32_t i) {
  std::int32_t root = i;
  while (runs[ix(root)].parent != root) root = runs[ix(root)].parent;
  while (runs[ix(i)].parent != root) {  // path compression
    const std::int32_t next = runs[ix(i)].parent;
    runs[ix(i)].parent = root;
    i = next;
  }
  return root;
}

}  // namespace

void Segmenter::merge_rows(int prev_begin, int prev_end, int cur_begin, int cur_end) {
  int i = prev_begin, j = cur_begin;
  while (i < prev_end && j < cur_end) {
    const Run& a = runs_[ix(i)];
    const Run& b = runs_[ix(j)];
    if (a.x0 < b.x1 && b.x0 < a.x1 && a.color == b.color) {
      const std::int32_t ra = find_root(runs_, i);
      const std::int32_t rb = find_root(runs_, j);
      if (ra != rb) {
        // The smaller index is the root, so a region's root is its first run in scan order.
        if (ra < rb)
          runs_[ix(rb)].parent = ra;
        else
          runs_[ix(ra)].parent = rb;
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
  region_of_run_.resize(ix(n));
  for (int i = 0; i < n; ++i) {
    Run& r = runs_[ix(i)];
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
      region = region_of_run_[ix(root)];
    }
    region_of_run_[ix(i)] = region;
    Region& g = all_[ix(region)];
    Sums& s = sums_[ix(region)];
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
    const auto c = static_cast<std::size_t>(g.color);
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
  if (static_cast<int>(row_.size()) < width_ + 8) row_.assign(ix(width_ + 8), 0);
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
