#include "playmaker/vision/field_calibration.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <opencv2/imgproc.hpp>

namespace playmaker::vision {
namespace {

// The parameters fitted: focal length (fy keeps its ratio to fx), k1, k2, the Rodrigues vector of
// the rotation, the camera's position in the field frame and the principal point.
constexpr int kF = 0, kK1 = 1, kK2 = 2, kRot = 3, kPos = 6, kCx = 9, kCy = 10, kParams = 11;
using Params = Eigen::Matrix<double, kParams, 1>;

Params params_of(const CameraCalibration& c) {
  Params x;
  x(kF) = c.intrinsics.fx_px;
  x(kK1) = c.distortion.k1;
  x(kK2) = c.distortion.k2;
  x.segment<3>(kRot) = c.pose.rodrigues();
  x.segment<3>(kPos) = c.pose.position_m();
  x(kCx) = c.intrinsics.cx_px;
  x(kCy) = c.intrinsics.cy_px;
  return x;
}

CameraCalibration camera_of(const CameraCalibration& base, const Params& x) {
  CameraCalibration c = base;
  const double aspect = base.intrinsics.fy_px / base.intrinsics.fx_px;
  c.intrinsics.fx_px = x(kF);
  c.intrinsics.fy_px = x(kF) * aspect;
  c.intrinsics.cx_px = x(kCx);
  c.intrinsics.cy_px = x(kCy);
  c.distortion.k1 = x(kK1);
  c.distortion.k2 = x(kK2);
  const Vec3 rvec = x.segment<3>(kRot);
  const CameraPose rotation_only = CameraPose::from_rodrigues(rvec, Vec3::Zero());
  c.pose = CameraPose::from_rodrigues(rvec, -rotation_only.rotation * Vec3(x.segment<3>(kPos)));
  return c;
}

// Levenberg-Marquardt over the parameters not in `fixed`, with a numerical Jacobian and Huber
// weights (a wrong match costs linearly, not quadratically). `residuals` fills one value per
// observation (nullopt-like NaN for a point that does not project).
using ResidualFn = std::function<void(const CameraCalibration&, std::vector<double>&)>;

struct LmResult {
  Params x;
  double rms = 0.0;
  Eigen::Matrix<double, kParams, kParams> normal = Eigen::Matrix<double, kParams, kParams>::Zero();
};

LmResult levenberg_marquardt(const CameraCalibration& base, Params x,
                             const std::array<bool, kParams>& fixed, const ResidualFn& residuals,
                             int iterations, double huber_px) {
  static const std::array<double, kParams> step{0.5,  1e-4, 1e-4, 1e-5, 1e-5, 1e-5,
                                                1e-4, 1e-4, 1e-4, 0.5,  0.5};
  std::vector<double> r, rp, rm;
  const auto cost = [&](const Params& p, std::vector<double>& out) {
    residuals(camera_of(base, p), out);
    double c = 0.0;
    for (const double v : out) {
      if (!std::isfinite(v)) {
        c += huber_px * huber_px * 4.0;
        continue;
      }
      const double a = std::abs(v);
      c += a <= huber_px ? a * a : huber_px * (2.0 * a - huber_px);
    }
    return c;
  };
  double lambda = 1e-3;
  double current = cost(x, r);
  LmResult out;
  for (int it = 0; it < iterations; ++it) {
    const std::size_t n = r.size();
    Eigen::MatrixXd J(static_cast<Eigen::Index>(n), kParams);
    J.setZero();
    for (int k = 0; k < kParams; ++k) {
      if (fixed[static_cast<std::size_t>(k)]) continue;
      Params a = x, b = x;
      a(k) += step[static_cast<std::size_t>(k)];
      b(k) -= step[static_cast<std::size_t>(k)];
      (void)cost(a, rp);
      (void)cost(b, rm);
      for (std::size_t i = 0; i < n; ++i) {
        const double d = (rp[i] - rm[i]) / (2.0 * step[static_cast<std::size_t>(k)]);
        J(static_cast<Eigen::Index>(i), k) = std::isfinite(d) ? d : 0.0;
      }
    }
    Eigen::VectorXd w(static_cast<Eigen::Index>(n)), e(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) {
      const double v = std::isfinite(r[i]) ? r[i] : 0.0;
      const double a = std::abs(v);
      w(static_cast<Eigen::Index>(i)) =
          std::isfinite(r[i]) ? (a <= huber_px ? 1.0 : huber_px / a) : 0.0;
      e(static_cast<Eigen::Index>(i)) = v;
    }
    const Eigen::MatrixXd JtW = J.transpose() * w.asDiagonal();
    Eigen::Matrix<double, kParams, kParams> H = JtW * J;
    const Params g = JtW * e;
    out.normal = H;
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::Matrix<double, kParams, kParams> A = H;
      for (int k = 0; k < kParams; ++k) {
        if (fixed[static_cast<std::size_t>(k)]) {
          A.row(k).setZero();
          A.col(k).setZero();
          A(k, k) = 1.0;
        } else {
          A(k, k) += lambda * (H(k, k) + 1e-9);
        }
      }
      Params gg = g;
      for (int k = 0; k < kParams; ++k)
        if (fixed[static_cast<std::size_t>(k)]) gg(k) = 0.0;
      const Params delta = A.ldlt().solve(-gg);
      const Params candidate = x + delta;
      std::vector<double> rc;
      const double c = cost(candidate, rc);
      if (std::isfinite(c) && c < current) {
        x = candidate;
        current = c;
        r = std::move(rc);
        lambda = std::max(lambda / 4.0, 1e-9);
        improved = true;
      } else {
        lambda *= 8.0;
      }
    }
    if (!improved) break;
  }
  out.x = x;
  double sum = 0.0;
  std::size_t count = 0;
  for (const double v : r)
    if (std::isfinite(v)) sum += v * v, ++count;
  out.rms = count > 0 ? std::sqrt(sum / static_cast<double>(count)) : 1e9;
  return out;
}

// The largest correlation of parameter `k` with any other parameter not in `fixed`, in the fit's
// covariance (from LM's normal matrix): near 1, the view cannot tell them apart.
double max_correlation(const Eigen::Matrix<double, kParams, kParams>& normal,
                       const std::array<bool, kParams>& fixed, int k, int* with) {
  std::vector<int> free;
  for (int i = 0; i < kParams; ++i)
    if (!fixed[static_cast<std::size_t>(i)]) free.push_back(i);
  const auto m = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd H(m, m);
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < m; ++j)
      H(i, j) = normal(free[static_cast<std::size_t>(i)], free[static_cast<std::size_t>(j)]);
  const Eigen::MatrixXd cov = H.completeOrthogonalDecomposition().pseudoInverse();
  const auto at = static_cast<Eigen::Index>(std::find(free.begin(), free.end(), k) - free.begin());
  double worst = 0.0;
  for (Eigen::Index j = 0; j < m; ++j) {
    if (j == at) continue;
    const double c = cov(at, j) / std::sqrt(std::max(cov(at, at) * cov(j, j), 1e-300));
    if (std::abs(c) > std::abs(worst)) {
      worst = c;
      if (with != nullptr) *with = free[static_cast<std::size_t>(j)];
    }
  }
  return worst;
}

// How white each pixel is (Y above the carpet's, where the chroma is near grey), averaged over
// the frames.
cv::Mat whiteness(const std::vector<cv::Mat>& images) {
  cv::Mat sum;
  for (const cv::Mat& image : images) {
    cv::Mat ycc;
    cv::cvtColor(image, ycc, cv::COLOR_BGR2YCrCb);
    cv::Mat w(image.rows, image.cols, CV_32F);
    for (int y = 0; y < image.rows; ++y) {
      const auto* p = ycc.ptr<std::uint8_t>(y);
      auto* o = w.ptr<float>(y);
      for (int x = 0; x < image.cols; ++x, p += 3) {
        const bool grey = std::abs(p[1] - 128) < 40 && std::abs(p[2] - 128) < 40;
        o[x] = grey ? std::max(0.0f, static_cast<float>(p[0]) - 110.0f) : 0.0f;
      }
    }
    if (sum.empty())
      sum = w;
    else
      sum += w;
  }
  if (!images.empty()) sum /= static_cast<double>(images.size());
  return sum;
}

float sample(const cv::Mat& w, double x, double y) {
  if (x < 0.0 || y < 0.0 || x >= w.cols - 1 || y >= w.rows - 1) return 0.0f;
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const auto fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float a = w.at<float>(y0, x0), b = w.at<float>(y0, x0 + 1);
  const float c = w.at<float>(y0 + 1, x0), d = w.at<float>(y0 + 1, x0 + 1);
  return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
}

// Where the white line's middle is across `normal` from `pixel`, within ± `search_px`: the
// offset along the normal, or NaN when there is no line (or too wide a white to be one).
double line_offset(const cv::Mat& w, const Vec2& pixel, const Vec2& normal, double search_px,
                   double line_px) {
  constexpr double kStep = 0.5;
  const int n = static_cast<int>(std::ceil(search_px / kStep));
  std::vector<float> v(static_cast<std::size_t>(2 * n + 1));
  float peak = 0.0f;
  for (int i = -n; i <= n; ++i) {
    const Vec2 p = pixel + (i * kStep) * normal;
    v[static_cast<std::size_t>(i + n)] = sample(w, p.x(), p.y());
    peak = std::max(peak, v[static_cast<std::size_t>(i + n)]);
  }
  if (peak < 40.0f) return std::nan("");
  const float threshold = 0.35f * peak;
  double best = std::nan("");
  for (int i = 0; i < static_cast<int>(v.size());) {
    if (v[static_cast<std::size_t>(i)] < threshold) {
      ++i;
      continue;
    }
    int j = i;
    double sw = 0.0, st = 0.0;
    while (j < static_cast<int>(v.size()) && v[static_cast<std::size_t>(j)] >= threshold) {
      const double t = (j - n) * kStep;
      sw += v[static_cast<std::size_t>(j)];
      st += t * v[static_cast<std::size_t>(j)];
      ++j;
    }
    const double width = (j - i) * kStep;
    // Runs cut by the window's edge have no known middle.
    if (i > 0 && j < static_cast<int>(v.size()) && width <= 2.0 * line_px + 4.0) {
      const double centre = st / sw;
      if (std::isnan(best) || std::abs(centre) < std::abs(best)) best = centre;
    }
    i = j;
  }
  return best;
}

struct Match {
  Vec3 field_m;
  Vec2 pixel;   // the line's middle found
  Vec2 normal;  // across the line, in the image
};

}  // namespace

std::vector<LinePoint> field_line_points(const FieldGeometry& f, double spacing_m) {
  std::vector<LinePoint> out;
  const double clear = 3.0 * f.line_width_m;
  const auto segment = [&](Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    const double len = d.norm();
    const Vec2 t = d / len;
    for (double s = clear; s <= len - clear; s += spacing_m) out.push_back({a + s * t, t});
  };
  const double hl = f.half_length_m(), hw = f.half_width_m();
  const double r = f.center_circle_radius_m;
  segment({-hl, -hw}, {hl, -hw});
  segment({-hl, hw}, {hl, hw});
  segment({-hl, -hw}, {-hl, hw});
  segment({hl, -hw}, {hl, hw});
  // The halfway line, in three pieces around its crossings with the circle.
  segment({0.0, -hw}, {0.0, -r});
  segment({0.0, -r}, {0.0, r});
  segment({0.0, r}, {0.0, hw});
  const double dd = f.defense_depth_m, dw = 0.5 * f.defense_width_m;
  for (const double side : {-1.0, 1.0}) {
    segment({side * (hl - dd), -dw}, {side * (hl - dd), dw});
    segment({side * (hl - dd), -dw}, {side * hl, -dw});
    segment({side * (hl - dd), dw}, {side * hl, dw});
  }
  const int n = static_cast<int>(std::ceil(2.0 * kPi * r / spacing_m));
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    // Clear of the halfway line's crossings.
    if (std::abs(std::cos(a)) * r < clear) continue;
    out.push_back({{r * std::cos(a), r * std::sin(a)}, {-std::sin(a), std::cos(a)}});
  }
  return out;
}

FieldCalibrationResult calibrate_from_field_lines(const std::vector<cv::Mat>& images,
                                                  const FieldGeometry& field,
                                                  const CameraCalibration& initial,
                                                  const FieldCalibrationSettings& settings) {
  if (images.empty()) throw CalibrationError("no images");
  for (const cv::Mat& m : images) {
    if (m.cols != initial.image_width_px || m.rows != initial.image_height_px ||
        m.type() != CV_8UC3)
      throw CalibrationError(
          fmt::format("an image is {}x{} ({} channels) but the camera is {}x{} (BGR)", m.cols,
                      m.rows, m.channels(), initial.image_width_px, initial.image_height_px));
  }
  const cv::Mat w = whiteness(images);
  const std::vector<LinePoint> model = field_line_points(field);
  FieldCalibrationResult result;
  std::array<bool, kParams> fixed{};
  if (settings.camera_height_m) {
    fixed[kPos + 2] = true;
    result.notes.push_back(
        fmt::format("the camera's height is fixed at {:.3f} m (given); the focal length is fitted",
                    *settings.camera_height_m));
  } else {
    fixed[kF] = true;  // until the fit shows it can tell the focal length from the height
  }
  if (!settings.fit_distortion) fixed[kK1] = fixed[kK2] = true;
  fixed[kCx] = fixed[kCy] = true;  // until the fit shows it can tell them from the tilt
  Params x = params_of(initial);
  if (settings.camera_height_m) x(kPos + 2) = *settings.camera_height_m;
  if (x(kPos + 2) <= 0.0)
    throw CalibrationError("the first estimate has the camera below the floor");

  std::vector<Match> fit, held_out;
  const auto match = [&](const CameraCalibration& camera, double search_px) {
    fit.clear();
    held_out.clear();
    const double metres_per_px = camera.pose.position_m().z() / camera.intrinsics.fx_px;
    const double line_px = field.line_width_m / std::max(metres_per_px, 1e-6);
    for (std::size_t i = 0; i < model.size(); ++i) {
      const LinePoint& p = model[i];
      const Vec3 a{p.pos_m.x(), p.pos_m.y(), 0.0};
      const Vec3 b{p.pos_m.x() + 0.01 * p.tangent.x(), p.pos_m.y() + 0.01 * p.tangent.y(), 0.0};
      const auto pa = camera.project(a), pb = camera.project(b);
      if (!pa || !pb || !camera.in_image(*pa, -search_px - 2.0)) continue;
      const Vec2 t = (*pb - *pa).normalized();
      const Vec2 normal{-t.y(), t.x()};
      const double offset = line_offset(w, *pa, normal, search_px, line_px);
      if (std::isnan(offset)) continue;
      (i % 5 == 4 ? held_out : fit).push_back({a, *pa + offset * normal, normal});
    }
  };
  const auto across = [](const std::vector<Match>& matches) {
    return [&matches](const CameraCalibration& camera, std::vector<double>& out) {
      out.resize(matches.size());
      for (std::size_t i = 0; i < matches.size(); ++i) {
        const auto p = camera.project(matches[i].field_m);
        out[i] = p ? (*p - matches[i].pixel).dot(matches[i].normal) : std::nan("");
      }
    };
  };
  LmResult lm;
  for (int round = 0; round < settings.rounds; ++round) {
    const double t = settings.rounds > 1 ? static_cast<double>(round) / (settings.rounds - 1) : 1.0;
    const double search =
        settings.first_search_px * std::pow(settings.last_search_px / settings.first_search_px, t);
    match(camera_of(initial, x), search);
    if (fit.size() < 40)
      throw CalibrationError(fmt::format(
          "only {} points of the field lines were found in the image (40 needed): is the first "
          "estimate near (give a few --point FIELD=PIXEL), and are the lines white?",
          fit.size()));
    // The lens's distortion only once the lines are found near where they are: fitted to the
    // first, wider search's wrong matches it runs away.
    // And the camera's place across the floor only then too: seen from above, moving it sideways
    // and tilting it look almost the same, and the wrong matches of the first rounds would drive
    // the two apart along that valley; a tilt alone takes the offset until the lines are close.
    std::array<bool, kParams> now = fixed;
    if (2 * round < settings.rounds) now[kK1] = now[kK2] = now[kPos] = now[kPos + 1] = true;
    lm = levenberg_marquardt(initial, x, now, across(fit), 12, 1.5);
    x = lm.x;
  }
  // Can this view tell the focal length from the height? Their correlation in the fit says.
  if (!settings.camera_height_m) {
    std::array<bool, kParams> both = fixed;
    both[kF] = false;
    const LmResult probe = levenberg_marquardt(initial, x, both, across(fit), 1, 1.5);
    int with = -1;
    const double corr = max_correlation(probe.normal, both, kF, &with);
    if (std::abs(corr) < 0.98) {
      lm = levenberg_marquardt(initial, x, both, across(fit), 20, 1.5);
      x = lm.x;
      fixed = both;
      result.notes.push_back(fmt::format(
          "the focal length and the height were both fitted (largest correlation {:.3f})", corr));
    } else {
      result.notes.push_back(fmt::format(
          "one view cannot tell the focal length from the camera's {} here (correlation "
          "{:.3f}): the focal length was kept at {:.1f} px; give --height (measured) to fit it",
          with == kPos + 2 ? "height" : "pose", corr, x(kF)));
    }
  }
  // And the principal point from the tilt: a camera looking straight down cannot.
  {
    std::array<bool, kParams> centre = fixed;
    centre[kCx] = centre[kCy] = false;
    const LmResult probe = levenberg_marquardt(initial, x, centre, across(fit), 1, 1.5);
    const double corr = std::max(std::abs(max_correlation(probe.normal, centre, kCx, nullptr)),
                                 std::abs(max_correlation(probe.normal, centre, kCy, nullptr)));
    if (corr < 0.98) {
      lm = levenberg_marquardt(initial, x, centre, across(fit), 20, 1.5);
      x = lm.x;
      result.notes.push_back(
          fmt::format("the principal point was fitted (largest correlation {:.3f})", corr));
    } else {
      result.notes.push_back(fmt::format(
          "one view cannot tell the principal point from the camera's tilt here (correlation "
          "{:.3f}): it was kept at ({:.1f}, {:.1f}) px",
          corr, initial.intrinsics.cx_px, initial.intrinsics.cy_px));
    }
  }
  result.camera = camera_of(initial, x);
  const Vec3 position = result.camera.pose.position_m();
  if (position.z() <= 0.0)
    throw CalibrationError(fmt::format(
        "the solution puts the camera {:.2f} m below the floor: the field frame is mirrored",
        -position.z()));
  if (const auto problem = validate(result.camera))
    throw CalibrationError("the solution is not a camera: " + problem->message);
  std::vector<double> r;
  across(fit)(result.camera, r);
  const auto rms = [](const std::vector<double>& v, std::size_t* n) {
    double s = 0.0;
    *n = 0;
    for (const double e : v)
      if (std::isfinite(e)) s += e * e, ++*n;
    return *n > 0 ? std::sqrt(s / static_cast<double>(*n)) : 0.0;
  };
  result.line_rms_px = rms(r, &result.line_points);
  across(held_out)(result.camera, r);
  result.held_out_rms_px = rms(r, &result.held_out_points);
  return result;
}

double reprojection_rms_px(const CameraCalibration& camera,
                           const std::vector<FieldPointObservation>& points) {
  double s = 0.0;
  for (const FieldPointObservation& p : points) {
    const auto px = camera.project(p.field_m);
    s += px ? (*px - p.pixel).squaredNorm() : 1e6;
  }
  return points.empty() ? 0.0 : std::sqrt(s / static_cast<double>(points.size()));
}

namespace {
// The points with their field x (or y) negated.
std::vector<FieldPointObservation> flipped(std::vector<FieldPointObservation> points, bool x) {
  for (auto& p : points) (x ? p.field_m.x() : p.field_m.y()) *= -1.0;
  return points;
}
}  // namespace

CameraCalibration pose_from_points(const CameraCalibration& initial,
                                   const std::vector<FieldPointObservation>& points) {
  if (points.size() < 4)
    throw CalibrationError(fmt::format("{} field points given, 4 needed", points.size()));
  std::array<bool, kParams> fixed{};
  fixed[kF] = fixed[kK1] = fixed[kK2] = fixed[kCx] = fixed[kCy] = true;
  // The best fits of `pts` with the camera above and below the floor, from starts above and
  // below the field at four headings (a fit may cross the floor on its way).
  struct Fit {
    Params x;
    double rms = 1e9;
  };
  struct Fits {
    Fit above, below;
  };
  const auto fits = [&](const std::vector<FieldPointObservation>& pts) {
    const auto residuals = [&pts](const CameraCalibration& c, std::vector<double>& out) {
      out.clear();
      for (const FieldPointObservation& p : pts) {
        const auto px = c.project(p.field_m);
        out.push_back(px ? px->x() - p.pixel.x() : std::nan(""));
        out.push_back(px ? px->y() - p.pixel.y() : std::nan(""));
      }
    };
    Fits best;
    const double height = std::abs(initial.pose.position_m().z());
    for (const double side : {1.0, -1.0}) {
      for (int k = 0; k < 4; ++k) {
        CameraCalibration start = initial;
        start.pose = CameraPose::look_at({0.0, 0.0, side * height}, {0.0, 0.0, 0.0}, k * 0.5 * kPi);
        const LmResult lm =
            levenberg_marquardt(initial, params_of(start), fixed, residuals, 60, 1e9);
        Fit& slot = lm.x(kPos + 2) > 0.0 ? best.above : best.below;
        if (lm.rms < slot.rms) slot = {lm.x, lm.rms};
      }
    }
    return best;
  };
  const Fits given = fits(points);
  if (given.above.rms <= 3.0 || given.above.rms <= given.below.rms + 0.5) {
    if (given.above.rms > 10.0)
      throw CalibrationError(
          fmt::format("the field points fit no camera above the floor (best {:.1f} px): check them",
                      given.above.rms));
    return camera_of(initial, given.above.x);
  }
  const Fit& below = given.below;
  const Fit fy = fits(flipped(points, false)).above, fx = fits(flipped(points, true)).above;
  // Only a camera below the floor fits: a mirrored frame. Which axis, by the heading it gives.
  const double yaw0 = std::atan2(initial.pose.rotation(0, 1), initial.pose.rotation(0, 0));
  const auto yaw_of = [&](const Fit& f) {
    const CameraCalibration c = camera_of(initial, f.x);
    return std::atan2(c.pose.rotation(0, 1), c.pose.rotation(0, 0));
  };
  const bool y_axis =
      std::abs(wrap_angle(yaw_of(fy) - yaw0)) <= std::abs(wrap_angle(yaw_of(fx) - yaw0));
  const CameraCalibration mirrored = camera_of(initial, below.x);
  throw CalibrationError(fmt::format(
      "the field points fit only a camera {:.2f} m below the floor ({:.2f} px): the field frame "
      "is mirrored — its {} axis points the wrong way (with {} negated the points fit a camera "
      "above the floor to {:.2f} px). The field frame: +x toward the goal on the image's right "
      "at yaw 0, +y 90° counter-clockwise from it seen from above, z up",
      -mirrored.pose.position_m().z(), below.rms, y_axis ? "y" : "x", y_axis ? "y" : "x",
      y_axis ? fy.rms : fx.rms));
}

cv::Mat draw_field_model(const cv::Mat& image, const CameraCalibration& camera,
                         const FieldGeometry& field) {
  cv::Mat out = image.clone();
  for (const LinePoint& p : field_line_points(field, 0.005)) {
    const auto px = camera.project({p.pos_m.x(), p.pos_m.y(), 0.0});
    if (!px || !camera.in_image(*px)) continue;
    cv::circle(
        out,
        cv::Point(static_cast<int>(std::lround(px->x())), static_cast<int>(std::lround(px->y()))),
        0, cv::Scalar(255, 0, 255), 1);
  }
  return out;
}

}  // namespace playmaker::vision
