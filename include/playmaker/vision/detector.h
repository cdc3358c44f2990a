#pragma once
// From regions to detections: the ball (orange, size and shape checks) and robots (a team-colour
// centre dot with the pink and green id dots of the standard 2010 pattern around it). Pixels
// become field positions through the camera's calibration at the height of what is seen.
//
// Asked to (DetectionExplanation), the detector says why it kept or rejected every blob and what
// it found around every robot candidate: what `playmaker vision --explain` prints, so that a
// robot that is not seen explains itself.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "playmaker/core/camera_model.h"
#include "playmaker/core/config.h"
#include "playmaker/core/detection.h"
#include "playmaker/vision/segmentation.h"

namespace playmaker::vision {

struct DetectorConfig {
  double robot_height_m = 0.15;   // where the pattern is: the top of the robots
  double ball_radius_m = 0.0215;  // the ball's centre is seen at its radius above the floor
  // The centre dot's area, as a fraction of the area its 50 mm disc would have at that place in
  // the image (so the limits hold for any camera height and lens).
  double center_min_area_ratio = 0.35;
  double center_max_area_ratio = 2.5;
  double dot_min_area_ratio = 0.25;  // id dots, relative to a 40 mm disc
  double dot_max_area_ratio = 2.5;
  double dot_distance_tolerance_m = 0.025;  // id dots are 65 mm ± this from the centre
  double robot_merge_distance_m = 0.135;    // two centre dots closer than this are one robot
  double ball_min_area_ratio = 0.25;        // relative to the 43 mm ball's image
  double ball_max_area_ratio = 3.0;
  double ball_max_aspect = 2.5;  // bounding box long side / short side
  double ball_min_fill = 0.4;    // area / bounding box area (a disc: 0.785)
  int max_balls = 4;
  int max_robots_per_team = 16;
  // The robot pattern: "2010", the standard one (the only one the rules allow today), and how
  // many of its four id dots a robot needs. 2 and more give the orientation (and 4 the id);
  // with 0 or 1 a centre dot alone is a robot, at the centre dot, orientation unknown (reported
  // as 0, confidence at most kCentreOnlyConfidence): for a team that only needs where the other
  // team's robots are.
  std::string pattern = "2010";
  int min_id_dots = 2;

  bool operator==(const DetectorConfig&) const = default;
};

void read(config::Node& node, DetectorConfig& config);

inline constexpr double kCentreOnlyConfidence = 0.2;

// What became of a blob (a region of a class at least its min_area_px).
enum class BlobVerdict {
  kBall,
  kIdDot,
  kRobot,         // a robot's centre dot
  kBehindCamera,  // its pixel does not reach the floor's plane
  kTooSmall,      // area below the min ratio of the expected area there
  kTooLarge,
  kNotRound,    // a ball too elongated (bounding box aspect)
  kNotFilled,   // a ball that fills too little of its bounding box
  kTooFewDots,  // a centre dot with fewer id dots near enough than min_id_dots
  kDuplicate,   // a centre dot closer than robot_merge_distance_m to a better robot
  kOverLimit,   // beyond max_balls or max_robots_per_team
  kNotUsed,     // a class the detector does not look at
};
[[nodiscard]] std::string_view to_string(BlobVerdict v);

struct BlobExplanation {
  ColorClass color = ColorClass::kNone;
  Vec2 pixel{0.0, 0.0};
  int area_px = 0;
  double expected_area_px = 0.0;  // of its disc at that place (0: behind the camera)
  std::optional<Vec2> field_m;    // at the height it is looked for
  BlobVerdict verdict = BlobVerdict::kNotUsed;
  std::string detail;  // the numbers behind the verdict
};

// An id dot near a robot candidate: its distance from the centre (the pattern has 65 mm).
struct NearDot {
  Vec2 pos_m{0.0, 0.0};
  Vec2 pixel{0.0, 0.0};
  bool pink = false;
  double distance_m = 0.0;
  bool used = false;  // within dot_distance_tolerance_m and among the four best
};

struct RobotExplanation {
  ColorClass team = ColorClass::kNone;
  Vec2 pixel{0.0, 0.0};       // the centre dot's
  Vec2 centre_m{0.0, 0.0};    // the centre dot's place
  std::vector<NearDot> dots;  // every dot within twice the pattern's radius, nearest first
  int dots_used = 0;
  bool kept = false;
  std::string why;           // the verdict on its centre dot, in words
  RobotDetection detection;  // when kept
};

struct DetectionExplanation {
  std::vector<BlobExplanation> blobs;
  std::vector<RobotExplanation> robots;
  void clear() {
    blobs.clear();
    robots.clear();
  }
};

// The explanation as text, a line per blob and per robot candidate with its dots under it.
[[nodiscard]] std::string format_explanation(const DetectionExplanation& explain,
                                             const DetectorConfig& config);

// Stateless apart from scratch buffers (copyable; not thread-safe).
class Detector {
 public:
  explicit Detector(DetectorConfig config = {}) : config_(config) {}

  // Fills frame.balls, robots_blue and robots_yellow (the rest of `frame` is the caller's), and
  // `explain` when given.
  void detect(const Segmenter& regions, const CameraCalibration& camera, DetectionFrame& frame,
              DetectionExplanation* explain = nullptr) const;

  [[nodiscard]] const DetectorConfig& config() const { return config_; }

 private:
  struct Dot {
    Vec2 pos_m;
    Vec2 pixel;
    bool pink = false;
    double area_ratio = 1.0;
  };
  void detect_team(const Segmenter& regions, ColorClass team, const CameraCalibration& camera,
                   const std::vector<Dot>& dots, std::vector<RobotDetection>& out,
                   DetectionExplanation* explain) const;

  DetectorConfig config_;
  mutable std::vector<Dot> dots_;
};

// The area in pixels of a horizontal disc of `diameter_m` at `field_point_m` (the camera's local
// scale there); 0 when it is behind the camera.
[[nodiscard]] double expected_disc_area_px(const CameraCalibration& camera,
                                           const Vec3& field_point_m, double diameter_m);

}  // namespace playmaker::vision
