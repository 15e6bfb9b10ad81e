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

#include "tau4d/problem/scenario.hpp"

namespace tau4d {

/// The permutation π minimising Σ_i cost[i·n + π(i)] over an n×n row-major matrix (the Hungarian
/// method in its shortest-augmenting-path form with potentials, O(n³) time, O(n) extra memory).
std::vector<std::size_t> optimal_assignment(std::span<const double> cost, std::size_t n);

struct AuctionOptions {
  double tolerance = 1e-6;  ///< the total may exceed the optimum by at most this share of itself
};

/// What `auction_pairing` found: a pairing and a lower bound on every pairing's total, so that
/// total − lower_bound bounds its excess over the optimum.
struct Pairing {
  std::vector<std::size_t> goal_of;  ///< for each start, the index of its goal
  double total = 0.0;                ///< Σ‖goal − start‖²
  double lower_bound = 0.0;          ///< Σ_i min_j (c_ij + p_j) − Σ_j p_j at the final prices p
  int phases = 0;                    ///< ε-scaling phases of the auction
  std::size_t bids = 0;              ///< bids over all phases
};

/// The pairing minimising Σ‖goal − start‖² to within `tolerance` of the optimum, at any size and
/// without an n×n matrix: the auction algorithm with ε-scaling (Bertsekas), each bid finding its
/// best and second-best goal at the current prices in a k-d tree over the goals (the price a lower
/// bound per branch). Each phase ends with every start within ε of its best goal over all goals,
/// so the total lies within n·ε of the optimum; phases shrink ε until n·ε ≤ tolerance × total, and
/// `lower_bound` (the dual of the final prices) proves the gap. O(n) memory.
Pairing auction_pairing(std::span<const Vec3> starts, std::span<const Vec3> goals,
                        const AuctionOptions& options = {});

/// Up to this many starts `nearest_pairing` is exact (the Hungarian method); above, the auction.
inline constexpr std::size_t kExactPairingMax = 2000;

/// For each start, the index of its goal in the pairing that minimises the total squared distance:
/// the Hungarian method's up to kExactPairingMax starts, `auction_pairing`'s above.
std::vector<std::size_t> nearest_pairing(std::span<const Vec3> starts, std::span<const Vec3> goals);

/// At most this many UAVs in one group of interchangeable UAVs (O(n²) time per pricing round).
inline constexpr std::size_t kMaxAssignedGroup = 20000;

/// The groups of interchangeable UAVs (the same start time and waypoint times), each in index
/// order, the groups in the order of their times.
std::vector<std::vector<std::size_t>> interchangeable_groups(const Scenario& scenario);

/// For every UAV i of the scenario, the UAV whose waypoints it flies (the identity where nothing
/// is exchanged). Throws std::length_error above kMaxAssignedGroup.
std::vector<std::size_t> assign_goals(const Scenario& scenario);

/// Whether UAV a may fly UAV b's waypoints: the same start time and the same waypoint times.
bool interchangeable(const UavSpec& a, const UavSpec& b);

/// The scenario with UAV i flying the waypoints of UAV goals_of[i] (a permutation).
Scenario with_assignment(const Scenario& scenario, const std::vector<std::size_t>& goals_of);

}  // namespace tau4d
