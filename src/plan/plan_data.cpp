#include "tau4d/plan/plan_data.hpp"

#include <limits>
#include <unordered_map>

namespace tau4d {

namespace {

/// The plan carries the waypoints it flew; with a stated goal assignment the scenario it came
/// from had them on the other UAV of each pair. Undone only where the assignment is a
/// permutation of the plan's UAVs; otherwise left as it is, for check_plan() to reject.
void unassign(const PlanData& plan, Scenario& sc) {
  if (plan.assignment.empty()) return;
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) index.emplace(sc.uavs[i].id, i);
  std::vector<std::pair<std::size_t, std::size_t>> moves;
  std::vector<char> from(sc.uavs.size(), 0), to(sc.uavs.size(), 0);
  for (const auto& [uav, waypoint_set] : plan.assignment) {
    const auto a = index.find(uav);
    if (a == index.end() || waypoint_set < 0 ||
        static_cast<std::size_t>(waypoint_set) >= sc.uavs.size())
      return;
    const auto b = static_cast<std::size_t>(waypoint_set);
    if (from[a->second]++ || to[b]++) return;
    moves.emplace_back(a->second, b);
  }
  std::vector<std::vector<Waypoint>> flown(sc.uavs.size());
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) flown[i] = sc.uavs[i].waypoints;
  for (const auto& [a, b] : moves) sc.uavs[b].waypoints = flown[a];
}

}  // namespace

Scenario embedded_scenario(const PlanData& plan) {
  constexpr double kHuge = std::numeric_limits<double>::max();
  Scenario sc;
  sc.name = plan.scenario;
  sc.r_safe = plan.r_safe();
  sc.v_max = plan.limits.v_max.value_or(1e6);
  sc.a_max = plan.limits.a_max;
  sc.v_min = plan.limits.v_min;
  sc.j_max = plan.limits.j_max;
  if (plan.limits.space) {
    sc.space = *plan.limits.space;
  } else {  // no stated space: the box around everything the plan holds, so no point lies outside
    sc.space = {Vec3::Constant(kHuge), Vec3::Constant(-kHuge)};
    auto grow = [&](const Vec3& p) {
      if (!p.allFinite()) return;
      sc.space.min = sc.space.min.cwiseMin(p - Vec3::Ones());
      sc.space.max = sc.space.max.cwiseMax(p + Vec3::Ones());
    };
    for (const PlannedUav& u : plan.uavs) {
      for (const KinematicState& s : u.samples) grow(s.position);
      for (const Waypoint& w : u.waypoints) grow(w.position);
      if (u.start) grow(u.start->position);
    }
    if (!(sc.space.max.array() > sc.space.min.array()).all()) sc.space = Box{};
  }
  sc.r_avoid = sc.r_comm = 2.0 * sc.r_safe + 1.0;
  sc.obstacles = plan.obstacles;
  for (const PlannedUav& u : plan.uavs) {
    UavSpec spec;
    spec.id = u.id;
    if (u.start)
      spec.start = *u.start;
    else if (!u.samples.empty())
      spec.start = u.samples.front();
    spec.waypoints = u.waypoints;
    sc.uavs.push_back(std::move(spec));
  }
  unassign(plan, sc);
  return sc;
}

}  // namespace tau4d
