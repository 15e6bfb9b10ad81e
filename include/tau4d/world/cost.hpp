#pragma once
/// The trajectory cost of paper Eq. 13 (a cost, not a reward: docs/ALGORITHMS.md §5.5):
///
///   R_i = ω_l·L_i + ω_v·‖v_max,i‖² + Σ_j l_ij ∫ ω_d/(‖p_i − p_j‖² + ε_d) dt
///         + ω_u·Σ_j C_u,ij + ω_o·Σ_o C_o,io,
///
/// accumulated in per-step increments that sum exactly to R_i over an episode.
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

}  // namespace tau4d
