// Example 2: five UAVs of one of the paper's §4 cases (random hovering starts in a 25 m cube,
// a formation-aggregation goal with a common velocity, three spherical obstacles) arrive
// together at T = 20 s. They fly fixed-k I-tau-G with the APF repulsion of Eq. 8 acting; the
// simulation reports the Eq. 13 cost, the separations and the arrival errors, and the plan checker
// confirms that no limit is broken.
#include <cstdio>
#include <string>

#include "tau4d/planners/itaug_planner.hpp"
#include "tau4d/problem/generator.hpp"

int main() {
  using namespace tau4d;
  const auto scenario = generate_case(GeneratorConfig{}, /*seed=*/1, /*index=*/5);
  if (!scenario) return 1;
  ItaugPlanner planner(CouplingCoefficients::Constant(0.3));
  const PlanOutcome outcome = plan_scenario(*scenario, planner);
  const PlanMetrics& m = outcome.result.metrics;
  for (const UavResult& u : outcome.result.uavs) {
    std::printf("%s: cost %.2f, length %.2f m, max speed %.2f m/s, arrival error %.1e m\n",
                u.id.c_str(), u.metrics.cost, u.metrics.length, u.metrics.speed_max,
                u.metrics.arrival_position_error);
  }
  std::printf("min separation %.2f m, min obstacle clearance %.2f m, conflicts %d/%d\n",
              m.min_separation, m.min_obstacle_clearance, m.uav_conflicts, m.obstacle_conflicts);
  // The plan was checked independently (verify's checks): status ok means every limit holds.
  std::printf("status %s\n", std::string(to_string(outcome.verdict.status)).c_str());
  return outcome.verdict.status == PlanStatus::kOk && m.arrival_position_error_max < 1e-9 ? 0 : 1;
}
