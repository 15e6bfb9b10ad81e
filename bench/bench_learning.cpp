// Learning benchmarks: one tau-MAQL decision (state → network → chosen k) and one training step
// (wire update, WoLF-PHC and one Adam step), with the default configuration.
#include <benchmark/benchmark.h>

#include "tau4d/planners/maql_planner.hpp"
#include "tau4d/problem/generator.hpp"

namespace {

using namespace tau4d;

/// A view of a paper case at its first decision, for the planner to decide on.
struct Fixture {
  Scenario scenario = *generate_case(GeneratorConfig{}, 1, 5);
  SimulationConfig config;
  std::vector<UavView> uavs;
  SimulationView view;
  Fixture() {
    for (const UavSpec& u : scenario.uavs) {
      UavView v;
      v.active = true;
      v.state = u.start;
      v.goal = u.waypoints[0];
      uavs.push_back(v);
    }
    view.scenario = &scenario;
    view.config = &config;
    view.uavs = uavs;
  }
};

void BM_MaqlDecision(benchmark::State& state) {
  Fixture f;
  MaqlModel model = MaqlModel::create(MaqlConfig{}, 1);
  MaqlPlanner planner(model);
  const std::size_t deciding[1] = {2};
  Decision out[1];
  for (auto _ : state) {
    planner.decide(f.view, deciding, out);
    benchmark::DoNotOptimize(out[0].k);
  }
}
BENCHMARK(BM_MaqlDecision);

void BM_MaqlDecisionWithoutShield(benchmark::State& state) {
  Fixture f;
  MaqlConfig cfg;
  cfg.shield = false;
  MaqlModel model = MaqlModel::create(cfg, 1);
  MaqlPlanner planner(model);
  const std::size_t deciding[1] = {2};
  Decision out[1];
  for (auto _ : state) {
    planner.decide(f.view, deciding, out);
    benchmark::DoNotOptimize(out[0].k);
  }
}
BENCHMARK(BM_MaqlDecisionWithoutShield);

void BM_WfnnqTrainingStep(benchmark::State& state) {
  WfnnqConfig cfg = MaqlConfig{}.learner;
  cfg.state_dim = 13;
  cfg.replay_capacity = static_cast<int>(state.range(0));
  Rng rng(1);
  WfnnqAgent agent(cfg, rng);
  Eigen::VectorXd s = Eigen::VectorXd::Constant(13, 0.1);
  const Vec3 u(0.2, -0.3, 0.5);
  double r = -1.0;
  for (auto _ : state) {
    agent.learn(s, u, r, nullptr);
    r = -1.0 - 0.001 * static_cast<double>(agent.updates() % 7);
  }
}
BENCHMARK(BM_WfnnqTrainingStep)->Arg(0)->Arg(5000);

}  // namespace
