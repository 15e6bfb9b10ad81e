#pragma once
/// What a UAV tells the others once per sample step, and how a UAV that has not been heard from is
/// predicted (docs/ALGORITHMS.md §5.9): the information model shared by the in-process simulation
/// and a fleet of processes.
#include <cstdint>
#include <optional>

#include "tau4d/problem/scenario.hpp"
#include "tau4d/sim/simulation.hpp"
#include "tau4d/sim/simulation_stages.hpp"

namespace tau4d {

struct Broadcast {
  std::uint32_t uav = 0;    ///< index in the scenario
  std::uint32_t round = 0;  ///< the grid point whose state this is
  KinematicState state;     ///< at that grid point, after the step to it
  CouplingCoefficients k = CouplingCoefficients::Constant(0.3);  ///< executed
  PlanInputs plan;                                               ///< the current plan, as made
  std::optional<DecisionRecord> decision;  ///< the decision made at the previous grid point
};

/// UAV `last.uav` at time t (grid point `round`), predicted from its broadcast `last`: it flies
/// I-tau-G from the broadcast state with its executed k through its remaining waypoints and holds
/// the last one. The prediction's plan is the leg it is on at t.
Broadcast predict(const Scenario& scenario, const Broadcast& last, std::uint32_t round, double t,
                  const DegeneracyGuard& guard);

/// Whether two plans were made from the same inputs (then they are the same trajectory).
bool same_plan(const PlanInputs& a, const PlanInputs& b);

}  // namespace tau4d
