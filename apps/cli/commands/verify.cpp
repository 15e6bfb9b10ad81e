// tau4d verify: the independent check of a plan file (check_plan_file), exit 3 when it fails.
#include <cmath>
#include <cstdio>
#include <optional>

#include "commands.hpp"
#include "tau4d/core/parallel.hpp"
#include "tau4d/io/plan_io.hpp"
#include "tau4d/io/scenario_io.hpp"

namespace tau4d::cli {

namespace {

struct VerifyArgs {
  std::string plan, scenario, format = "text";
  double tolerance = 1e-3;
  int threads = 0;
};

void bind(CLI::App* c, VerifyArgs& a) {
  c->add_option("--plan", a.plan, "plan file (tau4d.plan/1)")->required();
  c->add_option("--scenario", a.scenario, "scenario file (default: the facts the plan carries)");
  c->add_option("--tolerance", a.tolerance,
                "allowed start and waypoint miss, m and m/s (finite, >= 0)")
      ->capture_default_str();
  c->add_option("--format", a.format, "text, or json: the violation list on stdout")
      ->capture_default_str();
  c->add_option("--threads", a.threads, "worker threads (0: all cores)")->capture_default_str();
  c->footer("Example: tau4d verify --plan plan.json --scenario cases/case-005.json");
}

int verify(const VerifyArgs& a) {
  if (!std::isfinite(a.tolerance) || a.tolerance < 0.0)
    throw UsageError("--tolerance: must be a finite number of at least 0");
  if (a.threads < 0) throw UsageError("--threads: must be at least 0");
  std::optional<ThreadLimit> limit;
  if (a.threads > 0) limit.emplace(a.threads);
  if (a.format != "text" && a.format != "json")
    throw UsageError("--format: must be text or json, not '" + a.format + "'");
  const PlanData plan = read_plan_file(a.plan);
  const CheckReport r = checked_plan(plan, a.plan, a.scenario, a.tolerance);
  if (a.format == "json") std::printf("%s", violations_to_json(r).c_str());
  if (r.ok()) {
    if (a.format == "text") {
      std::printf(
          "ok %s: min separation %s, min clearance %s, max speed %.4f m/s, max arrival "
          "error %.2e m\n",
          a.plan.c_str(), metres(r.min_separation, 4).c_str(), metres(r.min_clearance, 4).c_str(),
          r.speed_max, r.arrival_position_error_max);
    }
    return 0;
  }
  std::fprintf(stderr, "%s fails %zu check(s): %s\n", a.plan.c_str(), r.violations.size(),
               violation_summary(r).c_str());
  if (a.format == "text") print_violations(r, 1000);
  return 3;
}

}  // namespace

CheckReport checked_plan(const PlanData& plan, const std::string& plan_path,
                         const std::string& scenario_path, double tolerance) {
  CheckOptions options;
  options.arrival_tolerance = tolerance;
  if (scenario_path.empty()) return check_plan_file(plan, plan_path, nullptr, options);
  const Scenario sc = read_scenario_file(scenario_path);
  return check_plan_file(plan, plan_path, &sc, options);
}

Command add_verify(CLI::App& app) {
  return make_command<VerifyArgs>(
      app.add_subcommand(
          "verify",
          "re-check a plan against its scenario; exit 3 with the failures when it does not hold"),
      bind, verify);
}

}  // namespace tau4d::cli
