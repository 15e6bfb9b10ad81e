#pragma once
/// The plan file `tau4d.plan/1` (docs/INTERFACES.md).
#include <string>
#include <string_view>

#include "tau4d/learning/maql_model.hpp"
#include "tau4d/plan/plan_check.hpp"
#include "tau4d/plan/plan_data.hpp"
#include "tau4d/planners/drho_planner.hpp"
#include "tau4d/planners/plan_request.hpp"
#include "tau4d/problem/scenario.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

inline constexpr std::string_view kPlanFormat = "tau4d.plan/1";

/// JSON text of a plan: the scenario's facts (limits, space, obstacles, starts, waypoints),
/// samples, decisions, every metric, and the verdict ("status", "violations", "warnings").
/// Throws NonFiniteError (naming the field) instead of writing a non-finite number.
/// `assignment` (from `plan --assign`) lists (UAV, UAV whose goals it flies) for every UAV.
/// Who made a plan: the planner's name and, where it has modes, the mode it ran (maql: "one-shot"
/// or "event", written as "decisions").
struct PlannerLabel {
  PlannerLabel(std::string_view planner_name, std::string_view planner_mode = {})  // NOLINT
      : name(planner_name), mode(planner_mode) {}
  PlannerLabel(const std::string& planner_name) : name(planner_name) {}  // NOLINT
  PlannerLabel(const char* planner_name) : name(planner_name) {}         // NOLINT
  std::string_view name, mode;
  /// The planner's own settings, for the plan's provenance.config (none: not recorded).
  const MaqlConfig* maql = nullptr;
  const DrhoConfig* drho = nullptr;
  /// What the repair stage tried, when it ran (the plan's "repair" section; none: not written).
  const RepairSummary* repair = nullptr;
};

std::string plan_to_json(const Scenario& scenario, const PlannerLabel& planner,
                         const SimulationConfig& config, const SimulationResult& result,
                         const PlanVerdict& verdict, const GoalAssignment& assignment = {});

/// The same, streamed into `path` atomically (memory stays that of the samples).
void write_plan_json(const std::string& path, const Scenario& scenario, const PlannerLabel& planner,
                     const SimulationConfig& config, const SimulationResult& result,
                     const PlanVerdict& verdict, const GoalAssignment& assignment = {});

/// The plan of a request's outcome (RequestOutcome), with its label, settings and assignment.
std::string plan_to_json(const RequestOutcome& outcome);
void write_plan_json(const std::string& path, const RequestOutcome& outcome);

/// CSV of a plan: one header row with units, one row per (time, UAV) in time order, round-trip
/// doubles: t_s, uav, x_m, y_m, z_m, vx_mps, vy_mps, vz_mps, ax_mps2, ay_mps2, az_mps2.
std::string plan_to_csv(const SimulationResult& result);
/// The same, streamed into `path` atomically. Throws NonFiniteError before writing anything
/// non-finite.
void write_plan_csv(const std::string& path, const SimulationResult& result);

/// The violation list as JSON text (an array of {"uav", "time", "kind", "limit", "value", ...}).
std::string violations_to_json(const CheckReport& report);

/// Reads a plan file (tau4d's, or anyone's with the same fields: t, position, velocity and
/// optionally acceleration, waypoints, start and the limits). Only the structure is checked here
/// (exit 2 with the JSON path); what the numbers mean is for check_plan(). Throws InputError.
PlanData parse_plan(std::string_view text, const std::string& file);

/// The independent check of a plan as it would be written: its JSON text, read back and checked
/// against `scenario` (what `campaign` records; nothing of the planner's own metrics is used).
CheckReport check_written_plan(const Scenario& scenario, std::string_view planner,
                               const SimulationConfig& config, const SimulationResult& result,
                               const PlanVerdict& verdict);
PlanData read_plan_file(const std::string& path);

/// The independent check of a plan on its own facts, the one call behind `tau4d verify`,
/// `tau4d export` and Python's verify: against `scenario` when one is given, else against the
/// scenario the plan carries (its limits, space, obstacles, starts and waypoints). Either is
/// validated as a scenario first. Throws InputError naming `source` (the plan) and the field when
/// the plan carries no r_safe and v_max or its scenario is invalid.
CheckReport check_plan_file(const PlanData& plan, const std::string& source,
                            const Scenario* scenario = nullptr, const CheckOptions& options = {});

}  // namespace tau4d
