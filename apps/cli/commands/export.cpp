// tau4d export: a plan that verifies, written for a flight stack (Crazyswarm, PX4, MCAP).
#include <cstdio>
#include <optional>

#include "commands.hpp"
#include "tau4d/io/export_io.hpp"
#include "tau4d/io/plan_io.hpp"

namespace tau4d::cli {

namespace {

struct ExportArgs {
  std::string plan, scenario, format, out;
  double tolerance = 0.01;
  std::optional<double> rate;
};

void bind(CLI::App* c, ExportArgs& a) {
  c->add_option("--plan", a.plan, "plan file (tau4d.plan/1)")->required();
  c->add_option("--format", a.format, "crazyswarm, px4 or mcap")->required();
  c->add_option("--out", a.out, "folder (crazyswarm, px4) or file (mcap)")->required();
  c->add_option("--scenario", a.scenario,
                "judge the plan against this scenario (as verify does), not its own facts");
  c->add_option("--tolerance", a.tolerance,
                "crazyswarm: largest position deviation of the polynomials from the plan, m")
      ->capture_default_str();
  c->add_option("--rate", a.rate,
                "px4 setpoints (default 50) or mcap frames (default 10) per second");
  c->footer("Example: tau4d export --plan plan.json --format px4 --out px4/");
}

int write_export(const ExportArgs& a, const PlanData& plan) {
  if (a.format == "crazyswarm") {
    const ExportSummary s = export_crazyswarm(plan, a.out, a.tolerance);
    if (s.files == 0) {
      std::fprintf(stderr,
                   "max deviation %.3g m exceeds --tolerance %.3g m where one sample interval "
                   "cannot do better; nothing exported\n",
                   s.max_deviation, a.tolerance);
      return 3;
    }
    std::fprintf(stderr, "wrote %zu file(s) to %s: %zu polynomial pieces, max deviation %.3g m\n",
                 s.files, a.out.c_str(), s.pieces, s.max_deviation);
  } else if (a.format == "px4") {
    const ExportSummary s = export_px4(plan, a.out, a.rate.value_or(50.0));
    std::fprintf(stderr, "wrote %zu file(s) to %s: %zu setpoints at %g Hz (NED)\n", s.files,
                 a.out.c_str(), s.setpoints, a.rate.value_or(50.0));
  } else {
    const ExportSummary s = export_mcap(plan, a.out, a.rate.value_or(10.0));
    std::fprintf(stderr, "wrote %s: %zu messages at %g Hz (foxglove.SceneUpdate)\n", a.out.c_str(),
                 s.setpoints, a.rate.value_or(10.0));
  }
  return 0;
}

int export_plan(const ExportArgs& a) {
  if (a.format != "crazyswarm" && a.format != "px4" && a.format != "mcap")
    throw UsageError("--format: must be crazyswarm, px4 or mcap, not '" + a.format + "'");
  if (!(a.tolerance >= 1e-6 && a.tolerance <= 1.0))
    throw UsageError("--tolerance: must be in [1e-6, 1] m");
  if (a.rate && !(*a.rate >= 1.0 && *a.rate <= 1000.0))
    throw UsageError("--rate: must be in [1, 1000] Hz");
  const PlanData plan = read_plan_file(a.plan);
  // Only a plan that holds goes to a vehicle: judged as verify judges it, first.
  const CheckReport check = checked_plan(plan, a.plan, a.scenario);
  if (!check.ok()) {
    std::fprintf(stderr, "%s fails %zu check(s): %s; nothing exported\n", a.plan.c_str(),
                 check.violations.size(), violation_summary(check).c_str());
    print_violations(check);
    return 3;
  }
  return write_export(a, plan);
}

}  // namespace

Command add_export(CLI::App& app) {
  return make_command<ExportArgs>(
      app.add_subcommand(
          "export", "write a checked plan for a flight stack: Crazyswarm, PX4 offboard or MCAP"),
      bind, export_plan);
}

}  // namespace tau4d::cli
