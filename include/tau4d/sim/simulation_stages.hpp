#pragma once
/// The stages of one simulation step (docs/ALGORITHMS.md §5.2), each a function of one state so
/// that it can be read and tested alone. `simulate` runs them in this order at every point of the
/// global time grid: take-offs, indexing the fleet, decisions, the advance by the RK4 rule, the
/// Eq. 13 accounting and the leg ends; `finish` adds the totals. Every per-UAV part writes only to
/// that UAV's slots and sums over neighbours in ascending index order, so the result is the same
/// for any thread count.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "tau4d/core/spatial_grid.hpp"
#include "tau4d/guidance/terminal_polynomial.hpp"
#include "tau4d/sim/cost.hpp"
#include "tau4d/sim/onset_window.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

/// Instants closer than this (s) are the same instant: take-offs, waypoints and decisions.
inline constexpr double kInstantTolerance = 1e-9;

/// A point of the global time grid.
struct GridPoint {
  double time;
  bool event;     ///< a start, waypoint or decision instant: kept exactly
  bool decision;  ///< a decision instant of the global decision grid
};

/// The global time grid of a non-empty scenario: t_ref + m·sample_dt from the first start to the
/// last waypoint, with every start, waypoint and decision instant inserted exactly; points closer
/// than kInstantTolerance are merged (an event's time wins).
std::vector<GridPoint> make_grid(const Scenario& scenario, const SimulationConfig& config);

/// What a plan of I-tau-G was made from: the plan is ItaugTrajectory(start, goal, k).
struct PlanInputs {
  KinematicState start;
  Waypoint goal;
  CouplingCoefficients k = CouplingCoefficients::Constant(0.3);  ///< as asked for
};

/// What the simulation keeps per UAV besides its view.
struct UavRuntime {
  bool started = false;
  bool plan_fresh = false;  ///< the state lies on the plan (no repulsion acted since it was made)
  bool needs_decision = false;
  bool has_decided = false;  ///< a decision is open (observe() pending)
  bool integrated = false;   ///< this step is integrated with RK4 (repulsion may act)
  CouplingCoefficients requested_k = CouplingCoefficients::Constant(-1.0);  ///< as asked for
  CostAccumulator cost;
  /// l_ij of Eq. 2 to the neighbours within R_c at the last decision (ascending j), held until
  /// the next decision.
  std::vector<std::pair<std::uint32_t, double>> weights;
  std::vector<std::uint32_t> conflict_partners;  ///< UAVs already counted in C_u (ascending)
  std::vector<char> obstacle_conflict;           ///< per obstacle, already counted in C_o
  std::vector<std::size_t> nearby;               ///< this step's UAVs that may come within R_avoid
  std::vector<std::size_t> nearby_obstacles;     ///< this step's obstacles within R_avoid reach
  KinematicState previous;                       ///< the state at the step's start
  OnsetWindow onset;                             ///< the onset of the latest law (§1.8)
  bool terminal = false;                         ///< in the terminal phase of a smoothed leg
  TerminalPolynomial terminal_plan;              ///< what the terminal phase flies (§1.8)
  PlanInputs plan_inputs;                        ///< what the view's plan was made from
};

struct SimulationState {
  SimulationState(const Scenario& scenario, const SimulationConfig& config);
  const Scenario& scenario;
  const SimulationConfig& config;
  std::vector<UavView> views;
  std::vector<UavRuntime> runtime;
  SimulationResult result;
  SimulationView view;          ///< what the planners see (points into `views` and `fleet_index`)
  std::vector<Vec3> positions;  ///< the UAVs' positions at the step's start
  std::vector<char> active;     ///< views[i].active, as the index holds it
  SpatialGrid fleet_index;      ///< the active UAVs at `positions`
  std::vector<Vec3> obstacle_centres;
  SpatialGrid obstacle_index;
  double obstacle_radius_max = 0.0;
  double speed_max = 0.0;   ///< the fastest active UAV at the step's start, m/s
  bool smooth = false;      ///< onsets are smoothed (smooth_onsets())
  double onset_jerk = 0.0;  ///< m/s³, the onsets' jerk (§1.8)
  /// The UAVs whose repulsion, decisions, flight and Eq. 13 accounting this process runs
  /// (ascending; every UAV by default). A fleet agent flies one and mirrors the others from their
  /// broadcasts (§5.9); take-offs and leg switches follow the scenario for every UAV.
  std::vector<std::size_t> flown;
  std::vector<char> is_flown;  ///< per UAV, 1 when it is in `flown`
  /// Run the stages for `uavs` only (ascending indices).
  void fly_only(std::vector<std::size_t> uavs);
};

/// Stage 1: the UAVs whose start time is t take off (state, first goal, a decision pending).
void take_off(SimulationState& state, double t);

/// Stage 2: the fleet index at the current positions, each active UAV's repulsion F_rep (Eq. 8)
/// and, for a step of h s, its `nearby` UAVs and obstacles.
void index_fleet(SimulationState& state, double h);

/// Stage 3a: with smooth onsets, the UAVs that enter the terminal phase of their leg fly the
/// terminal polynomial from their state from now on, and broadcast the plan of k ≤ terminal_k
/// (§1.8).
void enter_terminal_phases(SimulationState& state);

/// Stage 3: every UAV with a pending decision, at a decision instant or asking for one decides
/// (all together); the plans are remade and the communication weights frozen.
void decide(SimulationState& state, DecisionPolicy& policy, bool decision_instant);

/// Stage 3, in two parts: the active UAVs that decide now (ascending: a pending decision, a
/// decision instant, or the policy asks), then their decisions.
std::vector<std::size_t> deciding_uavs(const SimulationState& state, DecisionPolicy& policy,
                                       bool decision_instant);
void decide_for(SimulationState& state, DecisionPolicy& policy,
                const std::vector<std::size_t>& deciding);

/// UAV i's plan becomes I-tau-G from its state to its goal with `k` (the inputs are kept); in the
/// terminal phase its flight is also remade: the terminal polynomial from its state (§1.8).
void replan(SimulationState& state, std::size_t i, const CouplingCoefficients& k);

/// Freezes UAV i's communication weights l_ij (Eq. 2) to its neighbours within R_c at their
/// current positions; returns its group size (1 + the neighbours within R_c).
int freeze_weights(SimulationState& state, std::size_t i);

/// The last max(hold_time, hold_fraction·leg) s of a leg of `leg` s, flown open-loop (§1.3 item 7).
inline double hold_window(double leg, const SimulationConfig& config) {
  return std::max(config.hold_time, config.hold_fraction * leg);
}

/// Stage 4: every active UAV advances from t to t1: by its closed-form plan where no repulsion can
/// act, otherwise by RK4 on the feedback law plus the governed repulsion.
void advance(SimulationState& state, double t, double t1);

/// Stage 5: samples, the Eq. 13 increments and the continuous-time checks over [t, t1].
void account(SimulationState& state, double h);

/// Stage 6: the UAVs that reach a waypoint at t1 are scored and switch to the next leg or land.
void end_legs(SimulationState& state, DecisionPolicy& policy, double t1);

/// The totals of the plan metrics.
void finish(SimulationState& state);

/// F_rep (Eq. 8 plus the geofence walls) on UAV i at p, from the UAVs in `candidates` at
/// `positions` and the obstacles in `obstacles`.
Vec3 repulsion_on(const SimulationState& state, std::size_t i, const Vec3& p,
                  const std::vector<Vec3>& positions, const std::vector<std::size_t>& candidates,
                  const std::vector<std::size_t>& obstacles);

/// F_rep (Eq. 8 plus the geofence walls) at p from the UAVs at `others` and the obstacles in
/// `obstacles`.
Vec3 repulsion_from(const SimulationState& state, const Vec3& p, const std::vector<Vec3>& others,
                    const std::vector<std::size_t>& obstacles);

}  // namespace tau4d
