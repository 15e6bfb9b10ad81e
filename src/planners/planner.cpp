#include "tau4d/planners/planner.hpp"

#include <cstdio>

#include "tau4d/plan/plan_data.hpp"
#include "tau4d/sim/simulation_plan.hpp"

namespace tau4d {

namespace {
constexpr double kTwoG = 2.0 * 9.80665;  ///< m/s², the warning threshold where no a_max is set
}

PlanVerdict judge_plan(const Scenario& scenario, const SimulationResult& result,
                       const CheckOptions& check) {
  PlanVerdict v;
  v.check = check_plan(plan_data(scenario, result, ""), scenario, check);
  v.status = v.check.ok() ? PlanStatus::kOk : PlanStatus::kViolations;
  if (!scenario.a_max && v.check.acceleration_max > kTwoG) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "acceleration reaches %.3g m/s² (above 2 g) and the scenario sets no a_max",
                  v.check.acceleration_max);
    v.warnings.emplace_back(text);
  }
  return v;
}

PlanOutcome plan_scenario(const Scenario& scenario, Planner& planner,
                          const SimulationConfig& config, const CheckOptions& check) {
  PlanOutcome out;
  const MissionSize size = mission_size(scenario, config);
  if (!validate(scenario).empty() || size.samples > kMaxPlanSamples ||
      size.grid_points > kMaxPlanSamples) {
    out.verdict.status = PlanStatus::kInvalidInput;
    return out;
  }
  out.result = simulate(scenario, planner, config);
  out.verdict = judge_plan(scenario, out.result, check);
  for (std::string& w : planner.warnings()) out.verdict.warnings.push_back(std::move(w));
  return out;
}

}  // namespace tau4d
