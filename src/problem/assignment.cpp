#include "tau4d/problem/assignment.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>

namespace tau4d {

std::vector<std::size_t> optimal_assignment(std::span<const double> cost, std::size_t n) {
  if (cost.size() != n * n) throw std::invalid_argument("optimal_assignment: cost is not n×n");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Rows 1..n are added one at a time; column 0 is a virtual start. row_of[j] is the row on
  // column j, u and v the dual potentials, so reduced costs c(i,j) − u_i − v_j stay ≥ 0.
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0), slack(n + 1);
  std::vector<std::size_t> row_of(n + 1, 0), came_from(n + 1, 0);
  std::vector<char> visited(n + 1);
  auto c = [&](std::size_t i, std::size_t j) { return cost[(i - 1) * n + (j - 1)]; };
  for (std::size_t row = 1; row <= n; ++row) {
    row_of[0] = row;
    std::size_t col = 0;
    std::fill(slack.begin(), slack.end(), kInf);
    std::fill(visited.begin(), visited.end(), 0);
    do {  // grow the shortest-path tree until it reaches a free column
      visited[col] = 1;
      const std::size_t i = row_of[col];
      double delta = kInf;
      std::size_t next = 0;
      for (std::size_t j = 1; j <= n; ++j) {
        if (visited[j]) continue;
        const double reduced = c(i, j) - u[i] - v[j];
        if (reduced < slack[j]) slack[j] = reduced, came_from[j] = col;
        if (slack[j] < delta) delta = slack[j], next = j;
      }
      for (std::size_t j = 0; j <= n; ++j) {
        if (visited[j]) {
          u[row_of[j]] += delta;
          v[j] -= delta;
        } else {
          slack[j] -= delta;
        }
      }
      col = next;
    } while (row_of[col] != 0);
    do {  // augment along the path back to the virtual column
      const std::size_t previous = came_from[col];
      row_of[col] = row_of[previous];
      col = previous;
    } while (col != 0);
  }
  std::vector<std::size_t> assignment(n);
  for (std::size_t j = 1; j <= n; ++j) assignment[row_of[j] - 1] = j - 1;
  return assignment;
}

std::vector<std::size_t> nearest_pairing(std::span<const Vec3> starts,
                                         std::span<const Vec3> goals) {
  if (starts.size() != goals.size()) throw std::invalid_argument("nearest_pairing: sizes differ");
  const std::size_t n = starts.size();
  if (n > kExactPairingMax) return auction_pairing(starts, goals).goal_of;
  std::vector<double> cost(n * n);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) cost[a * n + b] = (goals[b] - starts[a]).squaredNorm();
  return optimal_assignment(cost, n);
}

bool interchangeable(const UavSpec& a, const UavSpec& b) {
  if (a.start.time != b.start.time || a.waypoints.size() != b.waypoints.size()) return false;
  for (std::size_t w = 0; w < a.waypoints.size(); ++w) {
    if (a.waypoints[w].time != b.waypoints[w].time) return false;
  }
  return true;
}

std::vector<std::vector<std::size_t>> interchangeable_groups(const Scenario& sc) {
  // Keyed by the start time and the waypoint times.
  std::map<std::vector<double>, std::vector<std::size_t>> by_times;
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    std::vector<double> key{sc.uavs[i].start.time};
    for (const Waypoint& w : sc.uavs[i].waypoints) key.push_back(w.time);
    by_times[key].push_back(i);
  }
  std::vector<std::vector<std::size_t>> groups;
  for (auto& [key, members] : by_times) groups.push_back(std::move(members));
  return groups;
}

std::vector<std::size_t> assign_goals(const Scenario& sc) {
  const std::size_t n = sc.uavs.size();
  std::vector<std::size_t> goals_of(n);
  for (std::size_t i = 0; i < n; ++i) goals_of[i] = i;
  for (const std::vector<std::size_t>& members : interchangeable_groups(sc)) {
    const std::size_t m = members.size();
    if (m < 2) continue;
    if (m > kMaxAssignedGroup)
      throw std::length_error(std::to_string(m) + " interchangeable UAVs, at most " +
                              std::to_string(kMaxAssignedGroup) + " in one group");
    std::vector<Vec3> starts, goals;
    for (const std::size_t i : members) {
      starts.push_back(sc.uavs[i].start.position);
      goals.push_back(sc.uavs[i].waypoints.front().position);
    }
    const std::vector<std::size_t> pick = nearest_pairing(starts, goals);
    for (std::size_t a = 0; a < m; ++a) goals_of[members[a]] = members[pick[a]];
  }
  return goals_of;
}

Scenario with_assignment(const Scenario& sc, const std::vector<std::size_t>& goals_of) {
  if (goals_of.size() != sc.uavs.size()) throw std::invalid_argument("assignment: wrong size");
  std::vector<char> taken(sc.uavs.size(), 0);
  Scenario out = sc;
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    const std::size_t j = goals_of[i];
    if (j >= sc.uavs.size() || taken[j]++)
      throw std::invalid_argument("assignment: not a permutation");
    if (!interchangeable(sc.uavs[i], sc.uavs[j]))
      throw std::invalid_argument("assignment: " + sc.uavs[i].id + " and " + sc.uavs[j].id +
                                  " do not share their start and waypoint times");
    out.uavs[i].waypoints = sc.uavs[j].waypoints;
  }
  return out;
}

}  // namespace tau4d
