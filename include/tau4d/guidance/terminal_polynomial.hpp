#pragma once
/// The terminal phase of a smoothed leg (docs/ALGORITHMS.md §1.8): per axis, the polynomial of
/// lowest degree (six) that starts at the vehicle's full state (p0, v0, a0) at t0 and reaches the
/// waypoint (p_T, v_T) at t0 + T with zero acceleration and zero jerk, as I-tau-G with k ≤ 1/4
/// does. In normalised time s = τ/T, with D = p_T − p0 − v0·T − a0·T²/2, V = (v_T − v0 − a0·T)·T
/// and A = −a0·T²,
///
///   x(τ) = p0 + v0·τ + a0·τ²/2 + Σ_{n=3..6} c_n·s^n,
///   c6 = −10D + 6V − 3A/2,   c5 = (8D − 10c6 − 3V)/3,   c4 = −(D + 9c5 + 19c6)/3,
///   c3 = −4c4 − 10c5 − 20c6.
///
/// It starts at the vehicle's acceleration, so entering it never steps the command, and remaking
/// it from any of its own states gives the same curve (time consistency). Flown as a feedback law
/// (remade at each sample step from the vehicle's state) it knows the acceleration the vehicle has,
/// so a jerk-limited command can follow it; a rate-limited I-tau-G law, which does not see that
/// acceleration, lags, overshoots and swings ever wider as its gains rise towards arrival.
#include <array>

#include "tau4d/core/types.hpp"

namespace tau4d {

class TerminalPolynomial {
 public:
  TerminalPolynomial() = default;
  /// From `start` (its time, position, velocity and acceleration) to `goal`. A goal at or before
  /// the start time gives a polynomial that holds `start`.
  TerminalPolynomial(const KinematicState& start, const Waypoint& goal);

  /// State at absolute time t (clamped to [start_time, goal_time]).
  [[nodiscard]] KinematicState evaluate(double t) const;
  [[nodiscard]] Vec3 jerk(double t) const;
  /// √(Σ_i max|jerk_i|²) over the polynomial, an upper bound on ‖jerk‖ (the per-axis maxima are
  /// found among the ends and the roots of the snap, a quadratic).
  [[nodiscard]] double jerk_bound() const;
  [[nodiscard]] double start_time() const { return start_.time; }
  [[nodiscard]] double duration() const { return duration_; }

 private:
  [[nodiscard]] double elapsed(double t) const;

  KinematicState start_;
  double duration_ = 0.0;
  std::array<Vec3, 4> c_{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  ///< c3..c6
};

}  // namespace tau4d
