#include "tau4d/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tau4d/core/spatial_grid.hpp"
#include "tau4d/core/status.hpp"
#include "tau4d/sim/simulation_stages.hpp"

namespace tau4d {

void SimulationView::neighbours(std::size_t i, double radius, std::vector<std::size_t>& out) const {
  const Vec3& p = uavs[i].state.position;
  const std::size_t first = out.size();
  if (index != nullptr) {
    index->query(p, radius * (1.0 + 1e-9) + 1e-9, out);  // then the exact test below
  } else {
    for (std::size_t j = 0; j < uavs.size(); ++j) {
      if (uavs[j].active) out.push_back(j);
    }
  }
  std::size_t kept = first;
  for (std::size_t a = first; a < out.size(); ++a) {
    const std::size_t j = out[a];
    if (j != i && uavs[j].active && (uavs[j].state.position - p).norm() <= radius) out[kept++] = j;
  }
  out.resize(kept);
}

void SimulationView::obstacles_within(std::size_t i, double radius,
                                      std::vector<std::size_t>& out) const {
  const Vec3& p = uavs[i].state.position;
  const std::vector<Sphere>& obstacles = scenario->obstacles;
  const std::size_t first = out.size();
  if (obstacle_index != nullptr) {
    obstacle_index->query(p, (radius + obstacle_radius_max) * (1.0 + 1e-9) + 1e-9, out);
  } else {
    for (std::size_t o = 0; o < obstacles.size(); ++o) out.push_back(o);
  }
  std::size_t kept = first;
  for (std::size_t a = first; a < out.size(); ++a) {
    if (clearance(p, obstacles[out[a]]) <= radius) out[kept++] = out[a];
  }
  out.resize(kept);
}

int SimulationView::group_size(std::size_t i) const {
  thread_local std::vector<std::size_t> found;
  found.clear();
  neighbours(i, scenario->r_comm, found);
  return 1 + static_cast<int>(found.size());
}

namespace {
constexpr double kTimeTol = kInstantTolerance;
}  // namespace

std::vector<GridPoint> make_grid(const Scenario& sc, const SimulationConfig& cfg) {
  double t_ref = std::numeric_limits<double>::infinity(), t_end = -t_ref;
  for (const UavSpec& u : sc.uavs) {
    t_ref = std::min(t_ref, u.start.time);
    t_end = std::max(t_end, u.waypoints.back().time);
  }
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

std::string mission_size_problem(const Scenario& sc, const SimulationConfig& cfg) {
  const MissionSize size = mission_size(sc, cfg);
  if (size.samples <= kMaxPlanSamples && size.grid_points <= kMaxPlanSamples) return {};
  char text[256];
  std::snprintf(text, sizeof text,
                "the mission needs %.3g samples at sample_dt %g s (%.3g time steps); the limit is "
                "%.3g: shorten it, split it, or raise the sample step (--sample-dt)",
                size.samples, cfg.sample_dt, size.grid_points, kMaxPlanSamples);
  return text;
}

SimulationState::SimulationState(const Scenario& sc, const SimulationConfig& cfg)
    : scenario(sc),
      config(cfg),
      views(sc.uavs.size()),
      runtime(sc.uavs.size()),
      positions(sc.uavs.size(), Vec3::Zero()),
      active(sc.uavs.size(), 0) {
  result.uavs.resize(sc.uavs.size());
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    result.uavs[i].id = sc.uavs[i].id;
    runtime[i].cost = CostAccumulator(cfg.cost);
    runtime[i].obstacle_conflict.assign(sc.obstacles.size(), 0);
  }
  for (const Sphere& s : sc.obstacles) {
    obstacle_centres.push_back(s.center);
    obstacle_radius_max = std::max(obstacle_radius_max, s.radius);
  }
  obstacle_index.build(obstacle_centres, {}, std::max(1.0, sc.r_avoid + obstacle_radius_max));
  view.scenario = &sc;
  view.config = &cfg;
  view.uavs = views;
  view.index = &fleet_index;
  view.obstacle_index = &obstacle_index;
  view.obstacle_radius_max = obstacle_radius_max;
  smooth = smooth_onsets(sc, cfg);
  onset_jerk = tau4d::onset_jerk(sc, cfg);
  std::vector<std::size_t> all(sc.uavs.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  fly_only(std::move(all));
}

void SimulationState::fly_only(std::vector<std::size_t> uavs) {
  flown = std::move(uavs);
  is_flown.assign(views.size(), 0);
  for (const std::size_t i : flown) is_flown[i] = 1;
}

SimulationResult simulate(const Scenario& sc, DecisionPolicy& policy, const SimulationConfig& cfg) {
  if (sc.uavs.empty()) return {};
  const std::vector<GridPoint> grid = make_grid(sc, cfg);
  SimulationState state(sc, cfg);
  for (UavResult& u : state.result.uavs) u.samples.reserve(grid.size());
  for (std::size_t m = 0; m < grid.size(); ++m) {
    const double t = grid[m].time;
    const bool last = m + 1 == grid.size();
    const double t1 = last ? t : grid[m + 1].time;
    state.view.time = t;
    take_off(state, t);
    index_fleet(state, t1 - t);
    if (last) break;
    enter_terminal_phases(state);
    decide(state, policy, grid[m].decision);
    advance(state, t, t1);
    account(state, t1 - t);
    end_legs(state, policy, t1);
  }
  finish(state);
  return std::move(state.result);
}

}  // namespace tau4d
