// tau4d plan: one scenario planned through the library's PlanRequest, checked and written.
#include <cstdio>

#include "commands.hpp"
#include "tau4d/io/plan_io.hpp"

namespace tau4d::cli {

namespace {

struct PlanArgs {
  MissionArgs mission;
  std::string out, format = "json";
  PlanOptions options;
};

void bind(CLI::App* c, PlanArgs& a) {
  add_mission_options(c, a.mission);
  c->add_option("--out", a.out, "plan file to write")->required();
  c->add_option("--format", a.format, "json (tau4d.plan/1) or csv (one row per time and UAV)")
      ->capture_default_str();
  c->add_flag("--repair", a.options.repair,
              "re-plan the UAVs that break a limit with the optimiser until the plan verifies");
  c->add_flag("--assign", a.options.assign,
              "interchangeable UAVs (same start and waypoint times) swap goals to minimise the "
              "total squared distance; the plan file records the assignment");
  c->add_flag("--smooth", a.options.smooth,
              "blend every change of the acceleration law in (take-offs, legs, new k) so that "
              "the acceleration never steps; always on when the scenario sets j_max");
  c->add_option("--sample-dt", a.options.sample_dt,
                "simulation and output sample step in s, [0.005, 1] (default: the "
                "configuration's, 0.05)");
  c->add_option("--decisions", a.options.decisions,
                "maql: one-shot (once per leg) or event (also when a conflict is predicted, the "
                "repulsion sets in or a neighbour's plan moves); default: the model's");
  c->add_option("--threads", a.options.threads,
                "worker threads (0: all cores); the plan does not depend on it")
      ->capture_default_str();
  c->footer(
      "Example: tau4d plan --scenario cases/case-005.json --planner itaug --k 0.3,0.3,0.3 --out "
      "plan.json");
}

void print_outcome(const std::string& out, const RequestOutcome& outcome) {
  if (!outcome.assignment.empty()) {
    std::fprintf(stderr, "assign: %zu of %zu UAV(s) fly another UAV's goals\n", outcome.reassigned,
                 outcome.assignment.size());
  }
  if (outcome.repair.rounds > 0) {
    std::fprintf(stderr, "repair: %d round(s), %zu UAV(s) re-decided by the optimiser\n",
                 outcome.repair.rounds, outcome.repair.repaired.size());
  }
  const PlanMetrics& m = outcome.result.metrics;
  const CheckReport& check = outcome.verdict.check;
  std::fprintf(stderr,
               "wrote %s: status %s%s%s, cost_mean %.3f, min separation %s, max speed %.3f "
               "m/s, max acceleration %.3f m/s², arrival error %.2e m\n",
               out.c_str(), std::string(to_string(outcome.verdict.status)).c_str(),
               check.ok() ? "" : " (", check.ok() ? "" : (violation_summary(check) + ")").c_str(),
               m.cost_mean, metres(check.min_separation).c_str(), check.speed_max,
               check.acceleration_max, check.arrival_position_error_max);
  for (const std::string& w : outcome.verdict.warnings)
    std::fprintf(stderr, "warning: %s\n", w.c_str());
}

int plan(const PlanArgs& a) {
  if (a.format != "json" && a.format != "csv")
    throw UsageError("--format: must be json or csv, not '" + a.format + "'");
  MaqlModel model;
  PlanRequest request = mission_request(a.mission, model);
  const std::string default_decisions = request.options.decisions;
  request.options = a.options;
  if (request.options.decisions.empty()) request.options.decisions = default_decisions;
  if (needs_model(a.mission.planner) && a.mission.model.empty() && request.model != nullptr)
    std::fprintf(stderr, "maql: the built-in default model (%s), %s decisions\n",
                 default_model_path().c_str(), request.options.decisions.c_str());
  const RequestOutcome outcome = request.plan();  // validates first: nothing is planned otherwise
  raise_first(outcome.problems, a.mission.scenario);
  if (outcome.verdict.status == PlanStatus::kInvalidInput)
    throw UsageError(a.mission.scenario + ": invalid scenario");
  if (a.format == "csv")
    write_plan_csv(a.out, outcome.result);
  else
    write_plan_json(a.out, outcome);
  print_outcome(a.out, outcome);
  if (outcome.verdict.check.ok()) return 0;
  print_violations(outcome.verdict.check);
  return 3;
}

}  // namespace

Command add_plan(CLI::App& app) {
  return make_command<PlanArgs>(app.add_subcommand("plan", "plan every UAV of a scenario"), bind,
                                plan);
}

}  // namespace tau4d::cli
