#include "playmaker/vision/opencv_image.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace playmaker::vision {

ImageView view_of(const cv::Mat& image, PixelFormat yuv_format) {
  ImageView v;
  if (image.empty() || image.depth() != CV_8U) return v;
  if (image.channels() == 3) {
    v.format = PixelFormat::kBgr;
  } else if (image.channels() == 2 && yuv_format != PixelFormat::kBgr) {
    v.format = yuv_format;
  } else {
    return v;
  }
  v.data = image.data;
  v.width_px = image.cols;
  v.height_px = image.rows;
  v.stride_bytes = static_cast<int>(image.step[0]);
  return v;
}

namespace {

void yuv_to_bgr(int y, int u, int v, std::uint8_t* out) {
  const double cb = u - 128.0, cr = v - 128.0;
  out[0] = cv::saturate_cast<std::uint8_t>(y + 1.772 * cb);
  out[1] = cv::saturate_cast<std::uint8_t>(y - 0.344136 * cb - 0.714136 * cr);
  out[2] = cv::saturate_cast<std::uint8_t>(y + 1.402 * cr);
}

}  // namespace

cv::Mat to_bgr(const ImageView& image) {
  if (!image.valid()) return {};
  cv::Mat out(image.height_px, image.width_px, CV_8UC3);
  for (int y = 0; y < image.height_px; ++y) {
    const std::uint8_t* src = image.data + static_cast<std::ptrdiff_t>(y) * image.stride_bytes;
    std::uint8_t* dst = out.ptr<std::uint8_t>(y);
    if (image.format == PixelFormat::kBgr) {
      std::copy(src, src + 3 * image.width_px, dst);
      continue;
    }
    const bool uyvy = image.format == PixelFormat::kUyvy;
    for (int x = 0; x < image.width_px; x += 2, src += 4, dst += 6) {
      const int u = uyvy ? src[0] : src[1], v = uyvy ? src[2] : src[3];
      const int y0 = uyvy ? src[1] : src[0], y1 = uyvy ? src[3] : src[2];
      yuv_to_bgr(y0, u, v, dst);
      yuv_to_bgr(y1, u, v, dst + 3);
    }
  }
  return out;
}

cv::Mat bgr_to_yuv422(const cv::Mat& bgr, PixelFormat format) {
  CV_Assert(bgr.type() == CV_8UC3 && bgr.cols % 2 == 0);
  cv::Mat out(bgr.rows, bgr.cols, CV_8UC2);
  const bool uyvy = format != PixelFormat::kYuyv;
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* s = bgr.ptr<std::uint8_t>(y);
    std::uint8_t* d = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; x += 2, s += 6, d += 4) {
      const Yuv a = bgr_to_yuv(s[0], s[1], s[2]);
      const Yuv b = bgr_to_yuv(s[3], s[4], s[5]);
      const auto u = static_cast<std::uint8_t>((a.u + b.u + 1) / 2);
      const auto v = static_cast<std::uint8_t>((a.v + b.v + 1) / 2);
      if (uyvy) {
        d[0] = u, d[1] = static_cast<std::uint8_t>(a.y), d[2] = v,
        d[3] = static_cast<std::uint8_t>(b.y);
      } else {
        d[0] = static_cast<std::uint8_t>(a.y), d[1] = u, d[2] = static_cast<std::uint8_t>(b.y),
        d[3] = v;
      }
    }
  }
  return out;
}

cv::Scalar display_color(ColorClass c) {
  switch (c) {
    case ColorClass::kOrange:
      return {0, 128, 255};
    case ColorClass::kYellow:
      return {0, 255, 255};
    case ColorClass::kBlue:
      return {255, 64, 0};
    case ColorClass::kPink:
      return {255, 0, 255};
    case ColorClass::kGreen:
      return {0, 255, 0};
    case ColorClass::kNone:
      break;
  }
  return {0, 0, 0};
}

cv::Mat draw_debug_image(const ImageView& image, const ColorTable& table,
                         const Segmenter& segmentation, const DetectionFrame& frame) {
  cv::Mat out = to_bgr(image);
  if (out.empty()) return out;
  // Segmented pixels in their class's display colour, the rest dimmed.
  out *= 0.5;
  for (const Run& r : segmentation.runs()) {
    if (r.y >= out.rows) continue;
    const cv::Scalar c = display_color(static_cast<ColorClass>(r.color));
    cv::line(out, {r.x0, r.y}, {r.x1 - 1, r.y}, c, 1);
  }
  for (int k = 1; k < kColorClassCount; ++k)
    for (const Region& g : segmentation.regions(static_cast<ColorClass>(k)))
      cv::rectangle(out, {g.x_min - 1, g.y_min - 1}, {g.x_max + 1, g.y_max + 1},
                    cv::Scalar(160, 160, 160), 1);
  for (const auto& b : frame.balls) {
    cv::circle(
        out,
        {static_cast<int>(std::lround(b.pixel.x())), static_cast<int>(std::lround(b.pixel.y()))}, 9,
        {0, 128, 255}, 2);
  }
  auto draw_robot = [&](const RobotDetection& r, const cv::Scalar& c) {
    const cv::Point p(static_cast<int>(std::lround(r.pixel.x())),
                      static_cast<int>(std::lround(r.pixel.y())));
    cv::circle(out, p, 22, c, 2);
    // Heading in the image: the field +y is image up for the usual overhead pose; draw along the
    // field direction projected roughly (the exact projection is in the CLI's JSON).
    const cv::Point tip(p.x + static_cast<int>(28 * std::cos(r.orientation_rad)),
                        p.y - static_cast<int>(28 * std::sin(r.orientation_rad)));
    cv::line(out, p, tip, {255, 255, 255}, 2);
    cv::putText(out, fmt::format("{} {:.2f}", r.id, r.confidence), {p.x + 24, p.y - 8},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, {255, 255, 255}, 1);
  };
  for (const auto& r : frame.robots_blue) draw_robot(r, {255, 128, 0});
  for (const auto& r : frame.robots_yellow) draw_robot(r, {0, 230, 230});
  (void)table;
  return out;
}

}  // namespace playmaker::vision
