#include <fmt/core.h>

#include <algorithm>

#include "json_util.hpp"
#include "tau4d/io/files.hpp"
#include "tau4d/io/plan_io.hpp"

namespace tau4d {

using io::Json;


std::string plan_to_json(const Scenario& sc, std::string_view planner, const SimulationConfig& cfg,
                         const SimulationResult& result) {
  Json doc;
  doc["format"] = kPlanFormat;
  doc["scenario"] = sc.name;
  doc["planner"] = planner;
  doc["sample_dt"] = cfg.sample_dt;
  // The scenario facts a checker needs, so that `track` and `verify` can work from the plan alone.
  doc["r_safe"] = sc.r_safe;
  doc["v_max"] = sc.v_max;
  if (sc.a_max) doc["a_max"] = *sc.a_max;
  if (sc.v_min) doc["v_min"] = *sc.v_min;
  Json obstacles = Json::array();
  for (const Sphere& o : sc.obstacles) obstacles.push_back({{"center", io::to_json(o.center)}, {"radius", o.radius}});
  doc["obstacles"] = std::move(obstacles);
  Json uavs = Json::array();
  for (std::size_t ui = 0; ui < result.uavs.size(); ++ui) {
    const UavResult& u = result.uavs[ui];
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
                    {"min_separation", io::distance_or_null(m.min_separation)},
                    {"min_obstacle_clearance", io::distance_or_null(m.min_obstacle_clearance)},
                    {"arrival_position_error", m.arrival_position_error},
                    {"arrival_velocity_error", m.arrival_velocity_error},
                    {"cost_terms", {{"length", m.terms.length}, {"speed_max", m.terms.speed_max},
                                    {"proximity", m.terms.proximity},
                                    {"uav_conflicts", m.terms.uav_conflicts},
                                    {"obstacle_conflicts", m.terms.obstacle_conflicts}}}};
    Json waypoints = Json::array();
    for (const Waypoint& w : sc.uavs[ui].waypoints) {
      waypoints.push_back({{"time", w.time}, {"position", io::to_json(w.position)}, {"velocity", io::to_json(w.velocity)}});
    }
    uavs.push_back({{"id", u.id}, {"t", t}, {"position", p}, {"velocity", v}, {"acceleration", a},
                    {"waypoints", waypoints}, {"decisions", decisions}, {"metrics", metrics}});
  }
  doc["uavs"] = uavs;
  const PlanMetrics& pm = result.metrics;
  doc["metrics"] = {{"cost_mean", pm.cost_mean},
                    {"min_separation", io::distance_or_null(pm.min_separation)},
                    {"min_obstacle_clearance", io::distance_or_null(pm.min_obstacle_clearance)},
                    {"uav_conflicts", pm.uav_conflicts},
                    {"obstacle_conflicts", pm.obstacle_conflicts},
                    {"speed_limit_exceeded", pm.speed_limit_exceeded},
                    {"arrival_position_error_max", pm.arrival_position_error_max},
                    {"arrival_velocity_error_max", pm.arrival_velocity_error_max},
                    {"acceleration_max", pm.acceleration_max},
                    {"accel_limit_exceeded", pm.accel_limit_exceeded},
                    {"speed_min", io::distance_or_null(pm.speed_min)},
                    {"speed_floor_violated", pm.speed_floor_violated},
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

namespace tau4d {

PlanData parse_plan(std::string_view text, const std::string& file) {
  const Json doc = io::parse_json(text, file);
  const io::Node root(doc, "", file);
  if (!root.value().is_object()) root.fail("must be an object");
  const io::Node format = root.child("format");
  if (format.string() != kPlanFormat) format.fail("must be \"" + std::string(kPlanFormat) + "\"");
  PlanData plan;
  if (root.has("scenario")) plan.scenario = root.child("scenario").string();
  if (root.has("planner")) plan.planner = root.child("planner").string();
  if (root.has("sample_dt")) plan.sample_dt = root.child("sample_dt").number();
  if (root.has("r_safe")) plan.r_safe = root.child("r_safe").number();
  if (root.has("obstacles")) {
    const io::Node obs = root.child("obstacles");
    obs.expect_array();
    for (std::size_t i = 0; i < obs.size(); ++i) {
      plan.obstacles.push_back({obs.at(i).child("center").vec3(), obs.at(i).child("radius").number()});
    }
  }
  const io::Node uavs = root.child("uavs");
  uavs.expect_array();
  if (uavs.size() == 0) uavs.fail("must list at least one UAV");
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const io::Node u = uavs.at(i);
    PlannedUav pu;
    pu.id = u.child("id").string();
    const io::Node t = u.child("t"), p = u.child("position"), v = u.child("velocity");
    t.expect_array();
    p.expect_array();
    v.expect_array();
    if (t.size() < 2) t.fail("must hold at least 2 samples");
    if (p.size() != t.size()) p.fail("must have as many entries as t (" + std::to_string(t.size()) + ")");
    if (v.size() != t.size()) v.fail("must have as many entries as t (" + std::to_string(t.size()) + ")");
    const bool has_a = u.has("acceleration");
    if (has_a) {
      const io::Node a = u.child("acceleration");
      a.expect_array();
      if (a.size() != t.size()) a.fail("must have as many entries as t (" + std::to_string(t.size()) + ")");
    }
    for (std::size_t k = 0; k < t.size(); ++k) {
      KinematicState s;
      s.time = t.at(k).number();
      if (k > 0 && !(s.time > pu.samples.back().time)) t.at(k).fail("sample times must increase");
      s.position = p.at(k).vec3();
      s.velocity = v.at(k).vec3();
      if (has_a) s.acceleration = u.child("acceleration").at(k).vec3();
      pu.samples.push_back(s);
    }
    if (u.has("waypoints")) {
      const io::Node w = u.child("waypoints");
      w.expect_array();
      for (std::size_t k = 0; k < w.size(); ++k) {
        pu.waypoints.push_back({w.at(k).child("time").number(), w.at(k).child("position").vec3(), w.at(k).child("velocity").vec3()});
      }
    }
    plan.uavs.push_back(std::move(pu));
  }
  return plan;
}

std::string plan_to_csv(const SimulationResult& result) {
  struct Row {
    double t;
    std::size_t uav, k;
  };
  std::vector<Row> rows;
  for (std::size_t i = 0; i < result.uavs.size(); ++i) {
    for (std::size_t k = 0; k < result.uavs[i].samples.size(); ++k) rows.push_back({result.uavs[i].samples[k].time, i, k});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.t < b.t; });
  std::string out = "t_s,uav,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,ax_mps2,ay_mps2,az_mps2\n";
  for (const Row& r : rows) {
    const KinematicState& s = result.uavs[r.uav].samples[r.k];
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", s.time, result.uavs[r.uav].id, s.position.x(), s.position.y(),
                       s.position.z(), s.velocity.x(), s.velocity.y(), s.velocity.z(), s.acceleration.x(),
                       s.acceleration.y(), s.acceleration.z());
  }
  return out;
}

PlanData read_plan_file(const std::string& path) { return parse_plan(read_text_file(path), path); }

PlanLimits read_plan_limits(const std::string& path) {
  const Json doc = io::parse_json(read_text_file(path), path);
  const io::Node root(doc, "", path);
  PlanLimits l;
  l.complete = root.has("r_safe") && root.has("v_max");
  if (root.has("r_safe")) l.r_safe = root.child("r_safe").number();
  if (root.has("v_max")) l.v_max = root.child("v_max").number();
  if (root.has("a_max")) l.a_max = root.child("a_max").number();
  return l;
}

}  // namespace tau4d
