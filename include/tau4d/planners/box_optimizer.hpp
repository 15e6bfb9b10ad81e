#pragma once
/// Derivative-free minimisation over a box with inequality constraints, as DRHO needs it
/// (docs/ALGORITHMS.md §6.3): a deterministic grid seed (the best feasible point, or the least
/// violating one), then NLopt's COBYLA from the better of the grid point and a warm start. NLopt
/// stays inside the implementation.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "tau4d/core/status.hpp"

namespace tau4d {

using Point3 = std::array<double, 3>;

struct BoxProblem {
  std::function<double(const Point3&)> objective;
  /// Each constraint is satisfied when ≤ 0.
  std::vector<std::function<double(const Point3&)>> constraints;
  Point3 lower{0, 0, 0}, upper{1, 1, 1};
  Point3 warm_start{0.5, 0.5, 0.5};  ///< tried alongside the grid's best point
  bool use_warm_start = false;
  int grid_points = 5;        ///< per axis (5 → 125 evaluations), ≥ 1
  int max_evaluations = 300;  ///< of the local stage
  double xtol_rel = 1e-4;
  double ftol_rel = 1e-6;
  double constraint_tol = 1e-3;
  double initial_step = 0.05;  ///< COBYLA's first step, in the variables' units
};

struct BoxSolution {
  Point3 x{0, 0, 0};
  double value = 0.0;
  double violation = 0.0;                     ///< max(0, max_c constraint(x))
  bool feasible = false;                      ///< violation ≤ constraint_tol
  int evaluations = 0;                        ///< objective evaluations, grid included
  OptimizerStop stop = OptimizerStop::kNone;  ///< NLopt's result, or kGridOnly
};

BoxSolution minimize_in_box(const BoxProblem& problem);

}  // namespace tau4d
