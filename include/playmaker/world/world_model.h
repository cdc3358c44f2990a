#pragma once
// The world model: detections, referee messages and the commands we sent in, the World out
// (DESIGN.md §1). Tracks the ball and every robot with Kalman filters, predicts the world forward
// by the system latency (our robots through their commands), flips it into our attack frame, runs
// the referee state machine and the high-level predicates' hysteresis.
//
// Copyable: it owns its tracks by value, and a copy continues independently (a test can branch a
// run). Not thread-safe. A warmed-up update() allocates nothing.

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "playmaker/core/detection.h"
#include "playmaker/core/field.h"
#include "playmaker/core/log.h"
#include "playmaker/core/referee.h"
#include "playmaker/core/robot_command.h"
#include "playmaker/core/robot_model.h"
#include "playmaker/core/team.h"
#include "playmaker/world/ball_filter.h"
#include "playmaker/world/referee_state.h"
#include "playmaker/world/robot_filter.h"
#include "playmaker/world/world.h"
#include "playmaker/world/world_config.h"

namespace playmaker::world {

struct WorldInput {
  double now_s = 0.0;                       // the loop's clock at this control frame
  std::span<const DetectionFrame> frames;   // every camera frame that arrived since the last
  std::span<const RefereeMessage> referee;  // game-controller messages that arrived, in order
  // The commands sent after the previous update(), which take effect at that World's t_s.
  const TeamCommands* last_commands = nullptr;
  // Characters from a legacy referee box that arrived, in order (received at now_s).
  std::span<const char> legacy_referee;
};

class WorldModel {
 public:
  WorldModel(const WorldConfig& config, const FieldGeometry& field, const TeamConfig& team,
             const RobotModel& robot, Logger logger);

  // One control frame. Never throws: bad input is reported through the Logger and ignored. The
  // World is the model's own, valid until the next update (copy it to keep it); once warmed up,
  // an update allocates nothing.
  [[nodiscard]] const World& update(const WorldInput& input);

  // SSL-Vision geometry updates.
  void set_field(const FieldGeometry& field) { field_ = field; }

  // The tracked world at t_s (not earlier than the latest capture processed), without the
  // high-level update or referee timers: tracks predicted to t_s, in the attack frame. Tests use
  // it at latest_capture_s() to compare the filters with the truth.
  [[nodiscard]] World predict(double t_s) const;
  // The same into `w`, reusing its storage.
  void predict_into(double t_s, World& w) const;
  // The capture time of the newest frame processed (-inf before any).
  [[nodiscard]] double latest_capture_s() const { return latest_capture_s_; }
  [[nodiscard]] const WorldConfig& config() const { return config_; }
  // Whether the world is flipped (we defend the vision frame's +x goal) right now.
  [[nodiscard]] bool flipped() const;

 private:
  static constexpr int kMaxIds = 16;
  static constexpr int kCommandHistory = 32;

  struct Outlier {
    Vec2 pos_m{0.0, 0.0};
    double theta_rad = 0.0;
    int count = 0;
    double t_s = -1e9;
  };
  struct RobotTrack {
    bool live = false;
    RobotFilter filter;
    double t_s = 0.0;          // the time the filter's state describes
    double last_seen_s = 0.0;  // capture time of the last detection used
    bool seen_this_update = false;
    Outlier outlier;
  };
  struct CommandRecord {
    double effect_s = 0.0;
    MotionTarget target;
  };
  struct CommandHistory {
    std::array<CommandRecord, kCommandHistory> records{};
    int count = 0;  // valid records, the newest at (head - 1)
    int head = 0;
  };
  struct BallTrack {
    bool live = false;
    BallFilter filter;
    double t_s = 0.0;
    double last_seen_s = 0.0;
    bool seen_this_update = false;
    Outlier outlier;
    // The robot whose dribbler the ball was last seen on (team index, id), or -1.
    int near_team = -1;
    int near_id = -1;
    // While the camera does not see it: the robot holding it.
    int held_team = -1;
    int held_id = -1;
  };
  // One merged observation of an object in a group of frames.
  struct RobotObs {
    Vec2 pos_m{0.0, 0.0};
    Vec2 heading_sum{0.0, 0.0};
    int n = 0;
  };

  const World& update_impl(const WorldInput& input);
  void record_commands(const TeamCommands& commands);
  void process_group(std::span<const DetectionFrame* const> group, double t_s);
  [[nodiscard]] std::array<std::array<RobotObs, kMaxIds>, 2> merge_robot_detections(
      std::span<const DetectionFrame* const> group) const;
  void predict_robot(int team, int id, RobotTrack& track, double t_s, bool with_covariance) const;
  void update_robot(int team, int id, RobotTrack& track, const Vec2& pos_m, double theta_rad,
                    double weight, double t_s);
  void update_ball(std::span<const BallDetection* const> balls, double t_s);
  [[nodiscard]] std::optional<MotionTarget> target_at(int id, double t_s) const;
  [[nodiscard]] double next_command_change(int id, double from_s, double to_s) const;
  void place_held_ball(BallFilter& ball, int team, int id, const RobotFilter& robot) const;
  [[nodiscard]] bool in_dribbler_zone(const Vec2& ball_m, const Pose2& robot) const;
  void expire(double t_ref_s);
  // Our chip kicks: a flight begins when the ball leaves one of our robots that was commanded to
  // chip, and ends at its first landing (or when the ball is held or lost). A chip deflected in
  // the air stays predicted until then: telling a deflection from the camera's projection would
  // need the cameras' positions.
  void track_chip(double t_s);
  [[nodiscard]] int our_team_index() const { return our_color_ == TeamColor::kBlue ? 0 : 1; }

  WorldConfig config_;
  FieldGeometry field_;
  TeamConfig team_;
  RobotModel robot_model_;
  MotionLimits limits_;
  Logger logger_;
  TeamColor our_color_;
  RefereeState referee_;

  // [team][id], team 0 = blue, 1 = yellow; the vision frame.
  std::array<std::array<RobotTrack, kMaxIds>, 2> robots_{};
  std::array<CommandHistory, kMaxIds> commands_{};
  BallTrack ball_;
  // The last chip each of our robots was commanded: when it took effect, and its speed.
  struct ChipCommand {
    double t_s = -1e9;
    double speed_mps = 0.0;
  };
  std::array<ChipCommand, kMaxIds> chip_commands_{};
  struct ChipFlight {
    bool active = false;
    Vec2 start_m{0.0, 0.0};
    Vec2 dir{1.0, 0.0};
    double along_mps = 0.0;  // along the floor
    double up_mps = 0.0;     // vertical, at the kick
    double t0_s = 0.0;
    [[nodiscard]] double landing_s() const { return t0_s + 2.0 * up_mps / kGravity_mps2; }
  };
  ChipFlight flight_;

  double latest_capture_s_;
  double t_ref_s_ = 0.0;        // the time the tracks describe: the latest capture, or later
  double capture_lag_s_ = 0.0;  // now_s - capture time of the newest frame, when it arrived
  bool have_world_ = false;
  World last_world_;
  World next_;  // the world being built in update(), swapped with last_world_ at its end

  // Scratch buffers, kept to avoid allocating every frame.
  std::vector<const DetectionFrame*> sorted_frames_;
  std::vector<const BallDetection*> group_balls_;
};

}  // namespace playmaker::world
