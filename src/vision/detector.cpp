#include "playmaker/vision/detector.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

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
  n.get("pattern", c.pattern);
  n.get("min_id_dots", c.min_id_dots, 0, 4);
  n.finish();
  if (c.pattern != "2010")
    throw n.error("pattern", "'" + c.pattern + "' is not a robot pattern we read (only \"2010\")");
  if (c.center_min_area_ratio > c.center_max_area_ratio)
    throw n.error("center_min_area_ratio", "is above center_max_area_ratio");
  if (c.dot_min_area_ratio > c.dot_max_area_ratio)
    throw n.error("dot_min_area_ratio", "is above dot_max_area_ratio");
  if (c.ball_min_area_ratio > c.ball_max_area_ratio)
    throw n.error("ball_min_area_ratio", "is above ball_max_area_ratio");
}

std::string_view to_string(BlobVerdict v) {
  switch (v) {
    case BlobVerdict::kBall:
      return "ball";
    case BlobVerdict::kIdDot:
      return "id dot";
    case BlobVerdict::kRobot:
      return "robot";
    case BlobVerdict::kBehindCamera:
      return "rejected: not on the floor's plane";
    case BlobVerdict::kTooSmall:
      return "rejected: too small";
    case BlobVerdict::kTooLarge:
      return "rejected: too large";
    case BlobVerdict::kNotRound:
      return "rejected: not round";
    case BlobVerdict::kNotFilled:
      return "rejected: not filled";
    case BlobVerdict::kTooFewDots:
      return "rejected: no pattern dots near enough";
    case BlobVerdict::kDuplicate:
      return "rejected: part of a better robot";
    case BlobVerdict::kOverLimit:
      return "rejected: over the limit";
    case BlobVerdict::kNotUsed:
      break;
  }
  return "not looked at";
}

std::string format_explanation(const DetectionExplanation& e, const DetectorConfig& config) {
  std::string out =
      fmt::format("{} blob{} (the regions of each class of at least its min_area_px):\n",
                  e.blobs.size(), e.blobs.size() == 1 ? "" : "s");
  for (const BlobExplanation& b : e.blobs) {
    out += fmt::format("  {:6}  pixel ({:7.1f}, {:7.1f})  area {:5} px", to_string(b.color),
                       b.pixel.x(), b.pixel.y(), b.area_px);
    if (b.expected_area_px > 0.0) out += fmt::format(" of {:6.1f} expected", b.expected_area_px);
    if (b.field_m)
      out += fmt::format("  field ({:+.3f}, {:+.3f}) m", b.field_m->x(), b.field_m->y());
    out += fmt::format("  {}", to_string(b.verdict));
    if (!b.detail.empty()) out += ": " + b.detail;
    out += "\n";
  }
  out += fmt::format(
      "{} robot candidate{} (centre dots of the right size; id dots {:.0f} ± {:.0f} "
      "mm from the centre count, {} needed):\n",
      e.robots.size(), e.robots.size() == 1 ? "" : "s",
      1e3 * std::hypot(kIdDotOffsetsM()[0].x(), kIdDotOffsetsM()[0].y()),
      1e3 * config.dot_distance_tolerance_m, config.min_id_dots);
  for (const RobotExplanation& r : e.robots) {
    out += fmt::format("  {:6}  pixel ({:7.1f}, {:7.1f})  centre ({:+.3f}, {:+.3f}) m  {}\n",
                       to_string(r.team), r.pixel.x(), r.pixel.y(), r.centre_m.x(), r.centre_m.y(),
                       r.why);
    if (r.kept) {
      out += fmt::format("          at ({:+.3f}, {:+.3f}) m, {:+.1f} deg, confidence {:.2f}\n",
                         r.detection.pos_m.x(), r.detection.pos_m.y(),
                         r.detection.orientation_rad * 180.0 / kPi, r.detection.confidence);
    }
    if (r.dots.empty()) out += "          no id dots within twice the pattern's radius\n";
    for (const NearDot& d : r.dots) {
      out += fmt::format("          {:5} dot at {:5.1f} mm  pixel ({:7.1f}, {:7.1f})  {}\n",
                         d.pink ? "pink" : "green", 1e3 * d.distance_m, d.pixel.x(), d.pixel.y(),
                         d.used ? "used" : "not used");
    }
  }
  return out;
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

// The size verdict for a blob of `ratio` of its expected area (and the words for it).
BlobVerdict size_verdict(double ratio, double min_ratio, double max_ratio, std::string& detail) {
  detail = fmt::format("{:.2f} of the expected area (limits {:.2f} to {:.2f})", ratio, min_ratio,
                       max_ratio);
  if (ratio < min_ratio) return BlobVerdict::kTooSmall;
  if (ratio > max_ratio) return BlobVerdict::kTooLarge;
  return BlobVerdict::kNotUsed;  // the size is right
}

BlobExplanation* add_blob(DetectionExplanation* explain, const Region& r,
                          const std::optional<Vec2>& field_m, double expected) {
  if (explain == nullptr) return nullptr;
  BlobExplanation& b = explain->blobs.emplace_back();
  b.color = r.color;
  b.pixel = {r.cx_px, r.cy_px};
  b.area_px = r.area_px;
  b.expected_area_px = expected;
  b.field_m = field_m;
  return &b;
}

}  // namespace

void Detector::detect_team(const Segmenter& segmenter, ColorClass team,
                           const CameraCalibration& camera, const std::vector<Dot>& dots,
                           std::vector<RobotDetection>& out, DetectionExplanation* explain) const {
  const double h = config_.robot_height_m;
  const double dot_r = std::hypot(kIdDotOffsetsM()[0].x(), kIdDotOffsetsM()[0].y());
  const auto min_dots = static_cast<std::size_t>(config_.min_id_dots);
  std::vector<RobotDetection> found;
  // Per found robot, when explaining: its explain->robots and explain->blobs indexes.
  std::vector<std::pair<std::size_t, std::size_t>> found_explained;
  for (const Region& r : segmenter.regions(team)) {
    const auto center = camera.unproject({r.cx_px, r.cy_px}, h);
    const double expected =
        center ? expected_disc_area_px(camera, {center->x(), center->y(), h}, kCenterDotDiameterM)
               : 0.0;
    BlobExplanation* blob = add_blob(explain, r, center, expected);
    if (!center || expected <= 0.0) {
      if (blob) blob->verdict = BlobVerdict::kBehindCamera;
      continue;
    }
    const double ratio = r.area_px / expected;
    if (blob) {
      blob->verdict = size_verdict(ratio, config_.center_min_area_ratio,
                                   config_.center_max_area_ratio, blob->detail);
      if (blob->verdict != BlobVerdict::kNotUsed) continue;
    } else if (ratio < config_.center_min_area_ratio || ratio > config_.center_max_area_ratio) {
      continue;
    }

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
    RobotExplanation* candidate = nullptr;
    if (explain != nullptr) {
      candidate = &explain->robots.emplace_back();
      candidate->team = team;
      candidate->pixel = {r.cx_px, r.cy_px};
      candidate->centre_m = *center;
      candidate->dots_used = static_cast<int>(count);
      for (std::size_t i = 0; i < dots.size(); ++i) {
        const double d = (dots[i].pos_m - *center).norm();
        if (d > 2.0 * dot_r) continue;
        const bool used = std::find(pick.begin(), pick.begin() + static_cast<long>(count), i) !=
                          pick.begin() + static_cast<long>(count);
        candidate->dots.push_back({dots[i].pos_m, dots[i].pixel, dots[i].pink, d, used});
      }
      std::sort(candidate->dots.begin(), candidate->dots.end(),
                [](const NearDot& a, const NearDot& b) { return a.distance_m < b.distance_m; });
    }
    if (count < min_dots) {
      if (blob) {
        blob->verdict = BlobVerdict::kTooFewDots;
        blob->detail = fmt::format("{} id dot{} at {:.0f} ± {:.0f} mm, {} needed", count,
                                   count == 1 ? "" : "s", 1e3 * dot_r,
                                   1e3 * config_.dot_distance_tolerance_m, min_dots);
        candidate->why = std::string(to_string(blob->verdict)) + " (" + blob->detail + ")";
      }
      continue;
    }

    RobotDetection d;
    const double area_score = std::min(ratio, 1.0 / ratio);
    if (count < 2) {
      // Centre only: where the centre dot is; the one dot (if any) cannot say which slot it is.
      d.pos_m = *center;
      d.orientation_rad = 0.0;
      d.confidence = std::clamp(kCentreOnlyConfidence * std::min(1.0, 0.5 + area_score), 0.0,
                                kCentreOnlyConfidence);
    } else {
      std::array<double, 4> angle{};
      for (std::size_t k = 0; k < count; ++k) angle[k] = angle_of(dots[pick[k]].pos_m - *center);
      const PatternFit fit = fit_pattern(angle, count);
      d.orientation_rad = wrap_angle(fit.theta_rad);
      // The centre from the markers that were seen, each equally: the centre dot and each id
      // dot moved back by its slot's offset. A missing dot is left out, not guessed, so it
      // does not pull the position toward where it should have been.
      Vec2 sum = *center;
      for (std::size_t k = 0; k < count; ++k)
        sum +=
            dots[pick[k]].pos_m - rotate(kIdDotOffsetsM()[fit.slot_of_dot[k]], d.orientation_rad);
      d.pos_m = sum / static_cast<double>(count + 1);
      if (count == 4) {
        std::array<bool, 4> pink{};
        for (std::size_t k = 0; k < 4; ++k) pink[fit.slot_of_dot[k]] = dots[pick[k]].pink;
        d.id = pattern_id(pink);
      }
      const double rms_rad = std::sqrt(fit.residual_rad2 / static_cast<double>(count));
      const double count_score = count == 4 ? 1.0 : (count == 3 ? 0.6 : 0.3);
      d.confidence = std::clamp(
          count_score * std::exp(-std::pow(rms_rad / 0.25, 2)) * std::min(1.0, 0.5 + area_score),
          0.0, 1.0);
    }
    if (const auto px = camera.project({d.pos_m.x(), d.pos_m.y(), h}))
      d.pixel = *px;
    else
      d.pixel = {r.cx_px, r.cy_px};
    if (blob) {
      blob->verdict = BlobVerdict::kRobot;
      blob->detail += fmt::format("; {} id dot{}", count, count == 1 ? "" : "s");
      candidate->detection = d;
      found_explained.emplace_back(explain->robots.size() - 1, explain->blobs.size() - 1);
    }
    found.push_back(d);
  }
  std::vector<std::size_t> order(found.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return found[a].confidence > found[b].confidence;
  });
  for (const std::size_t i : order) {
    const RobotDetection& d = found[i];
    RobotExplanation* candidate = explain ? &explain->robots[found_explained[i].first] : nullptr;
    BlobExplanation* blob = explain ? &explain->blobs[found_explained[i].second] : nullptr;
    if (static_cast<int>(out.size()) >= config_.max_robots_per_team) {
      if (candidate) {
        candidate->why = "rejected: over max_robots_per_team";
        blob->verdict = BlobVerdict::kOverLimit;
      }
      continue;
    }
    const auto better = std::find_if(out.begin(), out.end(), [&](const RobotDetection& o) {
      return (o.pos_m - d.pos_m).norm() < config_.robot_merge_distance_m;
    });
    if (better != out.end()) {
      if (candidate) {
        candidate->why = fmt::format("{} ({:.0f} mm from one of confidence {:.2f})",
                                     to_string(BlobVerdict::kDuplicate),
                                     1e3 * (better->pos_m - d.pos_m).norm(), better->confidence);
        blob->verdict = BlobVerdict::kDuplicate;
      }
      continue;
    }
    out.push_back(d);
    if (candidate) {
      candidate->kept = true;
      candidate->why = d.id >= 0
                           ? fmt::format("robot {}", d.id)
                           : fmt::format("robot, id unread ({} of 4 dots)", candidate->dots_used);
    }
  }
}

void Detector::detect(const Segmenter& segmenter, const CameraCalibration& camera,
                      DetectionFrame& frame, DetectionExplanation* explain) const {
  frame.balls.clear();
  frame.robots_blue.clear();
  frame.robots_yellow.clear();
  if (explain != nullptr) explain->clear();
  const double h = config_.robot_height_m;

  // Balls.
  for (const Region& r : segmenter.regions(ColorClass::kOrange)) {
    if (static_cast<int>(frame.balls.size()) >= config_.max_balls) {
      if (BlobExplanation* b = add_blob(explain, r, std::nullopt, 0.0)) {
        b->verdict = BlobVerdict::kOverLimit;
        b->detail = fmt::format("max_balls {}", config_.max_balls);
        continue;
      }
      break;
    }
    const auto pos = camera.unproject({r.cx_px, r.cy_px}, config_.ball_radius_m);
    const double expected =
        pos ? expected_disc_area_px(camera, {pos->x(), pos->y(), config_.ball_radius_m},
                                    2.0 * config_.ball_radius_m)
            : 0.0;
    BlobExplanation* blob = add_blob(explain, r, pos, expected);
    if (!pos || expected <= 0.0) {
      if (blob) blob->verdict = BlobVerdict::kBehindCamera;
      continue;
    }
    const double ratio = r.area_px / expected;
    const double w = r.width_px(), hh = r.height_px();
    const double aspect = std::max(w, hh) / std::min(w, hh);
    const double fill = r.area_px / (w * hh);
    if (blob) {
      blob->verdict = size_verdict(ratio, config_.ball_min_area_ratio, config_.ball_max_area_ratio,
                                   blob->detail);
      blob->detail += fmt::format("; aspect {:.2f} (max {:.2f}), fill {:.2f} (min {:.2f})", aspect,
                                  config_.ball_max_aspect, fill, config_.ball_min_fill);
      if (blob->verdict == BlobVerdict::kNotUsed) {
        if (aspect > config_.ball_max_aspect)
          blob->verdict = BlobVerdict::kNotRound;
        else if (fill < config_.ball_min_fill)
          blob->verdict = BlobVerdict::kNotFilled;
      }
      if (blob->verdict != BlobVerdict::kNotUsed) continue;
      blob->verdict = BlobVerdict::kBall;
    } else if (ratio < config_.ball_min_area_ratio || ratio > config_.ball_max_area_ratio ||
               aspect > config_.ball_max_aspect || fill < config_.ball_min_fill) {
      continue;
    }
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
      const double expected =
          pos ? expected_disc_area_px(camera, {pos->x(), pos->y(), h}, kIdDotDiameterM) : 0.0;
      BlobExplanation* blob = add_blob(explain, r, pos, expected);
      if (!pos || expected <= 0.0) {
        if (blob) blob->verdict = BlobVerdict::kBehindCamera;
        continue;
      }
      const double ratio = r.area_px / expected;
      if (blob) {
        blob->verdict = size_verdict(ratio, config_.dot_min_area_ratio, config_.dot_max_area_ratio,
                                     blob->detail);
        if (blob->verdict != BlobVerdict::kNotUsed) continue;
        blob->verdict = BlobVerdict::kIdDot;
      } else if (ratio < config_.dot_min_area_ratio || ratio > config_.dot_max_area_ratio) {
        continue;
      }
      dots_.push_back({*pos, {r.cx_px, r.cy_px}, c == ColorClass::kPink, ratio});
    }
  }
  detect_team(segmenter, ColorClass::kBlue, camera, dots_, frame.robots_blue, explain);
  detect_team(segmenter, ColorClass::kYellow, camera, dots_, frame.robots_yellow, explain);
}

}  // namespace playmaker::vision
