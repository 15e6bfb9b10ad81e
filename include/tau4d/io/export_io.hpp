#pragma once
/// `tau4d export`: a checked plan into the files flight stacks load (docs/INTERFACES.md).
/// - Crazyswarm: PATH/<uav>.csv, one row per 7th-degree polynomial piece ("Duration, x^0..x^7,
///   y^0..y^7, z^0..z^7, yaw^0..yaw^7", ENU, z up), pieces joined with continuous acceleration.
/// - PX4: PATH/<uav>.csv, the offboard TrajectorySetpoint stream at a fixed rate in NED:
///   (x, y, z)_NED = (y, x, −z)_ENU, yaw_NED = π/2 − yaw_ENU (the yaw policy's, fixed by default),
///   jerk from the plan's linear acceleration, yawspeed NaN unless the yaw follows the velocity.
/// - MCAP: one file for Foxglove, JSON messages with the foxglove.SceneUpdate schema: the UAVs as
///   spheres of diameter R_safe on /tau4d/uavs at a fixed rate, the obstacles on /tau4d/obstacles.
#include <cstdint>
#include <string>

#include "tau4d/core/types.hpp"
#include "tau4d/io/yaw_policy.hpp"
#include "tau4d/plan/plan_data.hpp"
#include "tau4d/plan/polynomial_pieces.hpp"

namespace tau4d {

struct ExportSummary {
  std::size_t files = 0;
  std::size_t pieces = 0;      ///< crazyswarm: polynomial pieces over all UAVs
  std::size_t setpoints = 0;   ///< px4: rows; mcap: messages
  double max_deviation = 0.0;  ///< crazyswarm: m, largest distance of a piece from the plan
  double max_acceleration_deviation = 0.0;  ///< crazyswarm: m/s²
  double max_jerk = 0.0;                    ///< crazyswarm: m/s³, of any piece
  std::size_t max_uav_pieces = 0;           ///< crazyswarm: the most pieces of one UAV
  double tolerance = 0.0;  ///< crazyswarm: m, the largest position tolerance a UAV needed
  std::string problem;     ///< crazyswarm: why nothing was written (empty: written)
};

/// Crazyswarm's pieces: the limits asked for, and the vehicle's trajectory memory (4 KiB: 31
/// pieces of 7th degree per Crazyflie). A UAV that needs more pieces gets its position tolerance
/// doubled, up to `max_tolerance`, until it fits.
struct CrazyswarmOptions {
  PieceLimits limits;
  double max_tolerance = 1.0;  ///< m
  std::size_t max_pieces = 31;
  YawOptions yaw;
};

/// (x, y, z)_NED = (y, x, −z)_ENU (adding 0 turns a −0 into 0).
inline Vec3 enu_to_ned(const Vec3& v) { return {v.y() + 0.0, v.x() + 0.0, -v.z() + 0.0}; }

/// One PX4 TrajectorySetpoint (px4_msgs v1.15): NED, µs; yawspeed NaN where yaw is fixed.
struct Px4Setpoint {
  std::uint64_t timestamp_us = 0;
  Vec3 position, velocity, acceleration, jerk;
  double yaw = 0.0;
  double yawspeed = 0.0;
};

/// The plan's state at t between consecutive samples a and b: cubic Hermite position and
/// velocity, linear acceleration (the plan checker's model).
KinematicState state_between(const KinematicState& a, const KinematicState& b, double t);
/// The setpoint at t between consecutive samples a and b, with the yaw `yaw` (ENU) gives there;
/// its timestamp counts µs from `origin` (≤ t), so that it never wraps.
Px4Setpoint px4_setpoint(const KinematicState& a, const KinematicState& b, double t, double origin,
                         YawTrack& yaw);
/// The yaw track of a planned UAV: from its first sample toward its last.
YawTrack yaw_track(const YawOptions& options, const std::vector<KinematicState>& samples);
/// The PX4 timestamps' origin of a mission whose first instant is `first_time`: mission time 0,
/// or the first instant when the mission starts before 0 (timestamps are unsigned µs).
inline double px4_origin(double first_time) { return first_time < 0.0 ? first_time : 0.0; }

/// Each throws InputError (naming the UAV) when an id cannot be a file name. The multi-file
/// exports write every file or none (FileSet): crazyswarm writes none, and reports `files` 0 with
/// the `problem`, when one sample interval cannot meet the limits or a UAV's pieces cannot fit
/// `max_pieces` within `max_tolerance`.
ExportSummary export_crazyswarm(const PlanData& plan, const std::string& folder,
                                const CrazyswarmOptions& options);
ExportSummary export_px4(const PlanData& plan, const std::string& folder, double rate_hz,
                         const YawOptions& yaw = {});
ExportSummary export_mcap(const PlanData& plan, const std::string& path, double rate_hz);

}  // namespace tau4d
