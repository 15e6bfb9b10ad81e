#pragma once
/// The communication graph of paper §2.1 (Eqs. 1–2), with the sign reading of docs/ALGORITHMS.md
/// §5.6.
#include <Eigen/Core>
#include <vector>

#include "tau4d/core/types.hpp"

namespace tau4d {

/// Proximity weight of a neighbour at distance d: the seed's l_ij = −ω_ij of Eqs. 1–2,
/// w = (R_c − d)/(R_c − R_safe) for d ≤ R_c, else 0. It is 1 at R_safe, 0 at R_c and keeps
/// growing inside R_safe (no cap).
double comm_weight(double distance, double r_comm, double r_safe);

/// The seed's matrix L of Eq. 1 (with the corrected diagonal l_ii = Σ_{j≠i} ω_ij) built from the
/// literal ω_ij of Eq. 2 (≤ 0 within range). Off-diagonal entries equal comm_weight().
Eigen::MatrixXd comm_laplacian(const std::vector<Vec3>& positions, double r_comm, double r_safe);

}  // namespace tau4d
