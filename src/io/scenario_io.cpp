#include "tau4d/io/scenario_io.hpp"

#include <filesystem>

#include "json_util.hpp"
#include "tau4d/io/files.hpp"

namespace tau4d {

using io::Json;
using io::Node;

namespace {

KinematicState read_start(const Node& n) {
  n.expect_object({"time", "position", "velocity"});
  KinematicState s;
  s.time = n.child("time").number();
  s.position = n.child("position").vec3();
  s.velocity = n.child("velocity").vec3();
  return s;
}

Waypoint read_waypoint(const Node& n) {
  n.expect_object({"time", "position", "velocity"});
  return {n.child("time").number(), n.child("position").vec3(), n.child("velocity").vec3()};
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::string& file) {
  const Json doc = io::parse_json(text, file);
  const Node root(doc, "", file);
  root.expect_object({"format", "name", "space", "v_max", "r_safe", "r_avoid", "r_comm", "a_max",
                      "v_min", "j_max", "obstacles", "uavs"});
  const Node format = root.child("format");
  if (format.string() != kScenarioFormat) {
    format.fail("must be \"" + std::string(kScenarioFormat) + "\", not \"" + format.string() +
                "\"");
  }
  Scenario sc;
  sc.name =
      root.has("name") ? root.child("name").string() : std::filesystem::path(file).stem().string();
  const Node space = root.child("space");
  space.expect_object({"min", "max"});
  sc.space.min = space.child("min").vec3();
  sc.space.max = space.child("max").vec3();
  sc.v_max = root.child("v_max").number();
  sc.r_safe = root.child("r_safe").number();
  sc.r_avoid = root.child("r_avoid").number();
  sc.r_comm = root.child("r_comm").number();
  if (root.has("a_max")) sc.a_max = root.child("a_max").number();
  if (root.has("v_min")) sc.v_min = root.child("v_min").number();
  if (root.has("j_max")) sc.j_max = root.child("j_max").number();
  if (root.has("obstacles")) {
    const Node obstacles = root.child("obstacles");
    obstacles.expect_array();
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const Node o = obstacles.at(i);
      o.expect_object({"center", "radius"});
      sc.obstacles.push_back({o.child("center").vec3(), o.child("radius").number()});
    }
  }
  const Node uavs = root.child("uavs");
  uavs.expect_array();
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const Node u = uavs.at(i);
    u.expect_object({"id", "start", "waypoints"});
    UavSpec spec;
    spec.id = u.child("id").string();
    spec.start = read_start(u.child("start"));
    const Node wps = u.child("waypoints");
    wps.expect_array();
    for (std::size_t w = 0; w < wps.size(); ++w) spec.waypoints.push_back(read_waypoint(wps.at(w)));
    sc.uavs.push_back(std::move(spec));
  }
  const auto problems = validate(sc);
  if (!problems.empty()) throw InputError(file, problems.front().path, problems.front().message);
  return sc;
}

Scenario read_scenario_file(const std::string& path) {
  return parse_scenario(read_text_file(path, kMaxScenarioBytes), path);
}

std::string scenario_to_json(const Scenario& sc) {
  Json doc;
  doc["format"] = kScenarioFormat;
  doc["name"] = sc.name;
  doc["space"] = {{"min", io::to_json(sc.space.min)}, {"max", io::to_json(sc.space.max)}};
  doc["v_max"] = sc.v_max;
  doc["r_safe"] = sc.r_safe;
  doc["r_avoid"] = sc.r_avoid;
  doc["r_comm"] = sc.r_comm;
  if (sc.a_max) doc["a_max"] = *sc.a_max;
  if (sc.v_min) doc["v_min"] = *sc.v_min;
  if (sc.j_max) doc["j_max"] = *sc.j_max;
  Json obstacles = Json::array();
  for (const Sphere& s : sc.obstacles)
    obstacles.push_back({{"center", io::to_json(s.center)}, {"radius", s.radius}});
  doc["obstacles"] = obstacles;
  Json uavs = Json::array();
  for (const UavSpec& u : sc.uavs) {
    Json wps = Json::array();
    for (const Waypoint& w : u.waypoints) {
      wps.push_back({{"time", w.time},
                     {"position", io::to_json(w.position)},
                     {"velocity", io::to_json(w.velocity)}});
    }
    uavs.push_back({{"id", u.id},
                    {"start",
                     {{"time", u.start.time},
                      {"position", io::to_json(u.start.position)},
                      {"velocity", io::to_json(u.start.velocity)}}},
                    {"waypoints", wps}});
  }
  doc["uavs"] = uavs;
  return doc.dump(2) + "\n";
}

}  // namespace tau4d
