#pragma once
/// The plan file `tau4d.plan/1` (INTERFACES.md).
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

/// Reads a plan file (tau4d's, or anyone's with the same fields: t, position, velocity and
/// optionally acceleration and waypoints per UAV). Throws InputError.
PlanData parse_plan(std::string_view text, const std::string& file);
PlanData read_plan_file(const std::string& path);

}  // namespace tau4d
