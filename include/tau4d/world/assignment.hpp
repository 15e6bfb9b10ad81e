#pragma once
/// Goal assignment for interchangeable UAVs (`plan --assign`, docs/DESIGN.md "Scale"): UAVs that
/// start at the same time and whose waypoint lists have the same times may swap their goals; the
/// goals are paired with the starts to minimise the total squared distance from each start to its
/// first waypoint. With synchronised, near-straight flights this pairing removes most crossings
/// before planning (the flights of a minimum-sum-of-squares pairing do not cross).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "tau4d/world/scenario.hpp"

namespace tau4d {

/// The permutation π minimising Σ_i cost[i·n + π(i)] over an n×n row-major matrix (the Hungarian
/// method in its shortest-augmenting-path form with potentials, O(n³) time, O(n) extra memory).
std::vector<std::size_t> optimal_assignment(std::span<const double> cost, std::size_t n);

/// What `sparse_pairing` found.
struct Pairing {
  std::vector<std::size_t> goal_of;  ///< for each start, the index of its goal
  bool proven_optimal = false;  ///< the duals hold on every start–goal pair: optimal over all
  int rounds = 0;               ///< pricing rounds
  std::size_t pairs = 0;        ///< start–goal pairs the paths ran over
};

/// The pairing minimising Σ‖goal − start‖² by shortest augmenting paths (Dijkstra with
/// potentials) over each start's `neighbours` nearest goals, then priced against every pair: the
/// pairs whose reduced cost is negative join and the paths resume, until none is (the pairing is
/// then optimal over all pairs, as the Hungarian method's) or `max_rounds` pass. O(n²) time for
/// the nearest goals and each pricing, O(n·neighbours) memory: no n×n matrix.
Pairing sparse_pairing(std::span<const Vec3> starts, std::span<const Vec3> goals,
                       std::size_t neighbours = 16, int max_rounds = 32);

/// For each start, the index of its goal in the pairing that minimises the total squared distance
/// (`sparse_pairing`'s).
std::vector<std::size_t> nearest_pairing(std::span<const Vec3> starts, std::span<const Vec3> goals);

/// At most this many UAVs in one group of interchangeable UAVs (O(n²) time per pricing round).
inline constexpr std::size_t kMaxAssignedGroup = 20000;

/// For every UAV i of the scenario, the UAV whose waypoints it flies (the identity where nothing
/// is exchanged). Throws std::length_error above kMaxAssignedGroup.
std::vector<std::size_t> assign_goals(const Scenario& scenario);

/// Whether UAV a may fly UAV b's waypoints: the same start time and the same waypoint times.
bool interchangeable(const UavSpec& a, const UavSpec& b);

/// The scenario with UAV i flying the waypoints of UAV goals_of[i] (a permutation).
Scenario with_assignment(const Scenario& scenario, const std::vector<std::size_t>& goals_of);

}  // namespace tau4d
