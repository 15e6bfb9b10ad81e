#pragma once
/// Artificial potential field repulsion, paper Eq. 8, in the precise form of docs/ALGORITHMS.md §2:
///
///   F(d) = ζ/(max(d − R_safe, 0)² + ε) − ζ/((R_avoid − R_safe)² + ε)   for d ≤ R_avoid, else 0,
///
/// directed from the obstacle centre (or the other UAV) to the UAV. It is read as an
/// acceleration (m/s²) added to the I-tau-G feedback law (option B, §0).
#include <span>

#include "tau4d/core/types.hpp"
#include "tau4d/problem/scenario.hpp"

namespace tau4d {

struct ApfParams {
  double zeta = 1.0;      ///< gain ζ, m³/s² (F has units of m/s² with d in m)
  double epsilon = 0.01;  ///< ε, m²; the magnitude saturates at ζ/ε inside R_safe
  /// Speed governor: above (1 − governor_band)·v_max the part of the repulsion that speeds the
  /// UAV up fades out linearly, and at v_max it is gone (the lateral push stays).
  bool speed_governor = true;
  double governor_band = 0.2;  ///< fraction of v_max, in (0, 1]
  /// Geofence: > 0 makes the faces of the space box repel within this distance (m), with the
  /// profile of Eq. 8 at R_safe = 0. 0 (the default, as in the paper): no walls. The repair
  /// layer turns it on for its re-plans.
  double wall_range = 0.0;
};

/// The geofence push on a UAV at `position` from the faces of `space` (ApfParams::wall_range).
Vec3 wall_repulsion(const Vec3& position, const Box& space, const ApfParams& apf);

/// The repulsion `push` acting on a UAV of velocity `v`, governed so that it never drives the
/// speed past v_max (ApfParams::speed_governor).
Vec3 governed_repulsion(const Vec3& push, const Vec3& v, double v_max, const ApfParams& apf);

/// |F| at surface distance d (≥ 0, exactly 0 at and beyond R_avoid).
double repulsion_magnitude(double distance, double r_safe, double r_avoid, const ApfParams& apf);

/// Total repulsion on a UAV at `position` from the other UAVs' positions and the obstacles.
/// `others` must not contain the UAV itself.
Vec3 repulsion(const Vec3& position, std::span<const Vec3> others,
               std::span<const Sphere> obstacles, double r_safe, double r_avoid,
               const ApfParams& apf);

}  // namespace tau4d
