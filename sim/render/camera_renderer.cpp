#include "playmaker/sim_render/camera_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace playmaker::sim {

namespace {

// Row-major pixel (x, y) of a w-pixel-wide image, as an index (x, y, w >= 0: the loops stay in
// the image).
inline std::size_t pixel_index(int x, int y, int w) {
  return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
}

// The standard 2010 pattern (ssl-protocols.md §4): dot centres in the robot frame and, per id,
// which of FL, FR, BL, BR are pink. Kept here as well as in vision so that sim depends on core
// only; the vision tests check that the two agree by reading every id back.
constexpr std::array<std::array<double, 2>, 4> kDotOffsetsM{
    {{0.035, 0.054772}, {0.035, -0.054772}, {-0.054772, 0.035}, {-0.054772, -0.035}}};
constexpr std::array<std::array<bool, 4>, 16> kPink{{
    {1, 1, 0, 1},
    {0, 1, 0, 1},
    {0, 0, 0, 1},
    {1, 0, 0, 1},
    {1, 1, 1, 0},
    {0, 1, 1, 0},
    {0, 0, 1, 0},
    {1, 0, 1, 0},
    {0, 0, 0, 0},
    {1, 1, 1, 1},
    {1, 1, 0, 0},
    {0, 0, 1, 1},
    {0, 1, 0, 0},
    {0, 1, 1, 1},
    {1, 0, 0, 0},
    {1, 0, 1, 1},
}};
constexpr double kCenterDotRadiusM = 0.025;
constexpr double kIdDotRadiusM = 0.020;
constexpr int kNoiseTableSize = 1 << 16;

Bgr read_bgr(config::Node& n, std::string_view key, Bgr value) {
  std::vector<int> v;
  n.get(key, v);
  if (v.empty()) return value;
  if (v.size() != 3 || std::any_of(v.begin(), v.end(), [](int c) { return c < 0 || c > 255; }))
    throw n.error(key, "expected [b, g, r] with each 0..255");
  return {static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1]),
          static_cast<std::uint8_t>(v[2])};
}

// The pixel box that holds the projection of a vertical cylinder (or a sphere's bounding one).
bool pixel_box(const CameraCalibration& cam, const Vec2& c, double radius_m, double z0_m,
               double z1_m, int* x0, int* y0, int* x1, int* y1) {
  double lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
  for (int k = 0; k < 16; ++k) {
    const double a = k * kPi / 8.0;
    for (const double z : {z0_m, z1_m}) {
      const auto p =
          cam.project({c.x() + radius_m * std::cos(a), c.y() + radius_m * std::sin(a), z});
      if (!p) return false;
      lo_x = std::min(lo_x, p->x()), hi_x = std::max(hi_x, p->x());
      lo_y = std::min(lo_y, p->y()), hi_y = std::max(hi_y, p->y());
    }
  }
  *x0 = std::max(0, static_cast<int>(std::floor(lo_x)) - 3);
  *y0 = std::max(0, static_cast<int>(std::floor(lo_y)) - 3);
  *x1 = std::min(cam.image_width_px - 1, static_cast<int>(std::ceil(hi_x)) + 3);
  *y1 = std::min(cam.image_height_px - 1, static_cast<int>(std::ceil(hi_y)) + 3);
  return *x0 <= *x1 && *y0 <= *y1;
}

void put(cv::Mat& out, int x, int y, const Bgr& c) {
  auto* px = out.ptr<std::uint8_t>(y) + 3 * x;
  px[0] = c.b, px[1] = c.g, px[2] = c.r;
}

}  // namespace

void read(config::Node& n, RenderConfig& c) {
  c.field = read_bgr(n, "field_bgr", c.field);
  c.line = read_bgr(n, "line_bgr", c.line);
  c.floor = read_bgr(n, "floor_bgr", c.floor);
  c.wall = read_bgr(n, "wall_bgr", c.wall);
  c.robot_top = read_bgr(n, "robot_top_bgr", c.robot_top);
  c.robot_side = read_bgr(n, "robot_side_bgr", c.robot_side);
  c.ball = read_bgr(n, "ball_bgr", c.ball);
  c.blue = read_bgr(n, "blue_bgr", c.blue);
  c.yellow = read_bgr(n, "yellow_bgr", c.yellow);
  c.pink = read_bgr(n, "pink_bgr", c.pink);
  c.green = read_bgr(n, "green_bgr", c.green);
  n.get("noise_sigma", c.noise_sigma, 0.0, 100.0);
  n.get("light_gain_left", c.light_gain_left, 0.0, 4.0);
  n.get("light_gain_right", c.light_gain_right, 0.0, 4.0);
  n.get("vignette", c.vignette, 0.0, 1.0);
  n.get("robot_radius_m", c.robot_radius_m, 0.03, 0.2);
  n.get("robot_front_m", c.robot_front_m, 0.0, 0.2);
  n.get("robot_height_m", c.robot_height_m, 0.0, 0.5);
  n.get("ball_radius_m", c.ball_radius_m, 0.005, 0.2);
  n.finish();
}

CameraRenderer::CameraRenderer(CameraCalibration camera, FieldGeometry field, RenderConfig config)
    : camera_(std::move(camera)), field_(std::move(field)), config_(config) {
  const int w = camera_.image_width_px, h = camera_.image_height_px;
  origin_m_ = camera_.pose.position_m();
  rays_.resize(pixel_index(0, h, w));
  gain_.resize(rays_.size());
  background_.create(h, w, CV_8UC3);
  const double cx = 0.5 * (w - 1), cy = 0.5 * (h - 1);
  const double r2_max = cx * cx + cy * cy;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = pixel_index(x, y, w);
      const Vec3 d = camera_.ray_vision({static_cast<double>(x), static_cast<double>(y)});
      rays_[i] = {static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z())};
      const double gx =
          config_.light_gain_left +
          (config_.light_gain_right - config_.light_gain_left) * x / std::max(1, w - 1);
      const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / r2_max;
      gain_[i] = static_cast<float>(gx * (1.0 - config_.vignette * r2));
      Bgr c = config_.floor;
      if (d.z() < -1e-9) {
        const double t = -origin_m_.z() / d.z();
        c = field_color(origin_m_.x() + t * d.x(), origin_m_.y() + t * d.y());
      }
      auto* px = background_.ptr<std::uint8_t>(y) + 3 * x;
      px[0] = c.b, px[1] = c.g, px[2] = c.r;
    }
  }
  Rng table_rng(0x5eed'ca3e'4a11'0001ULL);
  noise_.resize(kNoiseTableSize);
  for (float& v : noise_) v = static_cast<float>(table_rng.gaussian(config_.noise_sigma));
}

Bgr CameraRenderer::field_color(double x, double y) const {
  const FieldGeometry& f = field_;
  const double hl = f.half_length_m(), hw = f.half_width_m(), lw = 0.5 * f.line_width_m;
  const double ax = std::abs(x), ay = std::abs(y);
  // Goals: the box behind each goal line, its walls dark.
  if (ax > hl && ay <= 0.5 * f.goal_width_m + f.goal_wall_thickness_m &&
      ax <= hl + f.goal_depth_m + f.goal_wall_thickness_m) {
    if (ay > 0.5 * f.goal_width_m || ax > hl + f.goal_depth_m) return config_.wall;
    return config_.field;
  }
  const Rect walled = f.walled_area();
  if (!walled.contains({x, y})) return config_.floor;
  // Lines, centred on their nominal positions.
  const bool on_boundary =
      (std::abs(ax - hl) <= lw && ay <= hw + lw) || (std::abs(ay - hw) <= lw && ax <= hl + lw);
  const bool on_halfway = std::abs(x) <= lw && ay <= hw;
  const double r = std::hypot(x, y);
  const bool on_circle = std::abs(r - f.center_circle_radius_m) <= lw;
  const double dd = f.defense_depth_m, dw = 0.5 * f.defense_width_m;
  const bool on_defense = (std::abs(ax - (hl - dd)) <= lw && ay <= dw + lw) ||
                          (std::abs(ay - dw) <= lw && ax >= hl - dd - lw && ax <= hl);
  if (on_boundary || on_halfway || on_circle || on_defense) return config_.line;
  return config_.field;
}

cv::Mat CameraRenderer::render(const RenderScene& scene, Rng& rng) const {
  cv::Mat out;
  render_into(scene, rng, out);
  return out;
}

// One robot: its top (the pattern) and its round side, where they are nearer than `depth`.
void CameraRenderer::draw_robot(const SceneRobot& robot, cv::Mat& out,
                                std::vector<float>& depth) const {
  const int w = camera_.image_width_px;
  const double ox = origin_m_.x(), oy = origin_m_.y(), oz = origin_m_.z();
  const double rr = config_.robot_radius_m, rh = config_.robot_height_m;
  int x0, y0, x1, y1;
  if (!pixel_box(camera_, robot.pose.pos_m, rr, 0.0, rh, &x0, &y0, &x1, &y1)) return;
  const double c = std::cos(robot.pose.theta_rad), s = std::sin(robot.pose.theta_rad);
  const double px0 = robot.pose.pos_m.x(), py0 = robot.pose.pos_m.y();
  const auto& pink = kPink[static_cast<std::size_t>(std::clamp(robot.id, 0, 15))];
  const Bgr team = robot.team == TeamColor::kBlue ? config_.blue : config_.yellow;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const std::size_t i = pixel_index(x, y, w);
      const Ray& d = rays_[i];
      double best_t = depth[i];
      const Bgr* color = nullptr;
      Bgr top;
      // The top plane.
      if (d.dz < 0.0f) {
        const double t = (rh - oz) / d.dz;
        if (t > 0.0 && t < best_t) {
          const double qx = ox + t * d.dx - px0, qy = oy + t * d.dy - py0;
          const double lx = c * qx + s * qy, ly = -s * qx + c * qy;  // robot frame
          if (lx * lx + ly * ly <= rr * rr && lx <= config_.robot_front_m) {
            top = config_.robot_top;
            if (lx * lx + ly * ly <= kCenterDotRadiusM * kCenterDotRadiusM) {
              top = team;
            } else {
              for (std::size_t k = 0; k < 4; ++k) {
                const double ex = lx - kDotOffsetsM[k][0], ey = ly - kDotOffsetsM[k][1];
                if (ex * ex + ey * ey <= kIdDotRadiusM * kIdDotRadiusM) {
                  top = pink[k] ? config_.pink : config_.green;
                  break;
                }
              }
            }
            best_t = t;
            color = &top;
          }
        }
      }
      // The round side (the camera sees it away from the image centre).
      const double ex = ox - px0, ey = oy - py0;
      const double a = double(d.dx) * d.dx + double(d.dy) * d.dy;
      const double b = 2.0 * (ex * d.dx + ey * d.dy);
      const double cc = ex * ex + ey * ey - rr * rr;
      const double disc = b * b - 4.0 * a * cc;
      if (a > 1e-12 && disc >= 0.0) {
        const double t = (-b - std::sqrt(disc)) / (2.0 * a);
        const double z = oz + t * d.dz;
        if (t > 0.0 && t < best_t && z >= 0.0 && z <= rh) {
          const double qx = ex + t * d.dx, qy = ey + t * d.dy;
          if (c * qx + s * qy <= config_.robot_front_m) {
            best_t = t;
            color = &config_.robot_side;
          }
        }
      }
      if (color != nullptr) {
        depth[i] = static_cast<float>(best_t);
        put(out, x, y, *color);
      }
    }
  }
}

// One ball, lightly shaded, where it is nearer than `depth`.
void CameraRenderer::draw_ball(const SceneBall& ball, cv::Mat& out,
                               std::vector<float>& depth) const {
  const int w = camera_.image_width_px;
  const double ox = origin_m_.x(), oy = origin_m_.y(), oz = origin_m_.z();
  const double br = config_.ball_radius_m;
  const double bz = ball.height_m + br;
  int x0, y0, x1, y1;
  if (!pixel_box(camera_, ball.pos_m, br, bz - br, bz + br, &x0, &y0, &x1, &y1)) return;
  const double ex = ox - ball.pos_m.x(), ey = oy - ball.pos_m.y(), ez = oz - bz;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const std::size_t i = pixel_index(x, y, w);
      const Ray& d = rays_[i];
      const double b = ex * d.dx + ey * d.dy + ez * d.dz;  // rays are unit
      const double cc = ex * ex + ey * ey + ez * ez - br * br;
      const double disc = b * b - cc;
      if (disc < 0.0) continue;
      const double t = -b - std::sqrt(disc);
      if (t <= 0.0 || t >= depth[i]) continue;
      // A little shading: the top faces the hall lights.
      const double nz = (ez + t * d.dz) / br;
      const double shade = 0.85 + 0.15 * std::clamp(nz, 0.0, 1.0);
      const Bgr c{static_cast<std::uint8_t>(config_.ball.b * shade),
                  static_cast<std::uint8_t>(config_.ball.g * shade),
                  static_cast<std::uint8_t>(config_.ball.r * shade)};
      depth[i] = static_cast<float>(t);
      put(out, x, y, c);
    }
  }
}

// Lighting (the gain per pixel) and sensor noise over the whole image.
void CameraRenderer::light_and_noise(cv::Mat& out, Rng& rng) const {
  const int w = camera_.image_width_px, h = camera_.image_height_px;
  const int row_values = 3 * w;
  for (int y = 0; y < h; ++y) {
    std::uint8_t* p = out.ptr<std::uint8_t>(y);
    const float* g = gain_.data() + pixel_index(0, y, w);
    const float* n = noise_.data();
    if (config_.noise_sigma > 0.0 && row_values < kNoiseTableSize)
      n += rng.uniform_int(0, kNoiseTableSize - row_values);
    const bool noisy = config_.noise_sigma > 0.0 && row_values < kNoiseTableSize;
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < 3; ++k) {
        float v = p[3 * x + k] * g[x];
        if (noisy) v += n[3 * x + k];
        p[3 * x + k] = static_cast<std::uint8_t>(std::clamp(v + 0.5f, 0.0f, 255.0f));
      }
    }
  }
}

void CameraRenderer::render_into(const RenderScene& scene, Rng& rng, cv::Mat& out) const {
  const int w = camera_.image_width_px, h = camera_.image_height_px;
  background_.copyTo(out);
  std::vector<float> depth(pixel_index(0, h, w), std::numeric_limits<float>::infinity());
  for (const SceneRobot& robot : scene.robots) draw_robot(robot, out, depth);
  for (const SceneBall& ball : scene.balls) draw_ball(ball, out, depth);
  light_and_noise(out, rng);
}

}  // namespace playmaker::sim
