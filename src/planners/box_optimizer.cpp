#include "tau4d/planners/box_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

#include "tau4d/core/status.hpp"

namespace tau4d {

namespace {

struct Context {
  const BoxProblem* problem;
  int evaluations = 0;
  // The best point seen by the local stage (NLopt may stop on a round-off error).
  Point3 best_x{};
  double best_value = 0.0, best_violation = kInfinity;
};

double violation_of(const BoxProblem& p, const Point3& x) {
  double v = 0.0;
  for (const auto& c : p.constraints) v = std::max(v, c(x));
  return v;
}

/// Lexicographic: feasible beats infeasible; among feasible the lower value; else less violation.
bool better(double value, double violation, double best_value, double best_violation, double tol) {
  const bool feasible = violation <= tol, best_feasible = best_violation <= tol;
  if (feasible != best_feasible) return feasible;
  if (feasible) return value < best_value;
  return violation < best_violation;
}

double objective_thunk(unsigned, const double* x, double*, void* data) {
  auto* ctx = static_cast<Context*>(data);
  // COBYLA treats the bounds as constraints and may step a little outside them: the point
  // evaluated, and recorded, is the nearest one of the box.
  Point3 p{x[0], x[1], x[2]};
  for (std::size_t a = 0; a < 3; ++a)
    p[a] = std::clamp(p[a], ctx->problem->lower[a], ctx->problem->upper[a]);
  const double value = ctx->problem->objective(p);
  ++ctx->evaluations;
  const double violation = violation_of(*ctx->problem, p);
  if (better(value, violation, ctx->best_value, ctx->best_violation,
             ctx->problem->constraint_tol)) {
    ctx->best_x = p;
    ctx->best_value = value;
    ctx->best_violation = violation;
  }
  return value;
}

struct ConstraintData {
  const std::function<double(const Point3&)>* f;
};
double constraint_thunk(unsigned, const double* x, double*, void* data) {
  return (*static_cast<ConstraintData*>(data)->f)(Point3{x[0], x[1], x[2]});
}

OptimizerStop stop_of(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return OptimizerStop::kSuccess;
    case nlopt::STOPVAL_REACHED:
      return OptimizerStop::kStopValue;
    case nlopt::FTOL_REACHED:
      return OptimizerStop::kFtol;
    case nlopt::XTOL_REACHED:
      return OptimizerStop::kXtol;
    case nlopt::MAXEVAL_REACHED:
      return OptimizerStop::kMaxEvaluations;
    case nlopt::MAXTIME_REACHED:
      return OptimizerStop::kTimeLimit;
    default:
      return OptimizerStop::kFailure;
  }
}

}  // namespace

BoxSolution minimize_in_box(const BoxProblem& p) {
  Context ctx{&p};
  // Stage 1: the grid (cell centres of a g×g×g partition, deterministic).
  const int g = std::max(1, p.grid_points);
  for (int i = 0; i < g; ++i) {
    for (int j = 0; j < g; ++j) {
      for (int k = 0; k < g; ++k) {
        const std::array<int, 3> idx{i, j, k};
        Point3 x;
        for (int a = 0; a < 3; ++a) {
          const auto A = static_cast<std::size_t>(a);
          x[A] = p.lower[A] + (p.upper[A] - p.lower[A]) * (idx[A] + 0.5) / g;
        }
        objective_thunk(3, x.data(), nullptr, &ctx);
      }
    }
  }
  if (p.use_warm_start) {
    Point3 w = p.warm_start;
    for (std::size_t a = 0; a < 3; ++a) w[a] = std::clamp(w[a], p.lower[a], p.upper[a]);
    objective_thunk(3, w.data(), nullptr, &ctx);
  }
  BoxSolution sol;
  sol.stop = OptimizerStop::kGridOnly;
  if (p.max_evaluations > 0) {
    nlopt::opt opt(nlopt::LN_COBYLA, 3);
    opt.set_lower_bounds(std::vector<double>(p.lower.begin(), p.lower.end()));
    opt.set_upper_bounds(std::vector<double>(p.upper.begin(), p.upper.end()));
    opt.set_min_objective(objective_thunk, &ctx);
    std::vector<ConstraintData> cdata;
    cdata.reserve(p.constraints.size());
    for (const auto& c : p.constraints) cdata.push_back({&c});
    for (auto& c : cdata) opt.add_inequality_constraint(constraint_thunk, &c, p.constraint_tol);
    opt.set_xtol_rel(p.xtol_rel);
    opt.set_ftol_rel(p.ftol_rel);
    opt.set_maxeval(p.max_evaluations);
    std::vector<double> step(3);
    for (std::size_t a = 0; a < 3; ++a)  // a fixed axis (lower = upper) still needs a step > 0
      step[a] = p.upper[a] > p.lower[a] ? std::min(p.initial_step, 0.5 * (p.upper[a] - p.lower[a]))
                                        : p.initial_step;
    opt.set_initial_step(step);
    std::vector<double> x(ctx.best_x.begin(), ctx.best_x.end());
    double f = 0.0;
    try {
      sol.stop = stop_of(opt.optimize(x, f));
    } catch (const nlopt::roundoff_limited&) {
      sol.stop = OptimizerStop::kRoundoff;
    } catch (const nlopt::forced_stop&) {
      sol.stop = OptimizerStop::kForcedStop;
    } catch (const std::exception&) {
      sol.stop = OptimizerStop::kFailure;
    }
  }
  sol.x = ctx.best_x;
  sol.value = ctx.best_value;
  sol.violation = ctx.best_violation;
  sol.feasible = sol.violation <= p.constraint_tol;
  sol.evaluations = ctx.evaluations;
  return sol;
}

}  // namespace tau4d
