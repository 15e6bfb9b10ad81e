#include "tau4d/sim/comm_graph.hpp"

namespace tau4d {

double comm_weight(double distance, double r_comm, double r_safe) {
  if (distance > r_comm) return 0.0;
  return (r_comm - distance) / (r_comm - r_safe);
}

Eigen::MatrixXd comm_laplacian(const std::vector<Vec3>& positions, double r_comm, double r_safe) {
  const auto n = static_cast<Eigen::Index>(positions.size());
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (i == j) continue;
      const double d =
          (positions[static_cast<std::size_t>(i)] - positions[static_cast<std::size_t>(j)]).norm();
      if (d > r_comm) continue;
      const double omega = (d - r_comm) / (r_comm - r_safe);  // Eq. 2, literally
      L(i, j) = -omega;                                       // Eq. 1, j ≠ i
      L(i, i) += omega;                                       // Eq. 1, corrected diagonal
    }
  }
  return L;
}

}  // namespace tau4d
