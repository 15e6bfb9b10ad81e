// Priority planning in space-time (planners/priority_plan) and the repair layer's use of it: a
// crossing jam solved with every waypoint exact, the same plan on any thread count, flights that
// fly together as they flew alone, and the repair layer choosing it for a jam.
#include <gtest/gtest.h>

#include "tau4d/core/parallel.hpp"
#include "tau4d/planners/priority_plan.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/planners/repair.hpp"
#include "tau4d/problem/generator.hpp"

namespace tau4d {
namespace {

Scenario crossing(int uavs, bool sphere, std::uint64_t seed) {
  CrossingConfig cfg;
  cfg.uavs = uavs;
  cfg.central_obstacle = sphere;
  return crossing_case(cfg, seed, 0);
}

double max_sample_difference(const SimulationResult& a, const SimulationResult& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.uavs.size(); ++i) {
    EXPECT_EQ(a.uavs[i].samples.size(), b.uavs[i].samples.size());
    for (std::size_t s = 0; s < a.uavs[i].samples.size(); ++s) {
      const KinematicState &p = a.uavs[i].samples[s], &q = b.uavs[i].samples[s];
      worst = std::max({worst, (p.position - q.position).norm(), (p.velocity - q.velocity).norm(),
                        (p.acceleration - q.acceleration).norm()});
    }
  }
  return worst;
}

TEST(Priority, SolvesACrossingJamWithEveryWaypointExact) {
  // 40 UAVs on a 10 m sphere swap through a central sphere, all arriving at 20 s.
  const Scenario sc = crossing(40, true, 3);
  PrioritySummary summary;
  const PlanOutcome plan = plan_by_priority(sc, {}, {}, {}, {}, &summary);
  EXPECT_EQ(plan.verdict.status, PlanStatus::kOk) << violation_summary(plan.verdict.check);
  EXPECT_TRUE(summary.unsafe.empty());
  EXPECT_GT(summary.via_points.size(), 0U);  // straight flights alone do not pass the centre
  EXPECT_GE(plan.verdict.check.min_separation, sc.r_safe + PriorityOptions{}.separation_margin -
                                                   1e-3);  // the margin, up to resampling
  EXPECT_LE(plan.verdict.check.arrival_position_error_max, 1e-9);
  EXPECT_LE(plan.verdict.check.arrival_velocity_error_max, 1e-9);
  for (const ViaPoint& v : summary.via_points) {
    EXPECT_GT(v.via.time, 0.0);
    EXPECT_LT(v.via.time, 20.0);
  }
}

TEST(Priority, GivesTheSamePlanOnOneThreadAsOnMany) {
  const Scenario sc = crossing(24, false, 5);
  const PlanOutcome many = plan_by_priority(sc, {}, {});
  PlanOutcome one;
  {
    const ThreadLimit single(1);
    one = plan_by_priority(sc, {}, {});
  }
  EXPECT_EQ(max_sample_difference(many.result, one.result), 0.0);
  EXPECT_EQ(many.result.metrics.cost_mean, one.result.metrics.cost_mean);
}

TEST(Priority, AUavLeftWithoutASafeFlightIsNamedAndTheVerdictSaysSo) {
  // Two UAVs swap along a tube too narrow to pass in: no candidate keeps R_safe.
  Scenario sc;
  sc.name = "tube";
  sc.space = {Vec3::Zero(), Vec3(20.0, 1.6, 1.6)};
  sc.uavs.push_back({"a", {0.0, Vec3(1.0, 0.8, 0.8)}, {{20.0, Vec3(19.0, 0.8, 0.8)}}});
  sc.uavs.push_back({"b", {0.0, Vec3(19.0, 0.8, 0.8)}, {{20.0, Vec3(1.0, 0.8, 0.8)}}});
  PrioritySummary summary;
  const PlanOutcome plan = plan_by_priority(sc, {}, {}, {}, {}, &summary);
  EXPECT_EQ(plan.verdict.status, PlanStatus::kViolations);
  EXPECT_GT(plan.verdict.check.count(ViolationKind::kSeparation), 0);
  ASSERT_EQ(summary.unsafe.size(), 1U);
  EXPECT_EQ(summary.passes, PriorityOptions{}.passes);
}

TEST(Priority, TriesNoMoreFlightsPerUavThanItsBound) {
  // Each UAV flies at most max_flights candidates per pass, however many legs it has.
  Scenario sc = crossing(16, true, 4);
  for (UavSpec& u : sc.uavs) {  // a second leg: back to the start by 40 s
    u.waypoints.push_back({40.0, u.start.position, Vec3::Zero()});
  }
  PriorityOptions options;
  options.max_flights = 3;
  PrioritySummary summary;
  const PlanOutcome plan = plan_by_priority(sc, {}, {}, options, {}, &summary);
  EXPECT_LE(summary.candidates, summary.passes * 16 * 3);
  EXPECT_GT(summary.candidates, 0);
  EXPECT_LE(plan.verdict.check.arrival_position_error_max, 1e-9);
}

TEST(Priority, FliesNoMoreCandidatesThanItsBudget) {
  // Two flights per UAV for the whole stage (plus, for a UAV left with none that keeps its own
  // checks, its first flight once more): the search stops there, and the flights still land.
  const Scenario sc = crossing(16, true, 1);
  PriorityOptions options;
  options.flights_per_uav = 2;
  PrioritySummary summary;
  const PlanOutcome plan = plan_by_priority(sc, {}, {}, options, {}, &summary);
  EXPECT_LE(summary.candidates, 2 * 16 + 16);
  EXPECT_EQ(plan.result.uavs.size(), 16U);
  EXPECT_LE(plan.verdict.check.arrival_position_error_max, 1e-9);  // every flight still lands
}

TEST(Simulation, RepulsionAsAFeatureNeverMovesAUavInItsOnsets) {
  // Option A with smooth onsets (j_max set): each UAV flies its law, whoever is near, so the
  // fleet's flights equal each UAV's flight alone (the priority stage relies on it).
  const Scenario sc = crossing(12, false, 2);
  SimulationConfig cfg;
  cfg.repulsion = RepulsionMode::kFeatureOnly;
  const PreparedPlanner together_planner = make_planner({}, cfg);
  const SimulationResult together =
      simulate(sc, *together_planner.planner, together_planner.simulation);
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    Scenario alone = sc;
    alone.uavs = {sc.uavs[i]};
    const PreparedPlanner p = make_planner({}, cfg);
    const SimulationResult flown = simulate(alone, *p.planner, p.simulation);
    SimulationResult mine;
    mine.uavs = {together.uavs[i]};
    EXPECT_EQ(max_sample_difference(mine, flown), 0.0) << sc.uavs[i].id;
  }
}

TEST(Repair, TakesThePriorityStageForAJamAndSaysSo) {
  // 48 UAVs crossing: fixed k leaves a jam, which the priority stage solves before any round.
  const Scenario sc = crossing(48, true, 1);
  const PreparedPlanner p = make_planner({}, SimulationConfig{});
  RepairSummary summary;
  const PlanOutcome plan = plan_with_repair(sc, *p.planner, p.simulation, {}, {}, &summary);
  EXPECT_EQ(plan.verdict.status, PlanStatus::kOk) << violation_summary(plan.verdict.check);
  EXPECT_TRUE(summary.priority_ran);
  EXPECT_TRUE(summary.priority_returned);
  EXPECT_EQ(summary.rounds, 0);
}

}  // namespace
}  // namespace tau4d
