#include "tau4d/world/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tau4d/core/status.hpp"
#include "tau4d/guidance/feedback_law.hpp"
#include "tau4d/world/comm_graph.hpp"
#include "tau4d/world/conflicts.hpp"

namespace tau4d {

int SimulationView::group_size(std::size_t i) const {
  int count = 1;
  for (std::size_t j = 0; j < uavs.size(); ++j) {
    if (j == i || !uavs[j].active) continue;
    if ((uavs[j].state.position - uavs[i].state.position).norm() <= scenario->r_comm) ++count;
  }
  return count;
}

namespace {

constexpr double kTimeTol = 1e-9;

struct GridPoint {
  double time;
  bool event;     // a start, waypoint or decision instant: kept exactly
  bool decision;  // a decision instant of the global decision grid
};

/// Global time grid: t_ref + m·sample_dt, with every start, waypoint and decision instant inserted
/// exactly; points closer than kTimeTol are merged (an event's time wins).
std::vector<GridPoint> make_grid(const Scenario& sc, const SimulationConfig& cfg, double t_ref,
                                 double t_end) {
  std::vector<GridPoint> pts;
  const auto steps = static_cast<long>(std::ceil((t_end - t_ref) / cfg.sample_dt - 1e-9));
  for (long m = 0; m <= steps; ++m) {
    const double t = t_ref + static_cast<double>(m) * cfg.sample_dt;
    if (t < t_end - kTimeTol) pts.push_back({t, false, false});
  }
  pts.push_back({t_end, true, false});
  const auto decisions =
      static_cast<long>(std::floor((t_end - t_ref) / cfg.decision_interval + 1e-9));
  for (long j = 0; j <= decisions; ++j) {
    pts.push_back({t_ref + static_cast<double>(j) * cfg.decision_interval, true, true});
  }
  for (const UavSpec& u : sc.uavs) {
    pts.push_back({u.start.time, true, false});
    for (const Waypoint& w : u.waypoints) pts.push_back({w.time, true, false});
  }
  std::stable_sort(pts.begin(), pts.end(),
                   [](const GridPoint& a, const GridPoint& b) { return a.time < b.time; });
  std::vector<GridPoint> merged;
  for (const GridPoint& p : pts) {
    if (p.time > t_end + kTimeTol) continue;
    if (!merged.empty() && p.time - merged.back().time <= kTimeTol) {
      GridPoint& q = merged.back();
      if (p.event && !q.event) q.time = p.time;
      q.event = q.event || p.event;
      q.decision = q.decision || p.decision;
    } else {
      merged.push_back(p);
    }
  }
  return merged;
}

struct Runtime {
  bool started = false;
  bool plan_fresh = false;  // the state lies on `plan` (no repulsion acted since it was made)
  bool needs_decision = false;
  bool has_decided = false;  // a decision is open (observe() pending)
  double step_cost = 0.0;
  CouplingCoefficients requested_k = CouplingCoefficients::Constant(-1.0);  // as the planner asked
  std::vector<double> weights;  // comm weights to the other UAVs at the last decision
  std::vector<char> uav_conflict;
  std::vector<char> obstacle_conflict;
};

struct Stage {
  Vec3 p, v;
};

}  // namespace

MissionSize mission_size(const Scenario& sc, const SimulationConfig& cfg) {
  MissionSize size;
  double t_ref = std::numeric_limits<double>::infinity(), t_end = -t_ref;
  for (const UavSpec& u : sc.uavs) {
    if (u.waypoints.empty()) continue;
    const double span = u.waypoints.back().time - u.start.time;
    size.samples += span / cfg.sample_dt + 2.0 + static_cast<double>(u.waypoints.size());
    t_ref = std::min(t_ref, u.start.time);
    t_end = std::max(t_end, u.waypoints.back().time);
  }
  if (t_end > t_ref) {
    size.grid_points = (t_end - t_ref) / cfg.sample_dt + (t_end - t_ref) / cfg.decision_interval +
                       2.0 * static_cast<double>(sc.uavs.size()) + 2.0;
    for (const UavSpec& u : sc.uavs) size.grid_points += static_cast<double>(u.waypoints.size());
  }
  return size;
}

SimulationResult simulate(const Scenario& sc, DecisionPolicy& policy, const SimulationConfig& cfg) {
  const std::size_t n = sc.uavs.size();
  SimulationResult result;
  result.uavs.resize(n);
  if (n == 0) return result;

  double t_ref = std::numeric_limits<double>::infinity(), t_end = -t_ref;
  for (const UavSpec& u : sc.uavs) {
    t_ref = std::min(t_ref, u.start.time);
    t_end = std::max(t_end, u.waypoints.back().time);
  }
  const std::vector<GridPoint> grid = make_grid(sc, cfg, t_ref, t_end);

  std::vector<UavView> views(n);
  std::vector<Runtime> rt(n);
  for (std::size_t i = 0; i < n; ++i) {
    result.uavs[i].id = sc.uavs[i].id;
    result.uavs[i].samples.reserve(grid.size());
    rt[i].weights.assign(n, 0.0);
    rt[i].uav_conflict.assign(n, 0);
    rt[i].obstacle_conflict.assign(sc.obstacles.size(), 0);
  }
  const CostWeights& w = cfg.cost;
  const bool repulsion_acts = cfg.repulsion == RepulsionMode::kAcceleration;

  SimulationView view;
  view.scenario = &sc;
  view.config = &cfg;
  view.uavs = views;

  std::vector<Vec3> others;
  others.reserve(n);
  auto repulsion_on = [&](std::size_t i, const Vec3& p, const std::vector<Vec3>& positions) {
    others.clear();
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i && views[j].active) others.push_back(positions[j]);
    }
    return Vec3(repulsion(p, others, sc.obstacles, sc.r_safe, sc.r_avoid, cfg.apf) +
                wall_repulsion(p, sc.space, cfg.apf));
  };
  std::vector<Vec3> positions(n, Vec3::Zero());
  auto current_positions = [&]() {
    for (std::size_t i = 0; i < n; ++i) positions[i] = views[i].state.position;
  };
  auto record_sample = [&](std::size_t i) { result.uavs[i].samples.push_back(views[i].state); };

  std::vector<std::size_t> deciding;
  std::vector<Decision> decisions;
  std::vector<KinematicState> previous(n);
  std::vector<char> integrated(n, 0);
  std::vector<Stage> y(n), k1(n), k2(n), k3(n), k4(n), tmp(n);
  std::vector<Vec3> stage_pos(n, Vec3::Zero());

  for (std::size_t m = 0; m + 1 <= grid.size(); ++m) {
    const double t = grid[m].time;
    view.time = t;
    // 1. Take-offs.
    for (std::size_t i = 0; i < n; ++i) {
      if (rt[i].started || std::abs(sc.uavs[i].start.time - t) > kTimeTol) continue;
      rt[i].started = true;
      UavView& u = views[i];
      u.active = true;
      u.state = sc.uavs[i].start;
      u.state.time = t;
      u.state.acceleration.setZero();
      u.leg = 0;
      u.goal = sc.uavs[i].waypoints[0];
      u.leg_start_time = t;
      rt[i].needs_decision = true;
      record_sample(i);
    }
    current_positions();
    for (std::size_t i = 0; i < n; ++i) {
      if (views[i].active) views[i].repulsion = repulsion_on(i, views[i].state.position, positions);
    }
    if (m + 1 == grid.size()) break;
    const double t1 = grid[m + 1].time;
    const double h = t1 - t;

    // 2. Decisions: every UAV at a decision instant decides together.
    deciding.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (!views[i].active) continue;
      if (rt[i].needs_decision || grid[m].decision || policy.wants_replan(view, i))
        deciding.push_back(i);
    }
    if (!deciding.empty()) {
      for (const std::size_t i : deciding) {
        if (rt[i].has_decided) policy.observe(i, rt[i].step_cost, false);
        rt[i].step_cost = 0.0;
      }
      decisions.assign(deciding.size(), Decision{});
      policy.decide(view, deciding, decisions);
      for (std::size_t d = 0; d < deciding.size(); ++d) {
        const std::size_t i = deciding[d];
        UavView& u = views[i];
        // Repeating the same k on an undisturbed plan keeps the plan itself: by time consistency
        // the replan would be the same trajectory, and keeping it makes that exact.
        if (!(rt[i].plan_fresh && decisions[d].k == rt[i].requested_k)) {
          u.plan = ItaugTrajectory(u.state, u.goal, decisions[d].k, cfg.guard);
          u.k = u.plan.k();
          rt[i].requested_k = decisions[d].k;
        }
        rt[i].plan_fresh = true;
        rt[i].needs_decision = false;
        rt[i].has_decided = true;
        DecisionRecord rec;
        rec.time = t;
        rec.k = u.k;
        rec.group_size = view.group_size(i);
        rec.decision_time_s = decisions[d].compute_time_s;
        rec.fallback_axes = u.plan.fallback_axes();
        rec.evaluations = decisions[d].evaluations;
        rec.constraint_violation = decisions[d].constraint_violation;
        rec.feasible = decisions[d].feasible;
        rec.stop = decisions[d].stop;
        result.uavs[i].decisions.push_back(rec);
        for (std::size_t j = 0; j < n; ++j) {
          rt[i].weights[j] = (j != i && views[j].active)
                                 ? comm_weight((views[j].state.position - u.state.position).norm(),
                                               sc.r_comm, sc.r_safe)
                                 : 0.0;
        }
      }
    }

    // 3. Advance every active UAV from t to t1.
    bool any_integrated = false;
    for (std::size_t i = 0; i < n; ++i) {
      previous[i] = views[i].state;
      integrated[i] = 0;
      if (!views[i].active) continue;
      UavView& u = views[i];
      const double leg = u.goal.time - u.leg_start_time;
      const bool hold =
          u.goal.time - t <= std::max(cfg.hold_time, cfg.hold_fraction * leg) + kTimeTol;
      bool free = !repulsion_acts || hold;
      if (!free) {
        free = true;  // unless a neighbour or an obstacle may come within R_avoid during the step
        const double vi = u.state.velocity.norm();
        for (std::size_t j = 0; j < n && free; ++j) {
          if (j == i || !views[j].active) continue;
          const double margin = 1.5 * h * (vi + views[j].state.velocity.norm()) + 0.1;
          if ((views[j].state.position - u.state.position).norm() < sc.r_avoid + margin)
            free = false;
        }
        for (const Sphere& s : sc.obstacles) {
          if (clearance(u.state.position, s) < sc.r_avoid + 1.5 * h * vi + 0.1) free = false;
        }
        if (cfg.apf.wall_range > 0.0) {
          const Vec3 to_faces =
              (u.state.position - sc.space.min).cwiseMin(sc.space.max - u.state.position);
          if (to_faces.minCoeff() < cfg.apf.wall_range + 1.5 * h * vi + 0.1) free = false;
        }
      }
      if (free) {
        if (!rt[i].plan_fresh) {
          u.plan = ItaugTrajectory(u.state, u.goal, u.k, cfg.guard);
          rt[i].plan_fresh = true;
        }
      } else {
        integrated[i] = 1;
        any_integrated = true;
      }
    }
    if (any_integrated) {
      // The feedback law's gains grow like 1/(k·T_go): keep k·T_go/hs ≥ 4 for RK4's stability.
      double stiffest = kInfinity;
      for (std::size_t i = 0; i < n; ++i) {
        if (integrated[i])
          stiffest = std::min(stiffest, views[i].k.minCoeff() * (views[i].goal.time - t));
      }
      const int substeps = std::clamp(static_cast<int>(std::ceil(4.0 * h / stiffest)),
                                      std::max(1, cfg.integration_substeps), 256);
      const double hs = h / substeps;
      for (std::size_t i = 0; i < n; ++i) y[i] = {views[i].state.position, views[i].state.velocity};
      auto derivative = [&](double ts, const std::vector<Stage>& s, std::vector<Stage>& out) {
        for (std::size_t j = 0; j < n; ++j) {
          if (!views[j].active) continue;
          stage_pos[j] = integrated[j] ? s[j].p : views[j].plan.position(ts);
        }
        for (std::size_t i = 0; i < n; ++i) {
          if (!integrated[i]) continue;
          const UavView& u = views[i];
          const Vec3 push =
              governed_repulsion(repulsion_on(i, s[i].p, stage_pos), s[i].v, sc.v_max, cfg.apf);
          const Vec3 acc =
              feedback_acceleration(s[i].p, s[i].v, u.goal, u.goal.time - ts, u.k, cfg.guard) +
              push;
          out[i] = {s[i].v, acc};
        }
      };
      for (int sub = 0; sub < substeps; ++sub) {
        const double ts = t + sub * hs;
        auto axpy = [&](const std::vector<Stage>& k, double f) {
          for (std::size_t i = 0; i < n; ++i) {
            if (integrated[i]) tmp[i] = {y[i].p + f * k[i].p, y[i].v + f * k[i].v};
          }
        };
        derivative(ts, y, k1);
        axpy(k1, 0.5 * hs);
        derivative(ts + 0.5 * hs, tmp, k2);
        axpy(k2, 0.5 * hs);
        derivative(ts + 0.5 * hs, tmp, k3);
        axpy(k3, hs);
        derivative(ts + hs, tmp, k4);
        for (std::size_t i = 0; i < n; ++i) {
          if (!integrated[i]) continue;
          y[i].p += hs / 6.0 * (k1[i].p + 2.0 * k2[i].p + 2.0 * k3[i].p + k4[i].p);
          y[i].v += hs / 6.0 * (k1[i].v + 2.0 * k2[i].v + 2.0 * k3[i].v + k4[i].v);
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!views[i].active) continue;
      UavView& u = views[i];
      if (integrated[i]) {
        u.state.time = t1;
        u.state.position = y[i].p;
        u.state.velocity = y[i].v;
        rt[i].plan_fresh = false;
      } else {
        u.state = u.plan.evaluate(t1);
      }
    }
    for (std::size_t i = 0; i < n; ++i) positions[i] = views[i].state.position;
    for (std::size_t i = 0; i < n; ++i) {
      if (!integrated[i]) continue;
      UavView& u = views[i];
      const double tgo = u.goal.time - t1;
      u.state.acceleration =
          (tgo > kTimeTol ? feedback_acceleration(u.state.position, u.state.velocity, u.goal, tgo,
                                                  u.k, cfg.guard)
                          : Vec3::Zero().eval()) +
          governed_repulsion(repulsion_on(i, u.state.position, positions), u.state.velocity,
                             sc.v_max, cfg.apf);
    }

    // 4. Accounting over [t, t1]: samples, Eq. 13 increments, continuous-time separation.
    for (std::size_t i = 0; i < n; ++i) {
      if (!views[i].active) continue;
      const KinematicState& s0 = previous[i];
      const KinematicState& s1 = views[i].state;
      record_sample(i);
      UavMetrics& mt = result.uavs[i].metrics;
      const double dl = 0.5 * h * (s0.velocity.norm() + s1.velocity.norm());
      mt.terms.length += dl;
      rt[i].step_cost += w.length * dl;
      const double vmax_new =
          std::max({mt.terms.speed_max, s0.velocity.norm(), s1.velocity.norm()});
      rt[i].step_cost += w.speed * (vmax_new * vmax_new - mt.terms.speed_max * mt.terms.speed_max);
      mt.terms.speed_max = vmax_new;
      mt.acceleration_max =
          std::max({mt.acceleration_max, s0.acceleration.norm(), s1.acceleration.norm()});
      mt.speed_min = std::min({mt.speed_min, s0.velocity.norm(), s1.velocity.norm()});
      for (std::size_t o = 0; o < sc.obstacles.size(); ++o) {
        const double c = min_clearance_segment(s0.position, s1.position, sc.obstacles[o]);
        mt.min_obstacle_clearance = std::min(mt.min_obstacle_clearance, c);
        if (c < sc.r_safe && !rt[i].obstacle_conflict[o]) {
          rt[i].obstacle_conflict[o] = 1;
          ++mt.terms.obstacle_conflicts;
          rt[i].step_cost += w.obstacle_conflict;
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!views[i].active) continue;
      for (std::size_t j = i + 1; j < n; ++j) {
        if (!views[j].active) continue;
        const double dmin =
            min_distance_moving_points(previous[i].position, views[i].state.position,
                                       previous[j].position, views[j].state.position);
        for (const std::size_t a : {i, j}) {
          UavMetrics& mt = result.uavs[a].metrics;
          mt.min_separation = std::min(mt.min_separation, dmin);
        }
        if (dmin < sc.r_safe && !rt[i].uav_conflict[j]) {
          rt[i].uav_conflict[j] = rt[j].uav_conflict[i] = 1;
          for (const std::size_t a : {i, j}) {
            ++result.uavs[a].metrics.terms.uav_conflicts;
            rt[a].step_cost += w.uav_conflict;
          }
        }
        const double d0 = (previous[i].position - previous[j].position).squaredNorm();
        const double d1 = (views[i].state.position - views[j].state.position).squaredNorm();
        const double integral =
            0.5 * h * (1.0 / (d0 + w.proximity_eps) + 1.0 / (d1 + w.proximity_eps));
        for (const auto& [a, b] : {std::pair{i, j}, std::pair{j, i}}) {
          const double weight = rt[a].weights[b];
          if (weight <= 0.0) continue;
          result.uavs[a].metrics.terms.proximity += weight * integral;
          rt[a].step_cost += w.proximity * weight * integral;
        }
      }
    }

    // 5. Leg ends.
    for (std::size_t i = 0; i < n; ++i) {
      UavView& u = views[i];
      if (!u.active || std::abs(u.goal.time - t1) > kTimeTol) continue;
      UavMetrics& mt = result.uavs[i].metrics;
      mt.arrival_position_error =
          std::max(mt.arrival_position_error, (u.state.position - u.goal.position).norm());
      mt.arrival_velocity_error =
          std::max(mt.arrival_velocity_error, (u.state.velocity - u.goal.velocity).norm());
      policy.observe(i, rt[i].step_cost, true);
      rt[i].step_cost = 0.0;
      rt[i].has_decided = false;
      if (++u.leg >= sc.uavs[i].waypoints.size()) {
        u.active = false;
      } else {
        u.goal = sc.uavs[i].waypoints[u.leg];
        u.leg_start_time = t1;
        rt[i].needs_decision = true;
        rt[i].plan_fresh = false;
      }
    }
  }

  // Totals.
  PlanMetrics& pm = result.metrics;
  double decision_time_sum = 0.0;
  int conflict_pair_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    UavMetrics& mt = result.uavs[i].metrics;
    mt.length = mt.terms.length;
    mt.speed_max = mt.terms.speed_max;
    mt.cost = mt.terms.total(w);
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
    for (const DecisionRecord& d : result.uavs[i].decisions) {
      decision_time_sum += d.decision_time_s;
      pm.fallbacks += d.fallback_axes;
      pm.infeasible_decisions += d.feasible ? 0 : 1;
      ++pm.decisions;
    }
  }
  pm.uav_conflicts = conflict_pair_sum / 2;
  pm.decision_time_mean_s = pm.decisions > 0 ? decision_time_sum / pm.decisions : 0.0;
  return result;
}

}  // namespace tau4d
