// tau4d track: a plan flown by a vehicle model and its controller.
#include <fmt/core.h>

#include <cstdio>

#include "commands.hpp"
#include "tau4d/experiments/tracking.hpp"
#include "tau4d/io/errors.hpp"
#include "tau4d/io/files.hpp"
#include "tau4d/io/plan_io.hpp"
#include "tau4d/results/track_io.hpp"

namespace tau4d::cli {

namespace {

/// Gust and sensor-noise deviations beyond any flight the controller could be judged on.
constexpr double kMaxWindStd = 30.0;   // m/s
constexpr double kMaxNoiseStd = 10.0;  // m and m/s

struct TrackArgs {
  std::string plan, vehicle = "quadrotor", out;
  std::uint64_t seed = 1;
  double wind = 0.0, noise = 0.0;
};

void bind(CLI::App* c, TrackArgs& a) {
  c->add_option("--plan", a.plan, "plan file (tau4d.plan/1)")->required();
  c->add_option("--vehicle", a.vehicle, "quadrotor or fixedwing")->capture_default_str();
  c->add_option("--out", a.out, "track file to write (tau4d.track/1)")->required();
  c->add_option("--seed", a.seed, "seed of the wind and the sensor noise")->capture_default_str();
  c->add_option("--wind", a.wind, "quadrotor: std of the wind gusts, m/s")->capture_default_str();
  c->add_option("--noise", a.noise, "quadrotor: std of the position (m) and velocity (m/s) noise")
      ->capture_default_str();
  c->footer("Example: tau4d track --plan plan.json --vehicle quadrotor --out track.json");
}

/// A plan is flown only when its samples pass the checker's sample checks and its flight, summed
/// over UAVs, is no longer than the longest plan `plan` writes (kMaxPlanSamples at 0.05 s).
void check_trackable(const PlanData& plan, const std::string& plan_path) {
  const std::vector<Violation> problems = sample_problems(plan);
  if (!problems.empty()) {
    throw InputError(plan_path, "uavs[" + problems.front().uav + "]",
                     problems.front().quantity + "; not flown (tau4d verify lists every check)");
  }
  double flown = 0.0;
  for (const PlannedUav& u : plan.uavs) flown += u.samples.back().time - u.samples.front().time;
  const double limit = kMaxPlanSamples * 0.05;
  if (!(flown <= limit)) {
    throw InputError(
        plan_path, "uavs",
        fmt::format("{:.3g} s of flight summed over UAVs exceeds the limit of {:.3g} s", flown,
                    limit));
  }
}

TrackOptions track_options(const TrackArgs& a) {
  TrackOptions options;
  if (a.vehicle == "quadrotor")
    options.vehicle = Vehicle::kQuadrotor;
  else if (a.vehicle == "fixedwing")
    options.vehicle = Vehicle::kFixedWing;
  else
    throw UsageError("--vehicle: must be quadrotor or fixedwing, not '" + a.vehicle + "'");
  if (!(a.wind >= 0 && a.wind <= kMaxWindStd)) throw UsageError("--wind: must be in [0, 30] m/s");
  if (!(a.noise >= 0 && a.noise <= kMaxNoiseStd)) throw UsageError("--noise: must be in [0, 10]");
  options.seed = a.seed;
  options.quadrotor.wind_gust_std = a.wind;
  options.quadrotor.position_noise_std = a.noise;
  options.quadrotor.velocity_noise_std = a.noise;
  return options;
}

int track(const TrackArgs& a) {
  const PlanData plan = read_plan_file(a.plan);
  const TrackOptions options = track_options(a);
  check_trackable(plan, a.plan);
  const TrackResult result = track_plan(plan, options);
  write_file_atomic(a.out, track_to_json(plan, options, result));
  const TrackMetrics& m = result.metrics;
  std::fprintf(stderr,
               "wrote %s: tracking error max %.3f m, arrival %.3f m / %.3f s, min separation %s, "
               "%.0fx real time\n",
               a.out.c_str(), m.tracking_error_max, m.arrival_position_error, m.arrival_time_error,
               metres(m.min_separation).c_str(), result.real_time_factor);
  return 0;
}

}  // namespace

Command add_track(CLI::App& app) {
  return make_command<TrackArgs>(
      app.add_subcommand("track", "fly a plan with a vehicle model and its controller"), bind,
      track);
}

}  // namespace tau4d::cli
