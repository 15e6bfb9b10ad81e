#pragma once
/// The repair layer (docs/DESIGN.md, "Repair"): a plan that breaks a limit is planned again with
/// the UAVs at fault re-deciding by the I-tau-GDRHO optimiser from their last decision before the
/// breach, warm-started at the k their own planner chose, against the neighbours' broadcast plans,
/// every `decision_interval` seconds. The earliest breach is handled first; a UAV that breaks a
/// limit again re-decides from its leg start with wider margins. The loop ends when the whole plan
/// passes check_plan() or when the budget of rounds is spent: then the status is kInfeasible, and
/// the plan returned is the round's, or the input's, that is no worse than the input on any
/// violated quantity and has the fewest breaches: repair never returns a plan worse than its
/// input. The priority stage (RepairOptions::priority), which re-plans every UAV by priority in
/// space-time, goes first; the rounds are its fallback.
#include <string>
#include <vector>

#include "tau4d/planners/drho_planner.hpp"
#include "tau4d/planners/planner.hpp"
#include "tau4d/planners/priority_plan.hpp"

namespace tau4d {

struct RepairOptions {
  int max_rounds = 4;              ///< re-plans after the first plan, ≥ 0 (the budget)
  double decision_interval = 1.0;  ///< s, how often a repaired UAV re-decides
  double margin_step = 0.5;        ///< m of extra margin for each further round a UAV is at fault
  double wall_range = 2.0;  ///< m, the geofence the re-plans fly with (ApfParams::wall_range)
  /// s, the shortest terminal phase of the re-plans' smoothed legs (SmoothingConfig): the
  /// repulsion fades out over it, so that a neighbour near the waypoint does not push a UAV off
  /// its law in the last second, where the law's gains are highest.
  double terminal_time = 2.0;
  DrhoConfig drho;  ///< the optimiser of the repaired UAVs
  /// The priority stage (priority_plan.hpp): tried before the rounds when at least
  /// `priority_first_at` UAVs are at fault in the first plan (1, the default: always; measured
  /// faster and cheaper than the rounds on the README's campaign), else after rounds that did not
  /// verify; false: never.
  bool priority = true;
  int priority_first_at = 1;
  PriorityOptions priority_options;
};

/// What repair tried for one UAV.
struct RepairedUav {
  std::string id;
  double from = 0.0;          ///< s, where its optimiser's decisions began (in the last round)
  int rounds = 0;             ///< rounds it re-decided in
  double extra_margin = 0.0;  ///< m added to its separation margin, after the first round
};

struct RepairSummary {
  int rounds = 0;                     ///< re-plans made (0: the first plan held)
  int returned = 0;                   ///< the round whose plan is returned (0: the input's)
  std::vector<std::string> repaired;  ///< ids of the UAVs that re-decided by the optimiser
  std::vector<RepairedUav> uavs;      ///< the same UAVs, with what was tried
  bool priority_ran = false;          ///< the priority stage was tried
  bool priority_returned = false;     ///< and its plan is the one returned
  PrioritySummary priority;           ///< what it did, when it ran
};

/// Whether `candidate` is no worse than `input` on every quantity `input` violates (its worst
/// |value − limit| of each kind) and violates nothing `input` keeps.
bool no_worse_than(const CheckReport& candidate, const CheckReport& input);

/// Plans `scenario` with `base`, then repairs as above. `base` must be fresh (no episode run yet)
/// and is reused for every round. The verdict's status is kOk, or kInfeasible with what is left.
PlanOutcome plan_with_repair(const Scenario& scenario, Planner& base,
                             const SimulationConfig& config = {}, const RepairOptions& options = {},
                             const CheckOptions& check = {}, RepairSummary* summary = nullptr);

}  // namespace tau4d
