#pragma once
/// Wire fitting (Baird & Klopf; Gaskett et al.), paper Eqs. 9, 11 and 12 with the corrections of
/// docs/ALGORITHMS.md §3: n wires (u_m, f_m) interpolate Q(s, u) as a moving least-squares average,
///
///   d_m(u) = ‖u − u_m‖² + c·(f_max − f_m) + ε,   Q(u) = Σ f_m/d_m / Σ 1/d_m.    (Eq. 9)
///
/// Actions are normalised, u ∈ [−1, 1]³, so that ε and c are meaningful.
#include <span>
#include <vector>

#include "tau4d/core/types.hpp"

namespace tau4d {

struct WireFitParams {
  double smoothing = 0.01;  ///< c ≥ 0, weighs value differences against action distances
  double epsilon = 1e-4;    ///< ε > 0, keeps d_m > 0
};

/// Q(u) of Eq. 9.
double wire_q(std::span<const Vec3> u, std::span<const double> f, const Vec3& action,
              const WireFitParams& params);

/// Q(u) and its partial derivatives with respect to every f_m and u_m (Eq. 11, corrected form,
/// f_max held fixed): ∂Q/∂f_m = [(d_m + c·f_m)S − c·N]/(d_m S)², ∂Q/∂u_m = 2(u − u_m)(f_m S −
/// N)/(d_m S)².
double wire_q_gradient(std::span<const Vec3> u, std::span<const double> f, const Vec3& action,
                       const WireFitParams& params, std::span<double> d_f, std::span<Vec3> d_u);

struct WireUpdateParams {
  double step = 1.0;    ///< η_w ∈ (0, 1]: fraction of the minimum-norm correction per iteration
  int iterations = 10;  ///< at most this many corrections
  double tolerance = 1e-4;  ///< stop when |Q(u) − target| is below this
};

/// Eq. 12 with the minimum-norm share a(z_k) = g_k²/‖g‖²: moves the wires so that Q(action) reaches
/// `target` (Δz = η·ΔQ·g/‖g‖², repeated), then clips every u_m to [−1, 1]³. Returns the final |ΔQ|.
double wire_update(std::span<Vec3> u, std::span<double> f, const Vec3& action, double target,
                   const WireFitParams& params, const WireUpdateParams& update = {});

}  // namespace tau4d
