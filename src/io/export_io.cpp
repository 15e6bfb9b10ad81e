#include "tau4d/io/export_io.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "json_util.hpp"
#include "mcap_writer.hpp"
#include "scene_update_schema.hpp"
#include "tau4d/core/version.hpp"
#include "tau4d/io/errors.hpp"
#include "tau4d/io/files.hpp"
#include "tau4d/plan/hermite_segment.hpp"
#include "tau4d/plan/polynomial_pieces.hpp"

namespace tau4d {

namespace {

/// A UAV id as a file name: letters, digits, '_', '-', '.', not starting with '.'.
std::string file_name(const PlannedUav& u, const std::string& source) {
  const bool ok =
      !u.id.empty() && u.id.front() != '.' && std::all_of(u.id.begin(), u.id.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
      });
  if (!ok)
    throw InputError(source, "uavs[id=" + u.id + "]",
                     "cannot be a file name (letters, digits, '_', '-', '.')");
  return u.id + ".csv";
}

/// The samples with accelerations (central differences of velocity where the plan has none).
std::vector<KinematicState> with_accelerations(const PlannedUav& u) {
  std::vector<KinematicState> s = u.samples;
  if (u.has_acceleration || s.size() < 2) return s;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, s.size() - 1);
    s[k].acceleration =
        (u.samples[b].velocity - u.samples[a].velocity) / (u.samples[b].time - u.samples[a].time);
  }
  return s;
}

/// The index of the sample that starts the interval holding t.
std::size_t sample_before(const std::vector<KinematicState>& s, double t) {
  auto it = std::upper_bound(s.begin(), s.end(), t,
                             [](double x, const KinematicState& k) { return x < k.time; });
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s.begin(), 1)) - 1;
  return std::min(k, s.size() - 2);
}

/// The plan's state at t: cubic Hermite position and velocity, linear acceleration.
KinematicState state_at(const std::vector<KinematicState>& s, double t) {
  const std::size_t k = sample_before(s, t);
  return state_between(s[k], s[k + 1], t);
}

/// Times from the first to the last sample every 1/rate s, the last sample's time included.
std::vector<double> stream_times(const std::vector<KinematicState>& s, double rate) {
  std::vector<double> times;
  const double t0 = s.front().time, t1 = s.back().time;
  const auto steps = static_cast<long>(std::floor((t1 - t0) * rate + 1e-9));
  for (long m = 0; m <= steps; ++m) times.push_back(t0 + static_cast<double>(m) / rate);
  if (t1 - times.back() > 1e-9) times.push_back(t1);
  return times;
}

std::string folder_file(const std::string& folder, const std::string& name) {
  return (std::filesystem::path(folder) / name).string();
}

}  // namespace

namespace {

/// One UAV's pieces within the limits and the piece budget: the tolerance doubles (up to the cap)
/// while the pieces are too many. Empty `problem`: it fits.
struct UavPieces {
  PieceFit fit;
  double tolerance = 0.0;
  std::string problem;
};

UavPieces fit_within_budget(const std::vector<KinematicState>& s, const CrazyswarmOptions& o,
                            const std::string& id) {
  UavPieces out{{}, o.limits.tolerance, ""};
  PieceLimits limits = o.limits;
  out.fit = fit_pieces(s, limits);
  // Where the plan's own kinematics leave no room, pieces of one sample interval stand (the
  // quintic through the plan's sampled states): their acceleration deviation and jerk are the
  // plan's and are reported; the position tolerance is a limit.
  if (out.fit.max_deviation > limits.tolerance) {
    out.problem = fmt::format(
        "{}: max deviation {:.3g} m exceeds --tolerance {:.3g} m where one sample interval "
        "cannot do better",
        id, out.fit.max_deviation, limits.tolerance);
    return out;
  }
  while (out.fit.pieces.size() > o.max_pieces && limits.tolerance < o.max_tolerance) {
    limits.tolerance = std::min(o.max_tolerance, 2.0 * limits.tolerance);
    out.fit = fit_pieces(s, limits);
    out.tolerance = limits.tolerance;
  }
  if (out.fit.pieces.size() > o.max_pieces) {
    out.problem = fmt::format(
        "{}: needs {} pieces at a tolerance of {:.3g} m, above --max-pieces {} (the acceleration "
        "tolerance and the jerk bound stay)",
        id, out.fit.pieces.size(), limits.tolerance, o.max_pieces);
  }
  return out;
}

/// The yaw polynomial of each piece: the quintic through the yaw track's yaw and rate (and zero
/// yaw acceleration) at the piece's ends; a constant where the yaw is fixed.
std::vector<std::array<double, 8>> yaw_pieces(const std::vector<KinematicState>& s,
                                              const std::vector<PolynomialPiece>& pieces,
                                              const YawOptions& options) {
  YawTrack track = yaw_track(options, s);
  std::vector<YawTrack::Sample> at;
  for (const KinematicState& k : s) at.push_back(track.at(k.time, k.velocity));
  auto sample_at = [&](double t) {
    const std::size_t k = std::min(sample_before(s, t) + 1, s.size() - 1);
    return at[std::abs(s[k].time - t) < std::abs(s[k - 1].time - t) ? k : k - 1];
  };
  std::vector<std::array<double, 8>> out;
  for (const PolynomialPiece& p : pieces) {
    const YawTrack::Sample a = sample_at(p.t0), b = sample_at(p.t0 + p.duration);
    out.push_back(options.mode == YawMode::kFixed
                      ? std::array<double, 8>{a.yaw}
                      : quintic_through(a.yaw, a.rate, 0.0, b.yaw, b.rate, 0.0, p.duration));
  }
  return out;
}

std::string crazyswarm_csv(const std::vector<PolynomialPiece>& pieces,
                           const std::vector<std::array<double, 8>>& yaw) {
  std::string out = "Duration";
  for (const char* axis : {"x", "y", "z", "yaw"})
    for (int n = 0; n < 8; ++n) out += fmt::format(",{}^{}", axis, n);
  out += "\n";
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    out += fmt::format("{}", pieces[i].duration);
    for (const auto& axis : pieces[i].coefficients)
      for (const double c : axis) out += fmt::format(",{}", c);
    for (const double c : yaw[i]) out += fmt::format(",{}", c);
    out += "\n";
  }
  return out;
}

}  // namespace

ExportSummary export_crazyswarm(const PlanData& plan, const std::string& folder,
                                const CrazyswarmOptions& options) {
  ExportSummary summary;
  FileSet files;
  for (const PlannedUav& u : plan.uavs) {
    const std::string name = file_name(u, plan.scenario);
    const std::vector<KinematicState> s = with_accelerations(u);
    const UavPieces fit = fit_within_budget(s, options, u.id);
    summary.pieces += fit.fit.pieces.size();
    summary.max_uav_pieces = std::max(summary.max_uav_pieces, fit.fit.pieces.size());
    summary.max_deviation = std::max(summary.max_deviation, fit.fit.max_deviation);
    summary.max_acceleration_deviation =
        std::max(summary.max_acceleration_deviation, fit.fit.max_acceleration_deviation);
    summary.max_jerk = std::max(summary.max_jerk, fit.fit.max_jerk);
    summary.tolerance = std::max(summary.tolerance, fit.tolerance);
    if (!fit.problem.empty()) {
      summary.problem = fit.problem;
      return summary;  // nothing written
    }
    files.add(folder_file(folder, name),
              crazyswarm_csv(fit.fit.pieces, yaw_pieces(s, fit.fit.pieces, options.yaw)));
  }
  files.commit();
  summary.files = plan.uavs.size();
  return summary;
}

KinematicState state_between(const KinematicState& a, const KinematicState& b, double t) {
  if (t == a.time) return a;
  if (t == b.time) return b;
  const HermiteSegment seg = HermiteSegment::between(a, b);
  const double w = (t - a.time) / (b.time - a.time);
  return {t, seg.position(t), seg.velocity(t), (1.0 - w) * a.acceleration + w * b.acceleration};
}

Px4Setpoint px4_setpoint(const KinematicState& a, const KinematicState& b, double t, double origin,
                         YawTrack& yaw) {
  const KinematicState k = state_between(a, b, t);
  const YawTrack::Sample heading = yaw.at(t, k.velocity);
  const Vec3 jerk =
      b.time > a.time ? Vec3((b.acceleration - a.acceleration) / (b.time - a.time)) : Vec3::Zero();
  return {static_cast<std::uint64_t>(std::llround(std::max(0.0, t - origin) * 1e6)),
          enu_to_ned(k.position),
          enu_to_ned(k.velocity),
          enu_to_ned(k.acceleration),
          enu_to_ned(jerk),
          wrapped(std::numbers::pi / 2.0 - heading.yaw),
          yaw.controlled_rate() ? -heading.rate : std::nan("")};
}

YawTrack yaw_track(const YawOptions& options, const std::vector<KinematicState>& samples) {
  return {options, samples.front().velocity, samples.front().position, samples.back().position};
}

ExportSummary export_px4(const PlanData& plan, const std::string& folder, double rate_hz,
                         const YawOptions& yaw) {
  ExportSummary summary;
  FileSet files;
  double first = 0.0;
  for (const PlannedUav& u : plan.uavs) first = std::min(first, u.samples.front().time);
  const double origin = px4_origin(first);
  for (const PlannedUav& u : plan.uavs) {
    const std::string name = file_name(u, plan.scenario);
    const std::vector<KinematicState> s = with_accelerations(u);
    YawTrack heading = yaw_track(yaw, s);
    std::string out = "timestamp_us,x,y,z,vx,vy,vz,ax,ay,az,jerk_x,jerk_y,jerk_z,yaw,yawspeed\n";
    for (const double t : stream_times(s, rate_hz)) {
      // At a sample instant, the interval that starts there (as the live stream has it).
      const std::size_t k = sample_before(s, t + 1e-9);
      const Px4Setpoint p = px4_setpoint(s[k], s[k + 1], t, origin, heading);
      const Vec3 &x = p.position, &v = p.velocity, &a = p.acceleration, &j = p.jerk;
      out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", p.timestamp_us, x.x(),
                         x.y(), x.z(), v.x(), v.y(), v.z(), a.x(), a.y(), a.z(), j.x(), j.y(),
                         j.z(), p.yaw, p.yawspeed);
      ++summary.setpoints;
    }
    files.add(folder_file(folder, name), out);
  }
  files.commit();
  summary.files = plan.uavs.size();
  return summary;
}

namespace {

using io::Json;

Json time_json(std::uint64_t ns) { return {{"sec", ns / 1000000000u}, {"nsec", ns % 1000000000u}}; }

/// One entity with one sphere; a lifetime of 0 keeps it until an entity with its id replaces it.
Json sphere_entity(const std::string& id, std::uint64_t ns, const Vec3& centre, double diameter,
                   const Json& colour) {
  Json pose = {{"position", {{"x", centre.x()}, {"y", centre.y()}, {"z", centre.z()}}},
               {"orientation", {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 1}}}};
  Json sphere = {{"pose", pose},
                 {"size", {{"x", diameter}, {"y", diameter}, {"z", diameter}}},
                 {"color", colour}};
  return {
      {"timestamp", time_json(ns)}, {"frame_id", "world"},    {"id", id},
      {"lifetime", time_json(0)},   {"frame_locked", false},  {"metadata", Json::array()},
      {"arrows", Json::array()},    {"cubes", Json::array()}, {"spheres", Json::array({sphere})},
      {"cylinders", Json::array()}, {"lines", Json::array()}, {"triangles", Json::array()},
      {"texts", Json::array()},     {"models", Json::array()}};
}

}  // namespace

ExportSummary export_mcap(const PlanData& plan, const std::string& path, double rate_hz) {
  double t_first = kInfinity;
  for (const PlannedUav& u : plan.uavs) t_first = std::min(t_first, u.samples.front().time);
  const double offset = t_first < 0.0 ? -t_first : 0.0;  // log times are unsigned
  auto ns_of = [&](double t) {
    return static_cast<std::uint64_t>(std::llround((t + offset) * 1e9));
  };
  AtomicFileWriter file(path);
  io::McapWriter mcap([&](std::string_view bytes) { file.write(bytes); },
                      "tau4d " + std::string(version()));
  const std::uint16_t schema =
      mcap.add_schema("foxglove.SceneUpdate", "jsonschema", io::kSceneUpdateSchema);
  const std::uint16_t uavs = mcap.add_channel(schema, "/tau4d/uavs", "json");
  const std::uint16_t obstacles = mcap.add_channel(schema, "/tau4d/obstacles", "json");
  ExportSummary summary;
  const std::uint64_t start = ns_of(t_first);
  Json scene = {{"deletions", Json::array()}, {"entities", Json::array()}};
  for (std::size_t o = 0; o < plan.obstacles.size(); ++o) {
    scene["entities"].push_back(sphere_entity(
        "obstacle" + std::to_string(o), start, plan.obstacles[o].center,
        2.0 * plan.obstacles[o].radius, {{"r", 0.6}, {"g", 0.6}, {"b", 0.6}, {"a", 0.8}}));
  }
  mcap.add_message(obstacles, start, scene.dump());
  ++summary.setpoints;
  // One scene per instant of the common stream, with every UAV flying then.
  std::vector<std::vector<KinematicState>> tracks;
  double t_last = -kInfinity;
  for (const PlannedUav& u : plan.uavs) {
    tracks.push_back(with_accelerations(u));
    t_last = std::max(t_last, u.samples.back().time);
  }
  const Json colour = {{"r", 0.1}, {"g", 0.5}, {"b", 0.9}, {"a", 1.0}};
  const std::vector<KinematicState> span = {KinematicState{t_first}, KinematicState{t_last}};
  for (const double t : stream_times(span, rate_hz)) {
    Json frame = {{"deletions", Json::array()}, {"entities", Json::array()}};
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      const auto& s = tracks[i];
      if (t < s.front().time - 1e-9 || t > s.back().time + 1e-9) continue;
      frame["entities"].push_back(
          sphere_entity(plan.uavs[i].id, ns_of(t),
                        state_at(s, std::clamp(t, s.front().time, s.back().time)).position,
                        plan.r_safe(), colour));
    }
    mcap.add_message(uavs, ns_of(t), frame.dump());
    ++summary.setpoints;
  }
  mcap.finish();
  file.commit();
  summary.files = 1;
  return summary;
}

}  // namespace tau4d
