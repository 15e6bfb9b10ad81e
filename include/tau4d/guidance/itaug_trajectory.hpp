#pragma once
/// A 3-D I-tau-G 4D trajectory (paper §2.3, Eq. 7): three independent axes, each with its own
/// coupling coefficient, that reach (p_T, v_T) exactly at t0 + T.
#include <array>

#include "tau4d/core/types.hpp"
#include "tau4d/guidance/itaug_axis.hpp"

namespace tau4d {

class ItaugTrajectory {
 public:
  ItaugTrajectory() = default;
  /// Plans from `start` (its time, position, velocity) to `goal` with coefficients `k`.
  /// Each k is projected onto its axis's feasible set; `k()` returns what is executed.
  ItaugTrajectory(const KinematicState& start, const Waypoint& goal, const CouplingCoefficients& k,
                  const DegeneracyGuard& guard = {});
  /// The trajectory of three axes planned over [start_time, start_time + duration].
  ItaugTrajectory(double start_time, double duration, const std::array<ItaugAxis, 3>& axes);
  /// Axis `axis` of ItaugTrajectory(start, goal, k, guard) for that axis's k.
  [[nodiscard]] static ItaugAxis plan_axis(const KinematicState& start, const Waypoint& goal,
                                           int axis, double k, const DegeneracyGuard& guard);

  /// State at absolute time t (clamped to [start_time, goal_time]).
  [[nodiscard]] KinematicState evaluate(double t) const;
  [[nodiscard]] Vec3 position(double t) const;
  [[nodiscard]] Vec3 velocity(double t) const;
  /// Jerk at absolute time t, per axis (ItaugAxis::jerk).
  [[nodiscard]] Vec3 jerk(double t) const;

  /// Fast conservative speed check: true when max‖v‖ ≤ v_max. Uses the per-axis bound
  /// √(Σ max|v_i|²) first and the exact maximum only when the bound exceeds v_max.
  [[nodiscard]] bool speed_within(double v_max) const;
  /// Upper bound √(Σ max|v_i|²) on the 3-D speed (exact per-axis extrema, §1.4).
  [[nodiscard]] double speed_bound() const;
  /// max over [t0, t0+T] of ‖v‖: a grid, the per-axis candidate times and a golden-section
  /// refinement around the best sample (§1.4, "3-D speed").
  [[nodiscard]] double speed_max() const;
  /// max over the trajectory of ‖a‖, found the same way.
  [[nodiscard]] double acceleration_max() const;
  /// Fast conservative acceleration check, as speed_within: true when max‖a‖ ≤ a_max, by the
  /// per-axis bound √(Σ max|a_i|²) first and the search of acceleration_max() only above it.
  [[nodiscard]] bool acceleration_within(double a_max) const;
  /// Upper bound √(Σ max|a_i|²) on ‖a‖ (exact per-axis extrema, §1.4).
  [[nodiscard]] double acceleration_bound() const;

  [[nodiscard]] const ItaugAxis& axis(int i) const { return axes_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] CouplingCoefficients k() const;
  [[nodiscard]] double start_time() const { return start_time_; }
  [[nodiscard]] double goal_time() const { return start_time_ + duration_; }
  [[nodiscard]] double duration() const { return duration_; }
  /// Number of axes that fell back to the cubic Hermite polynomial.
  [[nodiscard]] int fallback_axes() const;

  /// Two plans made from the same inputs are equal.
  bool operator==(const ItaugTrajectory&) const = default;

 private:
  template <typename Norm2>
  double norm_max(Norm2 norm2, bool velocity_candidates) const;
  template <typename MaxAbs>
  double per_axis_bound(MaxAbs max_abs) const;

  std::array<ItaugAxis, 3> axes_{};
  double start_time_ = 0.0;
  double duration_ = 1.0;
};

}  // namespace tau4d
