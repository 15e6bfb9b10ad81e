#pragma once
/// The interpolation model of the plan checker (docs/DESIGN.md, "Plan checking"): between two
/// samples a track is the cubic Hermite curve through both samples' positions and velocities.
/// Written in Bézier form, P0 = p0, P1 = p0 + h·v0/3, P2 = p1 − h·v1/3, P3 = p1, the curve lies in
/// the convex hull of its control points, and subdividing it (de Casteljau) shrinks that hull, so
/// the extrema of ‖curve‖ and ‖velocity‖ are found by branch and bound to a stated accuracy, never
/// missed between grid points.
#include <array>
#include <span>

#include "tau4d/core/status.hpp"
#include "tau4d/core/types.hpp"

namespace tau4d {

struct HermiteSegment {
  double t0 = 0.0, h = 0.0;    ///< s, start and length of the segment
  std::array<Vec3, 4> ctrl{};  ///< Bézier control points of the position

  /// The Hermite curve through (p0, v0) at t0 and (p1, v1) at t0 + h.
  static HermiteSegment through(double t0, const Vec3& p0, const Vec3& v0, double h, const Vec3& p1,
                                const Vec3& v1);
  /// The curve a sampled track follows between two consecutive samples.
  static HermiteSegment between(const KinematicState& a, const KinematicState& b) {
    return through(a.time, a.position, a.velocity, b.time - a.time, b.position, b.velocity);
  }
  [[nodiscard]] Vec3 position(double t) const;
  [[nodiscard]] Vec3 velocity(double t) const;
  /// The same curve restricted to [ta, tb] ⊂ [t0, t0 + h] (exact: a cubic restricted is a cubic).
  [[nodiscard]] HermiteSegment restricted(double ta, double tb) const;
  /// Control points of the velocity (a quadratic Bézier curve).
  [[nodiscard]] std::array<Vec3, 3> velocity_ctrl() const;
  /// Control points of P(t) − Q(t) for a segment on the same interval.
  [[nodiscard]] std::array<Vec3, 4> minus(const HermiteSegment& other) const;
};

/// An extremum of ‖B(s)‖ over s ∈ [0, 1] and where it lies (s).
struct NormExtremum {
  double value = 0.0;
  double s = 0.0;
};

/// min over s of ‖B(s) − q‖ for a Bézier curve of up to 4 control points, found to within `tol`
/// (the true minimum lies in [value − tol, value]). Branches whose lower bound already exceeds
/// `stop_above` are pruned, so a far curve costs one bound.
NormExtremum min_norm(std::span<const Vec3> ctrl, const Vec3& q, double tol,
                      double stop_above = kInfinity);

/// max over s of ‖B(s)‖, to within `tol` (the true maximum lies in [value, value + tol]);
/// branches whose upper bound lies below `stop_below` are pruned.
NormExtremum max_norm(std::span<const Vec3> ctrl, double tol, double stop_below = -1.0);

}  // namespace tau4d
