#pragma once
/// A sampled plan as piecewise polynomials for vehicles that fly polynomials (Crazyswarm uploads
/// 7th-degree pieces). Each piece is the quintic that meets the plan's position, velocity and
/// acceleration at both of its ends (so the pieces join with continuous acceleration), written in
/// powers of the time since the piece's start. Pieces grow greedily, each as long as its position
/// and acceleration stay within their tolerances of the plan and its jerk within the bound.
/// Inner piece boundaries lie on multiples of 2^-12 s from the first sample (the plan's state
/// there), so that durations sum exactly, in any order, to a span that is such a multiple.
#include <array>
#include <limits>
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

struct PieceLimits {
  double tolerance = 0.01;  ///< m, position from the plan's cubic Hermite track
  double acceleration_tolerance = std::numeric_limits<double>::infinity();  ///< m/s², from the
                                                                            ///< plan's linear one
  double max_jerk = std::numeric_limits<double>::infinity();  ///< m/s³, ‖jerk‖ of a piece
};

struct PieceFit {
  std::vector<PolynomialPiece> pieces;
  double max_deviation = 0.0;               ///< m, checked densely
  double max_acceleration_deviation = 0.0;  ///< m/s²
  double max_jerk = 0.0;                    ///< m/s³
  /// Every piece within every limit (a piece of one sample interval is kept even where not).
  [[nodiscard]] bool within(const PieceLimits& limits) const;
};

/// Pieces over the samples (time-ordered, ≥ 2), each as long as it stays within `limits`; a piece
/// of one sample interval stands where even it cannot (what was reached is reported).
PieceFit fit_pieces(const std::vector<KinematicState>& samples, const PieceLimits& limits);

}  // namespace tau4d
