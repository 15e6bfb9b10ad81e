#include "tau4d/experiments/training.hpp"

#include <chrono>
#include <cmath>

namespace tau4d {

TrainResult train_maql(const std::vector<Scenario>& cases, const TrainOptions& options,
                       const std::function<void(int, int)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  TrainResult result;
  result.model = MaqlModel::create(options.maql, options.seed);
  Rng rng(mix_seed(options.seed, 7));
  const SimulationConfig simulation = maql_simulation_config(options.simulation, options.maql);
  const int total = static_cast<int>(cases.size()) * options.episodes;
  int done = 0;
  std::vector<double> last_costs;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    last_costs.clear();
    for (int e = 0; e < options.episodes; ++e) {
      const double progress_fraction = total > 1 ? static_cast<double>(done) / (total - 1) : 1.0;
      MaqlPlanner planner(result.model, rng, progress_fraction);
      const SimulationResult episode = simulate(cases[c], planner, simulation);
      result.log.push_back({static_cast<int>(c), cases[c].name, e, episode.metrics.cost_mean});
      last_costs.push_back(episode.metrics.cost_mean);
      ++done;
      if (progress) progress(done, total);
    }
  }
  if (!last_costs.empty()) {
    double mean = 0.0;
    for (const double x : last_costs) mean += x / static_cast<double>(last_costs.size());
    double var = 0.0;
    for (const double x : last_costs)
      var += (x - mean) * (x - mean) / static_cast<double>(last_costs.size());
    result.last_case_mean = mean;
    result.last_case_std = std::sqrt(var);
    result.converged = mean > 0.0 && result.last_case_std / mean < 0.1;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tau4d
