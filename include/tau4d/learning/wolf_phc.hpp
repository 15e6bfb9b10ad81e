#pragma once
/// WoLF-PHC, "win or learn fast" policy hill climbing (Bowling & Veloso 2002), paper Eqs. 14–16 in
/// the form of docs/ALGORITHMS.md §4: a mixed policy π over n actions (wires), its running average
/// π̄, and a projected step toward the greedy action whose size is δ_win when π beats π̄ against the
/// current values and δ_lose > δ_win otherwise.
#include <span>

namespace tau4d {

struct WolfPhcParams {
  double delta0 = 0.05;       ///< δ_win at the start
  double delta_decay = 2000;  ///< N_δ: δ_win(n) = δ0/(1 + n/N_δ)
  double lose_ratio = 4.0;    ///< λ = δ_lose/δ_win (> 1 for WoLF, = 1 for plain PHC)
  double average_cap = 1000;  ///< N_avg: Eq. 16's count n_l is capped here, so π̄ keeps moving
};

/// One WoLF-PHC update of (π, π̄) given action values q and the update count n (≥ 1):
///   π̄ ← π̄ + (π − π̄)/min(n, N_avg)                               (Eq. 16, β = 1)
///   winning ⇔ Σ π q > Σ π̄ q; δ = δ_win(n) or λ·δ_win(n)          (Eq. 14)
///   every a ≠ g = argmax q gives min(π_a, δ/(n_a − 1)) to g         (Eq. 15, projected)
/// π stays a probability vector exactly. Returns true when winning.
bool wolf_phc_update(std::span<double> pi, std::span<double> pi_average, std::span<const double> q,
                     long n, const WolfPhcParams& params);

}  // namespace tau4d
