#include "tau4d/experiments/paper.hpp"

#include <algorithm>

#include "tau4d/experiments/training.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/world/generator.hpp"

namespace tau4d {

FleetTrackSummary quadrotor_check(const std::vector<Scenario>& cases,
                                  const EvaluationResult& result, const EvaluationOptions& options,
                                  std::size_t planner, int threads) {
  std::vector<PlanData> flights;
  for (std::size_t c = 0; c < cases.size(); ++c)
    flights.push_back(plan_data(cases[c], result.plans[c][planner], options.planners[planner]));
  return track_many(flights, TrackOptions{}, threads);
}

MissionCheck fixedwing_mission(const Scenario& mission, std::uint64_t seed, int episodes) {
  MissionCheck check;
  // tau-MAQL at the mission's scale: a model trained on fixed-wing preset cases.
  std::vector<Scenario> training;
  for (int c = 0; c < 5; ++c) training.push_back(*generate_case(fixedwing_preset(), seed, c));
  TrainOptions options;
  options.seed = seed;
  options.episodes = episodes;
  options.maql.position_scale = fixedwing_preset().size;
  check.model = train_maql(training, options).model;
  for (const char* name : {"itaug", "drho", "maql"}) {
    PlannerChoice choice;
    choice.name = name;
    choice.model = &check.model;
    const PreparedPlanner prepared = make_planner(choice, SimulationConfig{});
    MissionFlight f;
    f.planner = name;
    f.simulation = prepared.simulation;
    f.plan = simulate(mission, *prepared.planner, f.simulation);
    f.verdict = judge_plan(mission, f.plan);
    f.data = plan_data(mission, f.plan, name);
    f.track.vehicle = Vehicle::kFixedWing;
    f.flown = track_plan(f.data, f.track);
    for (const TrackedUav& u : f.flown.uavs)
      f.waypoint_passage_max = std::max(f.waypoint_passage_max, u.waypoint_position_error_max);
    check.flights.push_back(std::move(f));
  }
  return check;
}

}  // namespace tau4d
