#pragma once
// ERRT path planning (Bruce & Veloso, "Real-Time Randomized Path Planning for Robot Navigation",
// IROS 2002): an RRT that extends toward the goal with probability p_goal, toward a random point of
// a cache of waypoints from earlier successful plans with probability p_waypoint, and toward a
// uniformly random point otherwise. Defaults are CMDragons'02's (play-language-facts.md §1.11).
//
// On top of the paper, as SSL teams do: the straight line is tried first; the previous frame's
// path is kept while it stays collision-free; every new node also tries to connect straight to the
// goal; the found path is shortcut and its corners are cut; a path much longer than the straight
// line is re-planned a few times and the shortest kept.
//
// The planner works on a plain PlanRequest of core types, so that it is testable without a World.
// Collision model (the configuration space of a disc robot of radius robot_radius_m):
//   - circle obstacle c: the robot's centre keeps |p - c.center| >= c.radius_m + robot_radius_m
//     (+ a margin that grows with our own speed, ErrtConfig::own_speed_margin_s);
//   - rectangle obstacle r: the centre keeps distance(r, p) >= robot_radius_m (r grown with
//     rounded corners), i.e. the robot's body never touches r;
//   - bounds: the centre stays inside bounds shrunk by robot_radius_m, i.e. the body stays inside.

#include <cstdint>
#include <vector>

#include "playmaker/core/config.h"
#include "playmaker/core/geometry.h"
#include "playmaker/core/random.h"

namespace playmaker::nav {

struct ErrtConfig {
  // ERRT itself (§1.11: path[i].init(400, 100, 0.15, 0.75, 100)).
  int max_nodes = 400;            // tree size limit per attempt
  int waypoint_cache_size = 100;  // points kept from earlier plans
  double p_goal = 0.15;           // probability of extending toward the goal
  double p_waypoint = 0.75;       // probability of extending toward a cached waypoint
  double step_m = 0.1;            // extension length
  // Extension attempts per tree before giving up (failed extensions add no node). 3 × max_nodes:
  // in the 10,000-scene test no successful plan needed more than ~1,000.
  int max_extend_attempts = 1200;
  // The same for the retries below, which mostly confirm that nothing better exists.
  int retry_extend_attempts = 1200;

  // SSL improvements.
  bool reuse_previous_path = true;
  // The previous path is reused only while the goal stays this close to the previous goal.
  double reuse_goal_tolerance_m = 0.1;
  // While reusing, a fresh plan is tried every this many frames and taken when it is shorter
  // than the reused path by at least switch_gain (relative); 0 disables the refresh.
  int refresh_period_frames = 15;
  double switch_gain = 0.1;
  // Corner-cutting passes after the shortcut (each pass: cut every corner as far as it is free,
  // then shortcut again). 3 passes bring paths to within a few % of the taut path; more gain <1 %.
  int smoothing_passes = 3;
  // A smoothed path longer than quality_ratio × a lower bound of the shortest (the straight line,
  // or the way around the circle it crosses that needs the longest detour) may have gone around
  // the wrong side of something: up to quality_retries more trees, alternately grown from the
  // goal and from the start, sampling narrow gaps and obstacle boundaries, and informed (they
  // only explore what could beat the best path so far); the shortest is kept. 4 retries: on
  // 50,000 random 10-robot scenes no path was then over 1.3 × the shortest (3: 1 in 10,000).
  double quality_ratio = 1.25;
  int quality_retries = 4;
  // When no path is found, up to this many more trees with samples along the obstacles (narrow
  // gaps); not again on the next frame toward the same goal.
  int failure_retries = 2;
  // A goal no path reached is searched for again only every this many frames while it stays
  // within failed_goal_hold_m; in between, what was found toward it (the partial path, as
  // far as it is still free) is followed, or the robot stays. A goal in a pocket (a blocker's
  // target between the defense area, the goal line and another robot) otherwise cost a full tree
  // every frame: with 2002's main.plb, half of BM_Tick's planning time. 1 (the paper's ERRT):
  // every frame; config/nav.yaml ships 6.
  int failed_goal_replan_frames = 1;
  double failed_goal_hold_m = 0.02;
  // Our own speed inflates every circle obstacle by speed × own_speed_margin_s, at most
  // max_own_speed_margin_m, so that a fast robot keeps further away (it cannot swerve as quickly).
  double own_speed_margin_s = 0.02;
  double max_own_speed_margin_m = 0.04;

  // The retries' sampler (narrow gaps and obstacle boundaries, see quality_ratio). A sample that
  // is not the goal (p_goal) is a narrow gap with probability p_gap, else a point just outside a
  // random obstacle with probability p_boundary, else uniform (or in the informed ellipse).
  // 0.4 and 0.5 were set with that sampler and quality_retries (commit 615d7ff), against the
  // 10,000-scene test (tests/nav: no path over 1.3 × the visibility-graph shortest); they have
  // not been swept on their own since.
  double p_gap = 0.4;
  double p_boundary = 0.5;
  // A boundary sample lies up to this many step_m outside its obstacle (uniformly): 0.5 keeps it
  // within half an extension of the boundary; set with p_gap and p_boundary.
  double boundary_offset_steps = 0.5;
  // Gaps narrower than this between two obstacles, or an obstacle and the wall, are sampled:
  // wider ones are found by the uniform samples of a tree of 400 nodes (set on the random scenes
  // with the defaults above).
  double max_gap_m = 0.3;
  // A tree gives up after this many extension attempts in a row added no node (blocked, or
  // outside the informed bound). Set on the random scenes (commit 9facfcc): lower ones start to
  // cost found paths or path quality.
  int max_idle_attempts = 100;
  int max_idle_attempts_informed = 50;

  bool operator==(const ErrtConfig&) const = default;
};

// Reads the keys of ErrtConfig (same names) from `node`; unknown keys are errors.
void read(config::Node& node, ErrtConfig& cfg);

struct PlanRequest {
  Vec2 start_m{0.0, 0.0};        // robot centre now, attack frame
  Vec2 goal_m{0.0, 0.0};         // where the centre should go
  Vec2 start_vel_mps{0.0, 0.0};  // current velocity, attack frame (for the speed margin)
  std::vector<Circle> circles;   // robots (radius incl. their speed margin), the ball when asked
  std::vector<Rect> rects;       // defense areas, goals
  // The area the body must stay in (the walled area, or the playing area plus a margin). Random
  // samples are drawn from it, so it must be the real field. Default: the F180-2002 walled area.
  Rect bounds{{-1.4, -1.2}, {1.4, 1.2}};
  double robot_radius_m = 0.09;

  bool operator==(const PlanRequest&) const = default;
};

enum class PlanStatus {
  kStraight,  // the straight line to the goal is free
  kReused,    // the previous frame's path, still free
  kPlanned,   // a new ERRT plan reaches the goal
  kPartial,   // no path: the path toward the tree node closest to the goal
  kStopped,   // no path and no progress: stay (waypoints is just the start)
};

struct PlanResult {
  // waypoints[0] is the start; the last one is the goal (when found), or where the partial path
  // ends. Every segment is collision-free, except the first one when the start was inside an
  // obstacle (it is then the shortest way out).
  std::vector<Vec2> waypoints;
  bool found = false;  // reaches goal_m (which may have been moved out of an obstacle)
  PlanStatus status = PlanStatus::kStopped;
  bool start_in_obstacle = false;  // the first segment leaves an obstacle
  bool goal_moved = false;         // the requested goal was inside an obstacle
  Vec2 goal_m{0.0, 0.0};           // the goal actually planned to
  double length_m = 0.0;           // along the waypoints
  int nodes = 0;                   // tree nodes built this call (all attempts)

  bool operator==(const PlanResult&) const = default;
};

// One per robot: it owns the waypoint cache and the previous path, so that the plan of one frame
// carries over to the next. Copyable: a copy continues with the same cache, previous path and
// random sequence (a seeded run repeats exactly; the copy's buffers are reserved again as it
// needs them). Not thread-safe; distinct planners are independent. After construction, plan()
// into a PlanResult it has filled before does not allocate unless a request has more obstacles
// than any before it, or larger bounds (tests/alloc checks it).
class PathPlanner {
 public:
  explicit PathPlanner(const ErrtConfig& cfg = {}, std::uint64_t seed = 1);

  // Plans from req.start_m to req.goal_m. Never throws; a request with NaNs or an empty bounds
  // rectangle gives kStopped.
  [[nodiscard]] PlanResult plan(const PlanRequest& req);
  // As plan(), into `out`, reusing its storage.
  void plan(const PlanRequest& req, PlanResult& out);

  // Forgets the previous path (e.g. when the robot's tactic changes); keeps the waypoint cache.
  void clear_previous_path();
  [[nodiscard]] const ErrtConfig& config() const { return cfg_; }
  [[nodiscard]] const std::vector<Vec2>& waypoint_cache() const { return cache_; }

 private:
  // The collision model of the current request (see the top of this file).
  [[nodiscard]] bool point_free(const Vec2& p) const;
  [[nodiscard]] bool segment_free(const Vec2& a, const Vec2& b) const;
  // The two halves of segment_free once both ends are inside the bounds.
  [[nodiscard]] bool clear_of_circles(const Vec2& a, const Vec2& b) const;
  [[nodiscard]] bool clear_of_rects(const Vec2& a, const Vec2& b) const;
  void build_obstacles(const PlanRequest& req);
  [[nodiscard]] Vec2 nearest_free_point(const Vec2& p) const;
  enum class Sampler {
    kErrt,      // the paper's: goal, cached waypoint, or uniform
    kBoundary,  // goal, a narrow gap, just outside a random obstacle, or uniform
  };
  void find_gaps();  // into gaps_
  // A lower bound of the shortest free path from a to b (both free).
  [[nodiscard]] double length_lower_bound(const Vec2& a, const Vec2& b) const;
  void grid_add(std::size_t node);
  [[nodiscard]] std::size_t nearest(const Vec2& p, double& d2_out) const;
  // One tree from `start` to `goal`; the tree path (start first) into raw_. Returns true when it
  // reaches the goal; otherwise raw_ ends at the node closest to the goal. With a finite
  // max_len_m only paths that could be shorter than it are explored.
  bool run_errt(const Vec2& start, const Vec2& goal, Sampler sampler, double max_len_m, int& nodes);
  // The pieces of run_errt. Each draws from rng_ in the order the tree needs: the seeded
  // sequence, and so every plan, depends on it.
  struct TreeSampling;
  struct TreeEnd;
  enum class Extension {
    kAtTarget,     // the nearest node is the target already: nothing to add
    kBlocked,      // the step is not free (or cannot lead to a shorter path)
    kAdded,        // one node more
    kReachedGoal,  // the new node sees the goal: the goal is the last node
  };
  [[nodiscard]] TreeSampling tree_sampling(const Vec2& start, const Vec2& goal, Sampler sampler,
                                           double max_len_m) const;
  void start_tree(const Vec2& root);
  void push_node(const Vec2& p, double cost, int parent);
  [[nodiscard]] Vec2 sample_target(const TreeSampling& s, const Vec2& goal, bool& connect);
  [[nodiscard]] Vec2 sample_near_obstacle(int n_obstacles);
  [[nodiscard]] Extension extend(const TreeSampling& s, const Vec2& target, bool connect,
                                 const Vec2& goal, TreeEnd& end);
  // The pieces of plan() once the start and goal are free: the path to take (null: none), with
  // out's status, found and nodes set.
  [[nodiscard]] const std::vector<Vec2>* choose_path(const Vec2& from, const Vec2& goal,
                                                     PlanResult& out);
  [[nodiscard]] const std::vector<Vec2>* plan_new_path(const Vec2& from, const Vec2& goal,
                                                       bool reused, PlanResult& out);
  // More trees after the first: with gap and boundary samples when it found nothing (true when
  // one does, into best_), and informed by best_len while the path is long (the shortest kept).
  [[nodiscard]] bool retry_after_failure(const Vec2& from, const Vec2& goal, int& nodes,
                                         double& best_len);
  void retry_for_quality(const Vec2& from, const Vec2& goal, int& nodes, double& best_len);
  void ensure_gaps();  // find_gaps() once per plan, when a retry first needs them
  // Shortcuts and corner-cuts `path` in place (path[0] and the last point stay).
  void smooth(std::vector<Vec2>& path);
  void shortcut(std::vector<Vec2>& path);
  // The previous path from `start` on, if still free and toward nearly the same goal, into tmp_.
  bool try_reuse(const Vec2& start, const Vec2& goal);
  // The last failed search's partial path from `start` on, if still free, into tmp_.
  bool try_follow_partial(const Vec2& start);
  // Shared by the two above, with `path`'s last point read as `last`: the furthest point of it
  // `start` sees (0: none), and tmp_ = start, then the path from there if every segment is free.
  [[nodiscard]] std::size_t furthest_seen(const Vec2& start, const std::vector<Vec2>& path,
                                          const Vec2& last) const;
  bool resume_into_tmp(const Vec2& start, const std::vector<Vec2>& path, std::size_t from,
                       const Vec2& last);
  void add_to_cache(const std::vector<Vec2>& path);
  // What the path buffers are reserved for: a tree path (max_nodes + 1 points) with every
  // corner cut once.
  [[nodiscard]] std::size_t path_capacity() const {
    return 2 * (static_cast<std::size_t>(cfg_.max_nodes) + 2);
  }

  ErrtConfig cfg_;
  Rng rng_;
  std::vector<Vec2> cache_;  // up to cfg_.waypoint_cache_size points
  std::vector<Vec2> previous_path_;
  Vec2 previous_goal_m_{0.0, 0.0};
  int frames_since_plan_ = 0;
  bool has_failed_goal_ = false;  // the last plan found no path toward failed_goal_m_
  Vec2 failed_goal_m_{0.0, 0.0};
  int frames_since_failure_ = 0;
  std::vector<Vec2> partial_path_;  // the last failed search's partial path (may be empty)

  // Scratch, kept between calls only to avoid allocation.
  std::vector<double> cx_, cy_, cr2_;                     // inflated circles (SoA)
  std::vector<double> circle_blocks_;                     // the same, blocked for segment_free
  std::vector<double> rx0_, ry0_, rx1_, ry1_;             // rectangles (SoA)...
  double rg_ = 0.0;                                       // ...grown by this, rounded
  double bx0_ = 0.0, by0_ = 0.0, bx1_ = 0.0, by1_ = 0.0;  // shrunk bounds
  std::vector<double> nx_, ny_, cost_;                    // tree nodes (SoA), cost from root
  std::vector<int> parent_;
  // The nearest-neighbour grid over the tree (see nearest()).
  bool grid_on_ = false;
  double grid_cell_m_ = 0.2;
  int grid_w_ = 0, grid_h_ = 0;
  std::vector<int> grid_head_, grid_next_;
  int grid_tx0_ = 0, grid_ty0_ = 0, grid_tx1_ = -1, grid_ty1_ = -1;  // cells the tree covers
  std::vector<Vec2> raw_, tmp_, best_, work_, gaps_;
  bool gaps_ready_ = false;  // gaps_ holds this plan's gaps
};

[[nodiscard]] double path_length(const std::vector<Vec2>& waypoints);

}  // namespace playmaker::nav
