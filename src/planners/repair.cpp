#include "tau4d/planners/repair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

namespace tau4d {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

/// The base planner decides; UAVs under repair take the optimiser's decision from their
/// escalation time on, warm-started at the base planner's k.
class RepairPolicy final : public DecisionPolicy {
 public:
  RepairPolicy(Planner& base, const RepairOptions& options, const std::vector<double>& from,
               const std::vector<double>& margins)
      : base_(base),
        options_(options),
        drho_(options.drho),
        from_(from),
        last_(from.size(), -kNever) {
    for (std::size_t i = 0; i < margins.size(); ++i) drho_.set_extra_margin(i, margins[i]);
  }

  void decide(const SimulationView& view, std::span<const std::size_t> deciding,
              std::span<Decision> out) override {
    base_.decide(view, deciding, out);
    std::vector<std::size_t> repaired;
    std::vector<std::size_t> slots;
    for (std::size_t d = 0; d < deciding.size(); ++d) {
      const std::size_t i = deciding[d];
      if (view.time < from_[i] - 1e-9) continue;
      drho_.warm_start(i, out[d].k);
      repaired.push_back(i);
      slots.push_back(d);
    }
    if (repaired.empty()) return;
    std::vector<Decision> fixed(repaired.size());
    drho_.decide(view, repaired, fixed);
    for (std::size_t r = 0; r < repaired.size(); ++r) {
      out[slots[r]] = fixed[r];
      last_[repaired[r]] = view.time;
    }
  }

  void observe(std::size_t uav, double step_cost, bool leg_done) override {
    base_.observe(uav, step_cost, leg_done);
  }

  bool wants_replan(const SimulationView& view, std::size_t i) override {
    if (view.time < from_[i] - 1e-9) return base_.wants_replan(view, i);
    if (view.time - last_[i] >= options_.decision_interval - 1e-9) return true;
    return drho_.wants_replan(view, i);
  }

 private:
  Planner& base_;
  const RepairOptions& options_;
  DrhoPlanner drho_;
  std::vector<double> from_;
  std::vector<double> last_;
};

/// The time of the last decision of `uav` at or before `t` (its leg start when none).
double last_decision_before(const UavResult& uav, double t) {
  double best = uav.decisions.empty() ? 0.0 : uav.decisions.front().time;
  for (const DecisionRecord& d : uav.decisions) {
    if (d.time <= t + 1e-9) best = d.time;
  }
  return best;
}

}  // namespace

namespace {

/// The worst breach |value − limit| of each violated kind.
std::map<ViolationKind, double> worst_breaches(const CheckReport& report) {
  std::map<ViolationKind, double> worst;
  for (const Violation& v : report.violations) {
    double& w = worst[v.kind];
    w = std::max(w, std::abs(v.value - v.limit));
  }
  return worst;
}

}  // namespace

bool no_worse_than(const CheckReport& candidate, const CheckReport& input) {
  const std::map<ViolationKind, double> before = worst_breaches(input);
  for (const auto& [kind, breach] : worst_breaches(candidate)) {
    const auto it = before.find(kind);
    if (it == before.end() || breach > it->second * (1.0 + 1e-9) + 1e-12) return false;
  }
  return true;
}

namespace {

/// The round's fault bookkeeping: each UAV at fault re-decides from its last decision before the
/// earliest breach it is part of; at fault again, from its mission start with a wider margin.
void mark_faults(const Scenario& sc, const PlanOutcome& outcome, const RepairOptions& options,
                 const std::unordered_map<std::string, std::size_t>& index,
                 std::vector<double>& from, std::vector<double>& margins,
                 std::vector<int>& rounds) {
  std::vector<Violation> found = outcome.verdict.check.violations;
  std::stable_sort(found.begin(), found.end(),
                   [](const Violation& a, const Violation& b) { return a.time < b.time; });
  std::vector<char> touched(sc.uavs.size(), 0);
  for (const Violation& v : found) {
    for (const std::string* id : {&v.uav, &v.other}) {
      const auto it = index.find(*id);
      if (it == index.end() || touched[it->second]) continue;
      const std::size_t i = it->second;
      touched[i] = 1;
      ++rounds[i];
      if (from[i] == kNever) {
        from[i] = last_decision_before(outcome.result.uavs[i], v.time);
      } else {
        from[i] = sc.uavs[i].start.time;
        margins[i] += options.margin_step;
      }
    }
  }
}

}  // namespace

namespace {

/// The UAVs named in the violations of `report`.
std::size_t uavs_at_fault(const CheckReport& report) {
  std::vector<std::string> ids;
  for (const Violation& v : report.violations) {
    ids.push_back(v.uav);
    if (!v.other.empty() && v.other.rfind("obstacles[", 0) != 0) ids.push_back(v.other);
  }
  std::sort(ids.begin(), ids.end());
  return static_cast<std::size_t>(std::unique(ids.begin(), ids.end()) - ids.begin());
}

/// The priority stage, each UAV's first candidate the k its planner first chose.
PlanOutcome priority_stage(const Scenario& sc, const PlanOutcome& first,
                           const SimulationConfig& config, const RepairOptions& options,
                           const CheckOptions& check, RepairSummary& summary) {
  std::vector<CouplingCoefficients> preferred;
  for (const UavResult& u : first.result.uavs)
    preferred.push_back(u.decisions.empty() ? CouplingCoefficients::Constant(0.3)
                                            : u.decisions.front().k);
  summary.priority_ran = true;
  return plan_by_priority(sc, config, preferred, options.priority_options, check,
                          &summary.priority);
}

/// The rounds of re-decisions by the optimiser (the header's loop), from the first plan
/// `outcome`; `best` is the best plan so far and is replaced by a round's that does as well.
void repair_rounds(const Scenario& sc, Planner& base, PlanOutcome outcome,
                   const SimulationConfig& config, const RepairOptions& options,
                   const CheckOptions& check, const CheckReport& input, PlanOutcome& best,
                   RepairSummary& local) {
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) index.emplace(sc.uavs[i].id, i);
  std::vector<double> from(sc.uavs.size(), kNever), margins(sc.uavs.size(), 0.0);
  std::vector<int> rounds(sc.uavs.size(), 0);
  SimulationConfig fenced = config;
  fenced.apf.wall_range = std::max(config.apf.wall_range, options.wall_range);
  fenced.smoothing.terminal_time = std::max(config.smoothing.terminal_time, options.terminal_time);
  for (int round = 0; round < options.max_rounds; ++round) {
    mark_faults(sc, outcome, options, index, from, margins, rounds);
    RepairPolicy policy(base, options, from, margins);
    outcome.result = simulate(sc, policy, fenced);
    outcome.verdict = judge_plan(sc, outcome.result, check);
    for (std::string& w : base.warnings()) outcome.verdict.warnings.push_back(std::move(w));
    local.rounds = round + 1;
    const bool solved = outcome.verdict.status == PlanStatus::kOk;
    if (solved ||
        (no_worse_than(outcome.verdict.check, input) &&
         outcome.verdict.check.violations.size() <= best.verdict.check.violations.size())) {
      best = outcome;
      local.returned = round + 1;
      local.priority_returned = false;
    }
    if (solved) break;
  }
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    if (from[i] == kNever) continue;
    local.repaired.push_back(sc.uavs[i].id);
    local.uavs.push_back({sc.uavs[i].id, from[i], rounds[i], margins[i]});
  }
}

/// Keeps the priority stage's plan in `best` when it is ok, or no worse than the input with no
/// more breaches than `best`.
void consider_priority(PlanOutcome candidate, const CheckReport& input, PlanOutcome& best,
                       RepairSummary& local) {
  const bool solved = candidate.verdict.status == PlanStatus::kOk;
  if (solved ||
      (no_worse_than(candidate.verdict.check, input) &&
       candidate.verdict.check.violations.size() < best.verdict.check.violations.size())) {
    best = std::move(candidate);
    local.priority_returned = true;
    local.returned = 0;
  }
}

}  // namespace

PlanOutcome plan_with_repair(const Scenario& sc, Planner& base, const SimulationConfig& config,
                             const RepairOptions& options, const CheckOptions& check,
                             RepairSummary* summary) {
  PlanOutcome outcome = plan_scenario(sc, base, config, check);
  if (outcome.verdict.status != PlanStatus::kViolations) return outcome;
  RepairSummary local;
  const CheckReport input = outcome.verdict.check;
  PlanOutcome best = outcome;  // the input, until a stage does as well on every quantity
  const bool first =
      options.priority && static_cast<int>(uavs_at_fault(input)) >= options.priority_first_at;
  if (first)
    consider_priority(priority_stage(sc, outcome, config, options, check, local), input, best,
                      local);
  if (best.verdict.status != PlanStatus::kOk)
    repair_rounds(sc, base, outcome, config, options, check, input, best, local);
  if (best.verdict.status != PlanStatus::kOk && options.priority && !first)
    consider_priority(priority_stage(sc, outcome, config, options, check, local), input, best,
                      local);
  if (best.verdict.status != PlanStatus::kOk) best.verdict.status = PlanStatus::kInfeasible;
  if (summary) *summary = local;
  return best;
}

}  // namespace tau4d
