#pragma once
/// Flying plans (paper §4.3 and §5): every UAV's planned samples are tracked by a vehicle model and
/// its controller; the flown states are compared with the plan and with each other.
#include <optional>
#include <string>
#include <vector>

#include "tau4d/core/status.hpp"
#include "tau4d/dynamics/fixedwing.hpp"
#include "tau4d/dynamics/quadrotor.hpp"
#include "tau4d/plan/plan_data.hpp"
#include "tau4d/problem/scenario.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

enum class Vehicle { kQuadrotor, kFixedWing };

struct TrackOptions {
  Vehicle vehicle = Vehicle::kQuadrotor;
  QuadrotorConfig quadrotor;
  FixedWingConfig fixedwing;
  std::uint64_t seed = 1;  ///< wind and sensor noise (quadrotor)
};

struct TrackMetrics {
  double tracking_error_max = 0.0;            ///< m, flown vs planned at the samples
  double arrival_position_error = 0.0;        ///< m, max over waypoints, at the waypoint time
  double arrival_time_error = 0.0;            ///< s, max |closest passage time − waypoint time|
  double min_separation = kInfinity;          ///< m, flown, continuous between samples
  double min_obstacle_clearance = kInfinity;  ///< m, flown
  double planned_min_separation = kInfinity;  ///< m, the plan's own, for comparison
};

struct TrackedUav {
  std::string id;
  std::vector<KinematicState> states;
  TrackMetrics metrics;
  double waypoint_position_error_max = 0.0;  ///< m, at the closest passage (fixed-wing figure)
};

struct TrackResult {
  std::vector<TrackedUav> uavs;
  TrackMetrics metrics;
  double flown_seconds = 0.0;  ///< simulated flight time, summed over UAVs
  double wall_seconds = 0.0;
  double real_time_factor = 0.0;  ///< flown_seconds / wall_seconds
  double quadrotor_max_rotor_thrust = 0.0, quadrotor_max_tilt = 0.0;
  double fixedwing_airspeed_min = 0.0, fixedwing_airspeed_max = 0.0,
         fixedwing_load_factor_max = 0.0, fixedwing_bank_max = 0.0;
};

TrackResult track_plan(const PlanData& plan, const TrackOptions& options);

/// The quadrotor check of paper §4.3 over many plans (run in parallel).
struct FleetTrackSummary {
  int plans = 0;
  double tracking_error_max = 0.0, arrival_position_error_max = 0.0, arrival_time_error_max = 0.0;
  double min_separation = kInfinity;
  /// Pairs of UAVs flown closer than R_safe although the plan kept them above R_safe + 0.2 m.
  int separation_violations = 0;
  double real_time_factor = 0.0;  ///< simulated flight time / wall time, summed over all flights
};
FleetTrackSummary track_many(const std::vector<PlanData>& plans, const TrackOptions& options,
                             int threads = 0);

}  // namespace tau4d
