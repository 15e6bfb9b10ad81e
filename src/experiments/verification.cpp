#include "tau4d/experiments/verification.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "tau4d/world/conflicts.hpp"

namespace tau4d {

VerifyLimits limits_from(const Scenario& sc) {
  return {sc.r_safe, sc.v_max, sc.a_max, sc.obstacles};
}

VerifyReport verify_plan(const PlanData& plan, const VerifyLimits& limits, const VerifyOptions& o) {
  VerifyReport r;
  auto fail = [&](std::string s) { r.failures.push_back(std::move(s)); };
  for (const PlannedUav& u : plan.uavs) {
    double vmax = 0.0, amax = 0.0;
    for (const KinematicState& s : u.samples) {
      vmax = std::max(vmax, s.velocity.norm());
      amax = std::max(amax, s.acceleration.norm());
    }
    r.speed_max = std::max(r.speed_max, vmax);
    r.acceleration_max = std::max(r.acceleration_max, amax);
    if (vmax > limits.v_max * (1 + 1e-9)) fail(fmt::format("{}: speed {:.4f} m/s exceeds v_max {:.4f}", u.id, vmax, limits.v_max));
    if (limits.a_max && amax > *limits.a_max * (1 + 1e-9)) {
      fail(fmt::format("{}: acceleration {:.4f} m/s² exceeds a_max {:.4f}", u.id, amax, *limits.a_max));
    }
    for (const Sphere& ob : limits.obstacles) {
      double c = 1e300, when = 0.0;
      for (std::size_t k = 0; k + 1 < u.samples.size(); ++k) {
        const double d = min_clearance_segment(u.samples[k].position, u.samples[k + 1].position, ob);
        if (d < c) c = d, when = u.samples[k].time;
      }
      r.min_obstacle_clearance = std::min(r.min_obstacle_clearance, c);
      if (c < limits.r_safe) {
        fail(fmt::format("{}: clearance {:.4f} m to the obstacle at ({:.2f}, {:.2f}, {:.2f}) is below r_safe {:.4f} (near t = {:.2f} s)",
                         u.id, c, ob.center.x(), ob.center.y(), ob.center.z(), limits.r_safe, when));
      }
    }
    for (std::size_t w = 0; w < u.waypoints.size(); ++w) {
      const Waypoint& wp = u.waypoints[w];
      const auto it = std::find_if(u.samples.begin(), u.samples.end(),
                                   [&](const KinematicState& s) { return std::abs(s.time - wp.time) <= o.time_tolerance; });
      if (it == u.samples.end()) {
        fail(fmt::format("{}: no sample at waypoints[{}].time {:.6f} s", u.id, w, wp.time));
        continue;
      }
      const double pe = (it->position - wp.position).norm(), ve = (it->velocity - wp.velocity).norm();
      r.arrival_position_error_max = std::max(r.arrival_position_error_max, pe);
      r.arrival_velocity_error_max = std::max(r.arrival_velocity_error_max, ve);
      if (pe > o.position_tolerance) fail(fmt::format("{}: misses waypoints[{}] by {:.6f} m at t = {:.3f} s", u.id, w, pe, wp.time));
      if (ve > o.velocity_tolerance) fail(fmt::format("{}: velocity at waypoints[{}] is off by {:.6f} m/s", u.id, w, ve));
    }
  }
  for (std::size_t i = 0; i < plan.uavs.size(); ++i) {
    for (std::size_t j = i + 1; j < plan.uavs.size(); ++j) {
      double when = 0.0;
      const double best = min_separation_of_tracks(plan.uavs[i].samples, plan.uavs[j].samples, &when);
      r.min_separation = std::min(r.min_separation, best);
      if (best < limits.r_safe) {
        fail(fmt::format("{} and {}: separation {:.4f} m is below r_safe {:.4f} (near t = {:.2f} s)", plan.uavs[i].id,
                         plan.uavs[j].id, best, limits.r_safe, when));
      }
    }
  }
  return r;
}

}  // namespace tau4d
