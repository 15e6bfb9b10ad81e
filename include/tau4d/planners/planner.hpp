#pragma once
/// The planner interface: a planner is a decision policy for the multi-UAV simulation (it chooses
/// every UAV's coupling coefficients at every decision) with a name. `itaug`, `maql` and `drho`
/// plug in here; the simulation does not know which one is deciding.
#include <string>
#include <string_view>
#include <vector>

#include "tau4d/plan/plan_check.hpp"
#include "tau4d/problem/scenario.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

class Planner : public DecisionPolicy {
 public:
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// The mode it ran in, for planners that have modes (maql: "one-shot" or "event"); else empty.
  [[nodiscard]] virtual std::string_view mode() const { return {}; }
  /// What the planner noticed about its own run (e.g. a learned policy outside its training
  /// range); plan_scenario() adds it to the verdict's warnings.
  [[nodiscard]] virtual std::vector<std::string> warnings() const { return {}; }
};

struct PlanOutcome {
  SimulationResult result;
  PlanVerdict verdict;  ///< the independent check of the plan (status ok or violations)
};

/// Validates the scenario, simulates it with `planner` deciding, and checks the plan it made
/// with check_plan(): a plan is never called ok unless it passes every check.
PlanOutcome plan_scenario(const Scenario& scenario, Planner& planner,
                          const SimulationConfig& config = {}, const CheckOptions& check = {});

/// The verdict of check_plan() on a simulation's plan, with its warnings (accelerations above 2 g
/// where the scenario sets no a_max).
PlanVerdict judge_plan(const Scenario& scenario, const SimulationResult& result,
                       const CheckOptions& check = {});

}  // namespace tau4d
