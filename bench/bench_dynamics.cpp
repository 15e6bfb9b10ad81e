// Flying one UAV of a paper plan: 20 s with the quadrotor (1 kHz RK4, 500 Hz control) and a
// 1,000 s fixed-wing mission leg set (50 Hz); real time / wall time is 20 s / the median.
#include <benchmark/benchmark.h>

#include "tau4d/dynamics/fixedwing.hpp"
#include "tau4d/dynamics/quadrotor.hpp"
#include "tau4d/planners/itaug_planner.hpp"
#include "tau4d/problem/generator.hpp"

namespace {

using namespace tau4d;

void BM_QuadrotorFlight20s(benchmark::State& state) {
  const Scenario sc = *generate_case(GeneratorConfig{}, 1, 5);
  ItaugPlanner planner;
  const SimulationResult plan = simulate(sc, planner);
  const SampledReference reference(plan.uavs[0].samples);
  for (auto _ : state) benchmark::DoNotOptimize(fly_quadrotor(reference).states.back().position);
}
BENCHMARK(BM_QuadrotorFlight20s)->Unit(benchmark::kMillisecond);

void BM_FixedWingFlight1000s(benchmark::State& state) {
  std::vector<KinematicState> ref;
  for (int k = 0; k <= 20000; ++k) {
    KinematicState s;
    s.time = 0.05 * k;
    s.velocity = Vec3(170, 0, 0);
    s.position = s.time * s.velocity;
    ref.push_back(s);
  }
  const SampledReference reference(ref);
  for (auto _ : state) benchmark::DoNotOptimize(fly_fixedwing(reference).states.back().position);
}
BENCHMARK(BM_FixedWingFlight1000s)->Unit(benchmark::kMillisecond);

}  // namespace
