#pragma once
/// A simulation's plan as the oracle reads it (plan/plan_data.hpp): the bridge from sim/ to plan/,
/// so that the oracle itself knows nothing of the simulation.
#include <string>

#include "tau4d/plan/plan_data.hpp"
#include "tau4d/problem/scenario.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

/// The plan of a simulation with its scenario's facts (limits, space, starts, waypoints).
PlanData plan_data(const Scenario& scenario, const SimulationResult& result,
                   const std::string& planner);

}  // namespace tau4d
