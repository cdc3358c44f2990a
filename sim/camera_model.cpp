#include "playmaker/sim/camera_model.h"

#include <cmath>

namespace playmaker::sim {

CameraModel::CameraModel(const CameraConfig& config, const FieldGeometry& field,
                         const RobotModel& robot, double ball_radius_m, Rng rng)
    : config_(config), field_(field), robot_(robot), ball_radius_m_(ball_radius_m), rng_(rng) {}

Vec2 CameraModel::ground_point(int camera) const {
  if (config_.count == 1) return {0.0, 0.0};
  const double x = 0.5 * field_.half_length_m();
  return {camera == 0 ? -x : x, 0.0};
}

bool CameraModel::in_view(int camera, const Vec2& p_m) const {
  if (config_.count == 1) return true;
  return camera == 0 ? p_m.x() <= config_.overlap_m : p_m.x() >= -config_.overlap_m;
}

bool CameraModel::occluded(int camera, const Vec2& ball_m, double ball_height_m,
                           const std::vector<RobotTruth>& robots) const {
  // The ray from the camera (height h) to the ball's centre (height r) crosses the robots' top
  // plane (height hr) at `top`; between `top` and the ball it is below the robots' height, so it
  // is blocked exactly when that part of its ground track meets a robot's disc.
  const Vec2 cam = ground_point(camera);
  const double h = config_.height_m;
  const double hr = robot_.height_m;
  const double zb = ball_radius_m_ + ball_height_m;
  if (h <= hr || zb >= hr) return false;
  const Vec2 top = cam + (ball_m - cam) * ((h - hr) / (h - zb));
  const Segment ray{top, ball_m};
  const double reach = (ball_m - top).norm() + robot_.radius_m;
  for (const RobotTruth& r : robots) {
    if ((r.pose.pos_m - ball_m).squaredNorm() > reach * reach) continue;
    if (touches(ray, Circle{r.pose.pos_m, robot_.radius_m})) return true;
  }
  return false;
}

void CameraModel::observe(const TruthState& truth) {
  // A small tolerance so that a 60 Hz camera fires on every 1/60 s frame despite rounding.
  constexpr double kEpsilon_s = 1e-9;
  if (truth.t_s + kEpsilon_s < next_capture_s_) return;
  const double period_s = 1.0 / config_.rate_hz;
  // On the camera's own clock from its first picture; when the caller's frames are slower than
  // the camera, it takes one picture per call.
  next_capture_s_ = frame_number_ == 0 ? truth.t_s + period_s : next_capture_s_ + period_s;
  if (next_capture_s_ <= truth.t_s) next_capture_s_ = truth.t_s + period_s;
  for (int camera = 0; camera < config_.count; ++camera) queue_.push_back(capture(camera, truth));
  ++frame_number_;
}

DetectionFrame CameraModel::capture(int camera, const TruthState& truth) {
  DetectionFrame f;
  f.camera_id = camera;
  f.frame_number = frame_number_;
  f.t_capture_s = truth.t_s;
  f.t_sent_s = truth.t_s + config_.latency_s;
  // Random numbers are drawn in the same order whatever is seen, so that a change of one object's
  // visibility does not shift every other object's noise.
  const double bx = rng_.gaussian(config_.ball_pos_sigma_m);
  const double by = rng_.gaussian(config_.ball_pos_sigma_m);
  const bool ball_missed = rng_.bernoulli(config_.ball_miss_probability);
  const double height_m = truth.ball.height_m;
  if (!ball_missed && in_view(camera, truth.ball.pos_m) &&
      !(config_.occlusion && occluded(camera, truth.ball.pos_m, height_m, truth.robots))) {
    BallDetection b;
    b.pos_m = truth.ball.pos_m + Vec2(bx, by);
    // SSL-Vision places every ball on the floor (at its radius): one in the air is seen where
    // the camera's ray through it meets that plane, farther from the camera.
    if (height_m > 0.0 && config_.height_m > ball_radius_m_ + height_m) {
      const Vec2 cam = ground_point(camera);
      b.pos_m = cam + (b.pos_m - cam) * ((config_.height_m - ball_radius_m_) /
                                         (config_.height_m - ball_radius_m_ - height_m));
    }
    f.balls.push_back(b);
  }
  for (const RobotTruth& r : truth.robots) {
    const double x = rng_.gaussian(config_.robot_pos_sigma_m);
    const double y = rng_.gaussian(config_.robot_pos_sigma_m);
    const double th = rng_.gaussian(config_.robot_heading_sigma_rad);
    const bool missed = rng_.bernoulli(config_.robot_miss_probability);
    if (missed || !in_view(camera, r.pose.pos_m)) continue;
    RobotDetection d;
    d.id = r.id;
    d.pos_m = r.pose.pos_m + Vec2(x, y);
    d.orientation_rad = wrap_angle(r.pose.theta_rad + th);
    (r.team == TeamColor::kBlue ? f.robots_blue : f.robots_yellow).push_back(d);
  }
  return f;
}

std::vector<DetectionFrame> CameraModel::take(double now_s) {
  constexpr double kEpsilon_s = 1e-9;
  std::vector<DetectionFrame> out;
  while (!queue_.empty() && queue_.front().t_sent_s <= now_s + kEpsilon_s) {
    out.push_back(std::move(queue_.front()));
    queue_.pop_front();
  }
  return out;
}

}  // namespace playmaker::sim
