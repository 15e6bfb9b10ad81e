#pragma once
/// The trajectory cost of paper Eq. 13 (a cost, not a reward: docs/ALGORITHMS.md §5.5):
///
///   R_i = ω_l·L_i + ω_v·‖v_max,i‖² + Σ_j l_ij ∫ ω_d/(‖p_i − p_j‖² + ε_d) dt
///         + ω_u·Σ_j C_u,ij + ω_o·Σ_o C_o,io,
///
/// accumulated in per-step increments that sum exactly to R_i over an episode.
#include <algorithm>
#include <utility>

namespace tau4d {

struct CostWeights {
  double length = 1.0;         ///< ω_l, 1/m
  double speed = 1.0;          ///< ω_v, 1/(m/s)²
  double proximity = 1.0;      ///< ω_d, m²/s·(1/s) (the integrand ω_d/(d²+ε_d) is per second)
  double proximity_eps = 0.1;  ///< ε_d, m²
  double uav_conflict = 100.0;       ///< ω_u, per UAV pair that ever comes closer than R_safe
  double obstacle_conflict = 100.0;  ///< ω_o, per obstacle whose clearance ever falls below R_safe
};

/// The raw terms of Eq. 13 for one UAV, as accumulated so far.
struct CostTerms {
  double length = 0.0;         ///< m, L_i
  double speed_max = 0.0;      ///< m/s, running max of ‖v‖
  double proximity = 0.0;      ///< Σ_j l_ij ∫ 1/(d² + ε_d) dt (without ω_d)
  int uav_conflicts = 0;       ///< Σ_j C_u,ij
  int obstacle_conflicts = 0;  ///< Σ_o C_o,io

  /// R_i of Eq. 13 for these terms.
  [[nodiscard]] double total(const CostWeights& w) const {
    return w.length * length + w.speed * speed_max * speed_max + w.proximity * proximity +
           w.uav_conflict * uav_conflicts + w.obstacle_conflict * obstacle_conflicts;
  }
};

/// The proximity integral ∫ 1/(d² + ε_d) dt over one step of h s by the trapezoid rule, from the
/// squared distances at its ends.
inline double proximity_step(double h, double d0_squared, double d1_squared, double eps) {
  return 0.5 * h * (1.0 / (d0_squared + eps) + 1.0 / (d1_squared + eps));
}

/// Eq. 13 accumulated step by step. The simulation keeps one per UAV and the DRHO optimiser one per
/// prediction, so both add the same terms by the same rules. `terms()` holds the running terms,
/// `take_increment()` the cost added since its last call (what a learner is rewarded with).
class CostAccumulator {
 public:
  explicit CostAccumulator(const CostWeights& weights = {}) : w_(weights) {}

  /// A step of h s between speeds v0 and v1: the path length by the trapezoid rule, and the
  /// running maximum speed (its term grows by the increase of ‖v_max‖²).
  void add_motion(double h, double speed0, double speed1) {
    const double dl = 0.5 * h * (speed0 + speed1);
    terms_.length += dl;
    increment_ += w_.length * dl;
    const double vmax = std::max({terms_.speed_max, speed0, speed1});
    increment_ += w_.speed * (vmax * vmax - terms_.speed_max * terms_.speed_max);
    terms_.speed_max = vmax;
  }
  /// One neighbour's proximity term: l_ij times ∫ 1/(d² + ε_d) dt over some interval.
  void add_proximity(double weight, double integral) {
    terms_.proximity += weight * integral;
    increment_ += w_.proximity * weight * integral;
  }
  void add_uav_conflict() {
    ++terms_.uav_conflicts;
    increment_ += w_.uav_conflict;
  }
  void add_obstacle_conflict() {
    ++terms_.obstacle_conflicts;
    increment_ += w_.obstacle_conflict;
  }
  /// The cost added since the last call, and a fresh start for the next.
  double take_increment() { return std::exchange(increment_, 0.0); }
  [[nodiscard]] const CostTerms& terms() const { return terms_; }
  [[nodiscard]] double total() const { return terms_.total(w_); }

 private:
  CostWeights w_;
  CostTerms terms_;
  double increment_ = 0.0;
};

}  // namespace tau4d
