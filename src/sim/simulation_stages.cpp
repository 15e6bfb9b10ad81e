#include "tau4d/sim/simulation_stages.hpp"

#include <algorithm>
#include <cmath>

#include "tau4d/core/parallel.hpp"
#include "tau4d/sim/comm_graph.hpp"

namespace tau4d {

namespace {
constexpr std::size_t kGrain = 64;  // UAVs per parallel chunk
}  // namespace

void take_off(SimulationState& st, double t) {
  const Scenario& sc = st.scenario;
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    UavRuntime& rt = st.runtime[i];
    if (rt.started || std::abs(sc.uavs[i].start.time - t) > kInstantTolerance) continue;
    rt.started = true;
    UavView& u = st.views[i];
    u.active = true;
    u.state = sc.uavs[i].start;
    u.state.time = t;
    u.state.acceleration.setZero();
    u.leg = 0;
    u.goal = sc.uavs[i].waypoints[0];
    u.leg_start_time = t;
    // Until it decides, its plan is the one the others predict of it (docs/ALGORITHMS.md §5.9).
    replan(st, i, u.k);
    rt.needs_decision = true;
    st.result.uavs[i].samples.push_back(u.state);
  }
}

Vec3 repulsion_from(const SimulationState& st, const Vec3& p, const std::vector<Vec3>& others,
                    const std::vector<std::size_t>& obstacles) {
  thread_local std::vector<Sphere> spheres;
  spheres.clear();
  for (const std::size_t o : obstacles) spheres.push_back(st.scenario.obstacles[o]);
  const Scenario& sc = st.scenario;
  return repulsion(p, others, spheres, sc.r_safe, sc.r_avoid, st.config.apf) +
         wall_repulsion(p, sc.space, st.config.apf);
}

Vec3 repulsion_on(const SimulationState& st, std::size_t i, const Vec3& p,
                  const std::vector<Vec3>& positions, const std::vector<std::size_t>& candidates,
                  const std::vector<std::size_t>& obstacles) {
  thread_local std::vector<Vec3> others;
  others.clear();
  for (const std::size_t j : candidates) {
    if (j != i && st.views[j].active) others.push_back(positions[j]);
  }
  return repulsion_from(st, p, others, obstacles);
}

namespace {

/// The step's candidates of UAV i: the UAVs and obstacles that may come within R_avoid (or R_safe)
/// during a step of h s, by the same motion bound as the advance's test for free flight.
void find_nearby(SimulationState& st, std::size_t i, double h) {
  const Scenario& sc = st.scenario;
  UavRuntime& rt = st.runtime[i];
  const Vec3& p = st.positions[i];
  const double vi = st.views[i].state.velocity.norm();
  const double reach = std::max(sc.r_avoid, sc.r_safe);
  rt.nearby.clear();
  st.fleet_index.query(p, reach + 1.5 * h * (vi + st.speed_max) + 0.2, rt.nearby);
  std::size_t kept = 0;
  for (const std::size_t j : rt.nearby) {
    const double margin = 1.5 * h * (vi + st.views[j].state.velocity.norm()) + 0.1;
    if (j != i && (st.positions[j] - p).norm() < reach + margin) rt.nearby[kept++] = j;
  }
  rt.nearby.resize(kept);
  rt.nearby_obstacles.clear();
  if (sc.obstacles.empty()) return;
  const double obstacle_reach = reach + 1.5 * h * vi + 0.1;
  st.obstacle_index.query(p, obstacle_reach + st.obstacle_radius_max + 0.1, rt.nearby_obstacles);
  kept = 0;
  for (const std::size_t o : rt.nearby_obstacles) {
    if (clearance(p, sc.obstacles[o]) < obstacle_reach) rt.nearby_obstacles[kept++] = o;
  }
  rt.nearby_obstacles.resize(kept);
}

}  // namespace

void index_fleet(SimulationState& st, double h) {
  const std::size_t n = st.views.size();
  st.speed_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    st.positions[i] = st.views[i].state.position;
    st.active[i] = st.views[i].active ? 1 : 0;
    if (st.active[i]) st.speed_max = std::max(st.speed_max, st.views[i].state.velocity.norm());
  }
  const Scenario& sc = st.scenario;
  st.fleet_index.build(st.positions, st.active,
                       std::max(0.5 * std::max(sc.r_avoid, sc.r_comm), 1.0));
  parallel_for(st.flown.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const std::size_t i = st.flown[f];
      if (!st.views[i].active) continue;
      find_nearby(st, i, h);
      const UavRuntime& rt = st.runtime[i];
      st.views[i].repulsion =
          repulsion_on(st, i, st.positions[i], st.positions, rt.nearby, rt.nearby_obstacles);
    }
  });
}

void replan(SimulationState& st, std::size_t i, const CouplingCoefficients& k) {
  UavView& u = st.views[i];
  UavRuntime& rt = st.runtime[i];
  u.plan = ItaugTrajectory(u.state, u.goal, k, st.config.guard);
  rt.plan_inputs = {u.state, u.goal, k};
  if (rt.terminal) rt.terminal_plan = TerminalPolynomial(u.state, u.goal);
}

int freeze_weights(SimulationState& st, std::size_t i) {
  const Scenario& sc = st.scenario;
  const Vec3& p = st.views[i].state.position;
  UavRuntime& rt = st.runtime[i];
  thread_local std::vector<std::size_t> in_range;
  in_range.clear();
  st.view.neighbours(i, sc.r_comm, in_range);
  rt.weights.clear();
  for (const std::size_t j : in_range) {
    const double w = comm_weight((st.views[j].state.position - p).norm(), sc.r_comm, sc.r_safe);
    if (w > 0.0) rt.weights.emplace_back(static_cast<std::uint32_t>(j), w);
  }
  return 1 + static_cast<int>(in_range.size());
}

namespace {

/// UAV i flies coefficients `k` from now on: a new plan from its state, entered through an onset
/// window when onsets are smoothed (in the terminal phase k changes only the broadcast plan).
void change_law(SimulationState& st, std::size_t i, const CouplingCoefficients& k) {
  UavView& u = st.views[i];
  UavRuntime& rt = st.runtime[i];
  replan(st, i, k);
  u.k = u.plan.k();
  rt.requested_k = k;
  if (st.smooth && !rt.terminal) {
    const double t = st.view.time;
    Vec3 target = u.plan.evaluate(t).acceleration;  // the new command at t
    if (st.config.repulsion == RepulsionMode::kAcceleration)
      target += governed_repulsion(u.repulsion, u.state.velocity, st.scenario.v_max, st.config.apf);
    rt.onset = OnsetWindow(t, u.goal.time - t, u.state.acceleration, target, st.onset_jerk,
                           st.config.smoothing);
  }
}

/// Remakes UAV i's plan for decision d and records it; freezes its communication weights.
void apply_decision(SimulationState& st, std::size_t i, const Decision& decision) {
  UavView& u = st.views[i];
  UavRuntime& rt = st.runtime[i];
  const CouplingCoefficients k =
      rt.terminal ? decision.k.cwiseMin(st.config.smoothing.terminal_k).eval() : decision.k;
  // Repeating the same k on an undisturbed plan keeps the plan itself: by time consistency the
  // replan would be the same trajectory, and keeping it makes that exact.
  if (!(rt.plan_fresh && k == rt.requested_k)) change_law(st, i, k);
  rt.plan_fresh = true;
  rt.needs_decision = false;
  rt.has_decided = true;
  DecisionRecord rec;
  rec.time = st.view.time;
  rec.k = u.k;
  rec.group_size = freeze_weights(st, i);
  rec.decision_time_s = decision.compute_time_s;
  rec.fallback_axes = u.plan.fallback_axes();
  rec.evaluations = decision.evaluations;
  rec.constraint_violation = decision.constraint_violation;
  rec.feasible = decision.feasible;
  rec.stop = decision.stop;
  st.result.uavs[i].decisions.push_back(rec);
}

}  // namespace

void enter_terminal_phases(SimulationState& st) {
  if (!st.smooth) return;
  const SmoothingConfig& cfg = st.config.smoothing;
  for (const std::size_t i : st.flown) {
    UavView& u = st.views[i];
    UavRuntime& rt = st.runtime[i];
    if (!u.active || rt.terminal || rt.needs_decision) continue;
    const double t_go = u.goal.time - st.view.time;
    if (t_go > terminal_phase(u.goal.time - u.leg_start_time, cfg) + kInstantTolerance) continue;
    // The terminal polynomial starts at the vehicle's acceleration: no onset is needed.
    rt.terminal = true;
    rt.onset = OnsetWindow();
    rt.requested_k = u.k.cwiseMin(cfg.terminal_k);
    replan(st, i, rt.requested_k);
    u.k = u.plan.k();
    rt.plan_fresh = true;
  }
}

std::vector<std::size_t> deciding_uavs(const SimulationState& st, DecisionPolicy& policy,
                                       bool decision_instant) {
  std::vector<std::size_t> deciding;
  for (const std::size_t i : st.flown) {
    if (!st.views[i].active) continue;
    if (st.runtime[i].needs_decision || decision_instant || policy.wants_replan(st.view, i))
      deciding.push_back(i);
  }
  return deciding;
}

void decide(SimulationState& st, DecisionPolicy& policy, bool decision_instant) {
  decide_for(st, policy, deciding_uavs(st, policy, decision_instant));
}

void decide_for(SimulationState& st, DecisionPolicy& policy,
                const std::vector<std::size_t>& deciding) {
  if (deciding.empty()) return;
  std::vector<Decision> decisions;
  for (const std::size_t i : deciding) {
    UavRuntime& rt = st.runtime[i];
    const double cost = rt.cost.take_increment();
    if (rt.has_decided) policy.observe(i, cost, false);
  }
  decisions.assign(deciding.size(), Decision{});
  policy.decide(st.view, deciding, decisions);
  parallel_for(deciding.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t d = begin; d < end; ++d) apply_decision(st, deciding[d], decisions[d]);
  });
}

void end_legs(SimulationState& st, DecisionPolicy& policy, double t1) {
  const Scenario& sc = st.scenario;
  for (std::size_t i = 0; i < st.views.size(); ++i) {
    UavView& u = st.views[i];
    if (!u.active || std::abs(u.goal.time - t1) > kInstantTolerance) continue;
    UavRuntime& rt = st.runtime[i];
    if (st.is_flown[i]) {
      UavMetrics& mt = st.result.uavs[i].metrics;
      mt.arrival_position_error =
          std::max(mt.arrival_position_error, (u.state.position - u.goal.position).norm());
      mt.arrival_velocity_error =
          std::max(mt.arrival_velocity_error, (u.state.velocity - u.goal.velocity).norm());
      policy.observe(i, rt.cost.take_increment(), true);
    }
    rt.has_decided = false;
    if (++u.leg >= sc.uavs[i].waypoints.size()) {
      u.active = false;
    } else {
      u.goal = sc.uavs[i].waypoints[u.leg];
      u.leg_start_time = t1;
      rt.needs_decision = true;
      rt.plan_fresh = false;
      rt.terminal = false;
      replan(st, i, u.k);  // the others' prediction of it until it decides, as at take-off
    }
  }
}

void finish(SimulationState& st) {
  const Scenario& sc = st.scenario;
  const std::size_t n = st.views.size();
  PlanMetrics& pm = st.result.metrics;
  double decision_time_sum = 0.0;
  int conflict_pair_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    UavMetrics& mt = st.result.uavs[i].metrics;
    mt.terms = st.runtime[i].cost.terms();
    mt.length = mt.terms.length;
    mt.speed_max = mt.terms.speed_max;
    mt.cost = mt.terms.total(st.config.cost);
    pm.cost_mean += mt.cost / static_cast<double>(n);
    pm.min_separation = std::min(pm.min_separation, mt.min_separation);
    pm.min_obstacle_clearance = std::min(pm.min_obstacle_clearance, mt.min_obstacle_clearance);
    conflict_pair_sum += mt.terms.uav_conflicts;
    pm.obstacle_conflicts += mt.terms.obstacle_conflicts;
    pm.speed_limit_exceeded = pm.speed_limit_exceeded || mt.speed_max > sc.v_max * (1.0 + 1e-9);
    pm.acceleration_max = std::max(pm.acceleration_max, mt.acceleration_max);
    pm.speed_min = std::min(pm.speed_min, mt.speed_min);
    pm.speed_floor_violated =
        pm.speed_floor_violated || (sc.v_min && mt.speed_min < *sc.v_min * (1.0 - 1e-9));
    pm.accel_limit_exceeded =
        pm.accel_limit_exceeded || (sc.a_max && mt.acceleration_max > *sc.a_max * (1.0 + 1e-9));
    pm.arrival_position_error_max =
        std::max(pm.arrival_position_error_max, mt.arrival_position_error);
    pm.arrival_velocity_error_max =
        std::max(pm.arrival_velocity_error_max, mt.arrival_velocity_error);
    for (const DecisionRecord& d : st.result.uavs[i].decisions) {
      decision_time_sum += d.decision_time_s;
      pm.fallbacks += d.fallback_axes;
      pm.infeasible_decisions += d.feasible ? 0 : 1;
      ++pm.decisions;
    }
  }
  pm.uav_conflicts = conflict_pair_sum / 2;
  pm.decision_time_mean_s = pm.decisions > 0 ? decision_time_sum / pm.decisions : 0.0;
}

}  // namespace tau4d
