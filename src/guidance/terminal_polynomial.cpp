#include "tau4d/guidance/terminal_polynomial.hpp"

#include <algorithm>
#include <cmath>

namespace tau4d {

TerminalPolynomial::TerminalPolynomial(const KinematicState& start, const Waypoint& goal)
    : start_(start), duration_(std::max(0.0, goal.time - start.time)) {
  if (duration_ <= 0.0) return;
  const double T = duration_, T2 = T * T;
  const Vec3& v0 = start.velocity;
  const Vec3& a0 = start.acceleration;
  const Vec3 D = goal.position - start.position - v0 * T - 0.5 * T2 * a0;
  const Vec3 V = (goal.velocity - v0 - a0 * T) * T;
  const Vec3 A = -a0 * T2;
  const Vec3 c6 = -10.0 * D + 6.0 * V - 1.5 * A;
  const Vec3 c5 = (8.0 * D - 10.0 * c6 - 3.0 * V) / 3.0;
  const Vec3 c4 = -(D + 9.0 * c5 + 19.0 * c6) / 3.0;
  const Vec3 c3 = -4.0 * c4 - 10.0 * c5 - 20.0 * c6;
  // Back to seconds: c_n·s^n = (c_n / T^n)·τ^n.
  c_ = {c3 / (T2 * T), c4 / (T2 * T2), c5 / (T2 * T2 * T), c6 / (T2 * T2 * T2)};
}

double TerminalPolynomial::elapsed(double t) const {
  return std::clamp(t - start_.time, 0.0, duration_);
}

KinematicState TerminalPolynomial::evaluate(double t) const {
  const double s = elapsed(t), s2 = s * s, s3 = s2 * s;
  const auto& [c3, c4, c5, c6] = c_;
  KinematicState out;
  out.time = start_.time + s;
  out.position = start_.position + s * start_.velocity + 0.5 * s2 * start_.acceleration +
                 s3 * (c3 + s * c4 + s2 * c5 + s3 * c6);
  out.velocity = start_.velocity + s * start_.acceleration +
                 s2 * (3.0 * c3 + 4.0 * s * c4 + 5.0 * s2 * c5 + 6.0 * s3 * c6);
  out.acceleration =
      start_.acceleration + s * (6.0 * c3 + 12.0 * s * c4 + 20.0 * s2 * c5 + 30.0 * s3 * c6);
  return out;
}

Vec3 TerminalPolynomial::jerk(double t) const {
  const double s = elapsed(t);
  const auto& [c3, c4, c5, c6] = c_;
  return 6.0 * c3 + s * (24.0 * c4 + s * (60.0 * c5 + 120.0 * s * c6));
}

double TerminalPolynomial::jerk_bound() const {
  const auto& [c3, c4, c5, c6] = c_;
  Vec3 largest = jerk(start_.time).cwiseAbs().cwiseMax(jerk(start_.time + duration_).cwiseAbs());
  for (int a = 0; a < 3; ++a) {
    // snap = 24c4 + 120c5·s + 360c6·s²: its roots inside the polynomial are the jerk's extrema.
    const double qa = 360.0 * c6[a], qb = 120.0 * c5[a], qc = 24.0 * c4[a];
    std::array<double, 2> roots{-1.0, -1.0};
    if (qa != 0.0) {
      const double disc = qb * qb - 4.0 * qa * qc;
      if (disc >= 0.0) {
        const double r = std::sqrt(disc);
        roots = {(-qb - r) / (2.0 * qa), (-qb + r) / (2.0 * qa)};
      }
    } else if (qb != 0.0) {
      roots[0] = -qc / qb;
    }
    for (const double s : roots) {
      if (s > 0.0 && s < duration_)
        largest[a] = std::max(largest[a], std::abs(jerk(start_.time + s)[a]));
    }
  }
  return largest.norm();
}

}  // namespace tau4d
