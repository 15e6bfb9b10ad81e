#pragma once
/// The planner interface: a planner is a decision policy for the multi-UAV simulation (it chooses
/// every UAV's coupling coefficients at every decision) with a name. `itaug`, `maql` and `drho`
/// plug in here; the simulation does not know which one is deciding.
#include <string_view>

#include "tau4d/world/scenario.hpp"
#include "tau4d/world/simulation.hpp"

namespace tau4d {

enum class PlanStatus {
  kSuccess,       ///< planned; every UAV reached every waypoint
  kInvalidInput,  ///< the scenario failed validation
  kInfeasible,    ///< planned, but the plan breaks a limit (conflict, speed) the request demands
};
std::string_view to_string(PlanStatus status);

class Planner : public DecisionPolicy {
 public:
  [[nodiscard]] virtual std::string_view name() const = 0;
};

struct PlanOutcome {
  PlanStatus status = PlanStatus::kSuccess;
  SimulationResult result;
};

/// Validates the scenario, then simulates it with `planner` deciding.
PlanOutcome plan_scenario(const Scenario& scenario, Planner& planner, const SimulationConfig& config = {});

}  // namespace tau4d
