#pragma once
// The SSL rules a simulated match is checked against (issue 20): the fouls today's rules define
// that a referee would see in the simulator's truth — robots in the defense areas, robots too
// fast or too close to the ball during STOP, too close at the opponent's free kick or kickoff,
// too many robots on the field, a ball kicked too fast. The harness feeds it every frame after
// the physics step, and its report goes into the match report beside the safety report; tests
// require zero of a kind, or count and explain them. It only observes: nothing is penalised.
//
//   RulesMonitor rules(field, robot_model.radius_m);
//   rules.set_team(TeamColor::kBlue, {.robots = 6, .goalie_id = 5, .defends_positive_x = false});
//   sim.step();
//   rules.observe(sim.truth(), sim.referee(), sim.last_touch());
//   if (rules.report().episodes() > 0) ... rules.report().first_episodes
//
// Each rule is counted per team as robot-frames (a robot breaking it for a frame; a frame for
// the team-wide rules) and as episodes: a robot that starts breaking it, goes on for some frames
// and stops is one episode. The first kKeptEpisodes are kept as text for a test's message.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "playmaker/core/field.h"
#include "playmaker/core/referee.h"
#include "playmaker/core/team.h"
#include "playmaker/sim/truth.h"

namespace playmaker::sim {

// The limits and tolerances, from the SSL rules of 2024 (robocup-ssl.github.io/ssl-rules).
struct RulesConfig {
  // Defense area ("a robot touches the defense area with any part of its body"): a robot counts
  // when its centre is within its radius plus this of the area's rectangle. The field files'
  // sizes are to the lines' outer edges (the line belongs to the area it bounds), so the
  // rectangle already holds the line: a body that overlaps it touches the area.
  double defense_area_margin_m = 0.0;
  // STOP: robots slow to 1.5 m/s; the rules give a robot 2 s after the command to do so (and to
  // get 0.5 m from the ball), so neither is counted within stop_grace_s of the STOP. The speed
  // tolerance is the rules' 0.1 m/s ("robots ... exceed the limit by more than 0.1 m/s").
  double stop_speed_mps = 1.5;
  double stop_speed_tolerance_mps = 0.1;
  double stop_grace_s = 2.0;
  // STOP, ball placement and the opponent's free kick: 0.5 m between robot and ball; a robot
  // counts when its centre is nearer than the distance less the tolerance.
  double ball_distance_m = 0.5;
  double ball_distance_tolerance_m = 0.05;
  // A kickoff or free kick is taken (the ball in play) when the ball has moved this far from
  // where it lay at the command (the rules' 0.05 m).
  double ball_moved_m = 0.05;
  // Kickoff: every robot inside its own half, the defenders outside the centre circle; a robot
  // counts when its body crosses the halfway line or enters the circle by more than this.
  double kickoff_tolerance_m = 0.01;
  // The ball's speed limit (the rules' 6.5 m/s), and how far over it a ball may be: the truth is
  // exact, the referee's tracking is not.
  double max_ball_speed_mps = 6.5;
  double ball_speed_tolerance_mps = 0.05;

  bool operator==(const RulesConfig&) const = default;
};

enum class Rule {
  kOwnDefenseArea,       // a field robot (not the goalie) in its own defense area
  kOpponentDefenseArea,  // any robot in the opponent's defense area
  kStopSpeed,            // faster than the STOP limit after the grace period
  kStopDistance,         // nearer the ball than 0.5 m in STOP (or the other team's placement)
  kFreeKickDistance,     // nearer the ball than 0.5 m at the other team's free kick
  kKickoffPosition,      // outside its own half, or a defender in the centre circle, at a kickoff
  kTooManyRobots,        // more robots on the field than allowed (team-wide; frames)
  kBallSpeed,            // the ball over the speed limit, by the team that touched it last
};
inline constexpr int kRuleCount = 8;
[[nodiscard]] std::string_view to_string(Rule rule);

struct RuleCount {
  std::uint64_t frames = 0;    // robot-frames (frames for the team-wide rules)
  std::uint64_t episodes = 0;  // starts

  bool operator==(const RuleCount&) const = default;
};

struct TeamRulesReport {
  std::array<RuleCount, kRuleCount> rules{};

  [[nodiscard]] const RuleCount& operator[](Rule r) const {
    return rules[static_cast<std::size_t>(r)];
  }
  [[nodiscard]] RuleCount& operator[](Rule r) { return rules[static_cast<std::size_t>(r)]; }
  [[nodiscard]] std::uint64_t violations() const;
  [[nodiscard]] std::uint64_t episodes() const;
  bool operator==(const TeamRulesReport&) const = default;
};

struct RuleEpisode {
  Rule rule = Rule::kOwnDefenseArea;
  std::optional<TeamColor> team;  // nullopt: a fast ball nobody had touched
  int robot_id = -1;              // -1: a team-wide rule
  double t_s = 0.0;               // when it began
  std::string what;               // when, who and what, for a test's message

  bool operator==(const RuleEpisode&) const = default;
};

struct RulesReport {
  std::uint64_t frames = 0;        // frames observed (HALT included)
  std::uint64_t robot_frames = 0;  // robots times frames observed
  TeamRulesReport blue;
  TeamRulesReport yellow;
  RuleCount unattributed_ball_speed;  // a fast ball before anyone touched it
  double max_ball_speed_mps = 0.0;
  std::vector<RuleEpisode> first_episodes;  // the first kKeptEpisodes, in order

  [[nodiscard]] const TeamRulesReport& team(TeamColor c) const {
    return c == TeamColor::kBlue ? blue : yellow;
  }
  [[nodiscard]] TeamRulesReport& team(TeamColor c) { return c == TeamColor::kBlue ? blue : yellow; }
  [[nodiscard]] std::uint64_t violations() const {
    return blue.violations() + yellow.violations() + unattributed_ball_speed.frames;
  }
  [[nodiscard]] std::uint64_t episodes() const {
    return blue.episodes() + yellow.episodes() + unattributed_ball_speed.episodes;
  }
  bool operator==(const RulesReport&) const = default;
};

// What the monitor needs to know of a team.
struct RulesTeam {
  int robots = -1;     // the team's size as configured; -1: any number (a team not added)
  int goalie_id = -1;  // -1: no goalie
  // Before the referee names the ends (RefereeMessage::blue_on_positive_half).
  bool defends_positive_x = false;

  bool operator==(const RulesTeam&) const = default;
};

// Copyable value.
class RulesMonitor {
 public:
  static constexpr std::size_t kKeptEpisodes = 12;

  RulesMonitor(const FieldGeometry& field, double robot_radius_m, const RulesConfig& config = {});

  void set_team(TeamColor color, const RulesTeam& team);
  // The game controller's max_allowed_bots (a yellow card): from now on at most `robots` of that
  // team, or the team's size if that is smaller.
  void set_max_allowed(TeamColor color, int robots);

  // The simulator's state after a frame, the referee's state then, and which team touched the
  // ball last (nullopt: nobody since the last restart, or unknown).
  void observe(const TruthState& truth, const RefereeMessage& referee,
               std::optional<TeamColor> last_touch = std::nullopt);

  [[nodiscard]] const RulesReport& report() const { return report_; }
  [[nodiscard]] const RulesConfig& config() const { return config_; }

 private:
  // A slot per robot id (0..15) and one for the team-wide rules; a third team for the ball
  // nobody touched.
  static constexpr std::size_t kSlots = 17;
  static constexpr std::size_t kTeamSlot = 16;
  using Flags = std::array<std::array<std::array<bool, kSlots>, kRuleCount>, 3>;

  struct Restart {
    std::optional<TeamColor> free_kick;  // DIRECT_FREE_* or INDIRECT_FREE_* for this team
    std::optional<TeamColor> kickoff;    // PREPARE_KICKOFF_* (and its NORMAL_START) for this team
    std::optional<TeamColor> placing;    // BALL_PLACEMENT_* by this team
    bool stop = false;
    bool taken = false;  // the ball has moved from its spot since the command
    Vec2 ball_m{0.0, 0.0};
    double since_s = 0.0;
  };

  void new_command(const RefereeMessage& referee, const Vec2& ball_m, double t_s);
  void check_robot(const RobotTruth& r, const Vec2& ball_m, bool positive, double t_s);
  // Counts a violation now; a new episode when it was not going on the frame before. True when
  // that episode is to be kept (keep() then says what it was).
  bool flag(std::size_t team, Rule rule, std::size_t slot);
  void keep(Rule rule, std::optional<TeamColor> team, int id, double t_s, std::string what);

  FieldGeometry field_;
  double robot_radius_m_;
  RulesConfig config_;
  std::array<RulesTeam, 2> teams_{};
  std::array<int, 2> max_allowed_{-1, -1};  // -1: no card
  RulesReport report_;
  Restart restart_;
  RefereeCommand command_ = RefereeCommand::kHalt;
  std::uint32_t command_counter_ = 0;
  bool seen_ = false;
  Flags before_{};  // the violations going on in the frame before
  Flags now_{};
};

}  // namespace playmaker::sim
