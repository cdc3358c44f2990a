#include "playmaker/vision/pose_solver.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace playmaker::vision {

std::optional<PoseSolution> solve_camera_pose(const CameraCalibration& cal,
                                              const std::vector<FieldPointObservation>& points) {
  if (points.size() < 4) return std::nullopt;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  bool planar = true;
  for (const auto& p : points) {
    object.emplace_back(p.field_m.x(), p.field_m.y(), p.field_m.z());
    image.emplace_back(p.pixel.x(), p.pixel.y());
    planar = planar && p.field_m.z() == points.front().field_m.z();
  }
  const cv::Matx33d k(cal.intrinsics.fx_px, 0, cal.intrinsics.cx_px, 0, cal.intrinsics.fy_px,
                      cal.intrinsics.cy_px, 0, 0, 1);
  const cv::Matx<double, 5, 1> dist(cal.distortion.k1, cal.distortion.k2, cal.distortion.p1,
                                    cal.distortion.p2, cal.distortion.k3);
  cv::Mat rvec, tvec;
  try {
    // IPPE is exact for coplanar points (the usual case: field markings); refine iteratively.
    const bool ok = cv::solvePnP(object, image, k, dist, rvec, tvec, false,
                                 planar ? cv::SOLVEPNP_IPPE : cv::SOLVEPNP_ITERATIVE);
    if (!ok) return std::nullopt;
    cv::solvePnPRefineLM(object, image, k, dist, rvec, tvec);
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  PoseSolution s;
  s.pose = CameraPose::from_rodrigues({rvec.at<double>(0), rvec.at<double>(1), rvec.at<double>(2)},
                                      {tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)});
  CameraCalibration solved = cal;
  solved.pose = s.pose;
  double sum = 0.0;
  for (const auto& p : points) {
    const auto px = solved.project(p.field_m);
    if (!px) return std::nullopt;  // a point behind the solved camera: a wrong solution
    sum += (*px - p.pixel).squaredNorm();
  }
  s.rms_reprojection_error_px = std::sqrt(sum / static_cast<double>(points.size()));
  if (!std::isfinite(s.rms_reprojection_error_px)) return std::nullopt;
  return s;
}

}  // namespace playmaker::vision
