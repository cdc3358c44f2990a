#pragma once
// Assigning play roles to robots from a cost matrix (the seed paper, section 3.3;
// play-language-facts.md §1.8). The cost of a robot for a role is the role's tactic's estimated
// time to carry it out, with the role-switching bias already subtracted for the current holder.
// Pure functions: the executor builds the matrix, these pick.

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace playmaker::exec {

// Role-major: cost(r, k) is robot k's cost for role r. Roles are in priority order.
struct CostMatrix {
  int roles = 0;
  int robots = 0;
  std::vector<double> cost;  // roles * robots

  CostMatrix() = default;
  CostMatrix(int n_roles, int n_robots)
      : roles(n_roles), robots(n_robots), cost(static_cast<std::size_t>(n_roles * n_robots), 0.0) {}
  [[nodiscard]] double& at(int r, int k) { return cost[static_cast<std::size_t>(r * robots + k)]; }
  [[nodiscard]] double at(int r, int k) const {
    return cost[static_cast<std::size_t>(r * robots + k)];
  }
};

// Both methods: `pinned[r]` (when not -1) is the robot role r keeps whatever it costs (a busy
// tactic); `pinned` may be empty. Of the other roles, the first ones in priority order are filled,
// as many as there are robots left, and the rest stay unfilled (-1). Returns the robot of each
// role.

// CMDragons: each role in priority order takes the cheapest robot left (ties: the lower index).
[[nodiscard]] std::vector<int> assign_greedy(const CostMatrix& m, std::span<const int> pinned);
// The same, asking `cost(role, robot)` only for the pairs it needs (roles that get a robot, robots
// still free): 4 + 3 + 2 + 1 estimates for four roles instead of 16. Estimates are what a frame's
// strategy time goes to.
[[nodiscard]] std::vector<int> assign_greedy(int roles, int robots, std::span<const int> pinned,
                                             const std::function<double(int, int)>& cost);

// What assign_greedy works in. A caller that assigns every frame keeps one, so that once warmed
// up an assignment allocates nothing (pass the cost as std::ref(lambda): a std::function holding
// a reference_wrapper does not allocate either).
struct AssignmentScratch {
  std::vector<int> assignment;    // the result, per role (-1: no robot)
  std::vector<char> robot_taken;  // per robot
  std::vector<int> to_fill;       // unpinned roles that get a robot, in priority order
};
// assign_greedy into scratch.assignment.
void assign_greedy(int roles, int robots, std::span<const int> pinned,
                   const std::function<double(int, int)>& cost, AssignmentScratch& scratch);

// Within priority tiers, the assignment of least total cost (Hungarian method). `tier_ends` are
// role counts closing each tier (e.g. {1}: role 1 alone first, then the rest together), in
// increasing order; a tier takes its robots before the next tier is solved, so a higher tier's
// choice never depends on a lower one. With one role per tier this is assign_greedy.
[[nodiscard]] std::vector<int> assign_optimal(const CostMatrix& m, std::span<const int> pinned,
                                              std::span<const int> tier_ends);

// The least-total-cost assignment of every role (row) to a distinct robot (column), for
// roles <= robots. Non-finite costs count as very large. Returns the robot of each role.
[[nodiscard]] std::vector<int> hungarian(const CostMatrix& m);

// Sum of the costs of the filled roles of `assignment`.
[[nodiscard]] double total_cost(const CostMatrix& m, std::span<const int> assignment);

// The robots that run the safe default (extras, holders of a role without a tactic) and its
// variants (executor.extra_robot_tactics, `variants` of them): assigned like roles, so that two
// defaults never make robots cross each other to swap places. Each variant in order takes the
// cheapest robot left by `time_s(variant, robot)` (non-finite counts as 1e6 s), less
// `switch_bias_s` where `previous[robot]` (last frame's variant, -1: none) is that variant; robots
// beyond the variants wrap around to the first ones, in robot order. Returns each robot's variant.
[[nodiscard]] std::vector<std::size_t> assign_default_variants(
    std::size_t variants, std::span<const int> previous, double switch_bias_s,
    const std::function<double(int variant, int robot)>& time_s);

// The role (0-based) that `robot_id` holds in `role_robot_ids` (-1: unfilled), or -1.
[[nodiscard]] int role_of(std::span<const int> role_robot_ids, int robot_id);
// The highest-priority filled role, or -1: the one that moves on our restart.
[[nodiscard]] int top_role(std::span<const int> role_robot_ids);

}  // namespace playmaker::exec
