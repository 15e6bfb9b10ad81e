// One suite over every planner (itaug, maql, drho): the same edge cases for each — a lone UAV,
// an axis with ρ → 0 (the Hermite fallback), coefficients at the top of (0, 0.5), and random
// paper cases — checking exact arrival, finite outputs, and that the verdict of the plan checker
// agrees with the limits the planner's own metrics report.
#include <gtest/gtest.h>

#include <cmath>

#include "property.hpp"
#include "small_model.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/experiments/training.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/problem/generator.hpp"

namespace tau4d {
namespace {

Scenario lone_uav(const KinematicState& start, const Waypoint& goal) {
  Scenario sc;
  sc.name = "lone";
  sc.space = {Vec3::Constant(-200.0), Vec3::Constant(200.0)};
  sc.v_max = 100.0;
  sc.uavs.push_back({"solo", start, {goal}});
  return sc;
}

bool finite(const SimulationResult& r) {
  for (const UavResult& u : r.uavs) {
    for (const KinematicState& s : u.samples) {
      if (!std::isfinite(s.time) || !s.position.allFinite() || !s.velocity.allFinite() ||
          !s.acceleration.allFinite()) {
        return false;
      }
    }
  }
  return std::isfinite(r.metrics.cost_mean);
}

class EveryPlanner : public ::testing::TestWithParam<std::string> {
 protected:
  PlanOutcome plan(const Scenario& sc,
                   const CouplingCoefficients& k = CouplingCoefficients::Constant(0.3)) {
    PlannerChoice choice;
    choice.name = GetParam();
    choice.k = k;
    choice.model = &test::small_model();
    PreparedPlanner p = make_planner(choice, SimulationConfig{});
    return plan_scenario(sc, *p.planner, p.simulation);
  }
  void expect_exact_arrival(const PlanOutcome& o, const std::string& what) {
    ASSERT_TRUE(finite(o.result)) << what;
    EXPECT_LE(o.result.metrics.arrival_position_error_max, 1e-9) << what;
    EXPECT_LE(o.result.metrics.arrival_velocity_error_max, 1e-9) << what;
    EXPECT_LE(o.verdict.check.arrival_position_error_max, 1e-6) << what;
  }
};

TEST_P(EveryPlanner, LoneUavArrivesExactly) {
  Rng rng(mix_seed(test::seed(), 501));
  const long n = std::min<long>(test::cases(), 200);
  for (long c = 0; c < n; ++c) {
    KinematicState start;
    start.time = uniform(rng, -10.0, 10.0);
    Waypoint goal;
    goal.time = start.time + uniform(rng, 5.0, 30.0);
    for (int a = 0; a < 3; ++a) {
      start.position[a] = uniform(rng, -20, 20);
      start.velocity[a] = uniform(rng, -1, 1);
      goal.position[a] = uniform(rng, -20, 20);
      goal.velocity[a] = uniform(rng, -1, 1);
    }
    const PlanOutcome o = plan(lone_uav(start, goal));
    expect_exact_arrival(o, "case " + std::to_string(c));
    EXPECT_EQ(o.verdict.status, PlanStatus::kOk)
        << "case " << c << ": " << violation_summary(o.verdict.check);
  }
}

TEST_P(EveryPlanner, NearZeroGapWithAVelocityGapFallsBackAndArrives) {
  // x: ρ = xT − x0 − vT·T = 1e-9 m with Δv = 1 m/s, no I-tau-G trajectory exists
  // (docs/ALGORITHMS.md §1.3).
  KinematicState start;
  start.position = Vec3(0.0, 0.0, 0.0);
  start.velocity = Vec3(0.0, 0.0, 0.0);
  const Waypoint goal{20.0, Vec3(20.0 + 1e-9, 5.0, 3.0), Vec3(1.0, 0.0, 0.0)};
  const PlanOutcome o = plan(lone_uav(start, goal));
  expect_exact_arrival(o, "rho -> 0");
  EXPECT_GT(o.result.metrics.fallbacks, 0);
}

TEST_P(EveryPlanner, CoefficientsNearOneHalfStayFiniteAndArrive) {
  KinematicState start;
  start.position = Vec3(1.0, 2.0, 3.0);
  const Waypoint goal{20.0, Vec3(15.0, -4.0, 9.0), Vec3(0.5, 0.0, -0.2)};
  const PlanOutcome o = plan(lone_uav(start, goal), CouplingCoefficients::Constant(0.499));
  expect_exact_arrival(o, "k -> 0.5");
}

TEST_P(EveryPlanner, PaperCasesGiveFiniteExactPlansAndAnHonestVerdict) {
  for (int c = 0; c < 3; ++c) {
    const Scenario sc = *generate_case(GeneratorConfig{}, 21, c);
    const PlanOutcome o = plan(sc);
    expect_exact_arrival(o, sc.name);
    const PlanMetrics& m = o.result.metrics;
    // A breach the planner's own metrics see is always a violation of the verdict.
    if (m.uav_conflicts > 0 || m.obstacle_conflicts > 0 || m.speed_limit_exceeded) {
      EXPECT_EQ(o.verdict.status, PlanStatus::kViolations) << sc.name;
    }
    EXPECT_EQ(o.verdict.status == PlanStatus::kOk, o.verdict.check.ok()) << sc.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Planners, EveryPlanner, ::testing::Values("itaug", "maql", "drho"),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace tau4d
