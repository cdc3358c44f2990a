#include "playmaker/exec/role_assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace playmaker::exec {
namespace {

// Finite stand-in for an impossible assignment, so that sums and potentials stay finite.
constexpr double kHugeCost = 1e9;

[[nodiscard]] double finite_cost(double c) {
  return std::isfinite(c) ? c : kHugeCost;
}

using Prepared = AssignmentScratch;

void prepare(int roles, int robots, std::span<const int> pinned, Prepared& p) {
  p.assignment.assign(static_cast<std::size_t>(roles), -1);
  p.robot_taken.assign(static_cast<std::size_t>(robots), 0);
  p.to_fill.clear();
  for (int r = 0; r < roles && r < static_cast<int>(pinned.size()); ++r) {
    const int k = pinned[static_cast<std::size_t>(r)];
    if (k >= 0 && k < robots && !p.robot_taken[static_cast<std::size_t>(k)]) {
      p.assignment[static_cast<std::size_t>(r)] = k;
      p.robot_taken[static_cast<std::size_t>(k)] = 1;
    }
  }
  int free_robots = 0;
  for (char t : p.robot_taken) free_robots += t ? 0 : 1;
  for (int r = 0; r < roles && free_robots > 0; ++r) {
    if (p.assignment[static_cast<std::size_t>(r)] >= 0) continue;
    p.to_fill.push_back(r);
    --free_robots;
  }
}

}  // namespace

std::vector<int> assign_greedy(const CostMatrix& m, std::span<const int> pinned) {
  return assign_greedy(m.roles, m.robots, pinned, [&m](int r, int k) { return m.at(r, k); });
}

std::vector<int> assign_greedy(int roles, int robots, std::span<const int> pinned,
                               const std::function<double(int, int)>& cost) {
  AssignmentScratch scratch;
  assign_greedy(roles, robots, pinned, cost, scratch);
  return std::move(scratch.assignment);
}

void assign_greedy(int roles, int robots, std::span<const int> pinned,
                   const std::function<double(int, int)>& cost, AssignmentScratch& p) {
  prepare(roles, robots, pinned, p);
  for (int r : p.to_fill) {
    int best = -1;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int k = 0; k < robots; ++k) {
      if (p.robot_taken[static_cast<std::size_t>(k)]) continue;
      const double c = finite_cost(cost(r, k));
      if (best < 0 || c < best_cost) {
        best = k;
        best_cost = c;
      }
    }
    if (best < 0) break;
    p.assignment[static_cast<std::size_t>(r)] = best;
    p.robot_taken[static_cast<std::size_t>(best)] = 1;
  }
}

std::vector<int> assign_optimal(const CostMatrix& m, std::span<const int> pinned,
                                std::span<const int> tier_ends) {
  Prepared p;
  prepare(m.roles, m.robots, pinned, p);
  std::size_t next = 0;
  std::size_t tier = 0;
  while (next < p.to_fill.size()) {
    // Roles of this tier: those below the tier's end (the last tier takes the rest).
    const int end = tier < tier_ends.size() ? tier_ends[tier] : m.roles;
    ++tier;
    std::vector<int> tier_roles;
    while (next < p.to_fill.size() && p.to_fill[next] < end)
      tier_roles.push_back(p.to_fill[next++]);
    if (tier_roles.empty()) continue;
    std::vector<int> free;
    for (int k = 0; k < m.robots; ++k)
      if (!p.robot_taken[static_cast<std::size_t>(k)]) free.push_back(k);
    CostMatrix sub(static_cast<int>(tier_roles.size()), static_cast<int>(free.size()));
    for (int i = 0; i < sub.roles; ++i)
      for (int j = 0; j < sub.robots; ++j)
        sub.at(i, j) =
            m.at(tier_roles[static_cast<std::size_t>(i)], free[static_cast<std::size_t>(j)]);
    const std::vector<int> sol = hungarian(sub);
    for (int i = 0; i < sub.roles; ++i) {
      const int j = sol[static_cast<std::size_t>(i)];
      if (j < 0) continue;
      const int k = free[static_cast<std::size_t>(j)];
      p.assignment[static_cast<std::size_t>(tier_roles[static_cast<std::size_t>(i)])] = k;
      p.robot_taken[static_cast<std::size_t>(k)] = 1;
    }
  }
  return p.assignment;
}

std::vector<int> hungarian(const CostMatrix& m) {
  // The potentials form of the Hungarian method (Kuhn-Munkres), O(n^2 m), 1-based inside.
  const int n = m.roles;
  const int cols = m.robots;
  std::vector<int> result(static_cast<std::size_t>(n), -1);
  if (n == 0 || cols < n) return result;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<std::size_t>(n + 1), 0.0),
      v(static_cast<std::size_t>(cols + 1), 0.0);
  std::vector<int> p(static_cast<std::size_t>(cols + 1), 0),
      way(static_cast<std::size_t>(cols + 1), 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(static_cast<std::size_t>(cols + 1), inf);
    std::vector<char> used(static_cast<std::size_t>(cols + 1), 0);
    do {
      used[static_cast<std::size_t>(j0)] = 1;
      const int i0 = p[static_cast<std::size_t>(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= cols; ++j) {
        if (used[static_cast<std::size_t>(j)]) continue;
        const double cur = finite_cost(m.at(i0 - 1, j - 1)) - u[static_cast<std::size_t>(i0)] -
                           v[static_cast<std::size_t>(j)];
        if (cur < minv[static_cast<std::size_t>(j)]) {
          minv[static_cast<std::size_t>(j)] = cur;
          way[static_cast<std::size_t>(j)] = j0;
        }
        if (minv[static_cast<std::size_t>(j)] < delta) {
          delta = minv[static_cast<std::size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= cols; ++j) {
        if (used[static_cast<std::size_t>(j)]) {
          u[static_cast<std::size_t>(p[static_cast<std::size_t>(j)])] += delta;
          v[static_cast<std::size_t>(j)] -= delta;
        } else {
          minv[static_cast<std::size_t>(j)] -= delta;
        }
      }
      j0 = j1;
    } while (p[static_cast<std::size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<std::size_t>(j0)];
      p[static_cast<std::size_t>(j0)] = p[static_cast<std::size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  for (int j = 1; j <= cols; ++j)
    if (p[static_cast<std::size_t>(j)] > 0)
      result[static_cast<std::size_t>(p[static_cast<std::size_t>(j)] - 1)] = j - 1;
  return result;
}

double total_cost(const CostMatrix& m, std::span<const int> assignment) {
  double sum = 0.0;
  for (int r = 0; r < m.roles && r < static_cast<int>(assignment.size()); ++r) {
    const int k = assignment[static_cast<std::size_t>(r)];
    if (k >= 0 && k < m.robots) sum += finite_cost(m.at(r, k));
  }
  return sum;
}

std::vector<std::size_t> assign_default_variants(
    std::size_t variants, std::span<const int> previous, double switch_bias_s,
    const std::function<double(int variant, int robot)>& time_s) {
  const std::size_t robots = previous.size();
  std::vector<std::size_t> variant(robots, 0);
  if (robots == 0 || variants == 0) return variant;
  const int n_variants = static_cast<int>(std::min(variants, robots));
  const std::vector<int> pick =
      assign_greedy(n_variants, static_cast<int>(robots), {}, [&](int v, int k) {
        double t = time_s(v, k);
        if (!std::isfinite(t)) t = 1e6;
        if (previous[static_cast<std::size_t>(k)] == v) t -= switch_bias_s;
        return t;
      });
  std::vector<bool> taken(robots, false);
  for (int v = 0; v < n_variants; ++v) {
    const int k = pick[static_cast<std::size_t>(v)];
    if (k < 0) continue;
    variant[static_cast<std::size_t>(k)] = static_cast<std::size_t>(v);
    taken[static_cast<std::size_t>(k)] = true;
  }
  std::size_t next = 0;
  for (std::size_t k = 0; k < robots; ++k)
    if (!taken[k]) variant[k] = next++ % variants;
  return variant;
}

int role_of(std::span<const int> role_robot_ids, int robot_id) {
  for (std::size_t r = 0; r < role_robot_ids.size(); ++r)
    if (role_robot_ids[r] == robot_id) return static_cast<int>(r);
  return -1;
}

int top_role(std::span<const int> role_robot_ids) {
  for (std::size_t r = 0; r < role_robot_ids.size(); ++r)
    if (role_robot_ids[r] >= 0) return static_cast<int>(r);
  return -1;
}

}  // namespace playmaker::exec
