// One I-tau-GDRHO decision (one UAV's optimisation: grid seed + COBYLA) with 1…5 connected UAVs,
// at the first decision of a paper case with the other UAVs' plans broadcast.
#include <benchmark/benchmark.h>

#include "tau4d/planners/drho_planner.hpp"
#include "tau4d/problem/generator.hpp"

namespace {

using namespace tau4d;

void BM_DrhoDecision(benchmark::State& state) {
  const auto group = static_cast<std::size_t>(state.range(0));
  Scenario sc = *generate_case(GeneratorConfig{}, 1, 5);
  sc.r_comm = 1e3;  // everyone within range: the group is the first `group` UAVs
  sc.uavs.resize(group);
  SimulationConfig config;
  std::vector<UavView> uavs;
  for (const UavSpec& u : sc.uavs) {
    UavView v;
    v.active = true;
    v.state = u.start;
    v.goal = u.waypoints[0];
    v.plan = ItaugTrajectory(u.start, u.waypoints[0], CouplingCoefficients::Constant(0.3));
    uavs.push_back(v);
  }
  SimulationView view;
  view.scenario = &sc;
  view.config = &config;
  view.uavs = uavs;
  DrhoConfig one_sweep;
  one_sweep.max_sweeps = 1;
  const std::size_t deciding[1] = {0};
  Decision out[1];
  for (auto _ : state) {
    DrhoPlanner planner(one_sweep);
    planner.decide(view, deciding, out);
    benchmark::DoNotOptimize(out[0].k);
  }
  state.counters["evaluations"] = out[0].evaluations;
}
BENCHMARK(BM_DrhoDecision)->DenseRange(1, 5)->Unit(benchmark::kMicrosecond);

}  // namespace
