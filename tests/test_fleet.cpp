// Tests of the fleet's information model (docs/ALGORITHMS.md §5.9) in one process: agents that
// each fly one UAV from the others' broadcasts fly the plan of `simulate`, and the recorder
// accounts it as `simulate` does; with messages lost, late or a UAV gone silent, the prediction
// from the newest broadcast keeps the mission going.
#include <gtest/gtest.h>

#include "small_model.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/experiments/training.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/problem/generator.hpp"
#include "tau4d/sim/fleet_mission.hpp"

namespace tau4d {
namespace {

/// What one round of an in-process fleet delivers: UAV j's newest broadcast as agent `to` gets it.
using Delivery = std::function<std::optional<Broadcast>(std::size_t to, std::size_t from,
                                                        const std::vector<Broadcast>& history)>;

std::optional<Broadcast> everything(std::size_t, std::size_t,
                                    const std::vector<Broadcast>& history) {
  if (history.empty()) return std::nullopt;
  return history.back();
}

/// Runs one agent per UAV (each with its own planner) and the recorder, exchanging broadcasts.
SimulationResult fly_fleet(const Scenario& sc, const PlannerChoice& choice,
                           const SimulationConfig& base, const Delivery& deliver,
                           std::size_t silent = static_cast<std::size_t>(-1),
                           double silent_from = 1e300) {
  const std::size_t n = sc.uavs.size();
  std::vector<PreparedPlanner> planners;
  std::vector<std::unique_ptr<AgentMission>> agents;
  for (std::size_t i = 0; i < n; ++i) {
    planners.push_back(make_planner(choice, base));
    agents.push_back(std::make_unique<AgentMission>(sc, planners.back().simulation,
                                                    *planners.back().planner, i));
  }
  MissionRecorder recorder(sc, planners.front().simulation);
  std::vector<std::vector<Broadcast>> history(n);
  while (!recorder.done()) {
    const double t = recorder.time(recorder.round());
    for (std::size_t j = 0; j < n; ++j) {
      if (j == silent && t >= silent_from) continue;
      history[j].push_back(agents[j]->broadcast());
    }
    std::vector<std::optional<Broadcast>> truth(n);
    for (std::size_t j = 0; j < n; ++j) truth[j] = everything(0, j, history[j]);
    recorder.record(truth);
    for (std::size_t i = 0; i < n; ++i) {
      if (i == silent && t >= silent_from) continue;
      std::vector<std::optional<Broadcast>> heard(n);
      for (std::size_t j = 0; j < n; ++j) {
        if (j != i) heard[j] = deliver(i, j, history[j]);
      }
      agents[i]->next(heard);
    }
  }
  return recorder.result();
}

void expect_same_plan(const SimulationResult& got, const SimulationResult& expected) {
  ASSERT_EQ(got.uavs.size(), expected.uavs.size());
  EXPECT_EQ(got.metrics.cost_mean, expected.metrics.cost_mean);
  EXPECT_EQ(got.metrics.min_separation, expected.metrics.min_separation);
  EXPECT_EQ(got.metrics.uav_conflicts, expected.metrics.uav_conflicts);
  for (std::size_t i = 0; i < got.uavs.size(); ++i) {
    const UavResult& a = got.uavs[i];
    const UavResult& b = expected.uavs[i];
    ASSERT_EQ(a.samples.size(), b.samples.size()) << a.id;
    for (std::size_t s = 0; s < a.samples.size(); ++s) {
      ASSERT_EQ(a.samples[s].time, b.samples[s].time) << a.id << " sample " << s;
      ASSERT_EQ(a.samples[s].position, b.samples[s].position) << a.id << " sample " << s;
      ASSERT_EQ(a.samples[s].velocity, b.samples[s].velocity) << a.id << " sample " << s;
      ASSERT_EQ(a.samples[s].acceleration, b.samples[s].acceleration) << a.id << " sample " << s;
    }
    ASSERT_EQ(a.decisions.size(), b.decisions.size()) << a.id;
    for (std::size_t d = 0; d < a.decisions.size(); ++d) {
      EXPECT_EQ(a.decisions[d].time, b.decisions[d].time);
      EXPECT_EQ(a.decisions[d].k, b.decisions[d].k);
      EXPECT_EQ(a.decisions[d].group_size, b.decisions[d].group_size);
    }
    EXPECT_EQ(a.metrics.cost, b.metrics.cost) << a.id;
  }
}

TEST(FleetMission, AgentsFedEveryBroadcastFlyTheSimulationsPlan) {
  for (const std::string name : {"itaug", "maql"}) {
    for (int c = 0; c < 3; ++c) {
      Scenario sc = *generate_case(GeneratorConfig{}, 31, c);
      if (c == 2) {  // a second leg, smooth onsets and a jerk limit
        for (UavSpec& u : sc.uavs) u.waypoints.push_back({35.0, u.start.position, Vec3::Zero()});
        sc.j_max = 20.0;
      }
      PlannerChoice choice;
      choice.name = name;
      choice.k = Vec3(0.2, 0.3, 0.4);
      choice.model = &test::small_model();
      PreparedPlanner whole = make_planner(choice, SimulationConfig{});
      const SimulationResult expected = simulate(sc, *whole.planner, whole.simulation);
      SCOPED_TRACE(name + " case " + std::to_string(c));
      expect_same_plan(fly_fleet(sc, choice, SimulationConfig{}, everything), expected);
    }
  }
}

TEST(FleetMission, TheRepulsionActsInTheCasesCompared) {
  // The equality above means something only where UAVs push each other: check that it does.
  const Scenario sc = *generate_case(GeneratorConfig{}, 31, 0);
  PlannerChoice choice;
  PreparedPlanner p = make_planner(choice, SimulationConfig{});
  const SimulationResult r = simulate(sc, *p.planner, p.simulation);
  SimulationConfig free = p.simulation;
  free.repulsion = RepulsionMode::kFeatureOnly;
  PreparedPlanner q = make_planner(choice, free);
  const SimulationResult f = simulate(sc, *q.planner, q.simulation);
  double moved = 0.0;
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    for (std::size_t s = 0; s < r.uavs[i].samples.size(); ++s)
      moved =
          std::max(moved, (r.uavs[i].samples[s].position - f.uavs[i].samples[s].position).norm());
  }
  EXPECT_GT(moved, 0.01);
}

TEST(FleetMission, LostAndLateMessagesArePredictedAndTheFleetStaysSafe) {
  const Scenario sc = *generate_case(GeneratorConfig{}, 31, 1);
  PlannerChoice choice;
  for (const int mode : {0, 1}) {
    // mode 0: a fifth of the messages lost at random; mode 1: every message 0.5 s late.
    const Delivery lossy = [&](std::size_t to, std::size_t from,
                               const std::vector<Broadcast>& history) -> std::optional<Broadcast> {
      for (std::size_t back = 0; back < history.size(); ++back) {
        const Broadcast& b = history[history.size() - 1 - back];
        if (mode == 1 && back < 10) continue;
        Rng rng(mix_seed(7, (to * 1000 + from) * 100000 + b.round));
        if (mode == 0 && std::uniform_real_distribution<double>(0, 1)(rng) < 0.2) continue;
        return b;
      }
      return std::nullopt;
    };
    const SimulationResult r = fly_fleet(sc, choice, SimulationConfig{}, lossy);
    EXPECT_EQ(r.metrics.uav_conflicts, 0) << mode;
    EXPECT_LT(r.metrics.arrival_position_error_max, 1e-6) << mode;
    EXPECT_GE(r.metrics.min_separation, sc.r_safe) << mode;
  }
}

TEST(FleetMission, ASilentUavIsPredictedFromItsLastBroadcast) {
  const Scenario sc = *generate_case(GeneratorConfig{}, 31, 1);
  PlannerChoice choice;
  const SimulationResult r = fly_fleet(sc, choice, SimulationConfig{}, everything, 2, 5.0);
  EXPECT_EQ(r.metrics.uav_conflicts, 0);
  EXPECT_LT(r.metrics.arrival_position_error_max, 1e-6);
  // Its record after t = 5 s is the prediction: I-tau-G from its last state with its last k.
  const UavResult& ghost = r.uavs[2];
  const KinematicState last = ghost.samples[99];  // t = 4.95 s (sample step 0.05 s)
  ASSERT_NEAR(last.time, 4.95, 1e-9);
  const ItaugTrajectory rest(last, sc.uavs[2].waypoints[0], ghost.decisions.back().k);
  EXPECT_LT((ghost.samples[200].position - rest.position(ghost.samples[200].time)).norm(), 1e-9);
}

}  // namespace
}  // namespace tau4d
