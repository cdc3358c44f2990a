#pragma once
// Between OpenCV images and the vision's ImageView, and the debug drawing.

#include <opencv2/core.hpp>
#include <optional>

#include "playmaker/core/detection.h"
#include "playmaker/vision/color_table.h"
#include "playmaker/vision/image.h"
#include "playmaker/vision/segmentation.h"

namespace playmaker::vision {

// A view of a CV_8UC3 (BGR) or CV_8UC2 (YUV 4:2:2 in `yuv_format`) image; an invalid view for
// anything else.
[[nodiscard]] ImageView view_of(const cv::Mat& image, PixelFormat yuv_format = PixelFormat::kUyvy);
// A BGR copy of any image the vision takes (for drawing).
[[nodiscard]] cv::Mat to_bgr(const ImageView& image);
// BGR → packed YUV 4:2:2 (UYVY or YUYV), chroma averaged over each pixel pair, BT.601 full range
// as the colour tables.
[[nodiscard]] cv::Mat bgr_to_yuv422(const cv::Mat& bgr, PixelFormat format = PixelFormat::kUyvy);

// The frame with each pixel's colour class painted over it (half-tone), the regions' boxes and
// the detections (ball circles; robots with id, heading and confidence).
[[nodiscard]] cv::Mat draw_debug_image(const ImageView& image, const ColorTable& table,
                                       const Segmenter& segmentation, const DetectionFrame& frame);

// The display colour (BGR) of a class.
[[nodiscard]] cv::Scalar display_color(ColorClass c);

}  // namespace playmaker::vision
