// Plans one of the paper's cases with fixed-k I-tau-G through the installed library and checks
// that the plan passes every check: exit 0 when it does.
#include <cstdio>
#include <string>

#include "tau4d/planners/itaug_planner.hpp"
#include "tau4d/world/generator.hpp"

int main() {
  const auto scenario = tau4d::generate_case(tau4d::GeneratorConfig{}, 1, 5);
  if (!scenario) return 1;
  tau4d::ItaugPlanner planner;
  const tau4d::PlanOutcome outcome = tau4d::plan_scenario(*scenario, planner);
  std::printf("consumer: %zu UAVs planned, status %s\n", outcome.result.uavs.size(),
              std::string(tau4d::to_string(outcome.verdict.status)).c_str());
  return outcome.verdict.status == tau4d::PlanStatus::kOk ? 0 : 1;
}
