#include "tau4d/experiments/paper.hpp"

#include <algorithm>
#include <stdexcept>

#include "tau4d/experiments/training.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/problem/generator.hpp"
#include "tau4d/problem/presets.hpp"
#include "tau4d/sim/simulation_plan.hpp"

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
  for (const std::string_view name : {kItaugPlanner, kDrhoPlanner, kMaqlPlanner}) {
    PlannerChoice choice;
    choice.name = std::string(name);
    choice.model = &check.model;
    const PreparedPlanner prepared = make_planner(choice, SimulationConfig{});
    MissionFlight f;
    f.planner = name;
    f.simulation = prepared.simulation;
    f.plan = simulate(mission, *prepared.planner, f.simulation);
    f.verdict = judge_plan(mission, f.plan);
    f.data = plan_data(mission, f.plan, f.planner);
    f.track.vehicle = Vehicle::kFixedWing;
    f.flown = track_plan(f.data, f.track);
    for (const TrackedUav& u : f.flown.uavs)
      f.waypoint_passage_max = std::max(f.waypoint_passage_max, u.waypoint_position_error_max);
    check.flights.push_back(std::move(f));
  }
  return check;
}

namespace {

std::vector<Scenario> paper_cases(std::uint64_t seed, int count) {
  const PresetRequest request{"paper", 5, 3, std::nullopt, ""};
  std::vector<Scenario> cases;
  for (int c = 0; c < count; ++c) {
    std::optional<Scenario> sc = preset_case(request, seed, c);
    if (!sc) throw std::runtime_error("case " + std::to_string(c) + ": no admissible case found");
    cases.push_back(std::move(*sc));
  }
  return cases;
}

}  // namespace

void run_paper_job(const PaperJobOptions& o, PaperJob& job, const PaperProgress& progress) {
  if (o.count <= o.first || o.first < 1)
    throw std::invalid_argument("count must exceed first, and first be at least 1");
  const auto report = [&](std::string_view stage) {
    return [&progress, stage](int done, int total) {
      if (progress) progress(stage, done, total);
    };
  };
  job.cases = paper_cases(o.seed, o.count);
  const std::vector<Scenario> training(job.cases.begin(), job.cases.begin() + o.first);
  job.train_options.episodes = o.episodes;
  job.train_options.seed = o.seed;
  job.training = train_maql(training, job.train_options, report("train"));
  EvaluationOptions& e = job.evaluation_options;
  e.planners = {std::string(kMaqlPlanner), std::string(kDrhoPlanner), std::string(kItaugPlanner)};
  e.model = &job.training.model;
  e.threads = o.threads;
  e.keep_plans = true;
  e.repair = true;  // the repaired rows beside the raw planners (Table 2 keeps the raw ones)
  const std::vector<Scenario> tests(job.cases.begin() + o.first, job.cases.end());
  job.evaluation = evaluate_planners(tests, e, report("evaluate"));
  for (const std::size_t p : {std::size_t{0}, std::size_t{1}})
    job.quadrotor[p] = quadrotor_check(tests, job.evaluation, e, p, o.threads);
  if (o.mission) job.mission = fixedwing_mission(*o.mission, o.seed, o.episodes);
}

}  // namespace tau4d
