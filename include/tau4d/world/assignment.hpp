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

/// For each start, the index of its goal in the pairing that minimises the total squared distance.
std::vector<std::size_t> nearest_pairing(std::span<const Vec3> starts, std::span<const Vec3> goals);

/// At most this many UAVs in one group of interchangeable UAVs (an n² matrix, n³ time).
inline constexpr std::size_t kMaxAssignedGroup = 5000;

/// For every UAV i of the scenario, the UAV whose waypoints it flies (the identity where nothing
/// is exchanged). Throws std::length_error above kMaxAssignedGroup.
std::vector<std::size_t> assign_goals(const Scenario& scenario);

/// Whether UAV a may fly UAV b's waypoints: the same start time and the same waypoint times.
bool interchangeable(const UavSpec& a, const UavSpec& b);

/// The scenario with UAV i flying the waypoints of UAV goals_of[i] (a permutation).
Scenario with_assignment(const Scenario& scenario, const std::vector<std::size_t>& goals_of);

}  // namespace tau4d
