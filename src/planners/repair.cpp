#include "tau4d/planners/repair.hpp"

#include <algorithm>
#include <limits>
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

PlanOutcome plan_with_repair(const Scenario& sc, Planner& base, const SimulationConfig& config,
                             const RepairOptions& options, const CheckOptions& check,
                             RepairSummary* summary) {
  PlanOutcome outcome = plan_scenario(sc, base, config, check);
  if (outcome.verdict.status != PlanStatus::kViolations) return outcome;
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) index.emplace(sc.uavs[i].id, i);
  std::vector<double> from(sc.uavs.size(), kNever), margins(sc.uavs.size(), 0.0);
  SimulationConfig fenced = config;
  fenced.apf.wall_range = std::max(config.apf.wall_range, options.wall_range);
  fenced.smoothing.terminal_time = std::max(config.smoothing.terminal_time, options.terminal_time);
  RepairSummary local;
  for (int round = 0; round < options.max_rounds; ++round) {
    // Earliest breach first: each UAV at fault re-decides from its last decision before it.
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
        if (from[i] == kNever) {
          from[i] = last_decision_before(outcome.result.uavs[i], v.time);
        } else {  // at fault again: from the start of its mission, with wider margins
          from[i] = sc.uavs[i].start.time;
          margins[i] += options.margin_step;
        }
      }
    }
    RepairPolicy policy(base, options, from, margins);
    outcome.result = simulate(sc, policy, fenced);
    outcome.verdict = judge_plan(sc, outcome.result, check);
    for (std::string& w : base.warnings()) outcome.verdict.warnings.push_back(std::move(w));
    local.rounds = round + 1;
    if (outcome.verdict.status == PlanStatus::kOk) break;
  }
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    if (from[i] != kNever) local.repaired.push_back(sc.uavs[i].id);
  }
  if (outcome.verdict.status != PlanStatus::kOk) outcome.verdict.status = PlanStatus::kInfeasible;
  if (summary) *summary = local;
  return outcome;
}

}  // namespace tau4d
