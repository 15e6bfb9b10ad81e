#pragma once
/// The front door of planning: one request (scenario, planner, options) that is validated as a
/// whole, then planned, repaired if asked, and judged. The `tau4d` program, the Python module and
/// the fleet all plan through it, so a mission means the same thing whichever way it came in.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tau4d/core/types.hpp"
#include "tau4d/plan/plan_data.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/planners/repair.hpp"

namespace tau4d {

/// What the caller may change about how a plan is made (the options of `tau4d plan`).
struct PlanOptions {
  std::string decisions;            ///< maql: "one-shot" or "event"; empty: the model's
  bool smooth = false;              ///< smoothed legs (SmoothingConfig::enabled)
  std::optional<double> sample_dt;  ///< s, in [kMinRequestSampleDt, 1]; unset: the configuration's
  bool repair = false;              ///< plan_with_repair() instead of plan_scenario()
  bool assign = false;              ///< interchangeable UAVs exchange goals first (assign_goals)
  int threads = 0;                  ///< worker threads while planning; 0: all cores
};

inline constexpr double kMinRequestSampleDt = 0.005;  ///< s
inline constexpr double kMaxRequestSampleDt = 1.0;    ///< s

/// One thing wrong with a request: which part ("planner", "sample_dt", "scenario",
/// "scenario.uavs[2].v_max", ...) and what is wrong with it.
struct RequestProblem {
  std::string path;
  std::string message;
};

/// The planner and the simulation settings a valid request runs with, and the scenario it plans
/// (goals assigned when asked).
struct PreparedRequest {
  Scenario scenario;
  GoalAssignment assignment;   ///< (UAV, UAV whose goals it flies); empty without `assign`
  std::size_t reassigned = 0;  ///< UAVs that fly another UAV's goals
  PreparedPlanner planner;
  /// maql: the request's model with its decision mode; the planner reads it.
  std::shared_ptr<const MaqlModel> model;
};

/// What plan() made of a request.
struct RequestOutcome {
  std::vector<RequestProblem> problems;  ///< non-empty: the request was refused, nothing planned
  Scenario scenario;                     ///< as planned (goals assigned when asked)
  GoalAssignment assignment;
  std::size_t reassigned = 0;
  std::string planner_name, planner_mode;  ///< who made the plan (the plan file's label)
  SimulationConfig simulation;             ///< the settings it ran with
  std::optional<MaqlConfig> maql;          ///< maql: the configuration of the model it ran
  std::optional<DrhoConfig> drho;          ///< drho: the optimiser's settings
  SimulationResult result;
  PlanVerdict verdict;  ///< the independent check of the plan
  RepairSummary repair;
  [[nodiscard]] bool planned() const { return problems.empty(); }
};

struct PlanRequest {
  Scenario scenario;
  std::string planner{kItaugPlanner};                            ///< a planner_names() entry
  CouplingCoefficients k = CouplingCoefficients::Constant(0.3);  ///< itaug: each in [0.01, 0.5]
  const MaqlModel* model = nullptr;  ///< maql: the trained model (must outlive the request)
  DrhoConfig drho;                   ///< drho: its optimiser
  SimulationConfig simulation;       ///< the run configuration's; `options` override it
  PlanOptions options;
  RepairOptions repair_options;
  CheckOptions check;

  /// Every problem of the request: its scenario's (validate(), paths under "scenario."), the
  /// planner and its inputs, the options' ranges, and the resource bounds (the mission's samples,
  /// the assignment's group size), all before anything is allocated. Empty when valid.
  [[nodiscard]] std::vector<RequestProblem> validate() const;

  /// The planner and settings of a valid request, goals assigned when asked. Throws
  /// std::invalid_argument with the first problem when the request is not valid.
  [[nodiscard]] PreparedRequest prepare() const;

  /// Validates, prepares, plans (with repair when asked) and judges. A refused request comes back
  /// with its problems and no plan; a planned one with its verdict (kOk only when it holds).
  [[nodiscard]] RequestOutcome plan() const;
};

/// "PATH: MESSAGE" of a problem.
std::string describe(const RequestProblem& problem);

}  // namespace tau4d
