#pragma once
/// The paper's evaluation (§4.2, Tables 1 and 2): every test case with each planner; mean Eq. 13
/// cost, mean decision time by the number of communication-established UAVs, conflict cases by
/// kind, speed-limit and arrival figures. Cases run in parallel (oneTBB); every figure but the
/// wall-clock decision times is independent of the thread count.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "tau4d/core/status.hpp"
#include "tau4d/planners/drho_planner.hpp"
#include "tau4d/planners/maql_planner.hpp"
#include "tau4d/planners/planner_names.hpp"
#include "tau4d/problem/scenario.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

struct EvaluationOptions {
  std::vector<std::string> planners = {std::string(kMaqlPlanner),
                                       std::string(kDrhoPlanner)};  ///< any of kPlannerNames
  const MaqlModel* model = nullptr;                                 ///< needed for maql
  CouplingCoefficients itaug_k = CouplingCoefficients::Constant(0.3);
  DrhoConfig drho;
  SimulationConfig simulation;
  int threads = 0;          ///< 0: all cores
  bool keep_plans = false;  ///< keep every simulated plan in EvaluationResult::plans
  /// Adds, beside each planner P, a row "P+repair": the same planner with the repair layer.
  bool repair = false;
};

/// One planner on one case.
struct CaseResult {
  PlanMetrics metrics;
  bool verified = false;  ///< the plan passed check_plan (status ok)
  std::map<int, std::pair<double, int>> decision_time_by_group;  ///< group size → (sum s, count)
};

struct PlannerSummary {
  std::string name;
  double cost_mean = 0.0;
  double decision_time_mean_s = 0.0;
  std::map<int, double> decision_time_by_group_size_s;
  std::map<int, int> decisions_by_group_size;
  int cases_conflict_uav_only = 0, cases_conflict_obstacle_only = 0, cases_conflict_both = 0;
  int cases_speed_limit_exceeded = 0;
  int cases_verified = 0;  ///< plans that pass every check of `verify` (status ok)
  double arrival_position_error_max = 0.0, arrival_velocity_error_max = 0.0;
  double min_separation = kInfinity, min_obstacle_clearance = kInfinity;
  int decisions = 0, fallbacks = 0, infeasible_decisions = 0;
};

struct EvaluationResult {
  std::vector<std::string> case_names;
  std::vector<PlannerSummary> planners;              ///< the raw planners, then the "+repair" rows
  std::vector<std::vector<CaseResult>> per_case;     ///< [case][planner]
  std::vector<std::vector<SimulationResult>> plans;  ///< [case][planner], when keep_plans
  double cost_ratio = 0.0;                           ///< maql/drho when both ran, else 0
  double seconds = 0.0;
};

/// Evaluates `cases`; `progress(done, total)` may be called from worker threads (serialised).
EvaluationResult evaluate_planners(const std::vector<Scenario>& cases,
                                   const EvaluationOptions& options,
                                   const std::function<void(int, int)>& progress = {});

}  // namespace tau4d
