#pragma once
/// The flight checks of `tau4d paper` (paper §4.3 and §5), as results the program formats:
/// every test plan of a planner flown by the 6-DOF quadrotor, and the fixed-wing formation
/// mission planned by itaug, drho and a tau-MAQL model trained at the mission's scale, then flown
/// by the point-mass aircraft.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tau4d/experiments/evaluation.hpp"
#include "tau4d/experiments/tracking.hpp"
#include "tau4d/experiments/training.hpp"
#include "tau4d/plan/plan_check.hpp"
#include "tau4d/planners/maql_planner.hpp"

namespace tau4d {

/// Paper §4.3: the plans of evaluation planner `planner` (an index into options.planners) on
/// every case, flown by the quadrotor.
FleetTrackSummary quadrotor_check(const std::vector<Scenario>& cases,
                                  const EvaluationResult& result, const EvaluationOptions& options,
                                  std::size_t planner, int threads);

/// One planner's plan of the fixed-wing mission and its flight.
struct MissionFlight {
  std::string planner;
  SimulationConfig simulation;
  SimulationResult plan;
  PlanVerdict verdict;
  PlanData data;
  TrackOptions track;
  TrackResult flown;
  double waypoint_passage_max = 0.0;  ///< m, worst closest passage of a waypoint
};

struct MissionCheck {
  MaqlModel model;                     ///< tau-MAQL trained on five fixed-wing preset cases
  std::vector<MissionFlight> flights;  ///< itaug, drho, maql
};

/// Paper §5: the mission planned and flown; the model is trained with `seed` and `episodes`.
MissionCheck fixedwing_mission(const Scenario& mission, std::uint64_t seed, int episodes);

/// The paper job (`tau4d paper`): §4's cases generated, tau-MAQL trained on the first, the rest
/// planned by maql, drho and itaug (with their repaired rows), the §4.3 quadrotor flights and the
/// §5 fixed-wing mission.
struct PaperJobOptions {
  std::uint64_t seed = 1;           ///< of the cases and of the training
  int count = 100;                  ///< cases generated, > first
  int first = 5;                    ///< training cases, ≥ 1
  int episodes = 200;               ///< per training case
  int threads = 0;                  ///< of the evaluation and the flights (0: all cores)
  std::optional<Scenario> mission;  ///< §5's mission; none: skipped
};

struct PaperJob {
  std::vector<Scenario> cases;  ///< every generated case; the first `first` trained on
  TrainOptions train_options;
  TrainResult training;
  EvaluationOptions evaluation_options;        ///< its model points into `training`
  EvaluationResult evaluation;                 ///< of the cases after the training ones, plans kept
  std::array<FleetTrackSummary, 2> quadrotor;  ///< the maql and the drho plans flown
  std::optional<MissionCheck> mission;
};

/// Progress of the job's long stages: ("train" or "evaluate", done, total).
using PaperProgress = std::function<void(std::string_view stage, int done, int total)>;

/// Runs the job. Throws std::invalid_argument unless 1 ≤ first < count, std::runtime_error when
/// a case cannot be generated. The job must not be moved while evaluation_options is used.
void run_paper_job(const PaperJobOptions& options, PaperJob& job,
                   const PaperProgress& progress = {});

}  // namespace tau4d
