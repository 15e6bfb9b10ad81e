#pragma once
/// One axis of the improved intrinsic tau-gravity (I-tau-G) guidance law, paper Eqs. 4–6, in the
/// g-free σ form of docs/ALGORITHMS.md §1.2:
///
///   a = k·Δẋ0·T/ρ,   σ(s) = (1 − s)(1 + (1 + a)s),   s = τ/T,
///   x(τ) = x_T + ẋ_T(τ − T) − ρ·σ^{1/k},   ρ = x_T − x0 − ẋ_T·T.
///
/// τ is the time since the plan was made; T is the time to go at that instant.
#include <array>
#include <cstdint>

namespace tau4d {

/// How an axis is flown.
enum class AxisMode : std::uint8_t {
  kItaug,  ///< the I-tau-G closed form
  kTrivial,  ///< ρ = 0 and Δẋ0 = 0: the moving target is already matched, x = x_T + ẋ_T(τ − T)
  kHermite,  ///< degenerate axis (ρ ≈ 0 with a velocity gap, §1.3 item 6): cubic Hermite fallback
};

/// Position, velocity and acceleration along one axis.
struct AxisSample {
  double position = 0.0;      ///< m
  double velocity = 0.0;      ///< m/s
  double acceleration = 0.0;  ///< m/s²
};

/// Guards that decide when an axis is degenerate (docs/ALGORITHMS.md §1.3 item 6). An axis is
/// degenerate when the requested k would make the gap |e| grow by more than `excursion_max`
/// (an opening gap that is tiny against its rate: huge excursions), or close so fast that the
/// feasibility-capped plan would brake violently (a < a_min). Degenerate axes fly the Hermite
/// cubic.
struct DegeneracyGuard {
  double excursion_max = 3.0;  ///< largest growth factor max|e|/|e(0)| = σ_max^{1/k}, ≥ 1
  double a_min = -4.0;  ///< a = k·Δẋ0·T/ρ below this is degenerate; in [a_min, −2) k is capped
  double trivial_tol = 1e-12;  ///< |ρ| and |Δẋ0|·T below this (m) make the axis trivial
  /// A closing axis whose feasibility cap would put the executed k below this flies the Hermite
  /// cubic instead (0: never). DRHO sets its k_min, so that the k it executes stays in its box:
  /// a k far below it is a near-impulse (acceleration ≈ Δẋ0²/ρ at the start).
  double k_floor = 0.0;
};

/// How one axis is to be flown for a requested k: the mode, the executed k and a.
struct AxisLaw {
  AxisMode mode = AxisMode::kTrivial;
  double k = 0.0;  ///< executed coefficient (after the feasibility cap); the request for Hermite
  double a = 0.0;  ///< k·Δẋ0·T/ρ at the executed k (0 unless I-tau-G)
};
/// Classifies an axis with gap ρ, velocity gap Δẋ0 and time to go T for the requested k.
AxisLaw classify_axis(double rho, double velocity_gap, double duration, double k,
                      const DegeneracyGuard& guard = {});

/// Largest coupling coefficient for which σ stays positive on [0, 1) (a ≥ −2), §1.3 item 3:
/// k_feas = 2|ρ|/(|Δẋ0|·T) when the gap is closing (ρ·Δẋ0 < 0), +∞ otherwise.
double feasible_k_cap(double rho, double velocity_gap, double duration);

/// Projection of a proposed k onto the feasible set: min(k, (1 − 1e−6)·k_feas).
double project_k(double k, double rho, double velocity_gap, double duration);

/// The I-tau-G law on one axis from (x0, v0) to (x_T, v_T) over `duration` with coefficient k.
class ItaugAxis {
 public:
  ItaugAxis() = default;
  /// Plans the axis. k must lie in (0, 0.5]; it is projected onto the feasible set first (the
  /// executed coefficient is `k()`). Degenerate axes fall back to a cubic Hermite polynomial.
  ItaugAxis(double x0, double v0, double x_goal, double v_goal, double duration, double k,
            const DegeneracyGuard& guard = {});

  /// State at τ ∈ [0, duration] since the plan start (clamped to that range).
  [[nodiscard]] AxisSample evaluate(double tau) const;
  /// evaluate(tau).position, without the velocity and acceleration.
  [[nodiscard]] double position(double tau) const;
  [[nodiscard]] double velocity(double tau) const;
  [[nodiscard]] double acceleration(double tau) const { return evaluate(tau).acceleration; }
  /// Jerk x⃛ at τ (docs/ALGORITHMS.md §1.7): −ρ·n(n−1)/T³·σⁿ⁻³·σ'·[(n − 2)σ'² + 3σσ''] for
  /// I-tau-G, 6·h3 for the Hermite fallback. At τ = T it is +∞ in magnitude for k > 1/3.
  [[nodiscard]] double jerk(double tau) const;

  /// Times τ (s) at which the velocity can be extremal: both ends and the interior roots of
  /// ẍ = 0 (§1.4). Unused slots are negative; returns the number of valid entries.
  int velocity_candidate_times(std::array<double, 4>& times) const;
  /// Times τ (s) at which the acceleration can be extremal (§1.4: ends, σ' = 0, s_a±).
  int acceleration_candidate_times(std::array<double, 5>& times) const;
  /// Exact max |ẋ| and max |ẍ| over [0, duration].
  [[nodiscard]] double max_abs_velocity() const;
  [[nodiscard]] double max_abs_acceleration() const;

  [[nodiscard]] AxisMode mode() const { return mode_; }
  [[nodiscard]] double k() const { return k_; }      ///< executed coefficient
  [[nodiscard]] double a() const { return a_; }      ///< k·Δẋ0·T/ρ
  [[nodiscard]] double rho() const { return rho_; }  ///< m
  [[nodiscard]] double duration() const { return duration_; }
  [[nodiscard]] double goal_position() const { return x_goal_; }
  [[nodiscard]] double goal_velocity() const { return v_goal_; }
  /// Whether the requested k was lowered by the feasibility projection.
  [[nodiscard]] bool k_was_capped() const { return capped_; }

  /// Two axes planned from the same inputs are equal.
  bool operator==(const ItaugAxis&) const = default;

 private:
  AxisMode mode_ = AxisMode::kTrivial;
  double x_goal_ = 0.0, v_goal_ = 0.0, duration_ = 1.0, k_ = 0.3;
  double rho_ = 0.0, a_ = 0.0;
  bool capped_ = false;
  // Precomputed constants of the closed form.
  double n_minus_2_ = 0.0, one_plus_a_ = 1.0, c_ = 0.0, vel_gain_ = 0.0, acc_gain_ = 0.0;
  // Hermite coefficients x(τ) = h0 + h1 τ + h2 τ² + h3 τ³.
  double h0_ = 0.0, h1_ = 0.0, h2_ = 0.0, h3_ = 0.0;
};

}  // namespace tau4d
