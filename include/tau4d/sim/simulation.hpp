#pragma once
/// The multi-UAV simulation of docs/ALGORITHMS.md §5.2: every UAV decides its coupling coefficients
/// at every decision instant from its own state, replans I-tau-G from its actual state and flies
/// the plan; the APF repulsion (Eq. 8) acts as an added acceleration (option B) integrated with
/// RK4, and where no repulsion acts the exact closed form is flown. Eq. 13 is accumulated per step
/// and the separation is checked in continuous time.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tau4d/core/status.hpp"
#include "tau4d/core/types.hpp"
#include "tau4d/guidance/itaug_trajectory.hpp"
#include "tau4d/problem/scenario.hpp"
#include "tau4d/sim/apf.hpp"
#include "tau4d/sim/cost.hpp"
#include "tau4d/sim/onset_window.hpp"

namespace tau4d {

/// How the repulsion of Eq. 8 enters (docs/ALGORITHMS.md §2).
enum class RepulsionMode : std::uint8_t {
  kAcceleration,  ///< option B (default): added to the feedback law
  kFeatureOnly,   ///< option A: only a state feature; the UAVs fly the closed form
};

struct SimulationConfig {
  double decision_interval =
      1.0;                  ///< s, Δt_d; a value ≥ the leg duration gives one decision per leg
  double sample_dt = 0.05;  ///< s, simulation and output sample step
  int integration_substeps = 1;  ///< RK4 steps per sample step where repulsion acts, ≥ 1 (more
                                 ///< are added near the waypoint, where the law stiffens)
  RepulsionMode repulsion = RepulsionMode::kAcceleration;
  ApfParams apf;
  CostWeights cost;
  DegeneracyGuard guard;
  double hold_time = 0.05;      ///< s, below max(hold_time, hold_fraction·leg) to go the plan is
  double hold_fraction = 0.01;  ///< flown open-loop to the waypoint (§1.3 item 7)
  SmoothingConfig smoothing;    ///< smooth onsets (§1.8), off unless asked for or j_max is set
};

/// What the simulation exposes to deciding planners: every UAV's current state and plan.
struct UavView {
  bool active = false;   ///< flying at the current time (between start and last waypoint)
  KinematicState state;  ///< current state (acceleration: last commanded)
  Waypoint goal;         ///< the waypoint of the current leg
  std::size_t leg = 0;   ///< index of the current waypoint
  ItaugTrajectory plan;  ///< the current (latest broadcast) plan
  CouplingCoefficients k = CouplingCoefficients::Constant(0.3);  ///< executed coefficients
  Vec3 repulsion = Vec3::Zero();                                 ///< F_rep at the current state
  double leg_start_time = 0.0;                                   ///< s
};

class SpatialGrid;

struct SimulationView {
  const Scenario* scenario = nullptr;
  const SimulationConfig* config = nullptr;
  double time = 0.0;
  std::span<const UavView> uavs;
  const SpatialGrid* index = nullptr;  ///< the active UAVs at their current positions (optional)
  const SpatialGrid* obstacle_index = nullptr;  ///< the obstacles' centres (optional)
  double obstacle_radius_max = 0.0;             ///< the largest obstacle radius, with that index
  /// Appends the other active UAVs within `radius` of UAV i, ascending (from the index when
  /// there is one, else by a scan of every UAV).
  void neighbours(std::size_t i, double radius, std::vector<std::size_t>& out) const;
  /// Appends the obstacles whose surface lies within `radius` of UAV i (clearance ≤ radius),
  /// ascending (from the obstacle index when there is one, else by a scan of every obstacle).
  void obstacles_within(std::size_t i, double radius, std::vector<std::size_t>& out) const;
  /// 1 + the number of other active UAVs within R_c of UAV i.
  [[nodiscard]] int group_size(std::size_t i) const;
};

/// What a planner returns for one UAV at one decision.
struct Decision {
  CouplingCoefficients k = CouplingCoefficients::Constant(0.3);
  double compute_time_s = 0.0;  ///< wall time of this decision alone, s
  // Optimiser diagnostics (DRHO); zero for planners that do not optimise.
  int evaluations = 0;                        ///< objective evaluations
  double constraint_violation = 0;            ///< of the returned point (0 when feasible)
  bool feasible = true;                       ///< every constraint met within its tolerance
  OptimizerStop stop = OptimizerStop::kNone;  ///< why the optimiser stopped
};

/// The planner side of the simulation: a planner implements this to choose k.
class DecisionPolicy {
 public:
  virtual ~DecisionPolicy() = default;
  /// Decide for the UAVs in `deciding` (all deciding at view.time, simultaneously).
  virtual void decide(const SimulationView& view, std::span<const std::size_t> deciding,
                      std::span<Decision> out) = 0;
  /// The Eq. 13 cost of UAV i since its last decision; `leg_done` when that leg has ended.
  virtual void observe(std::size_t /*uav*/, double /*step_cost*/, bool /*leg_done*/) {}
  /// Event trigger, polled at every sample for every active UAV: true asks for a decision now.
  virtual bool wants_replan(const SimulationView& /*view*/, std::size_t /*uav*/) { return false; }
};

struct DecisionRecord {
  double time = 0.0;
  CouplingCoefficients k = CouplingCoefficients::Zero();  ///< executed (after the feasibility cap)
  int group_size = 1;
  double decision_time_s = 0.0;
  int fallback_axes = 0;
  int evaluations = 0;
  double constraint_violation = 0.0;
  bool feasible = true;
  OptimizerStop stop = OptimizerStop::kNone;
};

struct UavMetrics {
  double cost = 0.0;  ///< Eq. 13
  CostTerms terms;
  double length = 0.0;
  double speed_max = 0.0;
  double speed_min = kInfinity;  ///< m/s, lowest sampled speed
  double acceleration_max = 0.0;
  /// Continuous-time minimum distance to the other UAVs that came within max(R_avoid, R_c) at some
  /// step (a UAV farther from all is not measured here; `verify` measures every pair).
  double min_separation = kInfinity;
  /// Continuous-time minimum surface distance to the obstacles within R_avoid at some step.
  double min_obstacle_clearance = kInfinity;
  double arrival_position_error = 0.0;  ///< max over waypoints, m
  double arrival_velocity_error = 0.0;  ///< max over waypoints, m/s
};

struct UavResult {
  std::string id;
  std::vector<KinematicState> samples;
  std::vector<DecisionRecord> decisions;
  UavMetrics metrics;
};

struct PlanMetrics {
  double cost_mean = 0.0;
  double min_separation = kInfinity;
  double min_obstacle_clearance = kInfinity;
  int uav_conflicts = 0;       ///< UAV pairs that ever came closer than R_safe
  int obstacle_conflicts = 0;  ///< (UAV, obstacle) pairs whose clearance fell below R_safe
  bool speed_limit_exceeded = false;
  double acceleration_max = 0.0;      ///< m/s², over every UAV's samples
  bool accel_limit_exceeded = false;  ///< acceleration_max > the scenario's a_max (if any)
  double speed_min = kInfinity;       ///< m/s, lowest sampled speed of any UAV
  bool speed_floor_violated = false;  ///< speed_min < the scenario's v_min (if any)
  double arrival_position_error_max = 0.0;
  double arrival_velocity_error_max = 0.0;
  double decision_time_mean_s = 0.0;
  int decisions = 0;
  int fallbacks = 0;             ///< axes flown by the Hermite fallback, summed over decisions
  int infeasible_decisions = 0;  ///< optimiser decisions that ended without a feasible point
};

struct SimulationResult {
  std::vector<UavResult> uavs;
  PlanMetrics metrics;
};

/// What a simulation of a scenario would hold, computed before anything is allocated: samples
/// summed over UAVs, and points of the global time grid (from the first start to the last arrival).
struct MissionSize {
  double samples = 0.0;
  double grid_points = 0.0;
};
MissionSize mission_size(const Scenario& scenario, const SimulationConfig& config);

/// The resource bound of one plan: at most this many samples (UAVs × mission length / sample_dt)
/// and as many grid points, about 1 GB of memory at the peak of writing the plan file.
inline constexpr double kMaxPlanSamples = 4e6;

/// What is wrong with the mission's size under `config` (above kMaxPlanSamples), or empty: the
/// resource bound every entry point checks before anything is allocated.
std::string mission_size_problem(const Scenario& scenario, const SimulationConfig& config);

/// Runs one episode of `scenario` with `policy` deciding. The scenario must be valid.
SimulationResult simulate(const Scenario& scenario, DecisionPolicy& policy,
                          const SimulationConfig& config = {});

}  // namespace tau4d
