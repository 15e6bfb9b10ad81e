#pragma once
/// Continuous-time separation checks (docs/ALGORITHMS.md §5.7): between samples the motion is taken
/// as straight and uniform, and the closest approach inside the interval is found analytically.
#include <algorithm>
#include <cmath>
#include <vector>

#include "tau4d/core/types.hpp"
#include "tau4d/problem/scenario.hpp"

namespace tau4d {

/// Minimum over s ∈ [0, 1] of ‖(a0 + s(a1 − a0)) − (b0 + s(b1 − b0))‖², two points moving
/// uniformly over the same interval.
/// Inline: the optimiser's predictions call it for every neighbour and sample of every evaluation.
inline double min_squared_distance_moving_points(const Vec3& a0, const Vec3& a1, const Vec3& b0,
                                                 const Vec3& b1) {
  const Vec3 r0 = a0 - b0;
  const Vec3 dr = (a1 - a0) - (b1 - b0);
  const double dd = dr.squaredNorm();
  const double s = dd > 0.0 ? std::clamp(-r0.dot(dr) / dd, 0.0, 1.0) : 0.0;
  return (r0 + s * dr).squaredNorm();
}

/// The same distance: the square root of min_squared_distance_moving_points(), so that a minimum
/// over many intervals can take one root at the end and give the same number.
inline double min_distance_moving_points(const Vec3& a0, const Vec3& a1, const Vec3& b0,
                                         const Vec3& b1) {
  return std::sqrt(min_squared_distance_moving_points(a0, a1, b0, b1));
}

/// Continuous minimum distance between two sampled tracks over the intervals where both have the
/// same pair of sample times; `when` (optional) receives the start of the closest interval.
double min_separation_of_tracks(const std::vector<KinematicState>& a,
                                const std::vector<KinematicState>& b, double* when = nullptr);

/// Minimum over the segment [p0, p1] of the surface distance to a sphere.
double min_clearance_segment(const Vec3& p0, const Vec3& p1, const Sphere& sphere);

}  // namespace tau4d
