#include "tau4d/experiments/tracking.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "tau4d/core/parallel.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/core/status.hpp"
#include "tau4d/sim/conflicts.hpp"

namespace tau4d {

namespace {

/// Time of closest passage to `target` within [lo, hi], from the flown samples (uniform motion
/// between samples).
double closest_passage(const std::vector<KinematicState>& s, const Vec3& target, double lo,
                       double hi) {
  double best_time = s.front().time, best = kInfinity;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k].time < lo || s[k].time > hi) continue;
    const double d = (s[k].position - target).norm();
    if (d < best) best = d, best_time = s[k].time;
    if (k + 1 < s.size() && s[k + 1].time <= hi) {
      const Vec3 r0 = s[k].position - target, dr = s[k + 1].position - s[k].position;
      const double dd = dr.squaredNorm();
      if (dd > 0) {
        const double f = std::clamp(-r0.dot(dr) / dd, 0.0, 1.0);
        const double dist = (r0 + f * dr).norm();
        if (dist < best) best = dist, best_time = s[k].time + f * (s[k + 1].time - s[k].time);
      }
    }
  }
  return best_time;
}

/// One UAV's reference flown by the vehicle; the vehicle's extremes go into `result`.
TrackedUav fly_one(const PlannedUav& u, const TrackOptions& o, TrackResult& result) {
  TrackedUav t;
  t.id = u.id;
  const SampledReference reference(u.samples);
  if (o.vehicle == Vehicle::kQuadrotor) {
    const FlightResult f =
        fly_quadrotor(reference, o.quadrotor, mix_seed(o.seed, result.uavs.size()));
    t.states = f.states;
    result.wall_seconds += f.wall_seconds;
    result.quadrotor_max_rotor_thrust =
        std::max(result.quadrotor_max_rotor_thrust, f.max_rotor_thrust);
    result.quadrotor_max_tilt = std::max(result.quadrotor_max_tilt, f.max_tilt);
  } else {
    const FixedWingFlight f = fly_fixedwing(reference, o.fixedwing);
    t.states = f.states;
    result.wall_seconds += f.wall_seconds;
    result.fixedwing_airspeed_min = result.uavs.empty()
                                        ? f.airspeed_min
                                        : std::min(result.fixedwing_airspeed_min, f.airspeed_min);
    result.fixedwing_airspeed_max = std::max(result.fixedwing_airspeed_max, f.airspeed_max);
    result.fixedwing_load_factor_max =
        std::max(result.fixedwing_load_factor_max, f.load_factor_max);
    result.fixedwing_bank_max = std::max(result.fixedwing_bank_max, f.bank_max);
  }
  result.flown_seconds += u.samples.back().time - u.samples.front().time;
  return t;
}

/// The flown UAV's tracking error, waypoint arrivals (position, time, closest passage) and
/// obstacle clearance.
void measure_one(const PlannedUav& u, const std::vector<Sphere>& obstacles, TrackedUav& t) {
  TrackMetrics& m = t.metrics;
  for (std::size_t k = 0; k < u.samples.size(); ++k) {
    m.tracking_error_max =
        std::max(m.tracking_error_max, (t.states[k].position - u.samples[k].position).norm());
  }
  const SampledReference flown(t.states);
  for (std::size_t w = 0; w < u.waypoints.size(); ++w) {
    const Waypoint& wp = u.waypoints[w];
    const double previous = w == 0 ? u.samples.front().time : u.waypoints[w - 1].time;
    const double next = w + 1 < u.waypoints.size() ? u.waypoints[w + 1].time : wp.time;
    m.arrival_position_error =
        std::max(m.arrival_position_error, (flown.at(wp.time).position - wp.position).norm());
    const double lo = 0.5 * (previous + wp.time), hi = 0.5 * (wp.time + next);
    const double passage = closest_passage(t.states, wp.position, lo, std::max(hi, wp.time));
    m.arrival_time_error = std::max(m.arrival_time_error, std::abs(passage - wp.time));
    t.waypoint_position_error_max =
        std::max(t.waypoint_position_error_max, (flown.at(passage).position - wp.position).norm());
  }
  for (std::size_t k = 0; k + 1 < t.states.size(); ++k) {
    for (const Sphere& s : obstacles) {
      m.min_obstacle_clearance =
          std::min(m.min_obstacle_clearance,
                   min_clearance_segment(t.states[k].position, t.states[k + 1].position, s));
    }
  }
}

/// Flown and planned separation of every pair, and the fleet's metrics over its UAVs.
void measure_fleet(const PlanData& plan, TrackResult& result) {
  for (std::size_t i = 0; i < result.uavs.size(); ++i) {
    for (std::size_t j = i + 1; j < result.uavs.size(); ++j) {
      const double flown = min_separation_of_tracks(result.uavs[i].states, result.uavs[j].states);
      const double planned = min_separation_of_tracks(plan.uavs[i].samples, plan.uavs[j].samples);
      for (const std::size_t a : {i, j}) {
        result.uavs[a].metrics.min_separation =
            std::min(result.uavs[a].metrics.min_separation, flown);
        result.uavs[a].metrics.planned_min_separation =
            std::min(result.uavs[a].metrics.planned_min_separation, planned);
      }
    }
  }
  TrackMetrics& all = result.metrics;
  for (const TrackedUav& t : result.uavs) {
    all.tracking_error_max = std::max(all.tracking_error_max, t.metrics.tracking_error_max);
    all.arrival_position_error =
        std::max(all.arrival_position_error, t.metrics.arrival_position_error);
    all.arrival_time_error = std::max(all.arrival_time_error, t.metrics.arrival_time_error);
    all.min_separation = std::min(all.min_separation, t.metrics.min_separation);
    all.min_obstacle_clearance =
        std::min(all.min_obstacle_clearance, t.metrics.min_obstacle_clearance);
    all.planned_min_separation =
        std::min(all.planned_min_separation, t.metrics.planned_min_separation);
  }
}

}  // namespace

TrackResult track_plan(const PlanData& plan, const TrackOptions& o) {
  TrackResult result;
  for (const PlannedUav& u : plan.uavs) {
    TrackedUav t = fly_one(u, o, result);
    measure_one(u, plan.obstacles, t);
    result.uavs.push_back(std::move(t));
  }
  measure_fleet(plan, result);
  result.real_time_factor =
      result.wall_seconds > 0 ? result.flown_seconds / result.wall_seconds : 0.0;
  return result;
}

FleetTrackSummary track_many(const std::vector<PlanData>& plans, const TrackOptions& options,
                             int threads) {
  std::vector<TrackResult> results(plans.size());
  std::optional<ThreadLimit> limit;
  if (threads > 0) limit.emplace(threads);
  parallel_for(plans.size(), 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      TrackOptions o = options;
      o.seed = mix_seed(options.seed, i);
      results[i] = track_plan(plans[i], o);
    }
  });
  FleetTrackSummary s;
  double flown = 0.0, wall = 0.0;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const TrackResult& r = results[i];
    ++s.plans;
    s.tracking_error_max = std::max(s.tracking_error_max, r.metrics.tracking_error_max);
    s.arrival_position_error_max =
        std::max(s.arrival_position_error_max, r.metrics.arrival_position_error);
    s.arrival_time_error_max = std::max(s.arrival_time_error_max, r.metrics.arrival_time_error);
    s.min_separation = std::min(s.min_separation, r.metrics.min_separation);
    for (std::size_t a = 0; a < r.uavs.size(); ++a) {
      for (std::size_t b = a + 1; b < r.uavs.size(); ++b) {
        const double planned =
            min_separation_of_tracks(plans[i].uavs[a].samples, plans[i].uavs[b].samples);
        const double actual = min_separation_of_tracks(r.uavs[a].states, r.uavs[b].states);
        if (planned >= plans[i].r_safe() + 0.2 && actual < plans[i].r_safe())
          ++s.separation_violations;
      }
    }
    flown += r.flown_seconds;
    wall += r.wall_seconds;
  }
  s.real_time_factor = wall > 0 ? flown / wall : 0.0;
  return s;
}

}  // namespace tau4d
