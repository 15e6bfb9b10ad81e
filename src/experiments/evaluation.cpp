#include "tau4d/experiments/evaluation.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "tau4d/core/parallel.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/planners/repair.hpp"

namespace tau4d {

namespace {

constexpr std::string_view kRepairSuffix = "+repair";

CaseResult run_case(const Scenario& sc, const std::string& planner, const EvaluationOptions& o,
                    SimulationResult* keep) {
  // Each case its own planner; the model is shared read-only.
  const bool repair = planner.ends_with(kRepairSuffix);
  const std::string name =
      repair ? planner.substr(0, planner.size() - kRepairSuffix.size()) : planner;
  PreparedPlanner prepared = make_planner({name, o.itaug_k, o.model, o.drho}, o.simulation);
  const PlanOutcome outcome = repair ? plan_with_repair(sc, *prepared.planner, prepared.simulation)
                                     : plan_scenario(sc, *prepared.planner, prepared.simulation);
  const SimulationResult& r = outcome.result;
  CaseResult out;
  out.metrics = r.metrics;
  out.verified = outcome.verdict.status == PlanStatus::kOk;
  if (keep != nullptr) *keep = r;
  for (const UavResult& u : r.uavs) {
    for (const DecisionRecord& d : u.decisions) {
      auto& slot = out.decision_time_by_group[d.group_size];
      slot.first += d.decision_time_s;
      slot.second += 1;
    }
  }
  return out;
}

/// One row of the tables: planner `p`'s results over every case, reduced in case order (the same
/// figures whatever the thread count).
PlannerSummary summarize(const std::string& name, const EvaluationResult& result, std::size_t p) {
  PlannerSummary s;
  s.name = name;
  const std::size_t n = result.per_case.size();
  std::map<int, std::pair<double, int>> by_group;
  double time_sum = 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    const CaseResult& r = result.per_case[c][p];
    const PlanMetrics& pm = r.metrics;
    s.cost_mean += pm.cost_mean / static_cast<double>(n);
    const bool u = pm.uav_conflicts > 0, ob = pm.obstacle_conflicts > 0;
    s.cases_conflict_uav_only += u && !ob;
    s.cases_conflict_obstacle_only += ob && !u;
    s.cases_conflict_both += u && ob;
    s.cases_speed_limit_exceeded += pm.speed_limit_exceeded;
    s.cases_verified += r.verified;
    s.arrival_position_error_max =
        std::max(s.arrival_position_error_max, pm.arrival_position_error_max);
    s.arrival_velocity_error_max =
        std::max(s.arrival_velocity_error_max, pm.arrival_velocity_error_max);
    s.min_separation = std::min(s.min_separation, pm.min_separation);
    s.min_obstacle_clearance = std::min(s.min_obstacle_clearance, pm.min_obstacle_clearance);
    s.decisions += pm.decisions;
    s.fallbacks += pm.fallbacks;
    s.infeasible_decisions += pm.infeasible_decisions;
    for (const auto& [g, v] : r.decision_time_by_group) {
      by_group[g].first += v.first;
      by_group[g].second += v.second;
      time_sum += v.first;
    }
  }
  s.decision_time_mean_s = s.decisions > 0 ? time_sum / s.decisions : 0.0;
  for (const auto& [g, v] : by_group) {
    s.decision_time_by_group_size_s[g] = v.first / v.second;
    s.decisions_by_group_size[g] = v.second;
  }
  return s;
}

}  // namespace

EvaluationResult evaluate_planners(const std::vector<Scenario>& cases, const EvaluationOptions& o,
                                   const std::function<void(int, int)>& progress) {
  for (const std::string& p : o.planners) {
    if (!is_planner_name(p)) throw std::invalid_argument("unknown planner " + p);
    if (needs_model(p) && o.model == nullptr) throw std::invalid_argument(p + " needs a model");
  }
  const auto start = std::chrono::steady_clock::now();
  EvaluationResult result;
  std::vector<std::string> rows = o.planners;
  if (o.repair) {
    for (const std::string& p : o.planners) rows.push_back(p + std::string(kRepairSuffix));
  }
  const std::size_t n = cases.size(), m = rows.size();
  result.per_case.assign(n, std::vector<CaseResult>(m));
  if (o.keep_plans) result.plans.assign(n, std::vector<SimulationResult>(m));
  for (const Scenario& sc : cases) result.case_names.push_back(sc.name);
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  const int total = static_cast<int>(n * m);
  {
    std::optional<ThreadLimit> limit;
    if (o.threads > 0) limit.emplace(o.threads);
    parallel_for(n * m, 1, [&](std::size_t begin, std::size_t end) {
      for (std::size_t task = begin; task < end; ++task) {
        const std::size_t c = task / m, p = task % m;
        result.per_case[c][p] =
            run_case(cases[c], rows[p], o, o.keep_plans ? &result.plans[c][p] : nullptr);
        const int now = ++done;
        if (progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          progress(now, total);
        }
      }
    });
  }
  for (std::size_t p = 0; p < m; ++p) result.planners.push_back(summarize(rows[p], result, p));
  const auto find = [&](std::string_view name) -> const PlannerSummary* {
    for (const auto& s : result.planners) {
      if (s.name == name) return &s;
    }
    return nullptr;
  };
  if (const auto* a = find(kMaqlPlanner), *b = find(kDrhoPlanner); a && b && b->cost_mean > 0) {
    result.cost_ratio = a->cost_mean / b->cost_mean;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tau4d
