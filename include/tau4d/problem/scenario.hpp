#pragma once
/// The multi-UAV 4D trajectory problem of paper §2.1: N UAVs, each with a start state and a list
/// of 4D waypoints, in a box with spherical obstacles.
#include <optional>
#include <string>
#include <vector>

#include "tau4d/core/types.hpp"

namespace tau4d {

struct Sphere {
  Vec3 center = Vec3::Zero();  ///< m
  double radius = 1.0;         ///< m, > 0
};

struct Box {
  Vec3 min = Vec3::Zero();          ///< m
  Vec3 max = Vec3::Constant(25.0);  ///< m
  [[nodiscard]] bool contains(const Vec3& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

struct UavSpec {
  std::string id;
  KinematicState start;  ///< time, position and velocity at take-off (acceleration unused)
  std::vector<Waypoint> waypoints;  ///< in increasing time; the last one ends the mission
};

struct Scenario {
  std::string name;
  Box space;
  double v_max = 6.0;           ///< m/s, speed limit
  double r_safe = 1.0;          ///< m, minimum separation to UAVs and obstacle surfaces
  double r_avoid = 15.0;        ///< m, sensing range of the repulsion (Eq. 8)
  double r_comm = 20.0;         ///< m, communication range R_c (Eq. 2)
  std::optional<double> a_max;  ///< m/s², acceleration limit; none when absent
  std::optional<double>
      v_min;  ///< m/s, speed floor (a fixed-wing's stall margin); none when absent
  std::optional<double> j_max;  ///< m/s³, jerk limit; none when absent
  std::vector<Sphere> obstacles;
  std::vector<UavSpec> uavs;
};

/// The ranges every scenario number must lie in (validate() rejects the rest, so finite-but-huge
/// values never reach the maths).
inline constexpr double kMaxLength = 1e7;        ///< m: coordinates, radii and ranges
inline constexpr double kMaxTime = 1e7;          ///< s: |start and waypoint times|
inline constexpr double kMaxSpeed = 1e4;         ///< m/s: v_max
inline constexpr double kMaxAcceleration = 1e5;  ///< m/s²: a_max
inline constexpr double kMaxJerk = 1e7;          ///< m/s³: j_max
inline constexpr double kMinLegDuration =
    0.1;  ///< s: a waypoint at least this long after the one before

/// One thing wrong with a scenario: a JSON-style path ("uavs[2].waypoints[0].time") and a message.
struct ScenarioProblem {
  std::string path;
  std::string message;
};

/// The semantic checks of docs/INTERFACES.md: every number finite and in its range, waypoint
/// times increasing by at least kMinLegDuration, unique ids, starts and waypoints inside the space,
/// at least r_safe from every obstacle surface, speeds within v_max, and no two UAVs prescribed
/// closer than r_safe at the same instant. Empty when the scenario is valid.
std::vector<ScenarioProblem> validate(const Scenario& scenario);

/// Surface distance from p to a sphere (negative inside).
inline double clearance(const Vec3& p, const Sphere& s) { return (p - s.center).norm() - s.radius; }

}  // namespace tau4d
