#include "tau4d/problem/scenario.hpp"

#include <algorithm>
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

/// Two UAVs prescribed at the same instant closer than r_safe (starts or waypoints) ask for the
/// impossible: reported on the later-listed one.
template <class Bad>
void check_simultaneous_points(const Scenario& sc, Bad&& bad) {
  struct Point {
    double time;
    Vec3 position;
    std::size_t uav;
    std::string path;
  };
  std::vector<Point> points;
  for (std::size_t u = 0; u < sc.uavs.size(); ++u) {
    const std::string p = "uavs[" + std::to_string(u) + "]";
    points.push_back({sc.uavs[u].start.time, sc.uavs[u].start.position, u, p + ".start.position"});
    for (std::size_t w = 0; w < sc.uavs[u].waypoints.size(); ++w) {
      const Waypoint& wp = sc.uavs[u].waypoints[w];
      points.push_back(
          {wp.time, wp.position, u, p + ".waypoints[" + std::to_string(w) + "].position"});
    }
  }
  for (const Point& pt : points) {
    if (!std::isfinite(pt.time) || !finite(pt.position)) return;  // reported elsewhere
  }
  std::stable_sort(points.begin(), points.end(),
                   [](const Point& a, const Point& b) { return a.time < b.time; });
  for (std::size_t a = 0; a < points.size();) {
    std::size_t b = a;
    while (b < points.size() &&
           points[b].time - points[a].time <= 1e-9 * std::max(1.0, std::abs(points[a].time)))
      ++b;
    for (std::size_t i = a; i < b; ++i) {
      for (std::size_t j = i + 1; j < b; ++j) {
        if (points[i].uav == points[j].uav) continue;
        const double d = (points[i].position - points[j].position).norm();
        if (d < sc.r_safe) {
          const Point& later = points[i].uav > points[j].uav ? points[i] : points[j];
          const Point& earlier = points[i].uav > points[j].uav ? points[j] : points[i];
          bad(later.path, "lies " + fmt_num(d) + " m from " + earlier.path +
                              " at the same time, closer than r_safe (" + fmt_num(sc.r_safe) + ")");
          return;
        }
      }
    }
    a = b;
  }
}

/// The checks of validate(), in the order it reports them: the limits and the space, the
/// obstacles, then each UAV's id, start and waypoints.
class ScenarioChecker {
 public:
  explicit ScenarioChecker(const Scenario& sc) : sc_(sc) {}

  void bad(std::string path, std::string msg) { out_.push_back({std::move(path), std::move(msg)}); }

  void limits() {
    bounded("space.min", sc_.space.min, kMaxLength);
    bounded("space.max", sc_.space.max, kMaxLength);
    for (int i = 0; i < 3; ++i) {
      if (!(sc_.space.max[i] > sc_.space.min[i])) {
        bad("space.max[" + std::to_string(i) + "]",
            "must be greater than space.min[" + std::to_string(i) + "]");
      }
    }
    positive("v_max", sc_.v_max, kMaxSpeed);
    positive("r_safe", sc_.r_safe);
    positive("r_avoid", sc_.r_avoid);
    positive("r_comm", sc_.r_comm);
    if (std::isfinite(sc_.r_avoid) && std::isfinite(sc_.r_safe) && sc_.r_avoid <= sc_.r_safe)
      bad("r_avoid", "must be greater than r_safe (" + fmt_num(sc_.r_safe) + ")");
    if (sc_.a_max) positive("a_max", *sc_.a_max, kMaxAcceleration);
    if (sc_.j_max) positive("j_max", *sc_.j_max, kMaxJerk);
    if (sc_.v_min) {
      positive("v_min", *sc_.v_min);
      if (std::isfinite(*sc_.v_min) && std::isfinite(sc_.v_max) && *sc_.v_min >= sc_.v_max)
        bad("v_min", "must be below v_max (" + fmt_num(sc_.v_max) + ")");
    }
  }

  void obstacles() {
    for (std::size_t o = 0; o < sc_.obstacles.size(); ++o) {
      const std::string p = "obstacles[" + std::to_string(o) + "]";
      bounded(p + ".center", sc_.obstacles[o].center, kMaxLength);
      positive(p + ".radius", sc_.obstacles[o].radius);
    }
  }

  void uav(std::size_t u) {
    const UavSpec& uav = sc_.uavs[u];
    const std::string p = "uavs[" + std::to_string(u) + "]";
    if (uav.id.empty())
      bad(p + ".id", "must not be empty");
    else if (!ids_.insert(uav.id).second)
      bad(p + ".id", "duplicate id '" + uav.id + "'");
    time(p + ".start.time", uav.start.time);
    velocity(p + ".start.velocity", uav.start.velocity);
    point(p + ".start", uav.start.position);
    if (uav.waypoints.empty()) bad(p + ".waypoints", "must list at least one waypoint");
    double previous = uav.start.time;
    std::string previous_name = "start.time";
    for (std::size_t w = 0; w < uav.waypoints.size(); ++w) {
      const Waypoint& wp = uav.waypoints[w];
      const std::string q = p + ".waypoints[" + std::to_string(w) + "]";
      time(q + ".time", wp.time);
      if (std::isfinite(wp.time) && std::isfinite(previous) &&
          !(wp.time >= previous + kMinLegDuration)) {
        bad(q + ".time", "must be at least " + fmt_num(kMinLegDuration) + " s after " +
                             previous_name + " (" + fmt_num(previous) + ")");
      }
      velocity(q + ".velocity", wp.velocity);
      point(q, wp.position);
      previous = wp.time;
      previous_name = "waypoints[" + std::to_string(w) + "].time";
    }
  }

  std::vector<ScenarioProblem> take() { return std::move(out_); }

 private:
  void positive(const std::string& path, double v, double max = kMaxLength) {
    if (!std::isfinite(v))
      bad(path, "must be a finite number");
    else if (v <= 0.0)
      bad(path, "must be greater than 0");
    else if (v > max)
      bad(path, "must be at most " + fmt_num(max));
  }
  void bounded(const std::string& path, const Vec3& v, double max) {
    if (!finite(v))
      bad(path, "must be finite");
    else if (v.cwiseAbs().maxCoeff() > max)
      bad(path, "every coordinate must lie within ±" + fmt_num(max));
  }
  void velocity(const std::string& path, const Vec3& v) {
    if (!finite(v))
      bad(path, "must be finite");
    else if (std::isfinite(sc_.v_max) && v.norm() > sc_.v_max * (1 + 1e-9))
      bad(path, "speed " + fmt_num(v.norm()) + " exceeds v_max (" + fmt_num(sc_.v_max) + ")");
  }
  void time(const std::string& path, double t) {
    if (!std::isfinite(t))
      bad(path, "must be a finite number");
    else if (std::abs(t) > kMaxTime)
      bad(path, "must lie within ±" + fmt_num(kMaxTime) + " s");
  }
  void point(const std::string& path, const Vec3& pos) {
    if (!finite(pos)) {
      bad(path + ".position", "must be finite");
      return;
    }
    if (!sc_.space.contains(pos)) bad(path + ".position", "lies outside space");
    for (std::size_t o = 0; o < sc_.obstacles.size(); ++o) {
      if (!(sc_.obstacles[o].radius > 0.0)) continue;
      const double c = clearance(pos, sc_.obstacles[o]);
      if (c < 0.0)
        bad(path + ".position", "lies inside obstacles[" + std::to_string(o) + "]");
      else if (c < sc_.r_safe)
        bad(path + ".position", "lies within r_safe of obstacles[" + std::to_string(o) + "]");
    }
  }

  const Scenario& sc_;
  std::vector<ScenarioProblem> out_;
  std::set<std::string> ids_;
};

}  // namespace

std::vector<ScenarioProblem> validate(const Scenario& sc) {
  ScenarioChecker check(sc);
  check.limits();
  check.obstacles();
  if (sc.uavs.empty()) check.bad("uavs", "must list at least one UAV");
  for (std::size_t u = 0; u < sc.uavs.size(); ++u) check.uav(u);
  check_simultaneous_points(
      sc, [&](std::string path, std::string msg) { check.bad(std::move(path), std::move(msg)); });
  return check.take();
}

}  // namespace tau4d
