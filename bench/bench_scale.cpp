// Fleet scale: one full plan (simulation and the independent check of the plan) on tiled paper
// cases (the paper's density, 20 s missions) at N = 10, 100 and 1,000 for itaug and maql, at 10
// and 100 (and 1,000) for drho; the three families (tiled, a lattice rotation at the paper's
// density, a swarm with its goals assigned) planned by itaug at N = 100, 1,000 and 10,000, one
// sample step per family; one drho decision at N = 10 … 1,000; and `verify` of a written lattice
// plan at N = 100 … 10,000. `tau4d_scale_sweep` runs them and ends with the growth exponents fitted
// to the medians (log–log slopes between successive sizes).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include "tau4d/experiments/training.hpp"
#include "tau4d/io/plan_io.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/problem/assignment.hpp"
#include "tau4d/problem/swarm.hpp"
#include "tau4d/sim/simulation_stages.hpp"

namespace {

using namespace tau4d;

const Scenario& tiled(int n) {
  static std::map<int, Scenario> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, *tiled_case(n, 1, 0)).first;
  return it->second;
}

/// A policy trained on paper cases (five of them, 50 episodes each), run unchanged at any N.
const MaqlModel& paper_model() {
  static const MaqlModel model = [] {
    std::vector<Scenario> cases;
    for (int c = 0; c < 5; ++c) cases.push_back(*tiled_case(5, 1, c));
    TrainOptions options;
    options.episodes = 50;
    return train_maql(cases, options).model;
  }();
  return model;
}

/// Resets the kernel's record of the process's peak resident memory (Linux: clear_refs 5).
void reset_peak_memory() {
  if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", f);
    std::fclose(f);
  }
}

/// The peak resident memory since the last reset, MB (VmHWM; ru_maxrss where it is missing).
double peak_memory_mb() {
  if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    double kb = -1.0;
    while (std::fgets(line, sizeof line, f)) {
      if (std::sscanf(line, "VmHWM: %lf kB", &kb) == 1) break;
    }
    std::fclose(f);
    if (kb >= 0.0) return kb / 1024.0;
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

/// One full plan and its check of `sc` per iteration (its goals assigned first when `assign`, as
/// `plan --assign` does), with the plan's counters and the peak memory. A plan the library refuses
/// is an error, not a figure.
void time_full_plans(benchmark::State& state, const Scenario& sc, const PlannerChoice& choice,
                     const SimulationConfig& simulation, bool assign) {
  int conflicts = 0;
  std::size_t violations = 0;
  reset_peak_memory();
  for (auto _ : state) {
    const Scenario flown = assign ? with_assignment(sc, assign_goals(sc)) : sc;
    PreparedPlanner p = make_planner(choice, simulation);
    const PlanOutcome outcome = plan_scenario(flown, *p.planner, p.simulation);
    if (outcome.verdict.status == PlanStatus::kInvalidInput) {
      state.SkipWithError("the library refused the mission (invalid or over the size bound)");
      break;
    }
    conflicts = outcome.result.metrics.uav_conflicts;
    violations = outcome.verdict.check.violations.size();
    benchmark::DoNotOptimize(outcome.result.metrics.cost_mean);
  }
  state.counters["uavs"] = static_cast<double>(sc.uavs.size());
  state.counters["conflicts"] = conflicts;
  state.counters["violations"] = static_cast<double>(violations);
  state.counters["peak_rss_MB"] = peak_memory_mb();
}

void BM_ScaleFullPlan(benchmark::State& state, std::string_view name) {
  const Scenario& sc = tiled(static_cast<int>(state.range(0)));
  PlannerChoice choice;
  choice.name = std::string(name);
  choice.model = &paper_model();
  time_full_plans(state, sc, choice, SimulationConfig{}, false);
}
/// Wall time in ms over the whole process's CPU, at the given fleet sizes.
void full_plan_sizes(benchmark::internal::Benchmark* b, std::initializer_list<int> sizes) {
  for (const int n : sizes) b->Arg(n);
  b->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
}
BENCHMARK_CAPTURE(BM_ScaleFullPlan, itaug, tau4d::kItaugPlanner)->Apply([](auto* b) {
  full_plan_sizes(b, {10, 100, 1000});
});
BENCHMARK_CAPTURE(BM_ScaleFullPlan, maql, tau4d::kMaqlPlanner)->Apply([](auto* b) {
  full_plan_sizes(b, {10, 100, 1000});
});
BENCHMARK_CAPTURE(BM_ScaleFullPlan, drho, tau4d::kDrhoPlanner)->Apply([](auto* b) {
  full_plan_sizes(b, {10, 100, 1000});
});

/// One drho decision of the UAV nearest the centre at the first decision instant of a tiled case.
void BM_ScaleDrhoDecision(benchmark::State& state) {
  const Scenario& sc = tiled(static_cast<int>(state.range(0)));
  const SimulationConfig cfg;
  SimulationState st(sc, cfg);
  take_off(st, 0.0);
  index_fleet(st, cfg.sample_dt);
  for (UavView& u : st.views)
    u.plan = ItaugTrajectory(u.state, u.goal, CouplingCoefficients::Constant(0.3), cfg.guard);
  const Vec3 centre = 0.5 * (sc.space.min + sc.space.max);
  std::size_t middle = 0;
  for (std::size_t i = 0; i < st.views.size(); ++i) {
    if ((st.views[i].state.position - centre).norm() <
        (st.views[middle].state.position - centre).norm())
      middle = i;
  }
  DrhoConfig one_sweep;
  one_sweep.max_sweeps = 1;
  const std::size_t deciding[1] = {middle};
  Decision out[1];
  for (auto _ : state) {
    DrhoPlanner planner(one_sweep);
    planner.decide(st.view, deciding, out);
    benchmark::DoNotOptimize(out[0].k);
  }
  state.counters["group"] = st.view.group_size(middle);
}
/// The lattice family's rotation (`generate --preset lattice --transform rotate --seed 1`, case 0)
/// of N UAVs.
const Scenario& rotated_lattice(int n) {
  static std::map<int, Scenario> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    LatticeConfig cfg;
    cfg.uavs = n;
    cfg.change = LatticeChange::kRotate;
    it = cache.emplace(n, lattice_case(cfg, 1, 0)).first;
  }
  return it->second;
}

/// The swarm family's case 0 of seed 1 (a line folded into rows flying to a sphere) of N UAVs.
const Scenario& swarm(int n) {
  static std::map<int, Scenario> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    SwarmConfig cfg;
    cfg.uavs = n;
    it = cache.emplace(n, swarm_case(cfg, 1, 0)).first;
  }
  return it->second;
}

/// One itaug plan and its check on a fleet-scale family, one sample step per family for every N
/// (tiled 0.1 s, lattice and swarm 0.5 s: their missions are longer than the paper's and the
/// swarm's grow with N), so that 10,000 UAVs stay within the mission-size bound. The swarm's goals
/// are assigned inside the timing, as `plan --assign` does. A plan the library refuses is an error.
void BM_ScaleFamily(benchmark::State& state, const char* family) {
  const std::string name = family;
  const int n = static_cast<int>(state.range(0));
  const Scenario& sc = name == "swarm"     ? swarm(n)
                       : name == "lattice" ? rotated_lattice(n)
                                           : tiled(n);
  SimulationConfig simulation;
  simulation.sample_dt = name == "tiled" ? 0.1 : 0.5;
  PlannerChoice choice;
  choice.name = std::string(kItaugPlanner);
  time_full_plans(state, sc, choice, simulation, name == "swarm");
}
BENCHMARK_CAPTURE(BM_ScaleFamily, tiled_itaug, "tiled")->Apply([](auto* b) {
  full_plan_sizes(b, {100, 1000, 10000});
});
BENCHMARK_CAPTURE(BM_ScaleFamily, lattice_itaug, "lattice")->Apply([](auto* b) {
  full_plan_sizes(b, {100, 1000, 10000});
});
BENCHMARK_CAPTURE(BM_ScaleFamily, swarm_itaug_assign, "swarm")->Apply([](auto* b) {
  full_plan_sizes(b, {100, 1000, 10000});
});

BENCHMARK(BM_ScaleDrhoDecision)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

/// What `tau4d verify --plan FILE --scenario FILE` does with a written plan of the lattice
/// family's rotation (itaug, a 0.5 s step, written once before the timing): read the file and
/// check it against its scenario.
void BM_ScaleVerify(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Scenario& sc = rotated_lattice(n);
  const std::string file = "/tmp/tau4d-bench-verify-" + std::to_string(::getpid()) + "-" +
                           std::to_string(n) + ".plan.json";
  {
    SimulationConfig simulation;
    simulation.sample_dt = 0.5;
    PlannerChoice choice;
    choice.name = std::string(kItaugPlanner);
    PreparedPlanner p = make_planner(choice, simulation);
    const PlanOutcome outcome = plan_scenario(sc, *p.planner, p.simulation);
    write_plan_json(file, sc, PlannerLabel(choice.name), p.simulation, outcome.result,
                    outcome.verdict);
  }
  std::size_t violations = 0;
  reset_peak_memory();
  for (auto _ : state) {
    const PlanData plan = read_plan_file(file);
    violations = check_plan_file(plan, file, &sc).violations.size();
  }
  std::remove(file.c_str());
  state.counters["violations"] = static_cast<double>(violations);
  state.counters["peak_rss_MB"] = peak_memory_mb();
}
BENCHMARK(BM_ScaleVerify)->Apply([](auto* b) { full_plan_sizes(b, {100, 1000, 10000}); });

}  // namespace

/// Collects the median of every run while the console reporter prints it, and ends with a
/// Markdown summary (the README's scale table) and the growth exponents.
class SweepReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      // With repetitions only the median counts; a single run stands for itself.
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      if (run.error_occurred) continue;  // a refused plan has no figure
      const double n = std::atof(run.run_name.args.c_str());
      if (n <= 0) continue;
      Figure& f = figures_[run.run_name.function_name][n];
      if (run.run_type != Run::RT_Aggregate && f.real > 0.0) continue;
      f.real = run.GetAdjustedRealTime();
      f.cpu = run.GetAdjustedCPUTime();
      f.unit = benchmark::GetTimeUnitString(run.time_unit);
      for (const auto& [name, counter] : run.counters) f.counters[name] = counter.value;
    }
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\n<!-- scale sweep summary -->\n");
    std::printf(
        "| case | N | wall time (median) | CPU time | peak memory | conflicts | violations |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
    for (const auto& [family, by_n] : figures_) {
      for (const auto& [n, f] : by_n) {
        auto counter = [&](const char* name) {
          const auto it = f.counters.find(name);
          return it == f.counters.end() ? std::string("") : fmt(it->second, name);
        };
        std::printf("| %s | %.0f | %.3g %s | %.3g %s | %s | %s | %s |\n", label(family).c_str(), n,
                    f.real, f.unit.c_str(), f.cpu, f.unit.c_str(), counter("peak_rss_MB").c_str(),
                    counter("conflicts").c_str(), counter("violations").c_str());
      }
    }
    std::printf("\nGrowth of the median wall time, t ~ N^e:\n\n");
    for (const auto& [family, by_n] : figures_) {
      for (const auto& [from, to] :
           {std::pair{10.0, 100.0}, std::pair{100.0, 1000.0}, std::pair{1000.0, 10000.0}}) {
        const auto a = by_n.find(from), b = by_n.find(to);
        if (a == by_n.end() || b == by_n.end()) continue;
        std::printf("- %s: e(%.0f → %.0f) = %.2f\n", label(family).c_str(), from, to,
                    std::log(b->second.real / a->second.real) / std::log(to / from));
      }
    }
  }

 private:
  struct Figure {
    double real = 0.0, cpu = 0.0;
    std::string unit;
    std::map<std::string, double> counters;
  };
  static std::string label(const std::string& family) {
    if (family == "BM_ScaleDrhoDecision") return "one drho decision (one UAV, one sweep)";
    if (family == "BM_ScaleVerify")
      return "verify: a written lattice-rotation plan read and checked";
    const auto slash = family.find('/');
    if (family.rfind("BM_ScaleFamily/", 0) == 0) {
      const std::string rest = family.substr(slash + 1);
      if (rest.rfind("lattice", 0) == 0) return "lattice rotation (0.5 s step), itaug";
      if (rest.rfind("tiled", 0) == 0) return "tiled (0.1 s step), itaug";
      return "swarm line to sphere (0.5 s step), --assign, itaug";
    }
    if (slash != std::string::npos)
      return "tiled, one full plan and its check, " + family.substr(slash + 1);
    return family;
  }
  static std::string fmt(double value, const std::string& name) {
    char text[32];
    if (name == "peak_rss_MB")
      std::snprintf(text, sizeof text, "%.0f MB", value);
    else
      std::snprintf(text, sizeof text, "%.0f", value);
    return text;
  }
  std::map<std::string, std::map<double, Figure>> figures_;
};

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  SweepReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
