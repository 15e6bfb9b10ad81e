#pragma once
/// A sampled plan as piecewise polynomials for vehicles that fly polynomials (Crazyswarm uploads
/// 7th-degree pieces). Each piece is the quintic that meets the plan's position, velocity and
/// acceleration at both of its ends (so the pieces join with continuous acceleration), written in
/// powers of the time since the piece's start. Pieces grow greedily, each as long as its deviation
/// from the plan stays within the tolerance.
#include <array>
#include <vector>

#include "tau4d/core/types.hpp"

namespace tau4d {

struct PolynomialPiece {
  double t0 = 0.0;        ///< s, start of the piece (absolute)
  double duration = 0.0;  ///< s
  /// coefficients[axis][n] multiplies (t − t0)^n, n = 0…7 (6 and 7 are 0 for a quintic).
  std::array<std::array<double, 8>, 3> coefficients{};
  [[nodiscard]] Vec3 position(double t) const;
  [[nodiscard]] Vec3 velocity(double t) const;
  [[nodiscard]] Vec3 acceleration(double t) const;
};

/// The quintic on [0, T] with the given position, velocity and acceleration at both ends.
std::array<double, 8> quintic_through(double p0, double v0, double a0, double p1, double v1,
                                      double a1, double T);

struct PieceFit {
  std::vector<PolynomialPiece> pieces;
  double max_deviation = 0.0;  ///< m, from the plan's cubic Hermite track, checked densely
};

/// Pieces over the samples (time-ordered, ≥ 2) whose deviation from the plan stays within
/// `tolerance` where one sample interval allows it (the deviation reached is reported).
PieceFit fit_pieces(const std::vector<KinematicState>& samples, double tolerance);

}  // namespace tau4d
