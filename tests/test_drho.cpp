// I-tau-GDRHO and the evaluation: the optimiser on a convex problem with a known optimum, a
// crossing that DRHO must resolve by itself, determinism, and thread-count independence.
#include <gtest/gtest.h>

#include <cmath>

#include "tau4d/experiments/evaluation.hpp"
#include "tau4d/experiments/training.hpp"
#include "tau4d/planners/box_optimizer.hpp"
#include "tau4d/planners/drho_planner.hpp"
#include "tau4d/planners/itaug_planner.hpp"
#include "tau4d/planners/plan_request.hpp"
#include "tau4d/problem/generator.hpp"
#include "tau4d/problem/presets.hpp"

namespace tau4d {
namespace {

TEST(BoxOptimizer, FindsTheKnownOptimumOfAConvexConstrainedProblem) {
  // min ‖x − (0.8, 0.7, 0.1)‖² s.t. x0 + x1 ≤ 1 on [0, 1]³: optimum (0.55, 0.45, 0.1), value 0.125.
  BoxProblem p;
  p.objective = [](const Point3& x) {
    return (x[0] - 0.8) * (x[0] - 0.8) + (x[1] - 0.7) * (x[1] - 0.7) + (x[2] - 0.1) * (x[2] - 0.1);
  };
  p.constraints.push_back([](const Point3& x) { return x[0] + x[1] - 1.0; });
  p.constraint_tol = 1e-6;
  p.xtol_rel = 1e-8;
  p.ftol_rel = 1e-12;
  p.max_evaluations = 2000;
  const BoxSolution s = minimize_in_box(p);
  EXPECT_TRUE(s.feasible);
  EXPECT_NEAR(s.x[0], 0.55, 1e-3);
  EXPECT_NEAR(s.x[1], 0.45, 1e-3);
  EXPECT_NEAR(s.x[2], 0.10, 1e-3);
  EXPECT_NEAR(s.value, 0.125, 1e-4);
  EXPECT_GT(s.evaluations, 125);  // the grid, then the local stage
  // Unconstrained with the optimum at a bound.
  BoxProblem q;
  q.objective = [](const Point3& x) { return -x[0] + (x[1] - 0.3) * (x[1] - 0.3) + x[2] * x[2]; };
  q.max_evaluations = 1000;
  const BoxSolution t = minimize_in_box(q);
  EXPECT_NEAR(t.x[0], 1.0, 1e-3);
  EXPECT_NEAR(t.x[1], 0.3, 1e-2);
  EXPECT_NEAR(t.x[2], 0.0, 1e-2);
  // An infeasible problem returns the least-violating point, flagged.
  BoxProblem r = p;
  r.constraints = {
      [](const Point3& x) { return 2.0 - x[0] - x[1]; }};  // needs x0 + x1 ≥ 2 → (1, 1)
  r.constraint_tol = 1e-9;
  const BoxSolution u = minimize_in_box(r);
  EXPECT_NEAR(u.x[0] + u.x[1], 2.0, 1e-3);
}

/// Two UAVs cross paths in the xy-plane; with equal k they meet in the middle.
Scenario crossing() {
  Scenario sc;
  sc.name = "crossing";
  sc.space.max = Vec3::Constant(25);
  for (int i = 0; i < 2; ++i) {
    UavSpec u;
    u.id = i == 0 ? "a" : "b";
    u.start.position = i == 0 ? Vec3(2, 10, 12.5) : Vec3(23, 10, 12.5);
    u.waypoints.push_back({20.0, i == 0 ? Vec3(23, 15, 12.5) : Vec3(2, 15, 12.5), Vec3::Zero()});
    sc.uavs.push_back(u);
  }
  return sc;
}

TEST(Drho, ResolvesACrossingThatFixedKCollidesIn) {
  SimulationConfig no_push;
  no_push.repulsion = RepulsionMode::kFeatureOnly;  // the optimiser alone must separate them
  ItaugPlanner fixed;
  EXPECT_GT(simulate(crossing(), fixed, no_push).metrics.uav_conflicts, 0);
  DrhoPlanner drho;
  const SimulationResult r = simulate(crossing(), drho, no_push);
  EXPECT_EQ(r.metrics.uav_conflicts, 0);
  EXPECT_GE(r.metrics.min_separation, 1.0);
  EXPECT_LE(r.metrics.arrival_position_error_max, 1e-9);
  EXPECT_EQ(r.metrics.infeasible_decisions, 0);
  for (const auto& u : r.uavs) {
    for (const auto& d : u.decisions) {
      EXPECT_GT(d.evaluations, 0);
      EXPECT_NE(d.stop, OptimizerStop::kNone);
    }
  }
}

/// Every decision's executed k per axis within DRHO's box, and every metric finite.
void expect_k_in_box_and_finite(const SimulationResult& r, const DrhoConfig& box) {
  for (const UavResult& u : r.uavs) {
    for (const DecisionRecord& d : u.decisions)
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(d.k[a], box.k_min) << u.id << " t = " << d.time << " axis " << a;
        EXPECT_LE(d.k[a], box.k_max) << u.id << " t = " << d.time << " axis " << a;
      }
    EXPECT_TRUE(std::isfinite(u.metrics.cost)) << u.id;
    for (const KinematicState& s : u.samples)
      ASSERT_TRUE(s.position.allFinite() && s.velocity.allFinite() && s.acceleration.allFinite())
          << u.id << " t = " << s.time;
  }
  EXPECT_TRUE(std::isfinite(r.metrics.cost_mean));
}

TEST(Drho, TheKItExecutesStaysInItsBoxOnPaperAndDenseTraffic) {
  // Where the feasibility cap of a closing axis falls below k_min, DRHO used to fly a k of the
  // cap's size (down to 1e-4 on dense traffic: a near-impulse, positions of 1e11 m); now the
  // axis flies k_min's Hermite cubic. Paper cases 0, 2, 3 and 4 of seed 3 had such axes, and a
  // dense 30-UAV case (the paper's cube, many UAVs) has many.
  std::vector<Scenario> cases;
  for (const int c : {0, 2, 3, 4}) cases.push_back(*generate_case(GeneratorConfig{}, 3, c));
  PresetRequest dense;
  dense.preset = "dense";
  dense.uavs = 30;
  cases.push_back(*preset_case(dense, 11, 0));
  for (const Scenario& sc : cases) {
    SCOPED_TRACE(sc.name);
    PlanRequest request;
    request.scenario = sc;
    request.planner = kDrhoPlanner;
    const RequestOutcome out = request.plan();
    ASSERT_TRUE(out.problems.empty());
    expect_k_in_box_and_finite(out.result, request.drho);
  }
}

TEST(Drho, IsDeterministicAndMeetsTheConstraintsOnPaperCases) {
  for (int c = 5; c < 9; ++c) {
    const Scenario sc = *generate_case(GeneratorConfig{}, 1, c);
    DrhoPlanner a, b;
    const SimulationResult ra = simulate(sc, a), rb = simulate(sc, b);
    EXPECT_EQ(ra.metrics.cost_mean, rb.metrics.cost_mean);
    for (std::size_t i = 0; i < ra.uavs.size(); ++i) {
      ASSERT_EQ(ra.uavs[i].decisions.size(), rb.uavs[i].decisions.size());
      for (std::size_t d = 0; d < ra.uavs[i].decisions.size(); ++d) {
        EXPECT_EQ(ra.uavs[i].decisions[d].k, rb.uavs[i].decisions[d].k);
      }
    }
    EXPECT_EQ(ra.metrics.uav_conflicts, 0);
    EXPECT_EQ(ra.metrics.obstacle_conflicts, 0);
    EXPECT_FALSE(ra.metrics.speed_limit_exceeded);
    EXPECT_LE(ra.metrics.arrival_position_error_max, 1e-9);
    EXPECT_GE(ra.uavs[0].decisions.size(), 20u);  // time-driven every second, plus events
  }
}

TEST(Evaluation, FiguresDoNotDependOnTheThreadCount) {
  std::vector<Scenario> cases;
  for (int c = 0; c < 8; ++c) cases.push_back(*generate_case(GeneratorConfig{}, 4, c));
  TrainOptions train;
  train.episodes = 20;
  const TrainResult trained = train_maql({cases[0], cases[1]}, train);
  EvaluationOptions o;
  o.planners = {"maql", "drho", "itaug"};
  o.model = &trained.model;
  o.threads = 1;
  const EvaluationResult one = evaluate_planners(cases, o);
  o.threads = 2;
  const EvaluationResult two = evaluate_planners(cases, o);
  ASSERT_EQ(one.planners.size(), 3u);
  for (std::size_t p = 0; p < 3; ++p) {
    EXPECT_EQ(one.planners[p].cost_mean, two.planners[p].cost_mean);
    EXPECT_EQ(one.planners[p].decisions, two.planners[p].decisions);
    EXPECT_EQ(one.planners[p].cases_conflict_uav_only, two.planners[p].cases_conflict_uav_only);
  }
  EXPECT_EQ(one.cost_ratio, two.cost_ratio);
  EXPECT_NEAR(one.cost_ratio, one.planners[0].cost_mean / one.planners[1].cost_mean, 1e-15);
  double sum = 0;
  for (const auto& c : one.per_case) sum += c[1].metrics.cost_mean;
  EXPECT_NEAR(one.planners[1].cost_mean, sum / 8.0, 1e-12);
  int decisions = 0;
  for (const auto& [g, n] : one.planners[1].decisions_by_group_size) {
    EXPECT_GE(g, 1);
    EXPECT_LE(g, 5);
    decisions += n;
  }
  EXPECT_EQ(decisions, one.planners[1].decisions);
}

}  // namespace
}  // namespace tau4d
