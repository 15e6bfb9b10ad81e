#pragma once
/// A plan as data: every UAV's sampled states, and the scenario facts a plan file carries so that
/// a checker or a vehicle can work from the plan alone (`tau4d.plan/1`, docs/INTERFACES.md).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tau4d/core/types.hpp"
#include "tau4d/problem/scenario.hpp"

namespace tau4d {

struct PlannedUav {
  std::string id;
  std::vector<KinematicState> samples;  ///< as written; the checker trusts none of it
  bool has_acceleration = false;        ///< the file listed accelerations
  std::vector<Waypoint> waypoints;      ///< may be empty for plans that do not carry them
  std::optional<KinematicState> start;  ///< the scenario's start state, when the plan carries it
};

/// The limits a plan file states about itself; each may be absent in a foreign plan.
struct EmbeddedLimits {
  std::optional<double> r_safe, v_max, a_max, v_min, j_max;
  std::optional<Box> space;
};

/// (UAV id, index in the scenario of the UAV whose waypoint set it was given) per UAV, from
/// `plan --assign`; empty: every UAV flies its own.
using GoalAssignment = std::vector<std::pair<std::string, std::int64_t>>;

struct PlanData {
  std::string scenario, planner;
  GoalAssignment assignment;  ///< as the plan states it; check_plan() judges it
  double sample_dt = 0.05;
  std::vector<Sphere> obstacles;
  std::vector<PlannedUav> uavs;
  EmbeddedLimits limits;
  /// The plan's own r_safe (1 m when it states none).
  [[nodiscard]] double r_safe() const { return limits.r_safe.value_or(1.0); }
};

/// The scenario a plan states about itself, for checking a plan without its scenario file: the
/// embedded limits, space, obstacles, starts and waypoints. Missing facts take the values that
/// make them neutral (no space bound, r_avoid and r_comm just above r_safe); `validate()` then
/// judges what the plan states exactly as it judges a scenario.
Scenario embedded_scenario(const PlanData& plan);

}  // namespace tau4d
