// tau4d export: a plan that verifies, written for a flight stack (Crazyswarm, PX4, MCAP).
#include <cstdio>
#include <numbers>
#include <optional>

#include "commands.hpp"
#include "tau4d/io/export_io.hpp"
#include "tau4d/io/plan_io.hpp"
#include "tau4d/io/scenario_io.hpp"

namespace tau4d::cli {

namespace {

struct ExportArgs {
  std::string plan, scenario, format, out;
  double tolerance = 0.01;
  double acceleration_tolerance = 0.5;
  std::size_t max_pieces = 31;
  std::optional<double> rate;
  std::string yaw = "fixed";
  double yaw_rate = 45.0;  // deg/s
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
  c->add_option("--accel-tolerance", a.acceleration_tolerance,
                "crazyswarm: largest acceleration deviation of the polynomials from the plan, m/s²")
      ->capture_default_str();
  c->add_option("--max-pieces", a.max_pieces,
                "crazyswarm: pieces per UAV (a Crazyflie holds 31); the tolerance rises to fit")
      ->capture_default_str();
  c->add_option("--rate", a.rate,
                "px4 setpoints (default 50) or mcap frames (default 10) per second");
  c->add_option("--yaw", a.yaw,
                "px4, crazyswarm: fixed (nose east) or velocity (facing the horizontal velocity)")
      ->capture_default_str();
  c->add_option("--yaw-rate", a.yaw_rate, "deg/s: the velocity yaw's largest rate")
      ->capture_default_str();
  c->footer("Example: tau4d export --plan plan.json --format px4 --out px4/");
}

YawOptions yaw_options(const ExportArgs& a) {
  YawOptions yaw;
  yaw.mode = parse_yaw_mode(a.yaw);
  yaw.max_rate = a.yaw_rate * std::numbers::pi / 180.0;
  return yaw;
}

/// The pieces' limits: the tolerances asked for, the plan's j_max, and how far the position
/// tolerance may rise for the piece budget: within 1 m and half the plan's separation margin and
/// its clearance margin, so that the pieces keep R_safe wherever the plan does.
CrazyswarmOptions crazyswarm_options(const ExportArgs& a, const PlanData& plan,
                                     const CheckReport& check) {
  CrazyswarmOptions o;
  o.limits.tolerance = a.tolerance;
  o.limits.acceleration_tolerance = a.acceleration_tolerance;
  const Scenario sc = a.scenario.empty() ? embedded_scenario(plan) : read_scenario_file(a.scenario);
  if (sc.j_max) o.limits.max_jerk = *sc.j_max;
  const double margin =
      std::min(0.5 * (check.min_separation - sc.r_safe), check.min_clearance - sc.r_safe);
  o.max_tolerance = std::max(a.tolerance, std::min(1.0, margin));
  o.max_pieces = a.max_pieces;
  o.yaw = yaw_options(a);
  return o;
}

int write_crazyswarm(const ExportArgs& a, const PlanData& plan, const CheckReport& check) {
  const CrazyswarmOptions options = crazyswarm_options(a, plan, check);
  const ExportSummary s = export_crazyswarm(plan, a.out, options);
  if (s.files == 0) {
    std::fprintf(stderr, "%s; nothing exported\n", s.problem.c_str());
    return 3;
  }
  if (s.tolerance > a.tolerance)
    std::fprintf(stderr,
                 "the tolerance rose from %.3g m to %.3g m to keep within %zu pieces per UAV\n",
                 a.tolerance, s.tolerance, a.max_pieces);
  std::fprintf(stderr,
               "wrote %zu file(s) to %s: %zu polynomial pieces (at most %zu per UAV), max "
               "deviation %.3g m, acceleration %.3g m/s² from the plan, max jerk %.3g m/s³\n",
               s.files, a.out.c_str(), s.pieces, s.max_uav_pieces, s.max_deviation,
               s.max_acceleration_deviation, s.max_jerk);
  const PieceLimits& limits = options.limits;
  if (s.max_acceleration_deviation > limits.acceleration_tolerance || s.max_jerk > limits.max_jerk)
    std::fprintf(stderr,
                 "warning: pieces of one sample interval (the quintic through the plan's own "
                 "states) reach %.3g m/s² from the plan's acceleration (--accel-tolerance %.3g) "
                 "and a jerk of %.3g m/s³ (j_max %.3g); longer pieces keep within both\n",
                 s.max_acceleration_deviation, limits.acceleration_tolerance, s.max_jerk,
                 limits.max_jerk);
  return 0;
}

int write_export(const ExportArgs& a, const PlanData& plan, const CheckReport& check) {
  if (a.format == "crazyswarm") {
    return write_crazyswarm(a, plan, check);
  } else if (a.format == "px4") {
    const ExportSummary s = export_px4(plan, a.out, a.rate.value_or(50.0), yaw_options(a));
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
  if (!(a.acceleration_tolerance >= 1e-3 && a.acceleration_tolerance <= 100.0))
    throw UsageError("--accel-tolerance: must be in [0.001, 100] m/s²");
  if (a.max_pieces < 1 || a.max_pieces > 100000)
    throw UsageError("--max-pieces: must be in [1, 100000]");
  if (a.yaw != "fixed" && a.yaw != "velocity")
    throw UsageError("--yaw: must be fixed or velocity, not '" + a.yaw + "'");
  if (!(a.yaw_rate > 0.0 && a.yaw_rate <= 3600.0))
    throw UsageError("--yaw-rate: must be in (0, 3600] deg/s");
  const PlanData plan = read_plan_file(a.plan);
  // Only a plan that holds goes to a vehicle: judged as verify judges it, first.
  const CheckReport check = checked_plan(plan, a.plan, a.scenario);
  if (!check.ok()) {
    std::fprintf(stderr, "%s fails %zu check(s): %s; nothing exported\n", a.plan.c_str(),
                 check.violations.size(), violation_summary(check).c_str());
    print_violations(check);
    return 3;
  }
  return write_export(a, plan, check);
}

}  // namespace

Command add_export(CLI::App& app) {
  return make_command<ExportArgs>(
      app.add_subcommand(
          "export", "write a checked plan for a flight stack: Crazyswarm, PX4 offboard or MCAP"),
      bind, export_plan);
}

}  // namespace tau4d::cli
