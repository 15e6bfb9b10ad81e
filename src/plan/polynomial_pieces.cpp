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

/// The quintic from a to b over `duration` (b.time − a.time, exactly as the boundaries state it).
PolynomialPiece piece_between(const KinematicState& a, const KinematicState& b, double duration) {
  PolynomialPiece piece;
  piece.t0 = a.time;
  piece.duration = duration;
  for (int axis = 0; axis < 3; ++axis) {
    piece.coefficients[static_cast<std::size_t>(axis)] =
        quintic_through(a.position[axis], a.velocity[axis], a.acceleration[axis], b.position[axis],
                        b.velocity[axis], b.acceleration[axis], piece.duration);
  }
  return piece;
}

/// The offset from the first sample of sample k's piece boundary: the multiple of 2^-12 s nearest
/// to it, or the plan's span at its last sample.
double boundary_offset(const std::vector<KinematicState>& s, std::size_t k) {
  const double span = s[k].time - s.front().time;
  if (k + 1 == s.size()) return span;
  constexpr double kGrid = 1.0 / 4096.0;
  return std::round(span / kGrid) * kGrid;
}

/// The plan's state at sample k's piece boundary: sample k itself at both ends of the plan, else
/// on the Hermite track at the boundary's offset.
KinematicState boundary(const std::vector<KinematicState>& s, std::size_t k) {
  if (k == 0 || k + 1 == s.size()) return s[k];
  const double t = s.front().time + boundary_offset(s, k);
  const std::size_t i = t < s[k].time ? k - 1 : k;
  const KinematicState &a = s[i], &b = s[i + 1];
  const HermiteSegment seg = HermiteSegment::between(a, b);
  const double w = (t - a.time) / (b.time - a.time);
  return {t, seg.position(t), seg.velocity(t), (1.0 - w) * a.acceleration + w * b.acceleration};
}

struct PieceErrors {
  double position = 0.0, acceleration = 0.0, jerk = 0.0;
  [[nodiscard]] bool within(const PieceLimits& l) const {
    return position <= l.tolerance && acceleration <= l.acceleration_tolerance &&
           jerk <= l.max_jerk;
  }
};

/// The piece against the plan over samples [first, last], at every sample and seven points inside
/// every sample interval: position from the cubic Hermite track, acceleration from the linear one,
/// and the piece's own jerk.
PieceErrors errors(const PolynomialPiece& piece, const std::vector<KinematicState>& samples,
                   std::size_t first, std::size_t last) {
  PieceErrors e;
  for (std::size_t k = first; k < last; ++k) {
    const KinematicState& a = samples[k];
    const KinematicState& b = samples[k + 1];
    const HermiteSegment seg = HermiteSegment::between(a, b);
    for (int q = 0; q <= 8; ++q) {
      const double w = q / 8.0, t = a.time + (b.time - a.time) * w;
      e.position = std::max(e.position, (evaluate(piece, t, 0) - seg.position(t)).norm());
      const Vec3 plan_acceleration = (1.0 - w) * a.acceleration + w * b.acceleration;
      e.acceleration = std::max(e.acceleration, (evaluate(piece, t, 2) - plan_acceleration).norm());
      e.jerk = std::max(e.jerk, evaluate(piece, t, 3).norm());
    }
  }
  return e;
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

bool PieceFit::within(const PieceLimits& l) const {
  return PieceErrors{max_deviation, max_acceleration_deviation, max_jerk}.within(l);
}

PieceFit fit_pieces(const std::vector<KinematicState>& samples, const PieceLimits& limits) {
  PieceFit fit;
  if (samples.size() < 2) return fit;
  const std::size_t last = samples.size() - 1;
  std::size_t start = 0;
  KinematicState from = boundary(samples, 0);
  while (start < last) {
    auto fits = [&](std::size_t end) {
      const double duration = boundary_offset(samples, end) - boundary_offset(samples, start);
      return errors(piece_between(from, boundary(samples, end), duration), samples, start, end)
          .within(limits);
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
    const KinematicState to = boundary(samples, good);
    const PolynomialPiece piece =
        piece_between(from, to, boundary_offset(samples, good) - boundary_offset(samples, start));
    const PieceErrors e = errors(piece, samples, start, good);
    fit.max_deviation = std::max(fit.max_deviation, e.position);
    fit.max_acceleration_deviation = std::max(fit.max_acceleration_deviation, e.acceleration);
    fit.max_jerk = std::max(fit.max_jerk, e.jerk);
    fit.pieces.push_back(piece);
    start = good;
    from = to;
  }
  return fit;
}

}  // namespace tau4d
