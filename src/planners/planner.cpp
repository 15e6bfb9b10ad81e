#include "tau4d/planners/planner.hpp"

namespace tau4d {

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSuccess: return "success";
    case PlanStatus::kInvalidInput: return "invalid input";
    case PlanStatus::kInfeasible: return "infeasible";
  }
  return "unknown";
}

PlanOutcome plan_scenario(const Scenario& scenario, Planner& planner, const SimulationConfig& config) {
  PlanOutcome out;
  if (!validate(scenario).empty()) {
    out.status = PlanStatus::kInvalidInput;
    return out;
  }
  out.result = simulate(scenario, planner, config);
  return out;
}

}  // namespace tau4d
