#pragma once
// One moment of a log drawn as an SSL viewer draws it (`playmaker render`, issue 15): the field
// and its markings, the robots in team colours with their ids and headings, the ball with a
// fading trail, and for each team of ours its robots' planned paths, targets, roles and tactics;
// above the field a header with the log time, the referee's stage, command, score and stage time,
// and each team's play, step and game phase. Drawn with cairo (anti-aliased vector graphics), so
// the same drawing goes to a PNG, an SVG or a video frame.
//
//   LogPlayer player("match.log.gz");
//   BallTrail trail;
//   advance_with_trail(player, 12.5, trail);
//   write_png("at12.png", player.moment(), trail, {});
//
// Everything here is in the vision frame (metres, origin at the centre, +x to the right of the
// image, +y up); the frame records of ours are turned into it with RecordedFrame::to_vision.

#include <cairo.h>

#include <deque>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>

#include "log_player.h"
#include "playmaker/core/field.h"
#include "playmaker/core/geometry.h"

namespace playmaker::app::render {

struct SceneOptions {
  int width_px = 1280;
  int height_px = 720;
  // Whose frame records to draw (paths, targets, labels, play): vision, referee and field are
  // always drawn.
  bool blue_overlays = true;
  bool yellow_overlays = true;

  bool operator==(const SceneOptions&) const = default;
};

// Where the field lands in the image: the field with its boundary and goals, scaled to fit below
// the header keeping its aspect ratio, centred. A plain value; copyable.
struct ImageMapping {
  double scale_px_per_m = 1.0;
  Vec2 center_px{0.0, 0.0};  // where the field's centre (the vision origin) lands
  double header_px = 0.0;    // the header bar's height at the top of the image

  // A point of the vision frame in image pixels (x right, y down; (0, 0) is the top-left
  // corner of the top-left pixel, so pixel (i, j) covers [i, i + 1) x [j, j + 1)).
  [[nodiscard]] Vec2 to_image(const Vec2& pos_vision_m) const {
    return {center_px.x() + scale_px_per_m * pos_vision_m.x(),
            center_px.y() - scale_px_per_m * pos_vision_m.y()};
  }
  bool operator==(const ImageMapping&) const = default;
};

[[nodiscard]] ImageMapping image_mapping(const FieldGeometry& field, int width_px, int height_px);

// The ball's positions over the last `length_s` of log time, for its trail. Copyable.
class BallTrail {
 public:
  struct Point {
    double t_s = 0.0;
    Vec2 pos_m{0.0, 0.0};    // vision frame
    bool after_gap = false;  // the ball was not seen between the previous point and this one
  };
  explicit BallTrail(double length_s = 0.5) : length_s_(length_s) {}
  // The ball at log time `t_s` (nullopt: not seen, which leaves a gap); forgets what is older
  // than the trail's length. Times go forward; an earlier one than the last is ignored.
  void add(double t_s, const std::optional<Vec2>& ball_m);
  [[nodiscard]] const std::deque<Point>& points() const { return points_; }
  [[nodiscard]] double length_s() const { return length_s_; }

 private:
  double length_s_;
  std::deque<Point> points_;
  double last_t_s_ = -1e300;
  bool gap_ = false;
};

// Advances `player` to log time `t_s` (LogPlayer::advance_to), adding the ball to `trail` every
// kTrailSampleS over the trail's length before `t_s`, so that the trail is smooth whatever the
// step between calls. The advance_to's result: false when the log ended before `t_s`.
bool advance_with_trail(LogPlayer& player, double t_s, BallTrail& trail);
inline constexpr double kTrailSampleS = 1.0 / 60.0;

// Draws the moment onto `cr`, whose user space is the image's pixels (0..width x 0..height).
// Leaves `cr`'s state as it found it.
void draw_scene(cairo_t* cr, const LogMoment& moment, const BallTrail& trail,
                const SceneOptions& options);

// The moment as a PNG or an SVG file. Throws std::runtime_error naming the file when it cannot
// be written.
void write_png(const std::filesystem::path& path, const LogMoment& moment, const BallTrail& trail,
               const SceneOptions& options);
void write_svg(const std::filesystem::path& path, const LogMoment& moment, const BallTrail& trail,
               const SceneOptions& options);

// Draws video frames: one ARGB32 image surface, reused, turned into a BGR cv::Mat per frame.
// Owns its cairo surface; not copyable.
class FrameRenderer {
 public:
  explicit FrameRenderer(const SceneOptions& options);
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;
  ~FrameRenderer();

  // The moment as a BGR image of options.width_px x options.height_px, valid until the next
  // call.
  [[nodiscard]] const cv::Mat& draw(const LogMoment& moment, const BallTrail& trail);
  [[nodiscard]] const SceneOptions& options() const { return options_; }

 private:
  SceneOptions options_;
  cairo_surface_t* surface_ = nullptr;
  cairo_surface_t* background_ = nullptr;  // the field, redrawn when a geometry packet changes it
  std::optional<FieldGeometry> background_field_;
  cv::Mat bgr_;
};

}  // namespace playmaker::app::render
