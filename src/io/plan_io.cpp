#include "tau4d/io/plan_io.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <optional>
#include <queue>

#include "config_table.hpp"
#include "fast_json.hpp"
#include "json_util.hpp"
#include "object_stream.hpp"
#include "tau4d/core/version.hpp"
#include "tau4d/io/files.hpp"

namespace tau4d {

using io::Json;

namespace {

/// Appends a number that must be finite; `where` names the field for the error.
void put_number(std::string& out, double v, const char* where) {
  if (!std::isfinite(v)) throw NonFiniteError(std::string("the plan's ") + where);
  fmt::format_to(std::back_inserter(out), "{}", v);
}

void put_vec3(std::string& out, const Vec3& v, const char* where) {
  out += '[';
  put_number(out, v.x(), where);
  out += ',';
  put_number(out, v.y(), where);
  out += ',';
  put_number(out, v.z(), where);
  out += ']';
}

/// A JSON value of the small parts of the file, checked for non-finite numbers (nlohmann would
/// write them as null).
std::string dump_checked(const Json& j, const char* where) {
  io::require_finite(j, where);
  return j.dump();
}

Json header(const Scenario& sc, const PlannerLabel& planner, const SimulationConfig& cfg,
            const PlanVerdict& verdict) {
  Json doc;
  doc["format"] = kPlanFormat;
  doc["scenario"] = sc.name;
  doc["planner"] = planner.name;
  if (!planner.mode.empty()) doc["decisions"] = planner.mode;
  doc["status"] = to_string(verdict.status);
  doc["sample_dt"] = cfg.sample_dt;
  // The scenario facts a checker needs, so that `track` and `verify` can work from the plan alone.
  doc["r_safe"] = sc.r_safe;
  doc["v_max"] = sc.v_max;
  if (sc.a_max) doc["a_max"] = *sc.a_max;
  if (sc.v_min) doc["v_min"] = *sc.v_min;
  if (sc.j_max) doc["j_max"] = *sc.j_max;
  doc["space"] = {{"min", io::to_json(sc.space.min)}, {"max", io::to_json(sc.space.max)}};
  Json obstacles = Json::array();
  for (const Sphere& o : sc.obstacles)
    obstacles.push_back({{"center", io::to_json(o.center)}, {"radius", o.radius}});
  doc["obstacles"] = std::move(obstacles);
  return doc;
}

Json uav_facts(const UavSpec& spec, const UavResult& u) {
  Json waypoints = Json::array();
  for (const Waypoint& w : spec.waypoints) {
    waypoints.push_back({{"time", w.time},
                         {"position", io::to_json(w.position)},
                         {"velocity", io::to_json(w.velocity)}});
  }
  Json decisions = Json::array();
  for (const DecisionRecord& d : u.decisions) {
    Json rec = {{"time", d.time},
                {"k", io::to_json(d.k)},
                {"group_size", d.group_size},
                {"decision_time_s", d.decision_time_s}};
    if (d.evaluations > 0) {
      rec["evaluations"] = d.evaluations;
      rec["constraint_violation"] = d.constraint_violation;
      rec["feasible"] = d.feasible;
      rec["stop_reason"] = to_string(d.stop);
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
                  {"cost_terms",
                   {{"length", m.terms.length},
                    {"speed_max", m.terms.speed_max},
                    {"proximity", m.terms.proximity},
                    {"uav_conflicts", m.terms.uav_conflicts},
                    {"obstacle_conflicts", m.terms.obstacle_conflicts}}}};
  Json start = {{"time", spec.start.time},
                {"position", io::to_json(spec.start.position)},
                {"velocity", io::to_json(spec.start.velocity)}};
  return {
      {"start", start}, {"waypoints", waypoints}, {"decisions", decisions}, {"metrics", metrics}};
}

Json plan_metrics(const PlanMetrics& pm) {
  return {{"cost_mean", pm.cost_mean},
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
}

Json config_json(const SimulationConfig& cfg) {
  return io::write_table(io::simulation_table(), cfg);
}

Json violations_json(const CheckReport& report) {
  Json list = Json::array();
  for (const Violation& v : report.violations) {
    Json j = {{"uav", v.uav},     {"time", v.time},   {"kind", to_string(v.kind)},
              {"limit", v.limit}, {"value", v.value}, {"quantity", v.quantity}};
    if (!v.other.empty()) j["other"] = v.other;
    list.push_back(std::move(j));
  }
  return list;
}

/// The priority stage's report: whether its plan is the one returned, the orders it tried, the
/// candidates it flew, the UAVs it left unsafe, and the via-points it gave.
Json priority_json(const RepairSummary& r) {
  const PrioritySummary& p = r.priority;
  Json via = Json::array();
  for (const ViaPoint& v : p.via_points)
    via.push_back({{"id", v.id},
                   {"time", v.via.time},
                   {"position", io::to_json(v.via.position)},
                   {"velocity", io::to_json(v.via.velocity)}});
  return {{"returned", r.priority_returned},
          {"passes", p.passes},
          {"candidates", p.candidates},
          {"unsafe", p.unsafe},
          {"via_points", std::move(via)}};
}

/// The repair stage's report: its rounds, the round whose plan was kept (0: the input's) and,
/// per UAV that re-decided, from when, in how many rounds and with what extra margin.
Json repair_json(const RepairSummary& r) {
  Json uavs = Json::array();
  for (const RepairedUav& u : r.uavs)
    uavs.push_back(
        {{"id", u.id}, {"from", u.from}, {"rounds", u.rounds}, {"extra_margin", u.extra_margin}});
  Json out = {{"rounds", r.rounds}, {"returned", r.returned}, {"uavs", std::move(uavs)}};
  if (r.priority_ran) out["priority"] = priority_json(r);
  return out;
}

/// Streams the plan into `sink` in pieces of about a megabyte.
template <class Sink>
void emit_plan(Sink&& sink, const Scenario& sc, const PlannerLabel& planner,
               const SimulationConfig& cfg, const SimulationResult& result,
               const PlanVerdict& verdict, const GoalAssignment& assignment) {
  Json head = header(sc, planner, cfg, verdict);
  head["provenance"] = io::provenance_json(io::run_config_json(cfg, planner.maql, planner.drho));
  if (!assignment.empty()) {
    Json map = Json::object();
    for (const auto& [uav, waypoint_set] : assignment) map[uav] = waypoint_set;
    head["assignment"] = std::move(map);
  }
  if (planner.repair != nullptr) head["repair"] = repair_json(*planner.repair);
  std::string out = dump_checked(head, "header");
  out.pop_back();  // reopen the object
  out += ",\n\"uavs\":[";
  for (std::size_t ui = 0; ui < result.uavs.size(); ++ui) {
    const UavResult& u = result.uavs[ui];
    out += ui == 0 ? "\n{\"id\":" : ",\n{\"id\":";
    out += Json(u.id).dump();
    const std::pair<const char*, int> fields[] = {
        {"t", 0}, {"position", 1}, {"velocity", 2}, {"acceleration", 3}};
    for (const auto& [name, which] : fields) {
      fmt::format_to(std::back_inserter(out), ",\n \"{}\":[", name);
      for (std::size_t k = 0; k < u.samples.size(); ++k) {
        if (k > 0) out += ',';
        const KinematicState& s = u.samples[k];
        if (which == 0)
          put_number(out, s.time, "sample times");
        else if (which == 1)
          put_vec3(out, s.position, "positions");
        else if (which == 2)
          put_vec3(out, s.velocity, "velocities");
        else
          put_vec3(out, s.acceleration, "accelerations");
        if (out.size() > (1u << 20)) {
          sink(out);
          out.clear();
        }
      }
      out += ']';
    }
    std::string facts = dump_checked(uav_facts(sc.uavs[ui], u), "per-UAV metrics");
    facts.front() = ',';
    out += "\n ";
    out += facts;
  }
  out += "\n],\n\"metrics\":" + dump_checked(plan_metrics(result.metrics), "metrics");
  out += ",\n\"config\":" + dump_checked(config_json(cfg), "config");
  out += ",\n\"violations\":" + dump_checked(violations_json(verdict.check), "violations");
  out += ",\n\"warnings\":" + Json(verdict.warnings).dump() + "\n}\n";
  sink(out);
}

}  // namespace

std::string plan_to_json(const Scenario& sc, const PlannerLabel& planner,
                         const SimulationConfig& cfg, const SimulationResult& result,
                         const PlanVerdict& verdict, const GoalAssignment& assignment) {
  std::string text;
  emit_plan([&](const std::string& piece) { text += piece; }, sc, planner, cfg, result, verdict,
            assignment);
  return text;
}

namespace {

PlannerLabel label_of(const RequestOutcome& o) {
  PlannerLabel label(o.planner_name, o.planner_mode);
  label.maql = o.maql ? &*o.maql : nullptr;
  label.drho = o.drho ? &*o.drho : nullptr;
  label.repair = o.repair.rounds > 0 || o.repair.priority_ran ? &o.repair : nullptr;
  return label;
}

}  // namespace

std::string plan_to_json(const RequestOutcome& o) {
  return plan_to_json(o.scenario, label_of(o), o.simulation, o.result, o.verdict, o.assignment);
}

void write_plan_json(const std::string& path, const RequestOutcome& o) {
  write_plan_json(path, o.scenario, label_of(o), o.simulation, o.result, o.verdict, o.assignment);
}

void write_plan_json(const std::string& path, const Scenario& sc, const PlannerLabel& planner,
                     const SimulationConfig& cfg, const SimulationResult& result,
                     const PlanVerdict& verdict, const GoalAssignment& assignment) {
  AtomicFileWriter file(path);
  emit_plan([&](const std::string& piece) { file.write(piece); }, sc, planner, cfg, result, verdict,
            assignment);
  file.commit();
}

std::string violations_to_json(const CheckReport& report) {
  return dump_checked(violations_json(report), "violations") + "\n";
}

}  // namespace tau4d

namespace tau4d {

namespace {

std::optional<double> optional_number(const io::FastNode& root, const char* key) {
  if (!root.has(key)) return std::nullopt;
  return root.child(key).number();
}

/// One column of a UAV's track (t, position, velocity or acceleration) into its samples.
template <class Read>
void read_column(const io::FastNode& column, std::vector<KinematicState>& samples, Read&& read) {
  std::size_t k = 0;
  for (const simdjson::dom::element e : simdjson::dom::array(column.value())) {
    read(samples[k], e, k);
    ++k;
  }
}

/// The track arrays of one UAV: t, position, velocity and optionally acceleration, equal lengths.
void read_samples(const io::FastNode& u, PlannedUav& pu) {
  const io::FastNode t = u.child("t"), p = u.child("position"), v = u.child("velocity");
  t.expect_array();
  p.expect_array();
  v.expect_array();
  const std::size_t n = t.size();
  const std::string count = std::to_string(n);
  if (p.size() != n) p.fail("must have as many entries as t (" + count + ")");
  if (v.size() != n) v.fail("must have as many entries as t (" + count + ")");
  pu.has_acceleration = u.has("acceleration");
  pu.samples.assign(n, KinematicState{});
  read_column(t, pu.samples,
              [&](KinematicState& s, auto e, std::size_t k) { s.time = t.number_at(e, k); });
  read_column(p, pu.samples,
              [&](KinematicState& s, auto e, std::size_t k) { s.position = p.vec3_at(e, k); });
  read_column(v, pu.samples,
              [&](KinematicState& s, auto e, std::size_t k) { s.velocity = v.vec3_at(e, k); });
  if (pu.has_acceleration) {
    const io::FastNode a = u.child("acceleration");
    a.expect_array();
    if (a.size() != n) a.fail("must have as many entries as t (" + count + ")");
    read_column(a, pu.samples, [&](KinematicState& s, auto e, std::size_t k) {
      s.acceleration = a.vec3_at(e, k);
    });
  }
}

Waypoint read_state(const io::FastNode& n) {
  return {n.child("time").number(), n.child("position").vec3(), n.child("velocity").vec3()};
}

/// The plan's header: its names, assignment, limits, space and obstacles.
void read_header(const io::FastNode& root, PlanData& plan) {
  if (root.has("scenario")) plan.scenario = root.child("scenario").string();
  if (root.has("planner")) plan.planner = root.child("planner").string();
  if (root.has("sample_dt")) plan.sample_dt = root.child("sample_dt").number();
  if (root.has("assignment")) {
    const io::FastNode map = root.child("assignment");
    if (!map.is_object()) map.fail("must be an object: UAV id -> index of its waypoint set");
    map.for_each_member([&](const std::string& uav, const io::FastNode& value) {
      plan.assignment.emplace_back(uav, value.integer());
    });
  }
  plan.limits.r_safe = optional_number(root, "r_safe");
  plan.limits.v_max = optional_number(root, "v_max");
  plan.limits.a_max = optional_number(root, "a_max");
  plan.limits.v_min = optional_number(root, "v_min");
  plan.limits.j_max = optional_number(root, "j_max");
  if (root.has("space")) {
    const io::FastNode space = root.child("space");
    plan.limits.space = Box{space.child("min").vec3(), space.child("max").vec3()};
  }
  if (root.has("obstacles")) {
    root.child("obstacles").for_each([&](const io::FastNode& o) {
      plan.obstacles.push_back({o.child("center").vec3(), o.child("radius").number()});
    });
  }
}

PlannedUav read_uav(const io::FastNode& u) {
  PlannedUav pu;
  pu.id = u.child("id").string();
  read_samples(u, pu);
  if (u.has("start")) {
    const Waypoint s = read_state(u.child("start"));
    pu.start = KinematicState{s.time, s.position, s.velocity, Vec3::Zero()};
  }
  if (u.has("waypoints")) {
    u.child("waypoints").for_each([&](const io::FastNode& w) {
      pu.waypoints.push_back(read_state(w));
    });
  }
  return pu;
}

/// A plan from its root: the format, the header, and the UAVs (`streamed` when they were read
/// one at a time; the root's "uavs" is then empty).
PlanData read_plan_root(const io::FastNode& root, std::vector<PlannedUav>* streamed) {
  if (!root.is_object()) root.fail("must be an object");
  const io::FastNode format = root.child("format");
  if (format.string() != kPlanFormat) format.fail("must be \"" + std::string(kPlanFormat) + "\"");
  PlanData plan;
  read_header(root, plan);
  const io::FastNode uavs = root.child("uavs");
  uavs.expect_array();
  if (streamed != nullptr) {
    plan.uavs = std::move(*streamed);
    return plan;
  }
  plan.uavs.reserve(uavs.size());
  uavs.for_each([&](const io::FastNode& u) { plan.uavs.push_back(read_uav(u)); });
  return plan;
}

/// The plan parsed as one document. `readable`: the bytes readable from text.data() (a
/// std::string's capacity), so that a text with room for the parser's padding is not copied.
PlanData parse_plan_whole(std::string_view text, std::size_t readable, const std::string& file) {
  io::FastParser parser(file);
  return read_plan_root(parser.parse(text, readable), nullptr);
}

/// The plan read in pieces (io::stream_object): the header and the trailer as one small
/// document, each UAV as its own. Nothing when the whole document must be read instead, which
/// also gives any error its message, in the order parse_plan_whole() checks.
std::optional<PlanData> parse_plan_streamed(std::string_view whole, const io::MoreText& more,
                                            const std::string& file) {
  constexpr int kUavDepth = 2;  // the root object, then the "uavs" array
  io::FastParser parser(file);
  std::vector<PlannedUav> uavs;
  std::string rest;
  const auto on_uav = [&](std::string_view text, std::size_t index, std::size_t readable) {
    const std::string path = "uavs[" + std::to_string(index) + "]";
    uavs.push_back(read_uav(parser.parse(text, readable, path, 64 - kUavDepth)));
  };
  try {
    if (!io::stream_object(whole, more, "uavs", on_uav, rest)) return std::nullopt;
    return read_plan_root(parser.parse(rest, rest.capacity()), &uavs);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace

PlanData parse_plan(std::string_view text, const std::string& file) {
  if (auto plan = parse_plan_streamed(text, nullptr, file)) return std::move(*plan);
  return parse_plan_whole(text, text.size(), file);
}

namespace {

/// Streams the CSV rows into `sink` in pieces of about a megabyte, merging the UAVs' samples in
/// time order (a UAV's samples are already sorted; ties keep the UAV order).
template <class Sink>
void emit_csv(Sink&& sink, const SimulationResult& result) {
  std::string out = "t_s,uav,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,ax_mps2,ay_mps2,az_mps2\n";
  using Head = std::pair<double, std::size_t>;  // (time of the next sample, UAV)
  std::priority_queue<Head, std::vector<Head>, std::greater<>> heads;
  std::vector<std::size_t> next(result.uavs.size(), 0);
  for (std::size_t i = 0; i < result.uavs.size(); ++i) {
    if (!result.uavs[i].samples.empty()) heads.emplace(result.uavs[i].samples[0].time, i);
  }
  while (!heads.empty()) {
    const std::size_t i = heads.top().second;
    heads.pop();
    const KinematicState& s = result.uavs[i].samples[next[i]];
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{}\n", s.time,
                   result.uavs[i].id, s.position.x(), s.position.y(), s.position.z(),
                   s.velocity.x(), s.velocity.y(), s.velocity.z(), s.acceleration.x(),
                   s.acceleration.y(), s.acceleration.z());
    if (++next[i] < result.uavs[i].samples.size())
      heads.emplace(result.uavs[i].samples[next[i]].time, i);
    if (out.size() > (1u << 20)) {
      sink(out);
      out.clear();
    }
  }
  sink(out);
}

}  // namespace

std::string plan_to_csv(const SimulationResult& result) {
  std::string text;
  emit_csv([&](const std::string& piece) { text += piece; }, result);
  return text;
}

void write_plan_csv(const std::string& path, const SimulationResult& result) {
  for (const UavResult& u : result.uavs) {
    for (const KinematicState& s : u.samples) {
      if (!std::isfinite(s.time) || !s.position.allFinite() || !s.velocity.allFinite() ||
          !s.acceleration.allFinite())
        throw NonFiniteError("the plan's samples of " + u.id);
    }
  }
  AtomicFileWriter file(path);
  emit_csv([&](const std::string& piece) { file.write(piece); }, result);
  file.commit();
}

PlanData read_plan_file(const std::string& path) {
  {
    FileChunks chunks(path, kMaxPlanBytes);
    if (!chunks.regular()) {  // a pipe or a device: read once, whole
      std::string text;
      while (chunks.next(text)) {
      }
      return parse_plan(text, path);
    }
    const io::MoreText more = [&](std::string& out) { return chunks.next(out); };
    if (auto plan = parse_plan_streamed({}, more, path)) return std::move(*plan);
  }
  const std::string text = read_text_file(path, kMaxPlanBytes);  // read again, whole
  return parse_plan_whole(text, text.capacity(), path);
}

CheckReport check_written_plan(const Scenario& sc, std::string_view planner,
                               const SimulationConfig& config, const SimulationResult& result,
                               const PlanVerdict& verdict) {
  const PlanData plan =
      parse_plan(plan_to_json(sc, planner, config, result, verdict), sc.name + ".plan.json");
  return check_plan(plan, sc);
}

CheckReport check_plan_file(const PlanData& plan, const std::string& source,
                            const Scenario* scenario, const CheckOptions& options) {
  if (scenario != nullptr) {
    const auto problems = validate(*scenario);
    if (!problems.empty())
      throw InputError(scenario->name.empty() ? "scenario" : scenario->name, problems.front().path,
                       problems.front().message);
    return check_plan(plan, *scenario, options);
  }
  if (!plan.limits.r_safe || !plan.limits.v_max) {
    throw InputError(source, plan.limits.r_safe ? "v_max" : "r_safe",
                     "the plan does not carry r_safe and v_max; pass the scenario");
  }
  const Scenario carried = embedded_scenario(plan);
  const auto problems = validate(carried);
  if (!problems.empty()) throw InputError(source, problems.front().path, problems.front().message);
  return check_plan(plan, carried, options);
}

}  // namespace tau4d
