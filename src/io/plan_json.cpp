#include "json_util.hpp"
#include "tau4d/io/plan_io.hpp"

namespace tau4d {

using io::Json;

namespace {
/// Continuous minima are +huge when there was nothing to measure against: written as null.
Json distance_or_null(double d) { return d >= 1e299 ? Json(nullptr) : Json(d); }
}  // namespace

std::string plan_to_json(const Scenario& sc, std::string_view planner, const SimulationConfig& cfg,
                         const SimulationResult& result) {
  Json doc;
  doc["format"] = kPlanFormat;
  doc["scenario"] = sc.name;
  doc["planner"] = planner;
  doc["sample_dt"] = cfg.sample_dt;
  Json uavs = Json::array();
  for (const UavResult& u : result.uavs) {
    Json t = Json::array(), p = Json::array(), v = Json::array(), a = Json::array();
    for (const KinematicState& s : u.samples) {
      t.push_back(s.time);
      p.push_back(io::to_json(s.position));
      v.push_back(io::to_json(s.velocity));
      a.push_back(io::to_json(s.acceleration));
    }
    Json decisions = Json::array();
    for (const DecisionRecord& d : u.decisions) {
      Json rec = {{"time", d.time}, {"k", io::to_json(d.k)}, {"group_size", d.group_size},
                  {"decision_time_s", d.decision_time_s}};
      if (d.evaluations > 0) {
        rec["evaluations"] = d.evaluations;
        rec["constraint_violation"] = d.constraint_violation;
        rec["feasible"] = d.feasible;
        rec["stop_reason"] = d.stop_reason;
      }
      decisions.push_back(std::move(rec));
    }
    const UavMetrics& m = u.metrics;
    Json metrics = {{"cost", m.cost},
                    {"length", m.length},
                    {"speed_max", m.speed_max},
                    {"acceleration_max", m.acceleration_max},
                    {"min_separation", distance_or_null(m.min_separation)},
                    {"min_obstacle_clearance", distance_or_null(m.min_obstacle_clearance)},
                    {"arrival_position_error", m.arrival_position_error},
                    {"arrival_velocity_error", m.arrival_velocity_error},
                    {"cost_terms", {{"length", m.terms.length}, {"speed_max", m.terms.speed_max},
                                    {"proximity", m.terms.proximity},
                                    {"uav_conflicts", m.terms.uav_conflicts},
                                    {"obstacle_conflicts", m.terms.obstacle_conflicts}}}};
    uavs.push_back({{"id", u.id}, {"t", t}, {"position", p}, {"velocity", v}, {"acceleration", a},
                    {"decisions", decisions}, {"metrics", metrics}});
  }
  doc["uavs"] = uavs;
  const PlanMetrics& pm = result.metrics;
  doc["metrics"] = {{"cost_mean", pm.cost_mean},
                    {"min_separation", distance_or_null(pm.min_separation)},
                    {"min_obstacle_clearance", distance_or_null(pm.min_obstacle_clearance)},
                    {"uav_conflicts", pm.uav_conflicts},
                    {"obstacle_conflicts", pm.obstacle_conflicts},
                    {"speed_limit_exceeded", pm.speed_limit_exceeded},
                    {"arrival_position_error_max", pm.arrival_position_error_max},
                    {"arrival_velocity_error_max", pm.arrival_velocity_error_max},
                    {"decision_time_mean_s", pm.decision_time_mean_s},
                    {"decisions", pm.decisions},
                    {"fallbacks", pm.fallbacks},
                    {"infeasible_decisions", pm.infeasible_decisions}};
  doc["config"] = {{"decision_interval", cfg.decision_interval},
                   {"sample_dt", cfg.sample_dt},
                   {"integration_substeps", cfg.integration_substeps},
                   {"repulsion", cfg.repulsion == RepulsionMode::kAcceleration ? "acceleration" : "feature"},
                   {"apf", {{"zeta", cfg.apf.zeta}, {"epsilon", cfg.apf.epsilon}}},
                   {"cost", {{"w_length", cfg.cost.length}, {"w_speed", cfg.cost.speed},
                             {"w_proximity", cfg.cost.proximity}, {"eps_proximity", cfg.cost.proximity_eps},
                             {"w_uav_conflict", cfg.cost.uav_conflict},
                             {"w_obstacle_conflict", cfg.cost.obstacle_conflict}}}};
  return doc.dump(1) + "\n";
}

}  // namespace tau4d
