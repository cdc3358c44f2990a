#pragma once
// A log played back for the live view (`playmaker view LOG`): a clock over the log's time that
// plays, pauses, steps, seeks and changes speed as the page asks, and the LogPlayer moment at
// that time. LogPlayer only reads forward: a seek back reopens the log and reads up to the time
// asked (about two seconds to the end of a 10-minute log).
//
//   Replay r("match.log.gz");
//   every display frame: for (m : server.take_messages()) r.handle(m);
//                        r.advance(wall_dt_s); fill_snapshot(r.moment(), s); r.describe(s.replay);
//
// Owns its LogPlayer: not copyable.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "log_player.h"
#include "playmaker/core/team.h"
#include "view/snapshot.h"

namespace playmaker::app::view {

// What the timeline under the page's seek bar marks.
struct TimelineMark {
  double t_s = 0.0;
  TeamColor team = TeamColor::kBlue;
  std::string play;  // a play change: the play started; empty: a goal by `team`
  bool operator==(const TimelineMark&) const = default;
};

class Replay {
 public:
  // Reads the log through once for its length and its timeline (goals, play changes), then
  // stands at its start, playing at 1x. Throws io::LogFormatError when `path` is not a log.
  explicit Replay(std::filesystem::path path, FieldGeometry field = {});
  Replay(const Replay&) = delete;
  Replay& operator=(const Replay&) = delete;

  // One message of the page (JSON): {"cmd":"play"}, {"cmd":"pause"}, {"cmd":"toggle"},
  // {"cmd":"seek","t_s":T}, {"cmd":"step","frames":N} (N may be negative; pauses),
  // {"cmd":"speed","x":X}. False (and nothing changes) when it is none of these.
  bool handle(std::string_view message);
  // Moves the clock on by `wall_dt_s` at the current speed when playing; at the end it pauses.
  void advance(double wall_dt_s);

  [[nodiscard]] double t_s() const { return t_s_; }
  [[nodiscard]] double duration_s() const { return duration_s_; }
  [[nodiscard]] bool playing() const { return playing_; }
  [[nodiscard]] double speed_x() const { return speed_x_; }
  // The log at t_s(): read up to it (reopened first when it lies behind).
  [[nodiscard]] const LogMoment& moment();
  void describe(ViewReplay& r) const;
  [[nodiscard]] const std::vector<TimelineMark>& timeline() const { return timeline_; }
  // {"duration_s": D, "marks": [{"t_s", "team", "goal": true} | {"t_s", "team", "play"}]}
  [[nodiscard]] std::string timeline_json() const;

  // How far a step of one frame moves: the simulator's and the cameras' usual 60 Hz.
  static constexpr double kFrameS = 1.0 / 60.0;
  // The timeline is sampled this often on the first read through.
  static constexpr double kTimelineStepS = 0.05;

 private:
  void seek(double t_s);

  std::filesystem::path path_;
  FieldGeometry field_;
  std::unique_ptr<LogPlayer> player_;
  double read_to_s_ = 0.0;  // the player has read up to this time
  double t_s_ = 0.0;
  double duration_s_ = 0.0;
  bool playing_ = true;
  double speed_x_ = 1.0;
  std::vector<TimelineMark> timeline_;
};

}  // namespace playmaker::app::view
