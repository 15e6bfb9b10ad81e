#include <algorithm>

#include "tau4d/core/parallel.hpp"
#include "tau4d/sim/conflicts.hpp"
#include "tau4d/sim/simulation_stages.hpp"

namespace tau4d {

namespace {

constexpr std::size_t kGrain = 64;

/// Motion terms of Eq. 13 and the sampled extrema of UAV i over the step.
void account_motion(SimulationState& st, std::size_t i, double h) {
  UavRuntime& rt = st.runtime[i];
  const KinematicState& s0 = rt.previous;
  const KinematicState& s1 = st.views[i].state;
  st.result.uavs[i].samples.push_back(s1);
  UavMetrics& mt = st.result.uavs[i].metrics;
  rt.cost.add_motion(h, s0.velocity.norm(), s1.velocity.norm());
  mt.acceleration_max =
      std::max({mt.acceleration_max, s0.acceleration.norm(), s1.acceleration.norm()});
  mt.speed_min = std::min({mt.speed_min, s0.velocity.norm(), s1.velocity.norm()});
}

/// Obstacle clearance over the step's segment and the obstacle conflicts C_o of Eq. 13.
void account_obstacles(SimulationState& st, std::size_t i) {
  UavRuntime& rt = st.runtime[i];
  UavMetrics& mt = st.result.uavs[i].metrics;
  for (const std::size_t o : rt.nearby_obstacles) {
    const double c = min_clearance_segment(rt.previous.position, st.views[i].state.position,
                                           st.scenario.obstacles[o]);
    mt.min_obstacle_clearance = std::min(mt.min_obstacle_clearance, c);
    if (c < st.scenario.r_safe && !rt.obstacle_conflict[o]) {
      rt.obstacle_conflict[o] = 1;
      rt.cost.add_obstacle_conflict();
    }
  }
}

/// The UAVs whose pair terms UAV i accounts this step: its nearby UAVs and its communication
/// neighbours, ascending, each once.
void pair_partners(const UavRuntime& rt, std::vector<std::size_t>& out) {
  out.clear();
  auto w = rt.weights.begin();
  for (const std::size_t j : rt.nearby) {
    for (; w != rt.weights.end() && w->first < j; ++w) out.push_back(w->first);
    if (w != rt.weights.end() && w->first == j) ++w;
    out.push_back(j);
  }
  for (; w != rt.weights.end(); ++w) out.push_back(w->first);
}

/// Continuous-time separation, the UAV conflicts C_u and the proximity term of Eq. 13 for UAV i
/// against each partner (the same test runs from both sides of a pair with the same numbers).
void account_pairs(SimulationState& st, std::size_t i, double h) {
  thread_local std::vector<std::size_t> partners;
  UavRuntime& rt = st.runtime[i];
  pair_partners(rt, partners);
  UavMetrics& mt = st.result.uavs[i].metrics;
  const Scenario& sc = st.scenario;
  const Vec3& a0 = rt.previous.position;
  const Vec3& a1 = st.views[i].state.position;
  auto weight = rt.weights.begin();
  for (const std::size_t j : partners) {
    for (; weight != rt.weights.end() && weight->first < j; ++weight) {
    }
    if (!st.views[j].active) continue;
    const Vec3& b0 = st.runtime[j].previous.position;
    const Vec3& b1 = st.views[j].state.position;
    const double dmin = min_distance_moving_points(a0, a1, b0, b1);
    mt.min_separation = std::min(mt.min_separation, dmin);
    if (dmin < sc.r_safe) {
      auto at = std::lower_bound(rt.conflict_partners.begin(), rt.conflict_partners.end(), j);
      if (at == rt.conflict_partners.end() || *at != j) {
        rt.conflict_partners.insert(at, static_cast<std::uint32_t>(j));
        rt.cost.add_uav_conflict();
      }
    }
    if (weight != rt.weights.end() && weight->first == j) {
      rt.cost.add_proximity(weight->second,
                            proximity_step(h, (a0 - b0).squaredNorm(), (a1 - b1).squaredNorm(),
                                           st.config.cost.proximity_eps));
    }
  }
}

}  // namespace

void account(SimulationState& st, double h) {
  parallel_for(st.flown.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const std::size_t i = st.flown[f];
      if (!st.views[i].active) continue;
      account_motion(st, i, h);
      account_obstacles(st, i);
      account_pairs(st, i, h);
    }
  });
}

}  // namespace tau4d
