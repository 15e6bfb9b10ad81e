#include "tau4d/results/track_io.hpp"

#include "json_util.hpp"
#include "tau4d/io/config_io.hpp"

namespace tau4d {

using io::Json;

namespace {
Json metrics_json(const TrackMetrics& m) {
  return {{"tracking_error_max", m.tracking_error_max},
          {"arrival_position_error", m.arrival_position_error},
          {"arrival_time_error", m.arrival_time_error},
          {"min_separation", io::distance_or_null(m.min_separation)},
          {"min_obstacle_clearance", io::distance_or_null(m.min_obstacle_clearance)},
          {"planned_min_separation", io::distance_or_null(m.planned_min_separation)}};
}
}  // namespace

std::string track_to_json(const PlanData& plan, const TrackOptions& o, const TrackResult& r) {
  Json doc;
  doc["format"] = kTrackFormat;
  doc["scenario"] = plan.scenario;
  doc["planner"] = plan.planner;
  doc["vehicle"] = o.vehicle == Vehicle::kQuadrotor ? "quadrotor" : "fixedwing";
  doc["r_safe"] = plan.r_safe();
  Json uavs = Json::array();
  for (std::size_t i = 0; i < r.uavs.size(); ++i) {
    const TrackedUav& u = r.uavs[i];
    Json t = Json::array(), p = Json::array(), v = Json::array(), planned = Json::array();
    for (std::size_t k = 0; k < u.states.size(); ++k) {
      t.push_back(u.states[k].time);
      p.push_back(io::to_json(u.states[k].position));
      v.push_back(io::to_json(u.states[k].velocity));
      planned.push_back(io::to_json(plan.uavs[i].samples[k].position));
    }
    Json m = metrics_json(u.metrics);
    m["waypoint_passage_error_max"] = u.waypoint_position_error_max;
    uavs.push_back({{"id", u.id},
                    {"t", t},
                    {"position", p},
                    {"velocity", v},
                    {"planned_position", planned},
                    {"metrics", m}});
  }
  doc["uavs"] = std::move(uavs);
  doc["metrics"] = metrics_json(r.metrics);
  Json vehicle;
  if (o.vehicle == Vehicle::kQuadrotor) {
    const QuadrotorParams& q = o.quadrotor.params;
    vehicle = {{"mass", q.mass},
               {"inertia", io::to_json(q.inertia)},
               {"arm_length", q.arm_length},
               {"motor_time_constant", q.motor_time_constant},
               {"rotor_thrust_max", q.rotor_thrust_max},
               {"integration_rate", o.quadrotor.integration_rate},
               {"control_rate", o.quadrotor.control_rate},
               {"wind_gust_std", o.quadrotor.wind_gust_std},
               {"position_noise_std", o.quadrotor.position_noise_std},
               {"max_rotor_thrust_used", r.quadrotor_max_rotor_thrust},
               {"max_tilt_rad", r.quadrotor_max_tilt}};
  } else {
    const FixedWingParams& f = o.fixedwing.params;
    vehicle = {{"airspeed_min", f.airspeed_min},
               {"airspeed_max", f.airspeed_max},
               {"bank_max", f.bank_max},
               {"load_factor_max", f.load_factor_max},
               {"integration_rate", o.fixedwing.integration_rate},
               {"flown_airspeed_min", r.fixedwing_airspeed_min},
               {"flown_airspeed_max", r.fixedwing_airspeed_max},
               {"flown_load_factor_max", r.fixedwing_load_factor_max},
               {"flown_bank_max_rad", r.fixedwing_bank_max}};
  }
  doc["vehicle_model"] = std::move(vehicle);
  doc["seed"] = o.seed;
  doc["real_time_factor"] = r.real_time_factor;
  const Json config = {{"vehicle", doc["vehicle"]},
                       {"seed", o.seed},
                       {"wind_gust_std", o.quadrotor.wind_gust_std},
                       {"position_noise_std", o.quadrotor.position_noise_std},
                       {"velocity_noise_std", o.quadrotor.velocity_noise_std}};
  doc["provenance"] = Json::parse(provenance_to_json(config.dump()));
  io::require_measured(doc, "the track");
  return doc.dump(1) + "\n";
}

}  // namespace tau4d
