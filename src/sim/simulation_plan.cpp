#include "tau4d/sim/simulation_plan.hpp"

namespace tau4d {

PlanData plan_data(const Scenario& sc, const SimulationResult& r, const std::string& planner) {
  PlanData plan;
  plan.scenario = sc.name;
  plan.planner = planner;
  plan.obstacles = sc.obstacles;
  plan.limits = {sc.r_safe, sc.v_max, sc.a_max, sc.v_min, sc.j_max, sc.space};
  for (std::size_t i = 0; i < r.uavs.size(); ++i) {
    PlannedUav u;
    u.id = r.uavs[i].id;
    u.samples = r.uavs[i].samples;
    u.has_acceleration = true;
    u.waypoints = sc.uavs[i].waypoints;
    u.start = sc.uavs[i].start;
    plan.uavs.push_back(std::move(u));
  }
  return plan;
}

}  // namespace tau4d
