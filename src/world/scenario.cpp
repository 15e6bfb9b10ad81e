#include "tau4d/world/scenario.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

namespace tau4d {
namespace {

std::string fmt_num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

bool finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

std::vector<ScenarioProblem> validate(const Scenario& sc) {
  std::vector<ScenarioProblem> out;
  auto bad = [&](std::string path, std::string msg) { out.push_back({std::move(path), std::move(msg)}); };
  auto positive = [&](const char* path, double v) {
    if (!std::isfinite(v)) bad(path, "must be a finite number");
    else if (v <= 0.0) bad(path, "must be greater than 0");
  };

  if (!finite(sc.space.min)) bad("space.min", "must be finite");
  if (!finite(sc.space.max)) bad("space.max", "must be finite");
  for (int i = 0; i < 3; ++i) {
    if (!(sc.space.max[i] > sc.space.min[i])) {
      bad("space.max[" + std::to_string(i) + "]", "must be greater than space.min[" +
                                                      std::to_string(i) + "]");
    }
  }
  positive("v_max", sc.v_max);
  positive("r_safe", sc.r_safe);
  positive("r_avoid", sc.r_avoid);
  positive("r_comm", sc.r_comm);
  if (std::isfinite(sc.r_avoid) && std::isfinite(sc.r_safe) && sc.r_avoid <= sc.r_safe) {
    bad("r_avoid", "must be greater than r_safe (" + fmt_num(sc.r_safe) + ")");
  }
  if (sc.a_max) positive("a_max", *sc.a_max);
  if (sc.v_min) {
    positive("v_min", *sc.v_min);
    if (std::isfinite(*sc.v_min) && std::isfinite(sc.v_max) && *sc.v_min >= sc.v_max) {
      bad("v_min", "must be below v_max (" + fmt_num(sc.v_max) + ")");
    }
  }

  for (std::size_t o = 0; o < sc.obstacles.size(); ++o) {
    const std::string p = "obstacles[" + std::to_string(o) + "]";
    if (!finite(sc.obstacles[o].center)) bad(p + ".center", "must be finite");
    positive((p + ".radius").c_str(), sc.obstacles[o].radius);
  }

  if (sc.uavs.empty()) bad("uavs", "must list at least one UAV");
  std::set<std::string> ids;
  auto check_point = [&](const std::string& path, const Vec3& pos) {
    if (!finite(pos)) {
      bad(path + ".position", "must be finite");
      return;
    }
    if (!sc.space.contains(pos)) bad(path + ".position", "lies outside space");
    for (std::size_t o = 0; o < sc.obstacles.size(); ++o) {
      if (sc.obstacles[o].radius > 0.0 && clearance(pos, sc.obstacles[o]) < 0.0) {
        bad(path + ".position", "lies inside obstacles[" + std::to_string(o) + "]");
      }
    }
  };
  for (std::size_t u = 0; u < sc.uavs.size(); ++u) {
    const UavSpec& uav = sc.uavs[u];
    const std::string p = "uavs[" + std::to_string(u) + "]";
    if (uav.id.empty()) bad(p + ".id", "must not be empty");
    else if (!ids.insert(uav.id).second) bad(p + ".id", "duplicate id '" + uav.id + "'");
    if (!std::isfinite(uav.start.time)) bad(p + ".start.time", "must be a finite number");
    if (!finite(uav.start.velocity)) bad(p + ".start.velocity", "must be finite");
    check_point(p + ".start", uav.start.position);
    if (uav.waypoints.empty()) bad(p + ".waypoints", "must list at least one waypoint");
    double previous = uav.start.time;
    std::string previous_name = "start.time";
    for (std::size_t w = 0; w < uav.waypoints.size(); ++w) {
      const Waypoint& wp = uav.waypoints[w];
      const std::string q = p + ".waypoints[" + std::to_string(w) + "]";
      if (!std::isfinite(wp.time)) {
        bad(q + ".time", "must be a finite number");
      } else if (std::isfinite(previous) && !(wp.time > previous)) {
        bad(q + ".time", "must be greater than " + previous_name + " (" + fmt_num(previous) + ")");
      }
      if (!finite(wp.velocity)) bad(q + ".velocity", "must be finite");
      check_point(q, wp.position);
      previous = wp.time;
      previous_name = "waypoints[" + std::to_string(w) + "].time";
    }
  }
  return out;
}

}  // namespace tau4d
