#include "tau4d/plan/polynomial_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tau4d/plan/hermite_segment.hpp"

namespace tau4d {

namespace {

double horner(const std::array<double, 8>& c, double s, int derivative) {
  double value = 0.0;
  for (int n = 7; n >= derivative; --n) {
    double factor = 1.0;
    for (int d = 0; d < derivative; ++d) factor *= n - d;
    value = value * s + factor * c[static_cast<std::size_t>(n)];
  }
  return value;
}

Vec3 evaluate(const PolynomialPiece& piece, double t, int derivative) {
  const double s = t - piece.t0;
  return {horner(piece.coefficients[0], s, derivative),
          horner(piece.coefficients[1], s, derivative),
          horner(piece.coefficients[2], s, derivative)};
}

PolynomialPiece piece_between(const KinematicState& a, const KinematicState& b) {
  PolynomialPiece piece;
  piece.t0 = a.time;
  piece.duration = b.time - a.time;
  for (int axis = 0; axis < 3; ++axis) {
    piece.coefficients[static_cast<std::size_t>(axis)] =
        quintic_through(a.position[axis], a.velocity[axis], a.acceleration[axis], b.position[axis],
                        b.velocity[axis], b.acceleration[axis], piece.duration);
  }
  return piece;
}

/// The largest distance between the piece and the plan's cubic Hermite track over samples
/// [first, last], at every sample and eight points inside every sample interval.
double deviation(const PolynomialPiece& piece, const std::vector<KinematicState>& samples,
                 std::size_t first, std::size_t last) {
  double worst = 0.0;
  for (std::size_t k = first; k < last; ++k) {
    const KinematicState& a = samples[k];
    const KinematicState& b = samples[k + 1];
    const HermiteSegment seg = HermiteSegment::between(a, b);
    for (int q = 0; q <= 8; ++q) {
      const double t = a.time + (b.time - a.time) * q / 8.0;
      worst = std::max(worst, (evaluate(piece, t, 0) - seg.position(t)).norm());
    }
  }
  return worst;
}

}  // namespace

Vec3 PolynomialPiece::position(double t) const { return evaluate(*this, t, 0); }
Vec3 PolynomialPiece::velocity(double t) const { return evaluate(*this, t, 1); }
Vec3 PolynomialPiece::acceleration(double t) const { return evaluate(*this, t, 2); }

std::array<double, 8> quintic_through(double p0, double v0, double a0, double p1, double v1,
                                      double a1, double T) {
  if (!(T > 0.0)) throw std::invalid_argument("quintic_through: T must be positive");
  const double d = p1 - p0, T2 = T * T, T3 = T2 * T;
  std::array<double, 8> c{};
  c[0] = p0;
  c[1] = v0;
  c[2] = 0.5 * a0;
  c[3] = (20.0 * d - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3);
  c[4] = (-30.0 * d + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T3 * T);
  c[5] = (12.0 * d - 6.0 * (v1 + v0) * T - (a0 - a1) * T2) / (2.0 * T3 * T2);
  return c;
}

PieceFit fit_pieces(const std::vector<KinematicState>& samples, double tolerance) {
  PieceFit fit;
  if (samples.size() < 2) return fit;
  const std::size_t last = samples.size() - 1;
  std::size_t start = 0;
  while (start < last) {
    auto fits = [&](std::size_t end) {
      return deviation(piece_between(samples[start], samples[end]), samples, start, end) <=
             tolerance;
    };
    // Grow by doubling while it fits, then bisect between the last fit and the first miss.
    std::size_t good = start + 1, step = 1;
    while (good < last) {
      const std::size_t probe = std::min(last, start + 2 * step);
      if (!fits(probe)) break;
      good = probe;
      step *= 2;
    }
    std::size_t bad = std::min(last, start + 2 * step);
    if (good < last && bad > good) {
      while (bad - good > 1) {
        const std::size_t mid = good + (bad - good) / 2;
        (fits(mid) ? good : bad) = mid;
      }
    }
    const PolynomialPiece piece = piece_between(samples[start], samples[good]);
    fit.max_deviation = std::max(fit.max_deviation, deviation(piece, samples, start, good));
    fit.pieces.push_back(piece);
    start = good;
  }
  return fit;
}

}  // namespace tau4d
