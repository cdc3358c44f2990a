#include "playmaker/vision/ssl_vision_codec.h"

#include <Eigen/Geometry>
#include <cmath>

#include "ssl_vision_wrapper.pb.h"

namespace playmaker::vision {

namespace {

constexpr double kMmToM = 1e-3;
constexpr double kMToMm = 1e3;

bool finite_within(double v, double limit) {
  return std::isfinite(v) && std::abs(v) <= limit;
}

template <typename Robots>
bool read_robots(const Robots& in, std::vector<RobotDetection>& out, double limit_m, int max) {
  if (in.size() > max) return false;
  for (const auto& r : in) {
    // Pattern ids are 0..15. Checked on the wire's uint32: cast first, 2^31 and up would read
    // negative and pass for "no id".
    if (r.has_robot_id() && r.robot_id() > 15) return false;
    RobotDetection d;
    d.pos_m = {r.x() * kMmToM, r.y() * kMmToM};
    d.orientation_rad = r.has_orientation() ? r.orientation() : 0.0;
    d.confidence = r.confidence();
    d.pixel = {r.pixel_x(), r.pixel_y()};
    d.id = r.has_robot_id() ? static_cast<int>(r.robot_id()) : -1;
    if (!finite_within(d.pos_m.x(), limit_m) || !finite_within(d.pos_m.y(), limit_m) ||
        !std::isfinite(d.orientation_rad) || !std::isfinite(d.confidence) ||
        !std::isfinite(d.pixel.x()) || !std::isfinite(d.pixel.y()))
      return false;
    d.orientation_rad = wrap_angle(d.orientation_rad);
    d.confidence = std::clamp(d.confidence, 0.0, 1.0);
    out.push_back(d);
  }
  return true;
}

// One detection frame; nullopt when anything in it is out of range or not finite (the frame is
// dropped whole: a half-read frame would be tracked as robots that vanished).
std::optional<DetectionFrame> read_detection(const ssl::SSL_DetectionFrame& d,
                                             const SslVisionDecoderConfig& config) {
  const double limit = config.max_abs_coordinate_m;
  DetectionFrame f;
  f.camera_id = static_cast<int>(std::min<std::uint32_t>(d.camera_id(), 1u << 20));
  f.frame_number = d.frame_number();
  f.t_capture_s = d.t_capture();
  f.t_sent_s = d.t_sent();
  if (!std::isfinite(f.t_capture_s) || !std::isfinite(f.t_sent_s) ||
      d.balls_size() > config.max_balls)
    return std::nullopt;
  for (const auto& b : d.balls()) {
    BallDetection ball;
    ball.pos_m = {b.x() * kMmToM, b.y() * kMmToM};
    ball.confidence = b.confidence();
    ball.pixel = {b.pixel_x(), b.pixel_y()};
    if (!finite_within(ball.pos_m.x(), limit) || !finite_within(ball.pos_m.y(), limit) ||
        !std::isfinite(ball.confidence) || !std::isfinite(ball.pixel.x()) ||
        !std::isfinite(ball.pixel.y()))
      return std::nullopt;
    ball.confidence = std::clamp(ball.confidence, 0.0, 1.0);
    f.balls.push_back(ball);
  }
  if (!read_robots(d.robots_blue(), f.robots_blue, limit, config.max_robots_per_team) ||
      !read_robots(d.robots_yellow(), f.robots_yellow, limit, config.max_robots_per_team))
    return std::nullopt;
  return f;
}

// The field sizes over `base` (what earlier packets said; the optional sizes a packet leaves
// out keep their value). nullopt when a size is not positive or larger than the coordinates allow.
std::optional<FieldGeometry> read_field(const ssl::SSL_GeometryFieldSize& s, FieldGeometry base,
                                        double limit_m) {
  auto mm = [](std::int32_t v) { return v * kMmToM; };
  const bool sizes_ok = s.field_length() > 0 && s.field_width() > 0 && s.goal_width() > 0 &&
                        s.goal_depth() >= 0 && s.boundary_width() >= 0 &&
                        mm(s.field_length()) <= 2 * limit_m && mm(s.field_width()) <= 2 * limit_m;
  if (!sizes_ok) return std::nullopt;
  FieldGeometry field = std::move(base);
  field.name = "ssl-vision";
  field.length_m = mm(s.field_length());
  field.width_m = mm(s.field_width());
  field.goal_width_m = mm(s.goal_width());
  field.goal_depth_m = mm(s.goal_depth());
  field.boundary_width_m = mm(s.boundary_width());
  if (s.has_penalty_area_depth() && s.penalty_area_depth() > 0)
    field.defense_depth_m = mm(s.penalty_area_depth());
  if (s.has_penalty_area_width() && s.penalty_area_width() > 0)
    field.defense_width_m = mm(s.penalty_area_width());
  if (s.has_center_circle_radius() && s.center_circle_radius() > 0)
    field.center_circle_radius_m = mm(s.center_circle_radius());
  if (s.has_line_thickness() && s.line_thickness() > 0) field.line_width_m = mm(s.line_thickness());
  if (s.has_goal_center_to_penalty_mark() && s.goal_center_to_penalty_mark() > 0)
    field.penalty_mark_distance_m = mm(s.goal_center_to_penalty_mark());
  return field;
}

// One camera's calibration; nullopt when it is not a camera's (no rotation, a non-finite or
// non-positive focal length, an image side that does not fit an int).
std::optional<CameraCalibration> read_camera(const ssl::SSL_GeometryCameraCalibration& c) {
  CameraCalibration cal;
  cal.camera_id = static_cast<int>(std::min<std::uint32_t>(c.camera_id(), 1u << 20));
  cal.intrinsics = {c.focal_length(), c.focal_length(), c.principal_point_x(),
                    c.principal_point_y()};
  cal.distortion = {};
  cal.distortion.k1 = c.distortion();
  // An image size that does not fit an int (it would read negative) is not a camera's.
  constexpr std::uint32_t kMaxImageSidePx = 1u << 20;
  if (c.has_pixel_image_width())
    cal.image_width_px = static_cast<int>(std::min(c.pixel_image_width(), kMaxImageSidePx + 1));
  if (c.has_pixel_image_height())
    cal.image_height_px = static_cast<int>(std::min(c.pixel_image_height(), kMaxImageSidePx + 1));
  const Eigen::Quaterniond q(c.q3(), c.q0(), c.q1(), c.q2());
  const Vec3 t{c.tx() * kMmToM, c.ty() * kMmToM, c.tz() * kMmToM};
  const bool valid = std::isfinite(q.norm()) && q.norm() > 1e-6 && t.allFinite() &&
                     std::isfinite(cal.intrinsics.fx_px) && cal.intrinsics.fx_px > 0 &&
                     std::isfinite(cal.intrinsics.cx_px) && std::isfinite(cal.intrinsics.cy_px) &&
                     std::isfinite(cal.distortion.k1) &&
                     cal.image_width_px <= static_cast<int>(kMaxImageSidePx) &&
                     cal.image_height_px <= static_cast<int>(kMaxImageSidePx);
  if (!valid) return std::nullopt;
  cal.pose.rotation = q.normalized().toRotationMatrix();
  cal.pose.translation_m = t;
  return cal;
}

}  // namespace

std::optional<SslVisionPacket> SslVisionDecoder::decode(std::span<const std::uint8_t> bytes) {
  ++stats_.packets;
  if (bytes.size() > config_.max_packet_bytes) {
    ++stats_.oversized;
    return std::nullopt;
  }
  ssl::SSL_WrapperPacket wrapper;
  // ParsePartial, then the check of required fields ourselves: ParseFromArray also writes a line
  // to stderr, outside our logger, for every packet that misses one.
  if (!wrapper.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())) ||
      !wrapper.IsInitialized()) {
    ++stats_.malformed;
    return std::nullopt;
  }
  if (!wrapper.has_detection() && !wrapper.has_geometry()) {
    ++stats_.empty;
    return std::nullopt;
  }
  // A packet is taken whole or not at all: one bad part makes it invalid.
  SslVisionPacket out;
  if (wrapper.has_detection()) {
    out.detection = read_detection(wrapper.detection(), config_);
    if (!out.detection) {
      ++stats_.invalid;
      return std::nullopt;
    }
  }
  if (wrapper.has_geometry()) {
    const auto& g = wrapper.geometry();
    std::optional<FieldGeometry> field =
        read_field(g.field(), field_, config_.max_abs_coordinate_m);
    if (!field) {
      ++stats_.invalid;
      return std::nullopt;
    }
    for (const auto& c : g.calib()) {
      std::optional<CameraCalibration> camera = read_camera(c);
      if (!camera) {
        ++stats_.invalid;
        return std::nullopt;
      }
      out.cameras.push_back(std::move(*camera));
    }
    // Later packets fill what they leave out from this one: only a field that passes the
    // config's own checks may be that base (the source refuses the others as a whole).
    if (!validate(*field)) field_ = *field;
    out.field = std::move(field);
  }
  if (out.detection) ++stats_.detections;
  if (out.field) ++stats_.geometries;
  return out;
}

namespace {

// A double through a float, and metres through a float of millimetres, as the wire has them.
// Through memory: GCC 12 at -O2 vectorised `static_cast<float>(x) * k` on a Vec2's two
// coordinates without the float (seen in this function's code), which is not what the packet
// holds.
double as_sent(double v) {
  const volatile float f = static_cast<float>(v);
  return f;
}
double as_sent_m(double m) {
  return as_sent(m * kMToMm) * kMmToM;
}

}  // namespace

void round_as_sent(DetectionFrame& frame) {
  frame.frame_number = static_cast<std::uint32_t>(frame.frame_number);
  frame.camera_id = static_cast<int>(
      std::min<std::uint32_t>(static_cast<std::uint32_t>(frame.camera_id), 1u << 20));
  for (BallDetection& b : frame.balls) {
    b.pos_m = {as_sent_m(b.pos_m.x()), as_sent_m(b.pos_m.y())};
    b.confidence = std::clamp(as_sent(b.confidence), 0.0, 1.0);
    b.pixel = {as_sent(b.pixel.x()), as_sent(b.pixel.y())};
  }
  for (auto* robots : {&frame.robots_blue, &frame.robots_yellow}) {
    for (RobotDetection& r : *robots) {
      r.pos_m = {as_sent_m(r.pos_m.x()), as_sent_m(r.pos_m.y())};
      r.orientation_rad = wrap_angle(as_sent(r.orientation_rad));
      r.confidence = std::clamp(as_sent(r.confidence), 0.0, 1.0);
      r.pixel = {as_sent(r.pixel.x()), as_sent(r.pixel.y())};
      if (r.id < 0) r.id = -1;  // sent without an id
    }
  }
}

namespace {

template <typename Add>
void write_robot(const RobotDetection& r, double height_m, Add* robot) {
  robot->set_confidence(static_cast<float>(r.confidence));
  if (r.id >= 0) robot->set_robot_id(static_cast<std::uint32_t>(r.id));
  robot->set_x(static_cast<float>(r.pos_m.x() * kMToMm));
  robot->set_y(static_cast<float>(r.pos_m.y() * kMToMm));
  robot->set_orientation(static_cast<float>(r.orientation_rad));
  robot->set_pixel_x(static_cast<float>(r.pixel.x()));
  robot->set_pixel_y(static_cast<float>(r.pixel.y()));
  robot->set_height(static_cast<float>(height_m * kMToMm));
}

}  // namespace

std::string encode_ssl_detection(const DetectionFrame& frame, double robot_height_m) {
  // One message per thread, cleared and refilled: Clear() keeps the robots' and balls'
  // sub-messages for the next frame, which a recorded match encodes 60 times a second.
  thread_local ssl::SSL_WrapperPacket w;
  w.Clear();
  auto* d = w.mutable_detection();
  d->set_frame_number(static_cast<std::uint32_t>(frame.frame_number));
  d->set_t_capture(frame.t_capture_s);
  d->set_t_sent(frame.t_sent_s);
  d->set_camera_id(static_cast<std::uint32_t>(frame.camera_id));
  for (const auto& b : frame.balls) {
    auto* ball = d->add_balls();
    ball->set_confidence(static_cast<float>(b.confidence));
    ball->set_x(static_cast<float>(b.pos_m.x() * kMToMm));
    ball->set_y(static_cast<float>(b.pos_m.y() * kMToMm));
    ball->set_pixel_x(static_cast<float>(b.pixel.x()));
    ball->set_pixel_y(static_cast<float>(b.pixel.y()));
  }
  for (const auto& r : frame.robots_blue) write_robot(r, robot_height_m, d->add_robots_blue());
  for (const auto& r : frame.robots_yellow) write_robot(r, robot_height_m, d->add_robots_yellow());
  w.set_source(ssl::SSL_SOURCE_OTHER);
  return w.SerializeAsString();
}

std::string encode_ssl_geometry(const FieldGeometry& f,
                                const std::vector<CameraCalibration>& cams) {
  ssl::SSL_WrapperPacket w;
  auto* g = w.mutable_geometry();
  auto* s = g->mutable_field();
  auto mm = [](double m) { return static_cast<std::int32_t>(std::lround(m * kMToMm)); };
  s->set_field_length(mm(f.length_m));
  s->set_field_width(mm(f.width_m));
  s->set_goal_width(mm(f.goal_width_m));
  s->set_goal_depth(mm(f.goal_depth_m));
  s->set_boundary_width(mm(f.boundary_width_m));
  s->set_penalty_area_depth(mm(f.defense_depth_m));
  s->set_penalty_area_width(mm(f.defense_width_m));
  s->set_center_circle_radius(mm(f.center_circle_radius_m));
  s->set_line_thickness(mm(f.line_width_m));
  s->set_goal_center_to_penalty_mark(mm(f.penalty_mark_distance_m));
  for (const auto& c : cams) {
    auto* k = g->add_calib();
    k->set_camera_id(static_cast<std::uint32_t>(c.camera_id));
    k->set_focal_length(static_cast<float>(c.intrinsics.fx_px));
    k->set_principal_point_x(static_cast<float>(c.intrinsics.cx_px));
    k->set_principal_point_y(static_cast<float>(c.intrinsics.cy_px));
    k->set_distortion(static_cast<float>(c.distortion.k1));
    const Eigen::Quaterniond q(c.pose.rotation);
    k->set_q0(static_cast<float>(q.x()));
    k->set_q1(static_cast<float>(q.y()));
    k->set_q2(static_cast<float>(q.z()));
    k->set_q3(static_cast<float>(q.w()));
    k->set_tx(static_cast<float>(c.pose.translation_m.x() * kMToMm));
    k->set_ty(static_cast<float>(c.pose.translation_m.y() * kMToMm));
    k->set_tz(static_cast<float>(c.pose.translation_m.z() * kMToMm));
    const Vec3 p = c.pose.position_m();
    k->set_derived_camera_world_tx(static_cast<float>(p.x() * kMToMm));
    k->set_derived_camera_world_ty(static_cast<float>(p.y() * kMToMm));
    k->set_derived_camera_world_tz(static_cast<float>(p.z() * kMToMm));
    k->set_pixel_image_width(static_cast<std::uint32_t>(c.image_width_px));
    k->set_pixel_image_height(static_cast<std::uint32_t>(c.image_height_px));
  }
  w.set_source(ssl::SSL_SOURCE_OTHER);
  return w.SerializeAsString();
}

}  // namespace playmaker::vision
