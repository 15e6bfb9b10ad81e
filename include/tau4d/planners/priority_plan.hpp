#pragma once
/// Priority planning in space-time (docs/ALGORITHMS.md §7): the UAVs, one at a time in priority
/// order, each take the cheapest open-loop flight of a family of candidates that keeps
/// R_safe + margin from every flight already taken, clear of the obstacles, inside the space and
/// within the vehicle's limits. The family: the UAV's own I-tau-G law at its preferred k and a
/// grid of k per axis, and its law through one via-point beside the straight path, passed early,
/// on time or late. Every waypoint keeps its exact time and velocity. A UAV left without a safe
/// candidate moves to the front of the order and the order is tried again. The flights taken are
/// then flown together with the repulsion as a feature only (each flies its law, as taken), and
/// check_plan() judges the whole plan. The flights flown in the search are bounded by
/// PriorityOptions::flights_per_uav per UAV.
#include <span>
#include <string>
#include <vector>

#include "tau4d/planners/planner.hpp"

namespace tau4d {

struct PriorityOptions {
  double separation_margin = 0.2;  ///< m beyond R_safe to every flight already taken
  double clearance_margin = 0.2;   ///< m beyond R_safe to every obstacle surface
  int passes = 6;                  ///< orders tried, ≥ 1
  /// Lateral offsets of the via-points, as fractions of the leg's straight length (each at least
  /// 2·R_safe).
  std::vector<double> offsets = {0.1, 0.2, 0.3, 0.45, 0.6};
  int directions = 12;  ///< via-point directions around the straight path, ≥ 1
  /// Where along the leg (fraction of its length, and of its time) the via-points lie.
  std::vector<double> fractions = {0.5, 0.35, 0.65};
  /// Uniform k of the direct candidates after the preferred one (all within the action box).
  std::vector<double> k_grid = {0.3, 0.2, 0.4, 0.45, 0.1};
  /// Flights in a UAV's family at most, ≥ 1 (the via-points of later legs are left out beyond
  /// it; one leg has 188).
  std::size_t max_flights = 400;
  /// The stage's budget: at most this many candidate flights per UAV of the fleet, over all its
  /// passes (then each UAV left flies its first candidate). A UAV none of whose family keeps its
  /// own checks tries only its first candidate in later passes.
  std::size_t flights_per_uav = 400;
};

/// A via-point a UAV's flight was given.
struct ViaPoint {
  std::string id;  ///< the UAV's
  Waypoint via;
};

struct PrioritySummary {
  int passes = 0;                    ///< orders tried
  std::vector<ViaPoint> via_points;  ///< of the UAVs whose flight passes one, in scenario order
  std::vector<std::string> unsafe;   ///< UAVs left without a safe candidate (in the plan returned)
  int candidates = 0;                ///< candidate flights simulated, over every pass
};

/// Plans `scenario` (valid) by priority as above. `preferred` holds each UAV's first candidate k
/// (e.g. its own planner's first decision; empty: k = 0.3). The verdict is check_plan()'s.
PlanOutcome plan_by_priority(const Scenario& scenario, const SimulationConfig& config,
                             std::span<const CouplingCoefficients> preferred,
                             const PriorityOptions& options = {}, const CheckOptions& check = {},
                             PrioritySummary* summary = nullptr);

}  // namespace tau4d
