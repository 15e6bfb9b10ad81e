#include "tau4d/planners/plan_request.hpp"

#include <cstdio>
#include <stdexcept>

#include "tau4d/core/parallel.hpp"
#include "tau4d/problem/assignment.hpp"

namespace tau4d {

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

void add_scenario_problems(const Scenario& sc, std::vector<RequestProblem>& out) {
  for (const ScenarioProblem& p : validate(sc))
    out.push_back({p.path.empty() ? "scenario" : "scenario." + p.path, p.message});
}

void add_planner_problems(const PlanRequest& r, std::vector<RequestProblem>& out) {
  if (!is_planner_name(r.planner)) {
    out.push_back({"planner", "unknown planner '" + r.planner + "' (" + planner_name_list() + ")"});
    return;
  }
  if (needs_model(r.planner) && r.model == nullptr)
    out.push_back({"model", "the " + r.planner + " planner needs a trained model (tau4d train)"});
  if (r.planner == kItaugPlanner) {
    for (int a = 0; a < 3; ++a) {
      if (!(r.k[a] >= 0.01 && r.k[a] <= 0.5))
        out.push_back({"k", "each must be in [0.01, 0.5], not " + number(r.k[a])});
    }
  }
  if (!r.options.decisions.empty()) {
    if (!has_decision_modes(r.planner))
      out.push_back({"decisions", "only the " + std::string(kMaqlPlanner) + " planner has modes"});
    else if (!decisions_from_string(r.options.decisions))
      out.push_back({"decisions", "must be one-shot or event, not '" + r.options.decisions + "'"});
  }
}

void add_option_problems(const PlanOptions& o, std::vector<RequestProblem>& out) {
  if (o.sample_dt && !(*o.sample_dt >= kMinRequestSampleDt && *o.sample_dt <= kMaxRequestSampleDt))
    out.push_back({"sample_dt", "must be in [0.005, 1] s"});
  if (o.threads < 0) out.push_back({"threads", "must be at least 0"});
}

/// The simulation settings the request runs with: the configuration's, the options over it, and
/// the planner's own (maql decides every decision_interval).
SimulationConfig run_simulation(const PlanRequest& r) {
  SimulationConfig sim = r.simulation;
  if (r.options.sample_dt) sim.sample_dt = *r.options.sample_dt;
  if (r.options.smooth) sim.smoothing.enabled = true;
  if (needs_model(r.planner) && r.model != nullptr)
    sim = maql_simulation_config(sim, r.model->config);
  return sim;
}

/// The resource bounds of a valid scenario, before anything is allocated.
void add_size_problems(const PlanRequest& r, std::vector<RequestProblem>& out) {
  if (const std::string problem = mission_size_problem(r.scenario, run_simulation(r));
      !problem.empty())
    out.push_back({"scenario", problem});
  if (!r.options.assign) return;
  for (const std::vector<std::size_t>& group : interchangeable_groups(r.scenario)) {
    if (group.size() > kMaxAssignedGroup) {
      out.push_back({"assign", std::to_string(group.size()) + " interchangeable UAVs, at most " +
                                   std::to_string(kMaxAssignedGroup) + " in one group"});
    }
  }
}

/// prepare() without the validation (the request is valid).
PreparedRequest prepare_valid(const PlanRequest& r) {
  PreparedRequest out;
  PlannerChoice choice{r.planner, r.k, nullptr, r.drho};
  if (r.model != nullptr) {
    auto model = std::make_shared<MaqlModel>(*r.model);
    if (!r.options.decisions.empty())
      model->config.decisions = *decisions_from_string(r.options.decisions);
    out.model = model;
    choice.model = model.get();
  }
  SimulationConfig base = r.simulation;
  if (r.options.sample_dt) base.sample_dt = *r.options.sample_dt;
  if (r.options.smooth) base.smoothing.enabled = true;
  out.planner = make_planner(choice, base);
  if (!r.options.assign) {
    out.scenario = r.scenario;
    return out;
  }
  const std::vector<std::size_t> goals_of = assign_goals(r.scenario);
  for (std::size_t i = 0; i < goals_of.size(); ++i) {
    out.assignment.emplace_back(r.scenario.uavs[i].id, static_cast<std::int64_t>(goals_of[i]));
    out.reassigned += goals_of[i] != i ? 1 : 0;
  }
  out.scenario = with_assignment(r.scenario, goals_of);
  return out;
}

}  // namespace

std::vector<RequestProblem> PlanRequest::validate() const {
  std::vector<RequestProblem> out;
  add_scenario_problems(scenario, out);
  add_planner_problems(*this, out);
  add_option_problems(options, out);
  if (out.empty()) add_size_problems(*this, out);
  return out;
}

PreparedRequest PlanRequest::prepare() const {
  if (const auto problems = validate(); !problems.empty())
    throw std::invalid_argument(describe(problems.front()));
  return prepare_valid(*this);
}

RequestOutcome PlanRequest::plan() const {
  RequestOutcome out;
  out.problems = validate();
  if (!out.problems.empty()) return out;
  std::optional<ThreadLimit> limit;
  if (options.threads > 0) limit.emplace(options.threads);
  const PreparedRequest prepared = prepare_valid(*this);
  Planner& chosen = *prepared.planner.planner;
  const SimulationConfig& sim = prepared.planner.simulation;
  PlanOutcome made = options.repair ? plan_with_repair(prepared.scenario, chosen, sim,
                                                       repair_options, check, &out.repair)
                                    : plan_scenario(prepared.scenario, chosen, sim, check);
  out.scenario = prepared.scenario;
  out.assignment = prepared.assignment;
  out.reassigned = prepared.reassigned;
  out.planner_name = std::string(chosen.name());
  out.planner_mode = std::string(chosen.mode());
  out.simulation = sim;
  if (prepared.model) out.maql = prepared.model->config;
  if (planner == kDrhoPlanner) out.drho = drho;
  out.result = std::move(made.result);
  out.verdict = std::move(made.verdict);
  return out;
}

std::string describe(const RequestProblem& problem) {
  return problem.path + ": " + problem.message;
}

}  // namespace tau4d
