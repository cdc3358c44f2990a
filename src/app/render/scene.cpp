#include "render/scene.h"

#include <cairo-svg.h>
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace playmaker::app::render {
namespace {

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
};

// The colours of an SSL viewer (the game controller's and the autoref's): green carpet, white
// lines, the teams' blue and yellow, an orange ball. The tests read them back from the pixels.
constexpr Rgb kBackground{0.16, 0.17, 0.18};
constexpr Rgb kCarpet{0.05, 0.42, 0.14};
constexpr Rgb kLines{1.0, 1.0, 1.0};
constexpr Rgb kGoalWalls{0.86, 0.86, 0.86};
constexpr Rgb kBlue{0.16, 0.40, 1.0};
constexpr Rgb kYellow{1.0, 0.86, 0.0};
constexpr Rgb kBall{1.0, 0.45, 0.0};
constexpr Rgb kOutline{0.08, 0.08, 0.08};
constexpr Rgb kHeader{0.09, 0.09, 0.10};
constexpr Rgb kText{0.95, 0.95, 0.95};

// SSL robots: 180 mm across, the front cut flat by a chord (the kicker and dribbler) about 0.8
// of the radius from the centre.
constexpr double kRobotRadiusM = 0.09;
constexpr double kRobotFrontFraction = 0.8;
constexpr double kBallRadiusM = 0.0215;
// The ball is drawn larger than life and never below a few pixels: at 1280 x 720 a 12 m field
// leaves it 1.5 px across otherwise.
constexpr double kBallScale = 1.3;
constexpr double kBallMinRadiusPx = 3.0;
// A trail segment faster than any kick (the rules cap kicks at 6.5 m/s) is the ball being placed
// by hand or a false detection: a gap, not a line across the field.
constexpr double kTrailMaxSpeedMps = 12.0;

Rgb team_rgb(TeamColor c) {
  return c == TeamColor::kBlue ? kBlue : kYellow;
}

void set(cairo_t* cr, const Rgb& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

// Metres of the vision frame as cairo's user space (the y axis turned up); line widths given
// in pixels are divided by the scale.
void use_field_space(cairo_t* cr, const ImageMapping& map) {
  cairo_identity_matrix(cr);
  cairo_translate(cr, map.center_px.x(), map.center_px.y());
  cairo_scale(cr, map.scale_px_per_m, -map.scale_px_per_m);
}

void rect(cairo_t* cr, double x0, double y0, double x1, double y1) {
  cairo_rectangle(cr, std::min(x0, x1), std::min(y0, y1), std::abs(x1 - x0), std::abs(y1 - y0));
}

// The extent of what is drawn of the field around its centre: the playing area, its boundary,
// the goals behind the goal lines, and a margin for robots that leave the field.
Vec2 drawn_half_extent_m(const FieldGeometry& f) {
  const double margin_m = std::max(0.1, 0.02 * f.length_m);
  const double behind_m = std::max(f.boundary_width_m, f.goal_depth_m + f.goal_wall_thickness_m);
  return {f.half_length_m() + behind_m + margin_m,
          f.half_width_m() + f.boundary_width_m + margin_m};
}

void draw_field(cairo_t* cr, const FieldGeometry& f, const ImageMapping& map) {
  const double px_m = 1.0 / map.scale_px_per_m;
  const double hl = f.half_length_m(), hw = f.half_width_m();
  const double b = f.boundary_width_m;
  // The carpet: inside the walls, and inside the goals.
  set(cr, kCarpet);
  rect(cr, -hl - b, -hw - b, hl + b, hw + b);
  rect(cr, -hl - f.goal_depth_m, -0.5 * f.goal_width_m, hl + f.goal_depth_m, 0.5 * f.goal_width_m);
  cairo_fill(cr);

  set(cr, kLines);
  cairo_set_line_width(cr, std::max(f.line_width_m, 1.5 * px_m));
  rect(cr, -hl, -hw, hl, hw);   // touch and goal lines
  cairo_move_to(cr, 0.0, -hw);  // halfway line
  cairo_line_to(cr, 0.0, hw);
  cairo_move_to(cr, -hl, 0.0);  // centre line
  cairo_line_to(cr, hl, 0.0);
  cairo_stroke(cr);
  cairo_new_sub_path(cr);
  cairo_arc(cr, 0.0, 0.0, f.center_circle_radius_m, 0.0, 2.0 * kPi);
  cairo_stroke(cr);
  for (const Rect& area : {f.our_defense_area(), f.their_defense_area()})
    rect(cr, area.min.x(), area.min.y(), area.max.x(), area.max.y());
  cairo_stroke(cr);
  // Penalty marks, where the field's numbers put one on the field.
  if (f.penalty_mark_distance_m > 0.0 && f.penalty_mark_distance_m < f.half_length_m()) {
    const double r_m = std::max(0.01, 2.0 * px_m);
    for (const Vec2& p : {f.our_penalty_mark(), f.their_penalty_mark()}) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, p.x(), p.y(), r_m, 0.0, 2.0 * kPi);
    }
    cairo_fill(cr);
  }

  // The goals as their walls: two sides and the back, goal_depth deep behind the goal line.
  set(cr, kGoalWalls);
  const double t = std::max(f.goal_wall_thickness_m, 2.0 * px_m);
  const double gw = 0.5 * f.goal_width_m;
  for (const double s : {-1.0, 1.0}) {
    const double x_line = s * hl, x_back = s * (hl + f.goal_depth_m), x_out = x_back + s * t;
    rect(cr, x_line, gw, x_out, gw + t);
    rect(cr, x_line, -gw, x_out, -gw - t);
    rect(cr, x_back, -gw - t, x_out, gw + t);
  }
  cairo_fill(cr);
}

// The robot's outline: a circle cut flat at the front.
void robot_path(cairo_t* cr, const Vec2& pos_m, double theta_rad) {
  const double half_front_rad = std::acos(kRobotFrontFraction);
  cairo_new_sub_path(cr);
  cairo_arc(cr, pos_m.x(), pos_m.y(), kRobotRadiusM, theta_rad + half_front_rad,
            theta_rad - half_front_rad + 2.0 * kPi);
  cairo_close_path(cr);
}

// Text centred on `center_px` (device space), in the current font.
void centred_text(cairo_t* cr, const std::string& text, const Vec2& center_px) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_move_to(cr, center_px.x() - (e.x_bearing + 0.5 * e.width),
                center_px.y() - (e.y_bearing + 0.5 * e.height));
  cairo_show_text(cr, text.c_str());
}

void draw_robots(cairo_t* cr, const LogMoment& m, const ImageMapping& map) {
  const double px_m = 1.0 / map.scale_px_per_m;
  cairo_set_line_width(cr, std::max(0.008, 1.0 * px_m));
  for (const SeenRobot& r : m.robots) {
    robot_path(cr, r.pos_m, r.theta_rad);
    set(cr, team_rgb(r.team));
    cairo_fill_preserve(cr);
    set(cr, kOutline);
    cairo_stroke(cr);
  }
  // The ids, in device space so that the text is upright.
  const double radius_px = kRobotRadiusM * map.scale_px_per_m;
  if (radius_px < 4.0) return;  // unreadable anyway
  cairo_save(cr);
  cairo_identity_matrix(cr);
  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 1.1 * radius_px);
  for (const SeenRobot& r : m.robots) {
    if (r.team == TeamColor::kBlue)
      cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
    else
      cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    centred_text(cr, std::to_string(r.id), map.to_image(r.pos_m));
  }
  cairo_restore(cr);
}

// A team's plans under the robots: each robot's path from where the team saw it, and its target.
void draw_plans(cairo_t* cr, const RecordedFrame& f, const ImageMapping& map) {
  const double px_m = 1.0 / map.scale_px_per_m;
  const Rgb c = team_rgb(f.team);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_width(cr, 2.0 * px_m);
  set(cr, c, 0.6);
  for (const RecordedRobot& r : f.us) {
    if (r.path_m.empty()) continue;
    const Vec2 start = f.to_vision(r.pos_m);
    cairo_move_to(cr, start.x(), start.y());
    for (const Vec2& p : r.path_m) {
      const Vec2 q = f.to_vision(p);
      cairo_line_to(cr, q.x(), q.y());
    }
    cairo_stroke(cr);
  }
  set(cr, c, 0.95);
  const double arm_m = std::max(0.4 * kRobotRadiusM, 5.0 * px_m);
  for (const RecordedRobot& r : f.us) {
    if (r.tactic.empty() && r.path_m.empty()) continue;
    const Vec2 t = f.to_vision(r.target_m);
    cairo_move_to(cr, t.x() - arm_m, t.y() - arm_m);
    cairo_line_to(cr, t.x() + arm_m, t.y() + arm_m);
    cairo_move_to(cr, t.x() - arm_m, t.y() + arm_m);
    cairo_line_to(cr, t.x() + arm_m, t.y() - arm_m);
  }
  cairo_stroke(cr);
}

// Under each robot of the team: its role index and tactic, on a dark box (device space).
void draw_labels(cairo_t* cr, const RecordedFrame& f, const ImageMapping& map) {
  const double radius_px = kRobotRadiusM * map.scale_px_per_m;
  const double font_px = std::clamp(0.55 * radius_px, 9.0, 13.0);
  cairo_save(cr);
  cairo_identity_matrix(cr);
  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font_px);
  for (const RecordedRobot& r : f.us) {
    if (r.role_index < 0 && r.tactic.empty()) continue;
    std::string text = r.role_index >= 0 ? fmt::format("{}", r.role_index) : std::string();
    if (!r.tactic.empty()) text += (text.empty() ? "" : " ") + r.tactic;
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    const Vec2 at = map.to_image(f.to_vision(r.pos_m)) + Vec2(0.0, radius_px + 0.3 * font_px);
    const double pad = 2.0;
    cairo_set_source_rgba(cr, 0.0, 0.0, 0.0, 0.55);
    cairo_rectangle(cr, at.x() - 0.5 * e.x_advance - pad, at.y(), e.x_advance + 2.0 * pad,
                    font_px + 2.0 * pad);
    cairo_fill(cr);
    set(cr, kText);
    cairo_move_to(cr, at.x() - 0.5 * e.x_advance, at.y() + pad + 0.8 * font_px);
    cairo_show_text(cr, text.c_str());
  }
  cairo_restore(cr);
}

double ball_radius_m(const ImageMapping& map) {
  return std::max(kBallScale * kBallRadiusM, kBallMinRadiusPx / map.scale_px_per_m);
}

void draw_ball(cairo_t* cr, const LogMoment& m, const BallTrail& trail, const ImageMapping& map) {
  const double r_m = ball_radius_m(map);
  const auto& points = trail.points();
  if (points.size() >= 2) {
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_width(cr, 1.2 * r_m);
    const double newest_s = points.back().t_s;
    // Each segment on its own, fading out with age.
    for (std::size_t i = 1; i < points.size(); ++i) {
      const BallTrail::Point& a = points[i - 1];
      const BallTrail::Point& b = points[i];
      const double dt_s = b.t_s - a.t_s;
      if (b.after_gap || dt_s <= 0.0 || (b.pos_m - a.pos_m).norm() > kTrailMaxSpeedMps * dt_s)
        continue;
      const double age = std::clamp((newest_s - b.t_s) / trail.length_s(), 0.0, 1.0);
      set(cr, kBall, 0.7 * (1.0 - age));
      cairo_move_to(cr, a.pos_m.x(), a.pos_m.y());
      cairo_line_to(cr, b.pos_m.x(), b.pos_m.y());
      cairo_stroke(cr);
    }
  }
  if (!m.ball_m) return;
  cairo_new_sub_path(cr);
  cairo_arc(cr, m.ball_m->x(), m.ball_m->y(), r_m, 0.0, 2.0 * kPi);
  set(cr, kBall);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, std::min(0.25 * r_m, 1.0 / map.scale_px_per_m));
  cairo_set_source_rgb(cr, 0.35, 0.12, 0.0);
  cairo_stroke(cr);
}

std::string clock_text(double t_s) {
  const double a = std::abs(t_s);
  const auto minutes = static_cast<int>(a / 60.0);
  return fmt::format("{}{:02}:{:02}", t_s < 0.0 ? "-" : "", minutes,
                     static_cast<int>(a - 60.0 * minutes));
}

double text_width(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

std::string team_line(const RecordedFrame& f) {
  return fmt::format("{}  step {}  ·  {}", f.play.empty() ? "no play" : f.play, f.step,
                     f.game_phase.empty() ? "-" : f.game_phase);
}

// A run of text in several colours, measured and drawn as one.
struct Span {
  std::string text;
  Rgb colour;
};

double spans_width(cairo_t* cr, const std::vector<Span>& spans) {
  double w = 0.0;
  for (const Span& s : spans) w += text_width(cr, s.text);
  return w;
}

void show_spans(cairo_t* cr, const std::vector<Span>& spans, double x, double baseline) {
  cairo_move_to(cr, x, baseline);
  for (const Span& s : spans) {
    set(cr, s.colour);
    cairo_show_text(cr, s.text.c_str());
  }
}

// Left, centre and right of a header row, the font made smaller until they fit side by side.
void header_row(cairo_t* cr, const std::vector<Span>& left, const std::vector<Span>& centre,
                const std::vector<Span>& right, double width_px, double baseline_px, double font_px,
                cairo_font_weight_t weight) {
  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, weight);
  cairo_set_font_size(cr, font_px);
  const double pad = 0.5 * font_px;
  const auto needed = [&] {
    const double side = std::max(spans_width(cr, left), spans_width(cr, right));
    return centre.empty() ? spans_width(cr, left) + spans_width(cr, right) + 6.0 * pad
                          : 2.0 * side + spans_width(cr, centre) + 8.0 * pad;
  };
  const double n = needed();
  if (n > width_px) {
    font_px *= width_px / n;
    cairo_set_font_size(cr, font_px);
  }
  const double p = 0.5 * font_px;
  show_spans(cr, left, p, baseline_px);
  show_spans(cr, centre, 0.5 * (width_px - spans_width(cr, centre)), baseline_px);
  show_spans(cr, right, width_px - p - spans_width(cr, right), baseline_px);
}

void draw_header(cairo_t* cr, const LogMoment& m, const SceneOptions& o, const ImageMapping& map) {
  const double h = map.header_px;
  const double w = static_cast<double>(o.width_px);
  cairo_identity_matrix(cr);
  set(cr, kHeader);
  cairo_rectangle(cr, 0.0, 0.0, w, h);
  cairo_fill(cr);
  const double font_px = 0.3 * h;
  const double row1 = 0.42 * h, row2 = 0.86 * h;  // baselines

  // Row 1: the log's clock, the stage and its time left; the score; the command.
  const std::string clock =
      fmt::format("{}.{}", clock_text(m.t_s), static_cast<int>(std::fmod(m.t_s, 1.0) * 10.0));
  std::vector<Span> left{{clock, kText}}, centre, right;
  if (m.referee) {
    const RefereeMessage& r = *m.referee;
    // The stage's time left, counted down since the message: the game controller sends one
    // ten times a second, so this only matters for sparse senders (the simulator's referee
    // sends on changes); it stands still in HALT, as the game controller's clock does.
    double left_s = r.stage_time_left_s;
    if (r.command != RefereeCommand::kHalt) left_s -= std::max(0.0, m.t_s - r.t_s);
    left.push_back({fmt::format("   {}   {} left", to_string(r.stage), clock_text(left_s)), kText});
    centre = {{r.blue_team_name.empty() ? "blue" : r.blue_team_name, kBlue},
              {fmt::format("  {} : {}  ", r.score_blue, r.score_yellow), kText},
              {r.yellow_team_name.empty() ? "yellow" : r.yellow_team_name, kYellow}};
    right = {{std::string(to_string(r.command)), kText}};
  } else {
    left.push_back({"   no referee", kText});
  }
  header_row(cr, left, centre, right, w, row1, font_px, CAIRO_FONT_WEIGHT_BOLD);

  // Row 2: each team's play, step and game phase: blue on the left, yellow on the right.
  std::vector<Span> blue, yellow;
  if (o.blue_overlays && m.blue) blue = {{team_line(*m.blue), kBlue}};
  if (o.yellow_overlays && m.yellow) yellow = {{team_line(*m.yellow), kYellow}};
  header_row(cr, blue, {}, yellow, w, row2, font_px, CAIRO_FONT_WEIGHT_NORMAL);
}

// The ARGB32 image surface's pixels, read as OpenCV's BGRA: cairo stores each pixel as a native
// 32-bit 0xAARRGGBB, which is B, G, R, A in memory on a little-endian machine.
static_assert(std::endian::native == std::endian::little, "ARGB32 read as BGRA bytes");

cairo_surface_t* image_surface(const SceneOptions& o) {
  if (o.width_px <= 0 || o.height_px <= 0)
    throw std::invalid_argument(fmt::format(
        "render: the image must be at least 1 x 1 pixels, not {} x {}", o.width_px, o.height_px));
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, o.width_px, o.height_px);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(s));
    cairo_surface_destroy(s);
    throw std::runtime_error(
        fmt::format("render: cannot make a {} x {} image: {}", o.width_px, o.height_px, why));
  }
  return s;
}

void draw_on(cairo_surface_t* surface, const LogMoment& m, const BallTrail& trail,
             const SceneOptions& o) {
  cairo_t* cr = cairo_create(surface);
  draw_scene(cr, m, trail, o);
  cairo_destroy(cr);
}

// What does not change while the field does not: the background and the field's markings.
void draw_background(cairo_t* cr, const FieldGeometry& field, const ImageMapping& map) {
  cairo_save(cr);
  set(cr, kBackground);
  cairo_paint(cr);
  use_field_space(cr, map);
  draw_field(cr, field, map);
  cairo_restore(cr);
}

// Everything else, over the background.
void draw_moment(cairo_t* cr, const LogMoment& m, const BallTrail& trail,
                 const SceneOptions& options, const ImageMapping& map) {
  cairo_save(cr);
  use_field_space(cr, map);
  const auto shown = [&](TeamColor c) -> const RecordedFrame* {
    const bool wanted = c == TeamColor::kBlue ? options.blue_overlays : options.yellow_overlays;
    return wanted && m.team(c) ? &*m.team(c) : nullptr;
  };
  for (const TeamColor c : {TeamColor::kBlue, TeamColor::kYellow})
    if (const RecordedFrame* f = shown(c)) draw_plans(cr, *f, map);
  draw_robots(cr, m, map);
  for (const TeamColor c : {TeamColor::kBlue, TeamColor::kYellow})
    if (const RecordedFrame* f = shown(c)) draw_labels(cr, *f, map);
  draw_ball(cr, m, trail, map);
  draw_header(cr, m, options, map);
  cairo_restore(cr);
}

}  // namespace

ImageMapping image_mapping(const FieldGeometry& field, int width_px, int height_px) {
  ImageMapping map;
  const double w = static_cast<double>(width_px), h = static_cast<double>(height_px);
  // Two rows of text; a fixed share of the height, within what stays readable.
  map.header_px = std::round(std::clamp(0.085 * h, std::min(28.0, 0.3 * h), 120.0));
  const Vec2 half = drawn_half_extent_m(field);
  const double field_h = std::max(1.0, h - map.header_px);
  map.scale_px_per_m = std::min(w / (2.0 * half.x()), field_h / (2.0 * half.y()));
  map.center_px = {0.5 * w, map.header_px + 0.5 * field_h};
  return map;
}

void BallTrail::add(double t_s, const std::optional<Vec2>& ball_m) {
  if (t_s < last_t_s_) return;
  last_t_s_ = t_s;
  if (ball_m) {
    points_.push_back({t_s, *ball_m, gap_});
    gap_ = false;
  } else {
    gap_ = true;
  }
  while (!points_.empty() && points_.front().t_s < t_s - length_s_) points_.pop_front();
}

bool advance_with_trail(LogPlayer& player, double t_s, BallTrail& trail) {
  // Up to where the trail begins, straight; then every kTrailSampleS. The samples are on a grid
  // of log time so that the trail does not depend on the step between calls.
  const double trail_from_s = t_s - trail.length_s();
  double at_s = player.moment().t_s;
  if (at_s < trail_from_s) {
    if (!player.advance_to(trail_from_s)) {
      trail.add(player.moment().t_s, player.moment().ball_m);
      return false;
    }
    at_s = trail_from_s;
  }
  for (double next_s = (std::floor(at_s / kTrailSampleS) + 1.0) * kTrailSampleS; next_s < t_s;
       next_s += kTrailSampleS) {
    if (!player.advance_to(next_s)) {
      trail.add(player.moment().t_s, player.moment().ball_m);
      return false;
    }
    trail.add(next_s, player.moment().ball_m);
  }
  const bool more = player.advance_to(t_s);
  trail.add(player.moment().t_s, player.moment().ball_m);
  return more;
}

void draw_scene(cairo_t* cr, const LogMoment& m, const BallTrail& trail,
                const SceneOptions& options) {
  const ImageMapping map = image_mapping(m.field, options.width_px, options.height_px);
  cairo_save(cr);
  draw_background(cr, m.field, map);
  draw_moment(cr, m, trail, options, map);
  cairo_restore(cr);
}

void write_png(const std::filesystem::path& path, const LogMoment& moment, const BallTrail& trail,
               const SceneOptions& options) {
  cairo_surface_t* surface = image_surface(options);
  draw_on(surface, moment, trail, options);
  // libpng's adaptive filtering is most of the time here (about 45 of 55 ms at 1280 x 720);
  // OpenCV's writer at zlib's fastest level saved only a tenth of it.
  const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(
        fmt::format("cannot write {}: {}", path.string(), cairo_status_to_string(status)));
}

void write_svg(const std::filesystem::path& path, const LogMoment& moment, const BallTrail& trail,
               const SceneOptions& options) {
  if (options.width_px <= 0 || options.height_px <= 0)
    throw std::invalid_argument(
        fmt::format("render: the image must be at least 1 x 1 pixels, not {} x {}",
                    options.width_px, options.height_px));
  cairo_surface_t* surface = cairo_svg_surface_create(
      path.c_str(), static_cast<double>(options.width_px), static_cast<double>(options.height_px));
  // In pixels, so that the SVG has the PNG's size.
  cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PX);
  if (cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS)
    draw_on(surface, moment, trail, options);
  cairo_surface_finish(surface);  // writes the file
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(
        fmt::format("cannot write {}: {}", path.string(), cairo_status_to_string(status)));
}

FrameRenderer::FrameRenderer(const SceneOptions& options)
    : options_(options), surface_(image_surface(options)) {
  try {
    background_ = image_surface(options);
  } catch (...) {
    cairo_surface_destroy(surface_);
    throw;
  }
  bgr_.create(options.height_px, options.width_px, CV_8UC3);
}

FrameRenderer::~FrameRenderer() {
  cairo_surface_destroy(surface_);
  cairo_surface_destroy(background_);
}

const cv::Mat& FrameRenderer::draw(const LogMoment& moment, const BallTrail& trail) {
  const ImageMapping map = image_mapping(moment.field, options_.width_px, options_.height_px);
  // The field drawn once, copied under every frame: its anti-aliased lines were a good share of
  // a frame's drawing.
  if (!background_field_ || *background_field_ != moment.field) {
    cairo_t* bg = cairo_create(background_);
    draw_background(bg, moment.field, map);
    cairo_destroy(bg);
    cairo_surface_flush(background_);
    background_field_ = moment.field;
  }
  cairo_t* cr = cairo_create(surface_);
  cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
  cairo_set_source_surface(cr, background_, 0.0, 0.0);
  cairo_paint(cr);
  cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
  draw_moment(cr, moment, trail, options_, map);
  cairo_destroy(cr);
  cairo_surface_flush(surface_);
  // The background is painted opaque, so the premultiplied alpha changes nothing.
  const cv::Mat bgra(options_.height_px, options_.width_px, CV_8UC4,
                     cairo_image_surface_get_data(surface_),
                     static_cast<std::size_t>(cairo_image_surface_get_stride(surface_)));
  cv::cvtColor(bgra, bgr_, cv::COLOR_BGRA2BGR);
  return bgr_;
}

}  // namespace playmaker::app::render
