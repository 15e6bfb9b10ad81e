#pragma once
/// The paper's training protocol (§4.1, docs/ALGORITHMS.md §5.8): the training cases one after
/// another, `episodes` episodes each, continuing the same networks; every episode's mean Eq. 13
/// cost per UAV is logged, and the convergence test std/mean < 0.1 is applied to the last case's
/// episodes.
#include <functional>
#include <string>
#include <vector>

#include "tau4d/planners/maql_planner.hpp"
#include "tau4d/problem/scenario.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

struct TrainOptions {
  int episodes = 200;      ///< per case
  std::uint64_t seed = 1;  ///< initialises the networks and the exploration
  MaqlConfig maql;
  SimulationConfig simulation;
};

struct TrainLogEntry {
  int case_index = 0;
  std::string case_name;
  int episode = 0;
  double cost_mean = 0.0;  ///< mean Eq. 13 cost per UAV of the episode
};

struct TrainResult {
  MaqlModel model;
  std::vector<TrainLogEntry> log;
  double last_case_mean = 0.0;
  double last_case_std = 0.0;
  bool converged = false;  ///< last_case_std / last_case_mean < 0.1
  double seconds = 0.0;    ///< wall time of the training
};

/// Trains on `cases` in order. `progress(done, total)` is called after every episode.
TrainResult train_maql(const std::vector<Scenario>& cases, const TrainOptions& options,
                       const std::function<void(int, int)>& progress = {});

}  // namespace tau4d
