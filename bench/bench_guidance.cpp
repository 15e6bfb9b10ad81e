// Kernel benchmarks: one 3-axis I-tau-G evaluation, one trajectory with its feasibility and speed
// check, and one full 5-UAV, 20 s simulated plan of a paper case (itaug, k = 0.3).
#include <benchmark/benchmark.h>

#include <vector>

#include "tau4d/core/random.hpp"
#include "tau4d/guidance/itaug_trajectory.hpp"
#include "tau4d/planners/itaug_planner.hpp"
#include "tau4d/problem/generator.hpp"
#include "tau4d/sim/simulation.hpp"
#include "tau4d/sim/stepped_simulation.hpp"

namespace {

using namespace tau4d;

/// Start/goal pairs drawn like the paper's cases (hovering start in the 25 m cube, goal
/// velocity up to 1 m/s, T = 20 s).
struct Problem {
  KinematicState start;
  Waypoint goal;
  Vec3 k;
};

std::vector<Problem> problems(int n) {
  Rng rng(42);
  std::vector<Problem> out;
  for (int i = 0; i < n; ++i) {
    Problem p;
    p.goal.time = 20.0;
    for (int a = 0; a < 3; ++a) {
      p.start.position[a] = uniform(rng, 1, 24);
      p.goal.position[a] = uniform(rng, 1, 24);
      p.goal.velocity[a] = uniform(rng, -0.5, 0.5);
      p.k[a] = uniform(rng, 0.05, 0.45);
    }
    out.push_back(p);
  }
  return out;
}

void BM_ItaugEvaluate3Axis(benchmark::State& state) {
  const auto ps = problems(64);
  std::vector<ItaugTrajectory> trajs;
  for (const auto& p : ps) trajs.emplace_back(p.start, p.goal, p.k);
  std::size_t i = 0;
  double t = 0.0;
  for (auto _ : state) {
    const KinematicState s = trajs[i & 63].evaluate(t);
    benchmark::DoNotOptimize(s);
    ++i;
    t += 0.3;
    if (t > 20.0) t -= 20.0;
  }
}
BENCHMARK(BM_ItaugEvaluate3Axis);

void BM_ItaugPlanAndSpeedCheck(benchmark::State& state) {
  const auto ps = problems(64);
  std::size_t i = 0;
  for (auto _ : state) {
    const Problem& p = ps[i++ & 63];
    const ItaugTrajectory traj(p.start, p.goal, p.k);
    benchmark::DoNotOptimize(traj.speed_within(6.0));
  }
}
BENCHMARK(BM_ItaugPlanAndSpeedCheck);

void BM_ItaugPlanAndExactSpeedMax(benchmark::State& state) {
  const auto ps = problems(64);
  std::size_t i = 0;
  for (auto _ : state) {
    const Problem& p = ps[i++ & 63];
    const ItaugTrajectory traj(p.start, p.goal, p.k);
    benchmark::DoNotOptimize(traj.speed_max());
  }
}
BENCHMARK(BM_ItaugPlanAndExactSpeedMax);

void BM_FivePaperUavPlan(benchmark::State& state) {
  const auto sc = generate_case(GeneratorConfig{}, 1, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    ItaugPlanner planner;
    const SimulationResult r = simulate(*sc, planner);
    benchmark::DoNotOptimize(r.metrics.cost_mean);
  }
}
BENCHMARK(BM_FivePaperUavPlan)->Arg(5)->Arg(6)->Arg(7)->Unit(benchmark::kMicrosecond);

/// The C++ side of the Python environment's step: one paper case (5 UAVs) driven decision by
/// decision with SteppedSimulation (compare examples/python/env_overhead.py).
void BM_SteppedEpisodePerDecision(benchmark::State& state) {
  const auto sc = generate_case(GeneratorConfig{}, 1, 5);
  std::int64_t instants = 0;
  for (auto _ : state) {
    ItaugPlanner planner;
    SteppedSimulation sim(*sc, SimulationConfig{}, planner);
    while (!sim.run_to_decision().empty()) {
      sim.step();
      ++instants;
    }
    benchmark::DoNotOptimize(sim.result().metrics.cost_mean);
  }
  // Decision instants per episode: the time per instant is the episode's time over this count.
  state.counters["decisions"] =
      benchmark::Counter(static_cast<double>(instants), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SteppedEpisodePerDecision)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
