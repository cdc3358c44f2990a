#include "playmaker/core/camera_model.h"

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace playmaker {

Vec2 LensDistortion::distort(const Vec2& xy) const {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Vec2 LensDistortion::undistort(const Vec2& xy_distorted) const {
  if (is_zero()) return xy_distorted;
  // Newton on f(p) = distort(p) - target, starting from the distorted point; the Jacobian is
  // analytic. Ten steps reach 1e-12 for any lens whose distortion is monotone over the image.
  Vec2 p = xy_distorted;
  for (int i = 0; i < 20; ++i) {
    const double x = p.x(), y = p.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dradial_dr2 = k1 + r2 * (2.0 * k2 + 3.0 * r2 * k3);
    const Vec2 f = distort(p) - xy_distorted;
    if (f.squaredNorm() < 1e-26) break;
    Eigen::Matrix2d j;
    j(0, 0) = radial + 2.0 * x * x * dradial_dr2 + 2.0 * p1 * y + 6.0 * p2 * x;
    j(0, 1) = 2.0 * x * y * dradial_dr2 + 2.0 * p1 * x + 2.0 * p2 * y;
    j(1, 0) = 2.0 * x * y * dradial_dr2 + 2.0 * p1 * x + 2.0 * p2 * y;
    j(1, 1) = radial + 2.0 * y * y * dradial_dr2 + 6.0 * p1 * y + 2.0 * p2 * x;
    const double det = j.determinant();
    if (!std::isfinite(det) || std::abs(det) < 1e-12) break;
    p -= j.inverse() * f;
    if (!p.allFinite()) return xy_distorted;
  }
  return p;
}

CameraPose CameraPose::look_at(const Vec3& position_m, const Vec3& target_m, double yaw_rad) {
  const Vec3 forward = target_m - position_m;
  if (forward.norm() < 1e-9) throw std::invalid_argument("camera pose: position equals target");
  const Vec3 z = forward.normalized();
  const Vec3 ref{std::cos(yaw_rad), std::sin(yaw_rad), 0.0};
  Vec3 x = ref - ref.dot(z) * z;
  if (x.norm() < 1e-6)
    throw std::invalid_argument("camera pose: the image x direction (yaw) is along the view");
  x.normalize();
  const Vec3 y = z.cross(x);
  CameraPose pose;
  pose.rotation.row(0) = x.transpose();
  pose.rotation.row(1) = y.transpose();
  pose.rotation.row(2) = z.transpose();
  pose.translation_m = -pose.rotation * position_m;
  return pose;
}

CameraPose CameraPose::from_rodrigues(const Vec3& rvec, const Vec3& tvec_m) {
  CameraPose pose;
  const double angle = rvec.norm();
  pose.rotation = angle < 1e-15 ? Eigen::Matrix3d::Identity()
                                : Eigen::AngleAxisd(angle, rvec / angle).toRotationMatrix();
  pose.translation_m = tvec_m;
  return pose;
}

Vec3 CameraPose::rodrigues() const {
  const Eigen::AngleAxisd aa(rotation);
  return aa.axis() * aa.angle();
}

std::optional<Vec2> CameraCalibration::project(const Vec3& field_point_m) const {
  const Vec3 p = pose.rotation * field_point_m + pose.translation_m;
  if (p.z() <= 1e-9) return std::nullopt;
  const Vec2 d = distortion.distort({p.x() / p.z(), p.y() / p.z()});
  return Vec2{intrinsics.fx_px * d.x() + intrinsics.cx_px,
              intrinsics.fy_px * d.y() + intrinsics.cy_px};
}

Vec3 CameraCalibration::ray_vision(const Vec2& pixel) const {
  const Vec2 d{(pixel.x() - intrinsics.cx_px) / intrinsics.fx_px,
               (pixel.y() - intrinsics.cy_px) / intrinsics.fy_px};
  const Vec2 n = distortion.undistort(d);
  return (pose.rotation.transpose() * Vec3{n.x(), n.y(), 1.0}).normalized();
}

std::optional<Vec2> CameraCalibration::unproject(const Vec2& pixel, double height_m) const {
  const Vec3 origin = pose.position_m();
  const Vec3 dir = ray_vision(pixel);
  if (std::abs(dir.z()) < 1e-12) return std::nullopt;
  const double t = (height_m - origin.z()) / dir.z();
  if (!(t > 0.0) || !std::isfinite(t)) return std::nullopt;
  const Vec3 hit = origin + t * dir;
  return Vec2{hit.x(), hit.y()};
}

std::optional<config::Problem> validate(const CameraCalibration& c) {
  using L = CameraLimits;
  const auto problem = [](const char* key, std::string message) {
    return config::Problem{key, std::move(message)};
  };
  if (c.image_width_px < L::kMinImageSidePx || c.image_height_px < L::kMinImageSidePx ||
      c.image_width_px > L::kMaxImageSidePx || c.image_height_px > L::kMaxImageSidePx)
    return problem("image_size_px",
                   fmt::format("{} x {} px is not between {} and {}", c.image_width_px,
                               c.image_height_px, L::kMinImageSidePx, L::kMaxImageSidePx));
  for (const auto& [key, f] :
       {std::pair{"fx_px", c.intrinsics.fx_px}, std::pair{"fy_px", c.intrinsics.fy_px}}) {
    if (!(f >= L::kMinFocalPx && f <= L::kMaxFocalPx))
      return problem(key, fmt::format("focal length {} px is not within [{}, {}]", f,
                                      L::kMinFocalPx, L::kMaxFocalPx));
  }
  for (const auto& [key, p] :
       {std::pair{"cx_px", c.intrinsics.cx_px}, std::pair{"cy_px", c.intrinsics.cy_px}}) {
    if (!(std::abs(p) <= L::kMaxAbsPrincipalPx))
      return problem(
          key, fmt::format("principal point {} px is not within ±{}", p, L::kMaxAbsPrincipalPx));
  }
  const LensDistortion& d = c.distortion;
  for (const auto& [name, k] : {std::pair{"k1", d.k1}, std::pair{"k2", d.k2}, std::pair{"p1", d.p1},
                                std::pair{"p2", d.p2}, std::pair{"k3", d.k3}}) {
    if (!(std::abs(k) < L::kMaxAbsDistortion))
      return problem("distortion",
                     fmt::format("{} = {} is not within ±{}", name, k, L::kMaxAbsDistortion));
  }
  const CameraPose& pose = c.pose;
  if (!pose.rotation.allFinite() || !pose.translation_m.allFinite())
    return problem("pose", "the rotation or translation is not finite");
  const double off = (pose.rotation.transpose() * pose.rotation - Eigen::Matrix3d::Identity())
                         .cwiseAbs()
                         .maxCoeff();
  if (off > 1e-6 || pose.rotation.determinant() < 0.0)
    return problem("pose", fmt::format("the rotation is not a rotation (R^T R is {:.2g} off the "
                                       "identity, det {:.3f})",
                                       off, pose.rotation.determinant()));
  const double z_m = pose.position_m().z();
  if (!(z_m > 0.0 && z_m <= L::kMaxHeightM))
    return problem("pose", fmt::format("the camera is at height {:.3f} m, not above the floor "
                                       "and below {} m",
                                       z_m, L::kMaxHeightM));
  return std::nullopt;
}

namespace {

Vec3 read_vec3(config::Node& n, std::string_view key, const Vec3& fallback) {
  std::vector<double> v;
  n.get(key, v);
  if (v.empty()) return fallback;
  if (v.size() != 3)
    throw n.error(key, "expected [x, y, z], saw " + std::to_string(v.size()) + " numbers");
  return {v[0], v[1], v[2]};
}

}  // namespace

void read(config::Node& n, CameraCalibration& c) {
  n.get("id", c.camera_id, 0, 255);
  std::vector<int> size;
  n.get("image_size_px", size);
  if (!size.empty()) {
    if (size.size() != 2 || size[0] < CameraLimits::kMinImageSidePx ||
        size[1] < CameraLimits::kMinImageSidePx || size[0] > CameraLimits::kMaxImageSidePx ||
        size[1] > CameraLimits::kMaxImageSidePx)
      throw n.error("image_size_px", "expected [width, height] between 16 and 8192");
    c.image_width_px = size[0];
    c.image_height_px = size[1];
  }
  n.get("fx_px", c.intrinsics.fx_px, 1.0, 1e5);
  n.get("fy_px", c.intrinsics.fy_px, 1.0, 1e5);
  n.get("cx_px", c.intrinsics.cx_px, -1e4, 1e4);
  n.get("cy_px", c.intrinsics.cy_px, -1e4, 1e4);
  std::vector<double> dist;
  n.get("distortion", dist);
  if (!dist.empty()) {
    if (dist.size() != 5 && dist.size() != 4 && dist.size() != 1)
      throw n.error("distortion", "expected [k1], [k1, k2, p1, p2] or [k1, k2, p1, p2, k3]");
    dist.resize(5, 0.0);
    c.distortion = {dist[0], dist[1], dist[2], dist[3], dist[4]};
  }
  if (auto p = n.child("pose")) {
    if (p->has("rvec") || p->has("tvec_m")) {
      const Vec3 rvec = read_vec3(*p, "rvec", Vec3::Zero());
      const Vec3 tvec = read_vec3(*p, "tvec_m", Vec3::Zero());
      p->finish();
      if (rvec.norm() > 1e3)  // finite (the reader saw to that), but no rotation in radians
        throw p->error("rvec", "expected a Rodrigues vector of a few radians");
      c.pose = CameraPose::from_rodrigues(rvec, tvec);
    } else {
      const Vec3 position = read_vec3(*p, "position_m", c.pose.position_m());
      const Vec3 target = read_vec3(*p, "look_at_m", Vec3{position.x(), position.y(), 0.0});
      double yaw_deg = 0.0;
      p->get("yaw_deg", yaw_deg, -360.0, 360.0);
      p->finish();
      if (position.z() <= target.z())
        throw p->error("position_m", "the camera must be above what it looks at");
      try {
        c.pose = CameraPose::look_at(position, target, yaw_deg * kPi / 180.0);
      } catch (const std::invalid_argument& e) {
        throw p->error("look_at_m", e.what());
      }
    }
  }
  n.finish();
  // Ranges were checked where each value was read; what is left (the distortion, where the pose
  // puts the camera) is located at its key.
  if (const auto problem = validate(c)) throw n.error(problem->key, problem->message);
}

}  // namespace playmaker
