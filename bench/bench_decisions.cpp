// tau-MAQL decisions in flight: the time of one UAV decision (state, network, shield; in event
// mode the shield plans against the neighbours' forecast that the event check made) over whole
// missions, one-shot against event decisions, on a paper case and on crossings. A policy wrapper
// times the planner's decide() and, apart, its event checks (wants_replan, forecasts included,
// per decision made); the mission around them is not counted.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <exception>

#include "small_model.hpp"  // testing/: 2 paper cases, 10 episodes each
#include "tau4d/experiments/campaign.hpp"
#include "tau4d/experiments/training.hpp"
#include "tau4d/io/config_io.hpp"
#include "tau4d/io/model_io.hpp"
#include "tau4d/planners/maql_planner.hpp"
#include "tau4d/problem/generator.hpp"

namespace {

using namespace tau4d;

/// Forwards to the planner and adds up the time of its decide() calls and the UAVs decided.
class TimedPolicy final : public DecisionPolicy {
 public:
  explicit TimedPolicy(MaqlPlanner& planner) : planner_(planner) {}
  void decide(const SimulationView& view, std::span<const std::size_t> deciding,
              std::span<Decision> out) override {
    const auto start = std::chrono::steady_clock::now();
    planner_.decide(view, deciding, out);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    decisions += static_cast<double>(deciding.size());
  }
  void observe(std::size_t uav, double cost, bool leg_done) override {
    planner_.observe(uav, cost, leg_done);
  }
  bool wants_replan(const SimulationView& view, std::size_t i) override {
    const auto start = std::chrono::steady_clock::now();
    const bool due = planner_.wants_replan(view, i);
    check_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return due;
  }
  double seconds = 0.0, decisions = 0.0;
  double check_seconds = 0.0;  ///< in the event checks (wants_replan), which make the forecasts

 private:
  MaqlPlanner& planner_;
};

Scenario bench_case(int which) {
  if (which == 0) return *generate_case(GeneratorConfig{}, 1, 5);  // a paper case, 5 UAVs
  CrossingConfig c;
  c.uavs = which;
  c.central_obstacle = true;
  return crossing_case(c, 11, 0);
}

/// The model the README's figures use: trained as `tau4d paper` trains it, on the first 5 paper
/// cases of seed 1, 200 episodes each (made on first use, some seconds).
const MaqlModel& paper_model() {
  static const MaqlModel model = [] {
    std::vector<Scenario> cases;
    for (int c = 0; c < 5; ++c) cases.push_back(*generate_case(GeneratorConfig{}, 1, c));
    return train_maql(cases, TrainOptions{}).model;
  }();
  return model;
}

/// The README's mix-trained model: `tau4d train --preset mixed --case-seed 7 --first 300
/// --episodes 5 --config configs/train-mixed.json` (made on first use, some 25 s), or the model
/// file TAU4D_BENCH_MIX_MODEL names (to time two builds with one model).
const MaqlModel& mix_model() {
  static const MaqlModel model = [] {
    if (const char* file = std::getenv("TAU4D_BENCH_MIX_MODEL")) return read_model_file(file);
    RunConfig config;
    apply_config_file(TAU4D_SOURCE_DIR "/configs/train-mixed.json", config);
    std::vector<Scenario> cases;
    for (int c = 0; c < 300; ++c) cases.push_back(campaign_case("mixed", 7, c).first);
    TrainOptions options;
    options.episodes = 5;
    options.maql = config.maql;
    options.simulation = config.simulation;
    return train_maql(cases, options).model;
  }();
  return model;
}

const MaqlModel& bench_model(std::int64_t which) {
  if (which == 0) return test::small_model();
  return which == 1 ? paper_model() : mix_model();
}

/// Arg 0: mode (0 one-shot, 1 event); arg 1: case (0 paper, N a crossing of N UAVs); arg 2:
/// model (0 the tests' small one, whose untrained choices send the shield far down its list; 1
/// the paper-trained one; 2 the mix-trained one).
void BM_MaqlDecisionInFlight(benchmark::State& state) {
  const Scenario sc = bench_case(static_cast<int>(state.range(1)));
  const MaqlDecisions mode = state.range(0) == 0 ? MaqlDecisions::kOneShot : MaqlDecisions::kEvent;
  const MaqlModel* loaded = nullptr;
  try {
    loaded = &bench_model(state.range(2));
  } catch (const std::exception& e) {  // TAU4D_BENCH_MIX_MODEL's file unreadable
    state.SkipWithError(e.what());
    return;
  }
  const MaqlModel& model = *loaded;
  double seconds = 0.0, decisions = 0.0, check_seconds = 0.0;
  for (auto _ : state) {
    MaqlPlanner planner(model, mode);
    TimedPolicy timed(planner);
    const SimulationResult r =
        simulate(sc, timed, maql_simulation_config(SimulationConfig{}, model.config));
    benchmark::DoNotOptimize(r.metrics.cost_mean);
    seconds += timed.seconds;
    decisions += timed.decisions;
    check_seconds += timed.check_seconds;
  }
  state.counters["us_per_decision"] = decisions > 0.0 ? 1e6 * seconds / decisions : 0.0;
  // The event checks' time per mission (each of its polls, one per UAV and sample step, with two
  // clock reads of some 20 ns each): the forecast a decision plans against is made there.
  state.counters["check_us_per_mission"] =
      benchmark::Counter(1e6 * check_seconds, benchmark::Counter::kAvgIterations);
  state.counters["decisions"] = benchmark::Counter(decisions, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_MaqlDecisionInFlight)
    ->ArgsProduct({{0, 1}, {0, 8, 16}, {0, 1, 2}})
    ->ArgNames({"event", "crossing", "trained"})
    ->Unit(benchmark::kMillisecond);

}  // namespace
