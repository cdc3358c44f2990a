#include "playmaker/nav/path_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace playmaker::nav {
namespace {

// Tree nodes, grid cells and drawn indexes are ints (the tree links use -1 for none); as an
// index, unsigned. Each use is after the check that makes it >= 0.
inline std::size_t ix(int i) {
  return static_cast<std::size_t>(i);
}

// Obstacles are inflated by this much so that a path the planner calls free passes a check with
// `distance >= radius` exactly, despite rounding.
constexpr double kInflate_m = 1e-6;
// How far beyond an obstacle's boundary an escape point or a moved goal is put.
constexpr double kExit_m = 1e-3;
// Bisection steps when cutting a corner: the cut is within 1/64 of the shorter leg of the best.
constexpr int kCutBisections = 6;
constexpr double kNoLimit = std::numeric_limits<double>::infinity();
// Doubles per block of two circles in PathPlanner::circle_blocks_.
constexpr std::size_t kCircleBlock = 6;

[[nodiscard]] bool finite(const Vec2& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

}  // namespace

void read(config::Node& n, ErrtConfig& c) {
  n.get("max_nodes", c.max_nodes, 2, 100000);
  n.get("waypoint_cache_size", c.waypoint_cache_size, 0, 100000);
  n.get("p_goal", c.p_goal, 0.0, 1.0);
  n.get("p_waypoint", c.p_waypoint, 0.0, 1.0);
  n.get("step_m", c.step_m, 0.001, 10.0);
  n.get("max_extend_attempts", c.max_extend_attempts, 1, 10000000);
  n.get("retry_extend_attempts", c.retry_extend_attempts, 1, 10000000);
  n.get("reuse_previous_path", c.reuse_previous_path);
  n.get("reuse_goal_tolerance_m", c.reuse_goal_tolerance_m, 0.0, 10.0);
  n.get("refresh_period_frames", c.refresh_period_frames, 0, 100000);
  n.get("switch_gain", c.switch_gain, 0.0, 1.0);
  n.get("smoothing_passes", c.smoothing_passes, 0, 100);
  n.get("quality_ratio", c.quality_ratio, 1.0, 100.0);
  n.get("quality_retries", c.quality_retries, 0, 100);
  n.get("failure_retries", c.failure_retries, 0, 100);
  n.get("failed_goal_replan_frames", c.failed_goal_replan_frames, 1, 100000);
  n.get("failed_goal_hold_m", c.failed_goal_hold_m, 0.0, 10.0);
  n.get("own_speed_margin_s", c.own_speed_margin_s, 0.0, 10.0);
  n.get("max_own_speed_margin_m", c.max_own_speed_margin_m, 0.0, 10.0);
  n.get("p_gap", c.p_gap, 0.0, 1.0);
  n.get("p_boundary", c.p_boundary, 0.0, 1.0);
  n.get("boundary_offset_steps", c.boundary_offset_steps, 0.0, 100.0);
  n.get("max_gap_m", c.max_gap_m, 0.0, 10.0);
  n.get("max_idle_attempts", c.max_idle_attempts, 1, 10000000);
  n.get("max_idle_attempts_informed", c.max_idle_attempts_informed, 1, 10000000);
  n.finish();
  if (c.p_goal + c.p_waypoint > 1.0)
    throw n.error("p_waypoint", "p_goal + p_waypoint must not exceed 1");
}

double path_length(const std::vector<Vec2>& w) {
  double len = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) len += (w[i] - w[i - 1]).norm();
  return len;
}

PathPlanner::PathPlanner(const ErrtConfig& cfg, std::uint64_t seed) : cfg_(cfg), rng_(seed) {
  cfg_.max_nodes = std::max(2, cfg_.max_nodes);
  cfg_.waypoint_cache_size = std::max(0, cfg_.waypoint_cache_size);
  cache_.reserve(ix(cfg_.waypoint_cache_size));
  nx_.reserve(ix(cfg_.max_nodes + 1));
  ny_.reserve(ix(cfg_.max_nodes + 1));
  cost_.reserve(ix(cfg_.max_nodes + 1));
  grid_next_.reserve(ix(cfg_.max_nodes + 1));
  grid_head_.reserve(4096);
  parent_.reserve(ix(cfg_.max_nodes + 1));
  // A tree path has at most max_nodes + 1 points and one smoothing pass at most doubles a
  // path's corners: reserved for that, the path buffers never grow (they swap storage with each
  // other, so a smaller reserve moved around and grew again after warm-up).
  for (auto* v : {&raw_, &tmp_, &best_, &work_, &previous_path_, &partial_path_})
    v->reserve(path_capacity());
  for (auto* v : {&cx_, &cy_, &cr2_, &rx0_, &ry0_, &rx1_, &ry1_}) v->reserve(32);
  circle_blocks_.reserve(3 * 32);
}

void PathPlanner::clear_previous_path() {
  previous_path_.clear();
  frames_since_plan_ = 0;
}

void PathPlanner::build_obstacles(const PlanRequest& req) {
  const double speed = finite(req.start_vel_mps) ? req.start_vel_mps.norm() : 0.0;
  const double own_margin = std::min(cfg_.max_own_speed_margin_m, speed * cfg_.own_speed_margin_s);
  const double rr = std::max(0.0, req.robot_radius_m);
  cx_.clear();
  cy_.clear();
  cr2_.clear();
  for (const Circle& c : req.circles) {
    const double r = c.radius_m + rr + own_margin + kInflate_m;
    if (!(r > 0.0) || !finite(c.center)) continue;
    cx_.push_back(c.center.x());
    cy_.push_back(c.center.y());
    cr2_.push_back(r * r);
  }
  // The same circles for segment_free, in blocks of two: x x y y r² r², the last block padded
  // with a circle that nothing is inside (r² < 0).
  circle_blocks_.clear();
  for (std::size_t k = 0; k < cx_.size(); k += 2) {
    const bool pad = k + 1 == cx_.size();
    circle_blocks_.insert(circle_blocks_.end(),
                          {cx_[k], pad ? 0.0 : cx_[k + 1], cy_[k], pad ? 0.0 : cy_[k + 1], cr2_[k],
                           pad ? -1.0 : cr2_[k + 1]});
  }
  rx0_.clear();
  ry0_.clear();
  rx1_.clear();
  ry1_.clear();
  const double g = rr + kInflate_m;
  for (const Rect& r : req.rects) {
    if (!finite(r.min) || !finite(r.max) || r.min.x() > r.max.x() || r.min.y() > r.max.y())
      continue;
    rx0_.push_back(r.min.x());
    ry0_.push_back(r.min.y());
    rx1_.push_back(r.max.x());
    ry1_.push_back(r.max.y());
  }
  // find_gaps() gives at most three points per pair of circles and per circle and rectangle or
  // wall side: reserved now, so that gaps_ grows only with the obstacles, not when a plan first
  // needs gaps.
  const std::size_t nc = cx_.size(), nr = rx0_.size();
  gaps_.reserve(3 * (nc * (nc > 0 ? nc - 1 : 0) / 2 + nc * (nr + 4)));
  rg_ = g;
  bx0_ = req.bounds.min.x() + g;
  by0_ = req.bounds.min.y() + g;
  bx1_ = req.bounds.max.x() - g;
  by1_ = req.bounds.max.y() - g;
}

bool PathPlanner::point_free(const Vec2& p) const {
  const double x = p.x(), y = p.y();
  if (!(x >= bx0_ && x <= bx1_ && y >= by0_ && y <= by1_)) return false;
  const std::size_t nc = cx_.size();
  bool hit = false;
  for (std::size_t i = 0; i < nc; ++i) {
    const double dx = cx_[i] - x, dy = cy_[i] - y;
    hit |= dx * dx + dy * dy < cr2_[i];
  }
  const std::size_t nr = rx0_.size();
  const double g2 = rg_ * rg_;
  for (std::size_t i = 0; i < nr; ++i) {
    const double ex = std::max({rx0_[i] - x, 0.0, x - rx1_[i]});
    const double ey = std::max({ry0_[i] - y, 0.0, y - ry1_[i]});
    hit |= ex * ex + ey * ey < g2;
  }
  return !hit;
}

bool PathPlanner::segment_free(const Vec2& a, const Vec2& b) const {
  // The bounds are convex: the segment is inside when both ends are.
  if (!(a.x() >= bx0_ && a.x() <= bx1_ && a.y() >= by0_ && a.y() <= by1_)) return false;
  if (!(b.x() >= bx0_ && b.x() <= bx1_ && b.y() >= by0_ && b.y() <= by1_)) return false;
  return clear_of_circles(a, b) && clear_of_rects(a, b);
}

bool PathPlanner::clear_of_circles(const Vec2& a, const Vec2& b) const {
  const double ax = a.x(), ay = a.y();
  const double dx = b.x() - ax, dy = b.y() - ay;
  const double dd = dx * dx + dy * dy;
  const double inv_dd = dd > 0.0 ? 1.0 / dd : 0.0;
  // Circles: the distance from each centre to the segment, branch-free, two circles at a time
  // from circle_blocks_ (the clamp of the projection mispredicts as a branch).
  const std::size_t nb = circle_blocks_.size();
  const double* blk = circle_blocks_.data();
#ifdef __SSE2__
  const __m128d vax = _mm_set1_pd(ax), vay = _mm_set1_pd(ay);
  const __m128d vdx = _mm_set1_pd(dx), vdy = _mm_set1_pd(dy), vinv = _mm_set1_pd(inv_dd);
  const __m128d zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0);
  __m128d hit = _mm_setzero_pd();
  for (std::size_t k = 0; k < nb; k += kCircleBlock) {
    const __m128d fx = _mm_sub_pd(_mm_loadu_pd(blk + k), vax);
    const __m128d fy = _mm_sub_pd(_mm_loadu_pd(blk + k + 2), vay);
    __m128d t = _mm_mul_pd(_mm_add_pd(_mm_mul_pd(fx, vdx), _mm_mul_pd(fy, vdy)), vinv);
    t = _mm_min_pd(_mm_max_pd(t, zero), one);
    const __m128d ex = _mm_sub_pd(fx, _mm_mul_pd(t, vdx));
    const __m128d ey = _mm_sub_pd(fy, _mm_mul_pd(t, vdy));
    const __m128d e2 = _mm_add_pd(_mm_mul_pd(ex, ex), _mm_mul_pd(ey, ey));
    hit = _mm_or_pd(hit, _mm_cmplt_pd(e2, _mm_loadu_pd(blk + k + 4)));
  }
  if (_mm_movemask_pd(hit) != 0) return false;
#else
  bool hit = false;
  for (std::size_t k = 0; k < nb; k += kCircleBlock) {
    for (std::size_t l = 0; l < 2; ++l) {
      const double fx = blk[k + l] - ax, fy = blk[k + 2 + l] - ay;
      double t = (fx * dx + fy * dy) * inv_dd;
      t = t > 0.0 ? t : 0.0;
      t = t < 1.0 ? t : 1.0;
      const double ex = fx - t * dx, ey = fy - t * dy;
      hit |= ex * ex + ey * ey < blk[k + 4 + l];
    }
  }
  if (hit) return false;
#endif
  return true;
}

bool PathPlanner::clear_of_rects(const Vec2& a, const Vec2& b) const {
  // Rectangles, grown by the robot radius with rounded corners. Most are far from the segment:
  // its bounding box misses the grown one. Otherwise a slab test (Liang-Barsky) against the
  // square-cornered growth rejects most; a hit there is a hit when it is in the cross of the two
  // one-axis growths or near a corner.
  const std::size_t nr = rx0_.size();
  if (nr == 0) return true;
  const double ax = a.x(), ay = a.y(), bx = b.x(), by = b.y();
  const double dx = bx - ax, dy = by - ay;
  const double dd = dx * dx + dy * dy;
  const double inv_dd = dd > 0.0 ? 1.0 / dd : 0.0;
  const double g = rg_;
  const double sx0 = std::min(ax, bx), sx1 = std::max(ax, bx);
  const double sy0 = std::min(ay, by), sy1 = std::max(ay, by);
  const double inv_dx = dx != 0.0 ? 1.0 / dx : 0.0, inv_dy = dy != 0.0 ? 1.0 / dy : 0.0;
  const auto slab = [&](double x0, double y0, double x1, double y1) {
    double t0 = 0.0, t1 = 1.0;
    if (dx != 0.0) {
      double u0 = (x0 - ax) * inv_dx, u1 = (x1 - ax) * inv_dx;
      if (u0 > u1) std::swap(u0, u1);
      t0 = std::max(t0, u0);
      t1 = std::min(t1, u1);
    } else if (ax < x0 || ax > x1) {
      return false;
    }
    if (dy != 0.0) {
      double u0 = (y0 - ay) * inv_dy, u1 = (y1 - ay) * inv_dy;
      if (u0 > u1) std::swap(u0, u1);
      t0 = std::max(t0, u0);
      t1 = std::min(t1, u1);
    } else if (ay < y0 || ay > y1) {
      return false;
    }
    return t0 <= t1;
  };
  const auto near_corner = [&](double px, double py) {
    const double fx = px - ax, fy = py - ay;
    const double t = std::min(std::max((fx * dx + fy * dy) * inv_dd, 0.0), 1.0);
    const double ex = fx - t * dx, ey = fy - t * dy;
    return ex * ex + ey * ey < g * g;
  };
  for (std::size_t i = 0; i < nr; ++i) {
    const double x0 = rx0_[i], y0 = ry0_[i], x1 = rx1_[i], y1 = ry1_[i];
    if (sx1 < x0 - g || sx0 > x1 + g || sy1 < y0 - g || sy0 > y1 + g) continue;
    if (!slab(x0 - g, y0 - g, x1 + g, y1 + g)) continue;
    if (slab(x0 - g, y0, x1 + g, y1) || slab(x0, y0 - g, x1, y1 + g) || near_corner(x0, y0) ||
        near_corner(x1, y0) || near_corner(x1, y1) || near_corner(x0, y1))
      return false;
  }
  return true;
}

Vec2 PathPlanner::nearest_free_point(const Vec2& p) const {
  // Candidates: the projection of p out of every obstacle that holds it, and out of the obstacles
  // that hold those (two overlapping obstacles); the nearest free one wins.
  Vec2 best = p;
  double best_d2 = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Vec2& q) {
    const double d2 = (q - p).squaredNorm();
    if (d2 < best_d2 && point_free(q)) {
      best = q;
      best_d2 = d2;
    }
  };
  const auto for_each_exit = [&](const Vec2& q, const auto& f) {
    for (std::size_t i = 0; i < cx_.size(); ++i) {
      const Vec2 c(cx_[i], cy_[i]);
      const Vec2 d = q - c;
      if (d.squaredNorm() >= cr2_[i]) continue;
      const double n = d.norm();
      const Vec2 dir = n > 1e-12 ? Vec2(d / n) : Vec2(1.0, 0.0);
      f(Vec2(c + dir * (std::sqrt(cr2_[i]) + kExit_m)));
    }
    for (std::size_t i = 0; i < rx0_.size(); ++i) {
      const Vec2 inner(std::clamp(q.x(), rx0_[i], rx1_[i]), std::clamp(q.y(), ry0_[i], ry1_[i]));
      const Vec2 d = q - inner;
      if (d.squaredNorm() >= rg_ * rg_) continue;
      const double out = rg_ + kExit_m;
      if (d.squaredNorm() > 1e-24) f(Vec2(inner + d * (out / d.norm())));  // round corner
      f(Vec2(rx0_[i] - out, q.y()));
      f(Vec2(rx1_[i] + out, q.y()));
      f(Vec2(q.x(), ry0_[i] - out));
      f(Vec2(q.x(), ry1_[i] + out));
    }
    if (!(q.x() >= bx0_ && q.x() <= bx1_ && q.y() >= by0_ && q.y() <= by1_)) {
      const double m = std::min(kExit_m, 0.25 * std::min(bx1_ - bx0_, by1_ - by0_));
      f(Vec2(std::clamp(q.x(), bx0_ + m, bx1_ - m), std::clamp(q.y(), by0_ + m, by1_ - m)));
    }
  };
  for_each_exit(p, [&](const Vec2& q1) {
    consider(q1);
    if (!point_free(q1)) for_each_exit(q1, consider);
  });
  // Out of a rectangle (a defense area) by its nearest sides, slid along them: when a robot stands
  // just outside the nearest exit, the nearest free projection was the far side, and the escape
  // segment (allowed through obstacles) crossed the whole defense area (seeded matches: field
  // robots up to 0.1 m inside their own area for hundreds of frames).
  for (std::size_t i = 0; i < rx0_.size(); ++i) {
    const Vec2 inner(std::clamp(p.x(), rx0_[i], rx1_[i]), std::clamp(p.y(), ry0_[i], ry1_[i]));
    if ((p - inner).squaredNorm() >= rg_ * rg_) continue;
    const double out = rg_ + kExit_m;
    constexpr int kSlides = 8;
    constexpr double kSlideStep_m = 0.06;
    for (int k = -kSlides; k <= kSlides; ++k) {
      if (k == 0) continue;
      const double t = k * kSlideStep_m;
      consider({rx0_[i] - out, p.y() + t});
      consider({rx1_[i] + out, p.y() + t});
      consider({p.x() + t, ry0_[i] - out});
      consider({p.x() + t, ry1_[i] + out});
    }
  }
  if (best_d2 < std::numeric_limits<double>::infinity()) return best;
  // Crowded: rings of growing radius, the first free point found. The directions are computed
  // once: the rings can reach across the field, and a sin and cos per candidate were most of a
  // two-against-one experiment trial's planning time.
  constexpr int kDirections = 32;
  static const std::array<Vec2, kDirections> directions = [] {
    std::array<Vec2, kDirections> d;
    for (int k = 0; k < kDirections; ++k)
      d[static_cast<std::size_t>(k)] = unit_vector(2.0 * kPi * k / kDirections);
    return d;
  }();
  const double reach = std::max(bx1_ - bx0_, by1_ - by0_);
  for (double r = 0.01; r <= reach; r += 0.01) {
    for (const Vec2& direction : directions) consider(p + r * direction);
    if (best_d2 < std::numeric_limits<double>::infinity()) return best;
  }
  return p;
}

double PathPlanner::length_lower_bound(const Vec2& a, const Vec2& b) const {
  // The shortest path around all obstacles is at least the one around any single circle: the
  // two tangents and the arc between them, for each circle the straight line crosses.
  const double straight = (b - a).norm();
  double bound = straight;
  for (std::size_t i = 0; i < cx_.size(); ++i) {
    const Vec2 c(cx_[i], cy_[i]);
    const double r2 = cr2_[i];
    const double da2 = (a - c).squaredNorm(), db2 = (b - c).squaredNorm();
    if (da2 <= r2 || db2 <= r2) continue;
    if ((closest_point(Segment{a, b}, c) - c).squaredNorm() >= r2) continue;
    const double r = std::sqrt(r2), da = std::sqrt(da2), db = std::sqrt(db2);
    const double angle = std::acos(std::clamp((a - c).dot(b - c) / (da * db), -1.0, 1.0));
    const double arc = angle - std::acos(r / da) - std::acos(r / db);
    if (arc <= 0.0) continue;
    bound = std::max(bound, std::sqrt(da2 - r2) + std::sqrt(db2 - r2) + r * arc);
  }
  return bound;
}

void PathPlanner::find_gaps() {
  // Every narrow gap between two circles, a circle and a rectangle, or a circle and the wall: the
  // passages a short path may need and uniform samples rarely find. Each gives three points along
  // its corridor: the middle of the gap and one to each side where the corridor is twice as wide,
  // so that a tree can thread even a gap of millimetres. 0.3 m: wider gaps are found by the
  // uniform samples of a tree of 400 nodes (ErrtConfig::max_gap_m).
  const double max_gap_m = cfg_.max_gap_m;
  gaps_.clear();
  const std::size_t nc = cx_.size();
  for (std::size_t i = 0; i < nc; ++i) {
    const Vec2 ci(cx_[i], cy_[i]);
    const double ri = std::sqrt(cr2_[i]);
    // `toward`: the other side's nearest point (a centre when other_r > 0); other_k: the
    // curvature of the other side's boundary there (0 for a wall or a rectangle's face).
    const auto add = [&](const Vec2& toward, double other_r, double other_k) {
      const Vec2 d = toward - ci;
      const double n = d.norm();
      const double gap = n - ri - other_r;
      if (!(gap > 0.0 && gap < max_gap_m)) return;
      const Vec2 u = d / n, t = perp(u);
      const Vec2 mid = ci + u * (ri + 0.5 * gap);
      gaps_.push_back(mid);
      // The width at offset x along the corridor is gap + x^2 (1/ri + other_k) / 2.
      const double k_sum = 1.0 / ri + other_k;
      const double x = std::sqrt(2.0 * gap / k_sum);
      const double shift = 0.25 * x * x * (other_k - 1.0 / ri);
      gaps_.push_back(mid + x * t - shift * u);
      gaps_.push_back(mid - x * t - shift * u);
    };
    for (std::size_t j = i + 1; j < nc; ++j) {
      const double rj = std::sqrt(cr2_[j]);
      add(Vec2(cx_[j], cy_[j]), rj, 1.0 / rj);
    }
    for (std::size_t j = 0; j < rx0_.size(); ++j) {
      const Vec2 q(std::clamp(ci.x(), rx0_[j], rx1_[j]), std::clamp(ci.y(), ry0_[j], ry1_[j]));
      const bool corner = q.x() != ci.x() && q.y() != ci.y();
      if ((q - ci).squaredNorm() > 1e-24) add(q, rg_, corner ? 1.0 / std::max(rg_, 1e-6) : 0.0);
    }
    add(Vec2(bx0_, ci.y()), 0.0, 0.0);
    add(Vec2(bx1_, ci.y()), 0.0, 0.0);
    add(Vec2(ci.x(), by0_), 0.0, 0.0);
    add(Vec2(ci.x(), by1_), 0.0, 0.0);
  }
}

// Nearest tree node: a linear scan while the tree is small, then a uniform grid searched in rings
// of cells outward. 96 nodes: where the grid starts to pay (BM_ErrtPlan's scenes; 96 to 160
// tie, 48 is 6 % slower: the scan's one loop predicts better than the grid's many short ones).
constexpr std::size_t kGridFromNodes = 96;

void PathPlanner::grid_add(std::size_t i) {
  if (!grid_on_) {
    if (nx_.size() < kGridFromNodes) return;
    // Cells of two steps, at most 4096 of them over the bounds.
    const double w = bx1_ - bx0_, h = by1_ - by0_;
    grid_cell_m_ = std::max({2.0 * cfg_.step_m, std::sqrt(w * h / 4096.0), 1e-3});
    grid_w_ = std::max(1, static_cast<int>(w / grid_cell_m_) + 1);
    grid_h_ = std::max(1, static_cast<int>(h / grid_cell_m_) + 1);
    grid_head_.assign(ix(grid_w_) * ix(grid_h_), -1);
    grid_next_.resize(nx_.size());
    grid_tx0_ = grid_ty0_ = 0;
    grid_tx1_ = grid_ty1_ = -1;  // no cell yet
    grid_on_ = true;
    for (std::size_t k = 0; k < nx_.size(); ++k) grid_add(k);
    return;
  }
  if (grid_next_.size() <= i) grid_next_.resize(i + 1);
  const int cx = std::clamp(static_cast<int>((nx_[i] - bx0_) / grid_cell_m_), 0, grid_w_ - 1);
  const int cy = std::clamp(static_cast<int>((ny_[i] - by0_) / grid_cell_m_), 0, grid_h_ - 1);
  const std::size_t c = ix(cy) * ix(grid_w_) + ix(cx);
  if (grid_tx0_ > grid_tx1_) {
    grid_tx0_ = grid_tx1_ = cx;
    grid_ty0_ = grid_ty1_ = cy;
  } else {
    grid_tx0_ = std::min(grid_tx0_, cx);
    grid_tx1_ = std::max(grid_tx1_, cx);
    grid_ty0_ = std::min(grid_ty0_, cy);
    grid_ty1_ = std::max(grid_ty1_, cy);
  }
  grid_next_[i] = grid_head_[c];
  grid_head_[c] = static_cast<int>(i);
}

std::size_t PathPlanner::nearest(const Vec2& p, double& d2_out) const {
  const double px = p.x(), py = p.y();
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  if (!grid_on_) {
    for (std::size_t i = 0; i < nx_.size(); ++i) {
      const double dx = nx_[i] - px, dy = ny_[i] - py;
      const double d2 = dx * dx + dy * dy;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    d2_out = best_d2;
    return best;
  }
  const int cx =
      std::clamp(static_cast<int>(std::floor((px - bx0_) / grid_cell_m_)), 0, grid_w_ - 1);
  const int cy =
      std::clamp(static_cast<int>(std::floor((py - by0_) / grid_cell_m_)), 0, grid_h_ - 1);
  // The distance from p to its own cell's edges bounds what ring r can still hold.
  const double lx = px - (bx0_ + cx * grid_cell_m_), ly = py - (by0_ + cy * grid_cell_m_);
  const double inner = std::max(0.0, std::min({lx, ly, grid_cell_m_ - lx, grid_cell_m_ - ly}));
  const auto visit = [&](int x, int y) {
    for (int i = grid_head_[ix(y) * ix(grid_w_) + ix(x)]; i >= 0; i = grid_next_[ix(i)]) {
      const double dx = nx_[ix(i)] - px, dy = ny_[ix(i)] - py;
      const double d2 = dx * dx + dy * dy;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = static_cast<std::size_t>(i);
      }
    }
  };
  // Only the cells of the tree's bounding box hold nodes: the rings start at the first one that
  // reaches it, end at the last one that does, and visit only the cells inside it. The cells are
  // visited in the same order as without the box, so the same node is found.
  const int tx0 = grid_tx0_, tx1 = grid_tx1_, ty0 = grid_ty0_, ty1 = grid_ty1_;
  const int min_r = std::max({0, tx0 - cx, cx - tx1, ty0 - cy, cy - ty1});
  const int max_r = std::max({cx - tx0, tx1 - cx, cy - ty0, ty1 - cy});
  for (int r = min_r; r <= max_r; ++r) {
    const int x0 = cx - r, x1 = cx + r, y0 = cy - r, y1 = cy + r;
    const int xa = std::max(tx0, x0), xb = std::min(tx1, x1);
    const bool top = y0 >= ty0, bottom = r > 0 && y1 <= ty1;
    if (top || bottom) {
      for (int x = xa; x <= xb; ++x) {
        if (top) visit(x, y0);
        if (bottom) visit(x, y1);
      }
    }
    const bool left = x0 >= tx0, right = r > 0 && x1 <= tx1;
    if (left || right) {
      for (int y = std::max(ty0, y0 + 1); y <= std::min(ty1, y1 - 1); ++y) {
        if (left) visit(x0, y);
        if (right) visit(x1, y);
      }
    }
    // Every cell of ring r + 1 is at least inner + r cells away.
    const double reach = inner + r * grid_cell_m_;
    if (best_d2 <= reach * reach) break;
  }
  d2_out = best_d2;
  return best;
}

// What one tree samples from and how long it keeps trying, fixed when it starts.
struct PathPlanner::TreeSampling {
  Sampler sampler = Sampler::kErrt;
  bool cache = false;   // cached waypoints are targets (the paper's sampler, a non-empty cache)
  int n_obstacles = 0;  // circles, then rectangles: the boundary sampler's choice
  // Informed sampling (as in Informed RRT*): a path shorter than max_len_m lies inside the
  // ellipse with foci start and goal and major axis max_len_m; sample there, and add no node
  // outside it, when that is smaller than the bounds.
  bool informed = false;
  bool sample_ellipse = false;
  double max_len_m = kNoLimit;
  Vec2 mid{0.0, 0.0}, axis{1.0, 0.0};
  double semi_major = 0.0, semi_minor = 0.0;
  int attempts = 0;  // extension attempts
  int max_idle = 0;  // attempts in a row that add no node before the tree gives up
};

// The tree's node nearest to the goal so far (the end of a partial path).
struct PathPlanner::TreeEnd {
  int index = 0;
  double d2 = 0.0;  // its squared distance to the goal
};

PathPlanner::TreeSampling PathPlanner::tree_sampling(const Vec2& start, const Vec2& goal,
                                                     Sampler sampler, double max_len_m) const {
  TreeSampling s;
  s.sampler = sampler;
  s.cache = sampler == Sampler::kErrt && !cache_.empty();
  s.n_obstacles = static_cast<int>(cx_.size() + rx0_.size());
  s.informed = std::isfinite(max_len_m);
  s.max_len_m = max_len_m;
  s.mid = 0.5 * (start + goal);
  const double focal = 0.5 * (goal - start).norm();
  s.axis = focal > 1e-12 ? Vec2((goal - start) / (2.0 * focal)) : Vec2(1.0, 0.0);
  s.semi_major = 0.5 * max_len_m;
  s.semi_minor =
      s.informed ? std::sqrt(std::max(0.0, s.semi_major * s.semi_major - focal * focal)) : 0.0;
  s.sample_ellipse =
      s.informed && kPi * s.semi_major * s.semi_minor < (bx1_ - bx0_) * (by1_ - by0_);
  // A tree that has added no node for a while is boxed in (or, when informed, has no room left
  // for a better path): give up and let the next tree, differently sampled, try.
  s.max_idle = s.informed ? cfg_.max_idle_attempts_informed : cfg_.max_idle_attempts;
  s.attempts = sampler == Sampler::kErrt ? cfg_.max_extend_attempts : cfg_.retry_extend_attempts;
  return s;
}

void PathPlanner::start_tree(const Vec2& root) {
  nx_.clear();
  ny_.clear();
  parent_.clear();
  cost_.clear();
  grid_on_ = false;
  push_node(root, 0.0, -1);
}

void PathPlanner::push_node(const Vec2& p, double cost, int parent) {
  nx_.push_back(p.x());
  ny_.push_back(p.y());
  cost_.push_back(cost);
  parent_.push_back(parent);
}

Vec2 PathPlanner::sample_target(const TreeSampling& s, const Vec2& goal, bool& connect) {
  // The order of the draws is the seeded sequence: a draw moved or added changes every plan.
  const double r = rng_.uniform();
  connect = false;
  if (r < cfg_.p_goal) return goal;
  if (s.cache && r < cfg_.p_goal + cfg_.p_waypoint)
    return cache_[ix(rng_.uniform_int(0, static_cast<int>(cache_.size()) - 1))];
  if (s.sampler == Sampler::kBoundary && !gaps_.empty() && rng_.bernoulli(cfg_.p_gap)) {
    connect = true;  // a gap is worth reaching in one go when the nearest node sees it
    return gaps_[ix(rng_.uniform_int(0, static_cast<int>(gaps_.size()) - 1))];
  }
  if (s.sampler == Sampler::kBoundary && s.n_obstacles > 0 && rng_.bernoulli(cfg_.p_boundary))
    return sample_near_obstacle(s.n_obstacles);
  if (s.sample_ellipse) {
    const double rho = std::sqrt(rng_.uniform());
    const double phi = rng_.uniform(-kPi, kPi);
    return s.mid + (s.semi_major * rho * std::cos(phi)) * s.axis +
           (s.semi_minor * rho * std::sin(phi)) * perp(s.axis);
  }
  const double x = rng_.uniform(bx0_, bx1_);
  return {x, rng_.uniform(by0_, by1_)};
}

Vec2 PathPlanner::sample_near_obstacle(int n_obstacles) {
  // Just outside a random obstacle: shortest paths run along obstacle boundaries and through the
  // gaps between them, which uniform samples rarely hit.
  const std::size_t k = ix(rng_.uniform_int(0, n_obstacles - 1));
  const double out = rng_.uniform(0.0, cfg_.boundary_offset_steps * cfg_.step_m);
  if (k < cx_.size()) {
    return Vec2(cx_[k], cy_[k]) + (std::sqrt(cr2_[k]) + out) * unit_vector(rng_.uniform(-kPi, kPi));
  }
  // A rectangle: a point of its perimeter grown by `out` (square corners), by arc length.
  const std::size_t j = k - cx_.size();
  const double o = out + rg_;
  const double w = rx1_[j] - rx0_[j] + 2.0 * o, h = ry1_[j] - ry0_[j] + 2.0 * o;
  double u = rng_.uniform(0.0, 2.0 * (w + h));
  const double x0 = rx0_[j] - o, y0 = ry0_[j] - o;
  if (u < w) return {x0 + u, y0};
  if ((u -= w) < h) return {x0 + w, y0 + u};
  if ((u -= h) < w) return {x0 + w - u, y0 + h};
  return {x0, y0 + h - (u - w)};
}

PathPlanner::Extension PathPlanner::extend(const TreeSampling& s, const Vec2& target, bool connect,
                                           const Vec2& goal, TreeEnd& end) {
  const double step = cfg_.step_m;
  double near_d2 = 0.0;
  const std::size_t near = nearest(target, near_d2);
  if (near_d2 < 1e-18) return Extension::kAtTarget;
  const Vec2 from(nx_[near], ny_[near]);
  const double dist = std::sqrt(near_d2);
  Vec2 next = dist <= step ? target : Vec2(from + (target - from) * (step / dist));
  if (connect && dist > step && segment_free(from, target)) {
    next = target;
  } else if (!segment_free(from, next)) {
    return Extension::kBlocked;
  }
  // With a bound, a node must leave room for a shorter path by its cost so far (along the
  // tree) plus the straight rest: later trees then look only for a better way.
  const double cost = cost_[near] + (next - from).norm();
  if (s.informed && cost + (next - goal).norm() >= s.max_len_m) return Extension::kBlocked;
  push_node(next, cost, static_cast<int>(near));
  grid_add(nx_.size() - 1);
  const int idx = static_cast<int>(nx_.size()) - 1;
  const double d2 = (next - goal).squaredNorm();
  if (d2 < end.d2) end = {idx, d2};
  // Greedy connection: a node that sees the goal ends the search (the smoothing straightens
  // what the tree found; waiting for a node to land near the goal only costs time). The goal
  // node ends the tree, so it needs no grid cell.
  if (d2 < 1e-18 || segment_free(next, goal)) {
    if (d2 >= 1e-18) push_node(goal, cost + std::sqrt(d2), idx);
    end.index = static_cast<int>(nx_.size()) - 1;
    return Extension::kReachedGoal;
  }
  return Extension::kAdded;
}

bool PathPlanner::run_errt(const Vec2& start, const Vec2& goal, Sampler sampler, double max_len_m,
                           int& nodes) {
  start_tree(start);
  const TreeSampling s = tree_sampling(start, goal, sampler, max_len_m);
  TreeEnd end{0, (start - goal).squaredNorm()};
  bool found = false;
  int idle = 0;
  for (int attempt = 0; attempt < s.attempts; ++attempt) {
    bool connect = false;
    const Vec2 target = sample_target(s, goal, connect);
    const Extension e = extend(s, target, connect, goal, end);
    if (e == Extension::kAtTarget) continue;  // neither progress nor a failed try
    if (e == Extension::kBlocked) {
      if (++idle >= s.max_idle) break;
      continue;
    }
    idle = 0;
    if (e == Extension::kReachedGoal) {
      found = true;
      break;
    }
    if (static_cast<int>(nx_.size()) >= cfg_.max_nodes) break;
  }
  nodes += static_cast<int>(nx_.size());
  raw_.clear();
  for (int i = end.index; i >= 0; i = parent_[ix(i)]) raw_.emplace_back(nx_[ix(i)], ny_[ix(i)]);
  std::reverse(raw_.begin(), raw_.end());
  return found;
}

void PathPlanner::shortcut(std::vector<Vec2>& path) {
  if (path.size() <= 2) return;
  work_.clear();
  work_.push_back(path.front());
  std::size_t i = 0;
  const std::size_t last = path.size() - 1;
  while (i < last) {
    std::size_t j = last;
    while (j > i + 1 && !segment_free(path[i], path[j])) --j;
    work_.push_back(path[j]);
    i = j;
  }
  path.swap(work_);
}

void PathPlanner::smooth(std::vector<Vec2>& path) {
  shortcut(path);
  for (int pass = 0; pass < cfg_.smoothing_passes && path.size() > 2; ++pass) {
    // Cut each corner v (between a and b) by the largest fraction t with the segment
    // v + t(a - v) -> v + t(b - v) free; a -> v and v -> b are free, so the rest stays free.
    work_.clear();
    work_.push_back(path.front());
    for (std::size_t i = 1; i + 1 < path.size(); ++i) {
      const Vec2 a = work_.back(), v = path[i], b = path[i + 1];
      if (segment_free(a, b)) continue;  // the corner is not needed any more
      double lo = 0.0, hi = 1.0;
      for (int k = 0; k < kCutBisections; ++k) {
        const double t = 0.5 * (lo + hi);
        if (segment_free(v + t * (a - v), v + t * (b - v))) {
          lo = t;
        } else {
          hi = t;
        }
      }
      if (lo > 0.0) {
        work_.push_back(v + lo * (a - v));
        work_.push_back(v + lo * (b - v));
      } else {
        work_.push_back(v);
      }
    }
    work_.push_back(path.back());
    path.swap(work_);
    shortcut(path);
  }
}

std::size_t PathPlanner::furthest_seen(const Vec2& start, const std::vector<Vec2>& path,
                                       const Vec2& last) const {
  const std::size_t n = path.size();
  std::size_t j = n - 1;
  while (j >= 1 && !segment_free(start, j == n - 1 ? last : path[j])) --j;
  return j;
}

bool PathPlanner::resume_into_tmp(const Vec2& start, const std::vector<Vec2>& path,
                                  std::size_t from, const Vec2& last) {
  const std::size_t n = path.size();
  const auto point = [&](std::size_t k) { return k == n - 1 ? last : path[k]; };
  tmp_.clear();
  tmp_.push_back(start);
  for (std::size_t k = from; k < n; ++k) {
    if (k > from && !segment_free(point(k - 1), point(k))) return false;
    tmp_.push_back(point(k));
  }
  return true;
}

bool PathPlanner::try_reuse(const Vec2& start, const Vec2& goal) {
  const std::size_t n = previous_path_.size();
  if (n < 2 || (goal - previous_goal_m_).norm() > cfg_.reuse_goal_tolerance_m) return false;
  const auto point = [&](std::size_t j) { return j == n - 1 ? goal : previous_path_[j]; };
  // The furthest waypoint the robot sees from where it is now: the ones before it are passed.
  const std::size_t j = furthest_seen(start, previous_path_, goal);
  if (j == 0) return false;
  // Following a path makes what is left of it shorter; it may grow only by how far the robot is
  // off it and how far the goal moved. More than that is not the path the robot is on.
  double len = (point(j) - start).norm();
  for (std::size_t k = j + 1; k < n; ++k) len += (point(k) - point(k - 1)).norm();
  const double allowed = path_length(previous_path_) + (start - previous_path_.front()).norm() +
                         (goal - previous_goal_m_).norm() + 1e-9;
  if (len > allowed) return false;
  return resume_into_tmp(start, previous_path_, j, goal);
}

void PathPlanner::add_to_cache(const std::vector<Vec2>& path) {
  const std::size_t cap = static_cast<std::size_t>(cfg_.waypoint_cache_size);
  if (cap == 0) return;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (cache_.size() < cap) {
      cache_.push_back(path[i]);
    } else {
      cache_[ix(rng_.uniform_int(0, static_cast<int>(cap) - 1))] = path[i];
    }
  }
}

PlanResult PathPlanner::plan(const PlanRequest& req) {
  PlanResult out;
  plan(req, out);
  return out;
}

void PathPlanner::plan(const PlanRequest& req, PlanResult& out) {
  out.waypoints.clear();
  // The chosen path, the start and its escape point: once per result, never again.
  out.waypoints.reserve(path_capacity() + 2);
  out.found = false;
  out.status = PlanStatus::kStopped;
  out.start_in_obstacle = false;
  out.goal_moved = false;
  out.goal_m = req.goal_m;
  out.length_m = 0.0;
  out.nodes = 0;
  const Vec2 start = req.start_m;
  if (!finite(start)) return;  // nowhere to stop at: no waypoints
  out.waypoints.push_back(start);
  if (!finite(req.goal_m) || !finite(req.bounds.min) || !finite(req.bounds.max) ||
      !std::isfinite(req.robot_radius_m)) {
    previous_path_.clear();
    return;
  }
  build_obstacles(req);
  if (!(bx0_ <= bx1_ && by0_ <= by1_)) {
    previous_path_.clear();
    return;
  }
  Vec2 from = start;
  if (!point_free(start)) {
    from = nearest_free_point(start);
    out.start_in_obstacle = true;
    out.waypoints.push_back(from);
  }
  Vec2 goal = req.goal_m;
  if (!point_free(goal)) {
    goal = nearest_free_point(goal);
    out.goal_moved = true;
  }
  out.goal_m = goal;

  const std::vector<Vec2>* chosen = choose_path(from, goal, out);
  if (out.found) {
    previous_path_.assign(chosen->begin(), chosen->end());
    previous_goal_m_ = goal;
  } else {
    previous_path_.clear();
  }
  if (chosen != nullptr) {
    for (std::size_t i = 1; i < chosen->size(); ++i) {
      if (((*chosen)[i] - out.waypoints.back()).squaredNorm() > 1e-18)
        out.waypoints.push_back((*chosen)[i]);
    }
  }
  out.length_m = path_length(out.waypoints);
}

const std::vector<Vec2>* PathPlanner::choose_path(const Vec2& from, const Vec2& goal,
                                                  PlanResult& out) {
  if (segment_free(from, goal)) {
    tmp_.clear();
    tmp_.push_back(from);
    tmp_.push_back(goal);
    out.status = PlanStatus::kStraight;
    out.found = true;
    frames_since_plan_ = 0;
    return &tmp_;
  }
  const bool reused = cfg_.reuse_previous_path && try_reuse(from, goal);
  ++frames_since_plan_;
  const bool refresh =
      cfg_.refresh_period_frames > 0 && frames_since_plan_ >= cfg_.refresh_period_frames;
  if (reused && !refresh) {
    out.status = PlanStatus::kReused;
    out.found = true;
    return &tmp_;
  }
  frames_since_plan_ = 0;
  return plan_new_path(from, goal, reused, out);
}

const std::vector<Vec2>* PathPlanner::plan_new_path(const Vec2& from, const Vec2& goal, bool reused,
                                                    PlanResult& out) {
  // A goal that stayed unreachable: no tree until failed_goal_replan_frames have passed.
  const double moved_m = (goal - failed_goal_m_).norm();
  const bool failed_before = has_failed_goal_ && moved_m <= cfg_.reuse_goal_tolerance_m;
  if (has_failed_goal_ && moved_m <= cfg_.failed_goal_hold_m &&
      ++frames_since_failure_ < cfg_.failed_goal_replan_frames) {
    if (reused) {  // a path that still reaches the goal from here (it may have moved)
      out.found = true;
      out.status = PlanStatus::kReused;
      return &tmp_;
    }
    if (try_follow_partial(from)) {
      out.status = PlanStatus::kPartial;
      return &tmp_;
    }
    return nullptr;
  }
  frames_since_failure_ = 0;
  int nodes = 0;
  bool found = run_errt(from, goal, Sampler::kErrt, kNoLimit, nodes);
  best_.assign(raw_.begin(), raw_.end());
  if (found) add_to_cache(raw_);
  smooth(best_);
  double best_len = path_length(best_);
  gaps_.clear();
  gaps_ready_ = false;
  // No path: try again with samples along the obstacles (narrow gaps), unless the last frame
  // already failed toward this goal (an unreachable goal must not cost this every frame).
  if (!found && !failed_before) found = retry_after_failure(from, goal, nodes, best_len);
  if (found) retry_for_quality(from, goal, nodes, best_len);
  has_failed_goal_ = !found;
  failed_goal_m_ = goal;
  out.nodes = nodes;
  if (found) {
    out.found = true;
    out.status = PlanStatus::kPlanned;
    if (reused && path_length(tmp_) * (1.0 - cfg_.switch_gain) <= best_len) {
      out.status = PlanStatus::kReused;
      return &tmp_;
    }
    return &best_;
  }
  if (reused) {
    out.found = true;
    out.status = PlanStatus::kReused;
    return &tmp_;
  }
  partial_path_.clear();
  if (best_.size() >= 2 && (best_.back() - from).squaredNorm() > 1e-12) {
    partial_path_.assign(best_.begin(), best_.end());
    out.status = PlanStatus::kPartial;
    return &best_;
  }
  return nullptr;
}

bool PathPlanner::try_follow_partial(const Vec2& start) {
  if (partial_path_.size() < 2) return false;
  // As try_reuse: from the furthest waypoint seen from here, every segment still free.
  const std::size_t j = furthest_seen(start, partial_path_, partial_path_.back());
  return j > 0 && resume_into_tmp(start, partial_path_, j, partial_path_.back());
}

void PathPlanner::ensure_gaps() {
  if (!gaps_ready_) find_gaps();
  gaps_ready_ = true;
}

bool PathPlanner::retry_after_failure(const Vec2& from, const Vec2& goal, int& nodes,
                                      double& best_len) {
  for (int k = 0; k < cfg_.failure_retries; ++k) {
    ensure_gaps();
    if (!run_errt(from, goal, Sampler::kBoundary, kNoLimit, nodes)) continue;
    add_to_cache(raw_);
    best_.swap(raw_);
    smooth(best_);
    best_len = path_length(best_);
    return true;
  }
  return false;
}

void PathPlanner::retry_for_quality(const Vec2& from, const Vec2& goal, int& nodes,
                                    double& best_len) {
  // A path within quality_ratio of a lower bound of the shortest is good enough; a longer one
  // may have gone around the wrong side of something.
  const double bound = cfg_.quality_ratio * length_lower_bound(from, goal);
  for (int k = 0; k < cfg_.quality_retries && best_len > bound; ++k) {
    ensure_gaps();
    // Every other tree grows from the goal: it finds the gaps near the goal that a tree from the
    // start reaches last.
    const bool reverse = k % 2 == 0;
    if (!run_errt(reverse ? goal : from, reverse ? from : goal, Sampler::kBoundary, best_len,
                  nodes))
      continue;
    if (reverse) std::reverse(raw_.begin(), raw_.end());
    add_to_cache(raw_);
    smooth(raw_);
    const double len = path_length(raw_);
    if (len < best_len) {
      best_.swap(raw_);
      best_len = len;
    }
  }
}

}  // namespace playmaker::nav
