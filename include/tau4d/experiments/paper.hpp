#pragma once
/// The flight checks of `tau4d paper` (paper §4.3 and §5), as results the program formats:
/// every test plan of a planner flown by the 6-DOF quadrotor, and the fixed-wing formation
/// mission planned by itaug, drho and a tau-MAQL model trained at the mission's scale, then flown
/// by the point-mass aircraft.
#include <cstdint>
#include <string>
#include <vector>

#include "tau4d/experiments/evaluation.hpp"
#include "tau4d/experiments/tracking.hpp"
#include "tau4d/planners/maql_planner.hpp"
#include "tau4d/world/plan_check.hpp"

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

}  // namespace tau4d
