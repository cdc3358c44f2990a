#include "playmaker/vision/detector.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "playmaker/vision/pattern.h"

namespace playmaker::vision {

void read(config::Node& n, DetectorConfig& c) {
  n.get("robot_height_m", c.robot_height_m, 0.0, 0.5);
  n.get("ball_radius_m", c.ball_radius_m, 0.005, 0.2);
  n.get("center_min_area_ratio", c.center_min_area_ratio, 0.0, 10.0);
  n.get("center_max_area_ratio", c.center_max_area_ratio, 0.0, 100.0);
  n.get("dot_min_area_ratio", c.dot_min_area_ratio, 0.0, 10.0);
  n.get("dot_max_area_ratio", c.dot_max_area_ratio, 0.0, 100.0);
  n.get("dot_distance_tolerance_m", c.dot_distance_tolerance_m, 0.0, 0.06);
  n.get("robot_merge_distance_m", c.robot_merge_distance_m, 0.0, 1.0);
  n.get("ball_min_area_ratio", c.ball_min_area_ratio, 0.0, 10.0);
  n.get("ball_max_area_ratio", c.ball_max_area_ratio, 0.0, 100.0);
  n.get("ball_max_aspect", c.ball_max_aspect, 1.0, 100.0);
  n.get("ball_min_fill", c.ball_min_fill, 0.0, 1.0);
  n.get("max_balls", c.max_balls, 0, 64);
  n.get("max_robots_per_team", c.max_robots_per_team, 0, 64);
  n.finish();
  if (c.center_min_area_ratio > c.center_max_area_ratio)
    throw n.error("center_min_area_ratio", "is above center_max_area_ratio");
  if (c.dot_min_area_ratio > c.dot_max_area_ratio)
    throw n.error("dot_min_area_ratio", "is above dot_max_area_ratio");
  if (c.ball_min_area_ratio > c.ball_max_area_ratio)
    throw n.error("ball_min_area_ratio", "is above ball_max_area_ratio");
}

double expected_disc_area_px(const CameraCalibration& camera, const Vec3& p, double diameter_m) {
  const double r = 0.5 * diameter_m;
  const auto xa = camera.project(p - Vec3{r, 0, 0}), xb = camera.project(p + Vec3{r, 0, 0});
  const auto ya = camera.project(p - Vec3{0, r, 0}), yb = camera.project(p + Vec3{0, r, 0});
  if (!xa || !xb || !ya || !yb) return 0.0;
  // The disc's image is (to first order) an ellipse spanned by the two projected diameters.
  return 0.25 * kPi * std::abs(cross(*xb - *xa, *yb - *ya));
}

namespace {

struct PatternFit {
  double theta_rad = 0.0;
  double residual_rad2 = 1e9;
  std::array<std::size_t, 4> slot_of_dot{};  // the first `count` entries: the dots' slots
};

// Tries every assignment of the (2..4) dots to distinct slots and keeps the one whose angles
// around the centre best match the pattern under one rotation.
PatternFit fit_pattern(const std::array<double, 4>& dot_angle_rad, std::size_t count) {
  static const std::array<double, 4> slot_angle = [] {
    std::array<double, 4> a{};
    for (std::size_t s = 0; s < 4; ++s) a[s] = angle_of(kIdDotOffsetsM()[s]);
    return a;
  }();
  PatternFit best;
  std::array<std::size_t, 4> perm{0, 1, 2, 3};
  do {
    // Each permutation's first `count` entries are an assignment; skip repeats of that prefix.
    double sx = 0.0, sy = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
      const double d = dot_angle_rad[k] - slot_angle[perm[k]];
      sx += std::cos(d);
      sy += std::sin(d);
    }
    const double theta = std::atan2(sy, sx);
    double res = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
      const double e = wrap_angle(dot_angle_rad[k] - slot_angle[perm[k]] - theta);
      res += e * e;
    }
    if (res < best.residual_rad2) {
      best.residual_rad2 = res;
      best.theta_rad = theta;
      best.slot_of_dot = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

}  // namespace

void Detector::detect_team(const Segmenter& segmenter, ColorClass team,
                           const CameraCalibration& camera, const std::vector<Dot>& dots,
                           std::vector<RobotDetection>& out) const {
  const double h = config_.robot_height_m;
  const double dot_r = std::hypot(kIdDotOffsetsM()[0].x(), kIdDotOffsetsM()[0].y());
  std::vector<RobotDetection> found;
  for (const Region& r : segmenter.regions(team)) {
    const auto center = camera.unproject({r.cx_px, r.cy_px}, h);
    if (!center) continue;
    const double expected =
        expected_disc_area_px(camera, {center->x(), center->y(), h}, kCenterDotDiameterM);
    if (expected <= 0.0) continue;
    const double ratio = r.area_px / expected;
    if (ratio < config_.center_min_area_ratio || ratio > config_.center_max_area_ratio) continue;

    // The id dots: up to four nearest the pattern's radius.
    std::array<std::size_t, 4> pick{};  // the first `count` entries: indexes into `dots`
    std::array<double, 4> pick_err{1e9, 1e9, 1e9, 1e9};
    std::size_t count = 0;
    for (std::size_t i = 0; i < dots.size(); ++i) {
      const double err = std::abs((dots[i].pos_m - *center).norm() - dot_r);
      if (err > config_.dot_distance_tolerance_m) continue;
      // Insert into the sorted four-best list.
      std::size_t k = std::min<std::size_t>(count, 3);
      if (count == 4 && err >= pick_err[3]) continue;
      while (k > 0 && pick_err[k - 1] > err) {
        pick[k] = pick[k - 1];
        pick_err[k] = pick_err[k - 1];
        --k;
      }
      pick[k] = i;
      pick_err[k] = err;
      count = std::min<std::size_t>(count + 1, 4);
    }
    if (count < 2) continue;
    std::array<double, 4> angle{};
    for (std::size_t k = 0; k < count; ++k) angle[k] = angle_of(dots[pick[k]].pos_m - *center);
    const PatternFit fit = fit_pattern(angle, count);

    RobotDetection d;
    d.orientation_rad = wrap_angle(fit.theta_rad);
    // The centre from all markers: the centre dot and each id dot moved back by its offset.
    Vec2 sum = *center;
    for (std::size_t k = 0; k < count; ++k)
      sum += dots[pick[k]].pos_m - rotate(kIdDotOffsetsM()[fit.slot_of_dot[k]], d.orientation_rad);
    d.pos_m = sum / static_cast<double>(count + 1);
    if (count == 4) {
      std::array<bool, 4> pink{};
      for (std::size_t k = 0; k < 4; ++k) pink[fit.slot_of_dot[k]] = dots[pick[k]].pink;
      d.id = pattern_id(pink);
    }
    if (const auto px = camera.project({d.pos_m.x(), d.pos_m.y(), h}))
      d.pixel = *px;
    else
      d.pixel = {r.cx_px, r.cy_px};
    const double rms_rad = std::sqrt(fit.residual_rad2 / static_cast<double>(count));
    const double area_score = std::min(ratio, 1.0 / ratio);
    const double count_score = count == 4 ? 1.0 : (count == 3 ? 0.6 : 0.3);
    d.confidence = std::clamp(
        count_score * std::exp(-std::pow(rms_rad / 0.25, 2)) * std::min(1.0, 0.5 + area_score), 0.0,
        1.0);
    found.push_back(d);
  }
  std::stable_sort(
      found.begin(), found.end(),
      [](const RobotDetection& a, const RobotDetection& b) { return a.confidence > b.confidence; });
  for (const RobotDetection& d : found) {
    if (static_cast<int>(out.size()) >= config_.max_robots_per_team) break;
    const bool duplicate = std::any_of(out.begin(), out.end(), [&](const RobotDetection& o) {
      return (o.pos_m - d.pos_m).norm() < config_.robot_merge_distance_m;
    });
    if (!duplicate) out.push_back(d);
  }
}

void Detector::detect(const Segmenter& segmenter, const CameraCalibration& camera,
                      DetectionFrame& frame) const {
  frame.balls.clear();
  frame.robots_blue.clear();
  frame.robots_yellow.clear();
  const double h = config_.robot_height_m;

  // Balls.
  for (const Region& r : segmenter.regions(ColorClass::kOrange)) {
    if (static_cast<int>(frame.balls.size()) >= config_.max_balls) break;
    const auto pos = camera.unproject({r.cx_px, r.cy_px}, config_.ball_radius_m);
    if (!pos) continue;
    const double expected = expected_disc_area_px(
        camera, {pos->x(), pos->y(), config_.ball_radius_m}, 2.0 * config_.ball_radius_m);
    if (expected <= 0.0) continue;
    const double ratio = r.area_px / expected;
    if (ratio < config_.ball_min_area_ratio || ratio > config_.ball_max_area_ratio) continue;
    const double w = r.width_px(), hh = r.height_px();
    const double aspect = std::max(w, hh) / std::min(w, hh);
    const double fill = r.area_px / (w * hh);
    if (aspect > config_.ball_max_aspect || fill < config_.ball_min_fill) continue;
    BallDetection b;
    b.pos_m = *pos;
    b.pixel = {r.cx_px, r.cy_px};
    b.confidence = std::clamp(std::min(ratio, 1.0 / ratio) * std::min(1.0, fill / 0.7), 0.0, 1.0);
    frame.balls.push_back(b);
  }
  std::stable_sort(
      frame.balls.begin(), frame.balls.end(),
      [](const BallDetection& a, const BallDetection& b) { return a.confidence > b.confidence; });

  // Id dots, once for both teams.
  dots_.clear();
  for (const ColorClass c : {ColorClass::kPink, ColorClass::kGreen}) {
    for (const Region& r : segmenter.regions(c)) {
      const auto pos = camera.unproject({r.cx_px, r.cy_px}, h);
      if (!pos) continue;
      const double expected =
          expected_disc_area_px(camera, {pos->x(), pos->y(), h}, kIdDotDiameterM);
      if (expected <= 0.0) continue;
      const double ratio = r.area_px / expected;
      if (ratio < config_.dot_min_area_ratio || ratio > config_.dot_max_area_ratio) continue;
      dots_.push_back({*pos, {r.cx_px, r.cy_px}, c == ColorClass::kPink, ratio});
    }
  }
  detect_team(segmenter, ColorClass::kBlue, camera, dots_, frame.robots_blue);
  detect_team(segmenter, ColorClass::kYellow, camera, dots_, frame.robots_yellow);
}

}  // namespace playmaker::vision
