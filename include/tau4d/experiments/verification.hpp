#pragma once
/// Re-checking any plan (tau4d's or anyone's in the plan format) against its scenario: continuous
/// separation and clearance, speed and acceleration limits, arrival at every waypoint.
#include <optional>
#include <string>
#include <vector>

#include "tau4d/experiments/tracking.hpp"
#include "tau4d/world/scenario.hpp"

namespace tau4d {

struct VerifyOptions {
  double position_tolerance = 1e-3;  ///< m, allowed miss at a waypoint
  double velocity_tolerance = 1e-3;  ///< m/s
  double time_tolerance = 1e-6;      ///< s, a sample must lie this close to each waypoint time
};

struct VerifyLimits {
  double r_safe = 1.0;
  double v_max = 1e300;
  std::optional<double> a_max;
  std::vector<Sphere> obstacles;
};

struct VerifyReport {
  std::vector<std::string> failures;  ///< empty when the plan holds
  double min_separation = 1e300, min_obstacle_clearance = 1e300, speed_max = 0.0, acceleration_max = 0.0;
  double arrival_position_error_max = 0.0, arrival_velocity_error_max = 0.0;
};

/// Limits from a scenario (its waypoints replace the plan's own, matched by UAV id).
VerifyLimits limits_from(const Scenario& scenario);
VerifyReport verify_plan(const PlanData& plan, const VerifyLimits& limits, const VerifyOptions& options = {});

}  // namespace tau4d
