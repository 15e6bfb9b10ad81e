#pragma once
/// The plan file `tau4d.plan/1` (INTERFACES.md).
#include <optional>
#include <string>
#include <string_view>

#include "tau4d/experiments/tracking.hpp"
#include "tau4d/world/scenario.hpp"
#include "tau4d/world/simulation.hpp"

namespace tau4d {

inline constexpr std::string_view kPlanFormat = "tau4d.plan/1";

/// JSON text of a plan: samples, decisions and every metric of the plan file.
std::string plan_to_json(const Scenario& scenario, std::string_view planner,
                         const SimulationConfig& config, const SimulationResult& result);

/// CSV of a plan: one header row with units, one row per (time, UAV) in time order, round-trip
/// doubles: t_s, uav, x_m, y_m, z_m, vx_mps, vy_mps, vz_mps, ax_mps2, ay_mps2, az_mps2.
std::string plan_to_csv(const SimulationResult& result);

/// Reads a plan file (tau4d's, or anyone's with the same fields: t, position, velocity and
/// optionally acceleration and waypoints per UAV). Throws InputError.
PlanData parse_plan(std::string_view text, const std::string& file);
PlanData read_plan_file(const std::string& path);

/// The limits a plan file carries (tau4d writes them): r_safe, v_max, a_max.
struct PlanLimits {
  bool complete = false;  ///< r_safe and v_max were present
  double r_safe = 1.0, v_max = 1e300;
  std::optional<double> a_max;
};
PlanLimits read_plan_limits(const std::string& path);

}  // namespace tau4d
