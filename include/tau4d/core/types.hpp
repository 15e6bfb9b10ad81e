#pragma once
/// Value types shared by every tau4d module. Units are SI; the frame is ENU (x east, y north, z
/// up).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace tau4d {

using Vec3 = Eigen::Vector3d;

/// Position, velocity and acceleration of one UAV at one instant.
struct KinematicState {
  double time = 0.0;                 ///< s, absolute mission time
  Vec3 position = Vec3::Zero();      ///< m
  Vec3 velocity = Vec3::Zero();      ///< m/s
  Vec3 acceleration = Vec3::Zero();  ///< m/s²
};

/// A 4D goal: be at `position` with `velocity` exactly at `time`.
struct Waypoint {
  double time = 0.0;             ///< s, absolute mission time
  Vec3 position = Vec3::Zero();  ///< m
  Vec3 velocity = Vec3::Zero();  ///< m/s
};

/// Coupling coefficients (k_x, k_y, k_z) of the I-tau-G law, one per axis, each in (0, 0.5).
using CouplingCoefficients = Vec3;

}  // namespace tau4d
