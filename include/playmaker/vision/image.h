#pragma once
// A non-owning view of one camera image, in one of the formats cameras deliver.

#include <cstdint>

namespace playmaker::vision {

enum class PixelFormat {
  kBgr,   // 3 bytes per pixel, B G R (OpenCV's default)
  kUyvy,  // YUV 4:2:2, 2 bytes per pixel: U Y0 V Y1 per pixel pair (IIDC/FireWire cameras)
  kYuyv,  // YUV 4:2:2: Y0 U Y1 V (V4L2 webcams)
};

struct ImageView {
  const std::uint8_t* data = nullptr;
  int width_px = 0;
  int height_px = 0;
  int stride_bytes = 0;  // bytes from one row to the next
  PixelFormat format = PixelFormat::kBgr;

  [[nodiscard]] int bytes_per_pixel() const { return format == PixelFormat::kBgr ? 3 : 2; }
  // True when the view can be read as it says (a per-frame check: bad input is skipped).
  [[nodiscard]] bool valid() const {
    return data != nullptr && width_px > 0 && height_px > 0 &&
           (format == PixelFormat::kBgr || width_px % 2 == 0) &&
           stride_bytes >= width_px * bytes_per_pixel();
  }
};

}  // namespace playmaker::vision
