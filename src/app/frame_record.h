#pragma once
// Playmaker's own frame record for an SSL log (proto/playmaker_frame.proto, io/ssl_log.h type
// kPlaymakerFrame): one team's controller after one tick — the tracked world, the predicates
// that hold, the game state, the play and its step, each robot's role, tactic, target, planned
// path and the command sent, the plays' statistics when they change — and the tick's time.
//
// The record leaves out what did not change since the team's previous one (the play, the game
// phase, a robot's tactic), so both sides keep state: one FrameRecordEncoder per controller, one
// FrameRecordDecoder per log (it keeps each team's apart). Every kKeyRecordPeriodS of loop time
// (and first) the encoder writes a key record, with everything absolute: a reader may skip the
// records before a key record of a team and start decoding that team there.
//
//   FrameRecordEncoder enc;                        // per controller
//   recorder.record({t, kPlaymakerFrame, enc.encode(controller, commands, now_s, tick_s)});
//   // or off the frame: snapshot.take(controller, ...) on it, enc.encode(snapshot) elsewhere
//   FrameRecordDecoder dec;                        // per log, records in order
//   if (auto f = dec.decode(record.payload)) use(f->us, f->play, ...);

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "controller.h"
#include "playmaker/core/geometry.h"
#include "playmaker/core/referee.h"
#include "playmaker/core/robot_command.h"
#include "playmaker/core/team.h"
#include "playmaker/exec/strategy.h"

namespace playmaker::log {
class TeamFrame;
}

namespace playmaker::app {

// One of our robots in a frame record, in the record's units turned back into ours (metres,
// radians, seconds; attack frame), to the record's precision (mm, cm, cm/s, 0.01 rad).
struct RecordedRobot {
  int id = -1;
  Vec2 pos_m{0.0, 0.0};
  double theta_rad = 0.0;
  Vec2 vel_mps{0.0, 0.0};
  bool seen = true;
  int role_index = -1;  // -1: none
  std::string tactic;   // "" none
  Vec2 target_m{0.0, 0.0};
  std::vector<Vec2> path_m;  // after the robot's position
  // The command sent (robot frame).
  Vec2 cmd_vel_mps{0.0, 0.0};
  double cmd_angular_radps = 0.0;
  double kick_mps = 0.0;
  double dribbler = 0.0;
  bool halt = false;
  bool operator==(const RecordedRobot&) const = default;
};

struct RecordedOpponent {
  int id = -1;
  Vec2 pos_m{0.0, 0.0};
  bool operator==(const RecordedOpponent&) const = default;
};

struct RecordedFrame {
  TeamColor team = TeamColor::kBlue;
  double now_s = 0.0;  // the tick's loop time
  double world_t_s = 0.0;
  double tick_s = 0.0;  // wall clock the tick took
  std::string game_phase;
  int our_score = 0;
  int their_score = 0;
  std::uint32_t predicates = 0;  // bit i: world::kPredicates[i] holds
  std::string play;              // "" none
  int step = 0;
  std::optional<Vec2> ball_m;
  Vec2 ball_vel_mps{0.0, 0.0};
  std::vector<RecordedRobot> us;
  std::vector<RecordedOpponent> them;
  bool vision_stale = false;
  bool defends_positive_x = false;
  // The first record's: the controller's seed, robots and goalie (-1: none).
  std::optional<std::uint64_t> seed;
  std::vector<int> robot_ids;
  int goalie_id = -1;
  bool team_defends_positive_x = false;   // the configuration's (the referee's side rules)
  std::optional<double> world_latency_s;  // the world model's latency compensation
  std::vector<double> referee_t_s;        // this tick's referee messages' arrival (loop clock)
  std::vector<exec::PlayStats> plays;     // those that changed with this frame (the first: all)

  // A point of this record (attack frame) in the vision frame, and an angle.
  [[nodiscard]] Vec2 to_vision(const Vec2& p) const { return defends_positive_x ? Vec2(-p) : p; }
  [[nodiscard]] double angle_to_vision(double a) const;
  bool operator==(const RecordedFrame&) const = default;
};

// A position in the record's whole units (mm or cm).
struct RecordPoint {
  std::int32_t x = 0;
  std::int32_t y = 0;
  bool operator==(const RecordPoint&) const = default;
};

// What a record leaves out when it did not change, per robot (encoder and decoder alike).
struct RecordedRobotState {
  std::string tactic;
  std::optional<RecordPoint> target_cm;
  std::optional<RecordPoint> pos_mm;
  std::int32_t theta_crad = 0;
};

// What `playmaker log info` needs of a frame record, read without the rest (the robots, the
// opponents): its team, the tick's time, the play when the record names it (it changed), and the
// plays' statistics it carries. nullopt when it is not a TeamFrame. Stateless.
struct FrameRecordSummary {
  TeamColor team = TeamColor::kBlue;
  double tick_s = 0.0;
  std::optional<std::string> play;
  std::vector<exec::PlayStats> plays;
};
[[nodiscard]] std::optional<FrameRecordSummary> summarise_frame_record(std::string_view payload);

inline constexpr double kKeyRecordPeriodS = 2.0;
// Whether a frame record is a key record, and of which team, read off the wire without parsing
// the rest; nullopt when it is not a TeamFrame. Stateless.
struct FrameRecordKind {
  TeamColor team = TeamColor::kBlue;
  bool key = false;
};
[[nodiscard]] std::optional<FrameRecordKind> frame_record_kind(std::string_view payload);

// What a frame record is made of, copied out of a controller after its tick so that the record
// can be serialised elsewhere (on the log's writer thread: app/tick_records.h). Refilled by
// assignment, a warmed-up snapshot allocates nothing.
struct FrameSnapshot {
  world::World world;
  TickTrace trace;
  TeamCommands commands;
  bool flipped = false;
  double now_s = 0.0;
  double tick_s = 0.0;
  std::vector<double> referee_t_s;
  // The controller's configuration, for the first record.
  std::uint64_t seed = 0;
  std::vector<int> robot_ids;
  int goalie_id = -1;
  bool team_defends_positive_x = false;
  double world_latency_s = 0.0;
  // The strategy's statistics, as of stats_version (copied only when that changed).
  std::uint64_t stats_version = 0;
  std::vector<exec::PlayStats> stats;

  // Refills this snapshot from `controller`'s last tick at loop time `now_s`, which was given
  // `referee`, sent `commands` and took `tick_s`.
  void take(const Controller& controller, const TeamCommands& commands, double now_s, double tick_s,
            std::span<const RefereeMessage> referee);
};

class FrameRecordEncoder {
 public:
  FrameRecordEncoder();
  ~FrameRecordEncoder();
  FrameRecordEncoder(FrameRecordEncoder&&) noexcept;
  FrameRecordEncoder& operator=(FrameRecordEncoder&&) noexcept;

  // The serialised playmaker.log.TeamFrame for `controller`'s last tick at loop time `now_s`,
  // which was given `referee`, sent `commands` and took `tick_s`.
  [[nodiscard]] std::string encode(const Controller& controller, const TeamCommands& commands,
                                   double now_s, double tick_s,
                                   std::span<const RefereeMessage> referee = {});
  // The same from a snapshot of it (the records of one controller in order, on any one thread).
  [[nodiscard]] std::string encode(const FrameSnapshot& snapshot);

 private:
  bool first_ = true;
  std::string play_;
  std::string phase_;
  std::map<int, RecordedRobotState> robots_;  // by id
  std::map<int, std::optional<RecordPoint>> them_cm_;
  std::optional<RecordPoint> ball_mm_;
  std::uint64_t now_bits_ = 0;
  double next_key_s_ = 0.0;
  std::unique_ptr<playmaker::log::TeamFrame> message_;  // refilled every record
  std::unique_ptr<FrameSnapshot> snapshot_;             // encode(controller, ...)'s
  std::uint64_t stats_version_ = 0;
  std::vector<exec::PlayStats> stats_;
};

class FrameRecordDecoder {
 public:
  FrameRecordDecoder();
  ~FrameRecordDecoder();
  FrameRecordDecoder(FrameRecordDecoder&&) noexcept;
  FrameRecordDecoder& operator=(FrameRecordDecoder&&) noexcept;

  // nullopt when `payload` is not a TeamFrame (or names no team).
  [[nodiscard]] std::optional<RecordedFrame> decode(std::string_view payload);
  // The same into `out`, reusing its storage; false (and `out` unspecified) when not a TeamFrame.
  [[nodiscard]] bool decode(std::string_view payload, RecordedFrame& out);

 private:
  struct TeamState {
    std::string play;
    std::string phase;
    std::map<int, RecordedRobotState> robots;
    std::map<int, std::optional<RecordPoint>> them_cm;
    std::optional<RecordPoint> ball_mm;
    std::uint64_t now_bits = 0;
  };
  std::map<TeamColor, TeamState> teams_;
  std::unique_ptr<playmaker::log::TeamFrame> message_;  // parsed into again and again
};

}  // namespace playmaker::app
