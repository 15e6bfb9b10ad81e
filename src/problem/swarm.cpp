#include "tau4d/problem/swarm.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "tau4d/core/random.hpp"
#include "tau4d/problem/assignment.hpp"
#include "tau4d/problem/generator.hpp"

namespace tau4d {

namespace {

constexpr double kTile = 25.0;  // m, the paper's cube
constexpr int kPerTile = 5;     // UAVs of one paper case

std::string uav_id(std::size_t i, std::size_t n) {
  const int digits = std::max(3, static_cast<int>(std::to_string(n).size()));
  char id[32];
  std::snprintf(id, sizeof id, "uav%0*zu", digits, i + 1);
  return id;
}

/// Whether tile `next` (already offset) keeps clear of everything placed before it.
bool fits_beside(const Scenario& placed, const Scenario& next, double spacing, double clear) {
  for (const UavSpec& u : next.uavs) {
    for (const UavSpec& v : placed.uavs) {
      if ((u.start.position - v.start.position).norm() < spacing) return false;
      if ((u.waypoints[0].position - v.waypoints[0].position).norm() < spacing) return false;
    }
    for (const Sphere& s : placed.obstacles) {
      if (clearance(u.start.position, s) < clear || clearance(u.waypoints[0].position, s) < clear)
        return false;
    }
  }
  for (const Sphere& s : next.obstacles) {
    for (const UavSpec& v : placed.uavs) {
      if (clearance(v.start.position, s) < clear || clearance(v.waypoints[0].position, s) < clear)
        return false;
    }
  }
  return true;
}

/// The block of tiles (nx ≥ ny ≥ nz) that holds `tiles` with the fewest empty tiles, then the
/// smallest surface (the most cube-like).
std::array<int, 3> tile_block(int tiles) {
  std::array<int, 3> best{tiles, 1, 1};
  auto score = [](const std::array<int, 3>& b) {
    return std::pair{b[0] * b[1] * b[2], b[0] * b[1] + b[1] * b[2] + b[0] * b[2]};
  };
  for (int nz = 1; nz * nz * nz <= tiles; ++nz) {
    for (int ny = nz; ny * ny * nz <= tiles + ny * nz; ++ny) {
      const int nx = (tiles + ny * nz - 1) / (ny * nz);
      if (nx < ny) continue;
      if (score({nx, ny, nz}) < score(best)) best = {nx, ny, nz};
    }
  }
  return best;
}

}  // namespace

std::optional<Scenario> tiled_case(int uavs, std::uint64_t seed, int index) {
  if (uavs < 1) return std::nullopt;
  const int tiles = (uavs + kPerTile - 1) / kPerTile;
  const auto [nx, ny, nz] = tile_block(tiles);
  const GeneratorConfig paper;
  Scenario sc;
  char name[48];
  std::snprintf(name, sizeof name, "tiled-%d-%03d", uavs, index);
  sc.name = name;
  sc.space = {Vec3::Zero(), kTile * Vec3(nx, ny, nz)};
  sc.v_max = paper.v_max;
  sc.r_safe = paper.r_safe;
  sc.r_avoid = paper.r_avoid;
  sc.r_comm = paper.r_comm;
  const std::uint64_t case_seed = mix_seed(seed, static_cast<std::uint64_t>(index));
  for (int t = 0; t < tiles; ++t) {
    GeneratorConfig cfg = paper;
    cfg.uavs = std::min(kPerTile, uavs - t * kPerTile);
    const int ix = t % nx, iy = (t / nx) % ny, iz = t / (nx * ny);  // the tile's place
    const Vec3 offset = kTile * Vec3(ix, iy, iz);
    bool placed = false;
    for (int attempt = 0; attempt < 64 && !placed; ++attempt) {
      std::optional<Scenario> tile = generate_case(cfg, case_seed, t * 64 + attempt);
      if (!tile) continue;
      for (UavSpec& u : tile->uavs) {
        u.start.position += offset;
        for (Waypoint& w : u.waypoints) w.position += offset;
      }
      for (Sphere& s : tile->obstacles) s.center += offset;
      if (!fits_beside(sc, *tile, cfg.start_spacing, cfg.r_safe + cfg.obstacle_margin)) continue;
      for (UavSpec& u : tile->uavs) sc.uavs.push_back(std::move(u));
      for (const Sphere& s : tile->obstacles) sc.obstacles.push_back(s);
      placed = true;
    }
    if (!placed) return std::nullopt;
  }
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) sc.uavs[i].id = uav_id(i, sc.uavs.size());
  if (!validate(sc).empty()) return std::nullopt;
  return sc;
}

std::string_view to_string(SwarmShape shape) {
  switch (shape) {
    case SwarmShape::kGrid:
      return "grid";
    case SwarmShape::kSphere:
      return "sphere";
    case SwarmShape::kRing:
      return "ring";
    case SwarmShape::kLine:
      return "line";
    case SwarmShape::kRandom:
      return "random";
  }
  return "?";
}

namespace {

/// Rows of `cols` slots `s` apart in the x–z plane (a line when rows = 1), centred.
std::vector<Vec3> wall_slots(int n, int rows, double s) {
  const int cols = (n + rows - 1) / rows;
  std::vector<Vec3> out;
  for (int k = 0; k < n; ++k) {
    const int r = k / cols, c = k % cols;
    const int in_row = std::min(cols, n - r * cols);
    out.emplace_back((c - 0.5 * (in_row - 1)) * s, 0.0, (r - 0.5 * (rows - 1)) * s);
  }
  return out;
}

std::vector<Vec3> grid_slots(int n, double s) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)) - 1e-9));
  std::vector<Vec3> out = wall_slots(n, side, s);
  for (Vec3& p : out) p = Vec3(p.x(), p.z(), 0.0);  // the same rows, lying flat
  return out;
}

/// A Fibonacci lattice on a sphere whose area gives each slot about s².
std::vector<Vec3> sphere_slots(int n, double s) {
  if (n == 1) return {Vec3::Zero()};
  const double radius = std::max(0.6 * s, 1.1 * s * std::sqrt(n / (4.0 * std::numbers::pi)));
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> out;
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    out.push_back(radius * Vec3(r * std::cos(golden * k), r * std::sin(golden * k), z));
  }
  return out;
}

/// Horizontal rings stacked s apart, each at most `width` across (one ring for small N).
std::vector<Vec3> ring_slots(int n, double s, double width) {
  const int fit = std::max(3, static_cast<int>(std::floor(std::numbers::pi * width / s)));
  const int layers = (n + fit - 1) / fit;
  const int per = (n + layers - 1) / layers;
  const double radius = std::max(0.6 * s, per * s / (2.0 * std::numbers::pi));
  std::vector<Vec3> out;
  for (int k = 0; k < n; ++k) {
    const int layer = k / per;
    const int in_layer = std::min(per, n - layer * per);
    const double phi = 2.0 * std::numbers::pi * (k % per) / in_layer;
    out.emplace_back(radius * std::cos(phi), radius * std::sin(phi),
                     (layer - 0.5 * (layers - 1)) * s);
  }
  return out;
}

/// N points drawn from a lattice of spacing s inside a ball, each jittered by up to ±0.2 s.
std::vector<Vec3> random_slots(int n, double s, std::uint64_t seed) {
  Rng rng(seed);
  double radius = s * std::cbrt(3.0 * n / (4.0 * std::numbers::pi)) * 1.15 + 0.5 * s;
  std::vector<Vec3> lattice;
  for (;; radius *= 1.1) {
    lattice.clear();
    const int m = static_cast<int>(std::ceil(radius / s));
    for (int i = -m; i <= m; ++i)
      for (int j = -m; j <= m; ++j)
        for (int k = -m; k <= m; ++k)
          if (s * Vec3(i, j, k).norm() <= radius) lattice.push_back(s * Vec3(i, j, k));
    if (static_cast<int>(lattice.size()) >= n) break;
  }
  for (std::size_t a = lattice.size(); a > 1; --a)  // Fisher–Yates
    std::swap(lattice[a - 1], lattice[uniform_index(rng, a)]);
  lattice.resize(static_cast<std::size_t>(n));
  for (Vec3& p : lattice) p += 0.2 * s * uniform_vec3(rng, -1, 1);
  return lattice;
}

}  // namespace

double swarm_width(int uavs) {
  return 1.2 * kTile * std::cbrt(uavs / static_cast<double>(kPerTile));
}

std::vector<Vec3> shape_slots(SwarmShape shape, int n, double s, std::uint64_t seed) {
  if (n < 1 || !(s > 0.0)) throw std::invalid_argument("shape_slots: N ≥ 1 and spacing > 0");
  const double width = swarm_width(n);
  switch (shape) {
    case SwarmShape::kGrid:
      return grid_slots(n, s);
    case SwarmShape::kSphere:
      return sphere_slots(n, s);
    case SwarmShape::kRing:
      return ring_slots(n, s, width);
    case SwarmShape::kLine: {
      const int cols = std::min(n, static_cast<int>(std::floor(width / s)) + 1);
      return wall_slots(n, (n + cols - 1) / cols, s);
    }
    case SwarmShape::kRandom:
      return random_slots(n, s, seed);
  }
  return {};
}

std::pair<SwarmShape, SwarmShape> swarm_shapes(std::uint64_t seed, int index) {
  Rng rng(mix_seed(mix_seed(seed, static_cast<std::uint64_t>(index)), 0x5e4a));
  const auto from = static_cast<int>(uniform_index(rng, 5));
  const auto to = (from + 1 + static_cast<int>(uniform_index(rng, 4))) % 5;
  return {static_cast<SwarmShape>(from), static_cast<SwarmShape>(to)};
}

namespace {

/// The shortest arrival time ≥ t_min at which a hovering UAV covers `distance` within v_max for
/// every k of the action box (the I-tau-G speed grows linearly with the displacement).
double arrival_time_for(double distance, const SwarmConfig& cfg) {
  Scenario one;
  one.space = {Vec3::Constant(-1.0), Vec3::Constant(distance + 1.0)};
  one.v_max = cfg.v_max;
  UavSpec u;
  u.id = "probe";
  u.waypoints.push_back(
      {cfg.arrival_time_min, Vec3(std::max(distance, 1e-3), 0.0, 0.0), Vec3::Zero()});
  one.uavs.push_back(u);
  double t = cfg.arrival_time_min;
  for (int step = 0; step < 400; ++step, t *= 1.02) {
    one.uavs[0].waypoints[0].time = t;
    if (speed_feasible_for_action_box(one, cfg.k_min, cfg.k_max)) break;
  }
  return std::ceil(t * 10.0) / 10.0;
}

/// The first n points, layer by layer, of a cubic lattice `s` apart with ⌈∛n⌉ points along x
/// and y, centred on their mean.
std::vector<Vec3> lattice_slots(int n, double s) {
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n)) - 1e-9));
  std::vector<Vec3> out;
  Vec3 mean = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    const int x = k % side, y = (k / side) % side, layer = k / (side * side);
    out.push_back(s * Vec3(x, y, layer));
    mean += out.back() / n;
  }
  for (Vec3& p : out) p -= mean;
  return out;
}

/// A formation change as a scenario: hovering UAVs at `starts` flying to `goals`, all arriving at
/// `arrival`, with the limits and ranges of `cfg` (a SwarmConfig or a LatticeConfig).
template <class Config>
Scenario formation_change(std::string name, const Box& space, const Config& cfg,
                          const std::vector<Vec3>& starts, const std::vector<Vec3>& goals,
                          double arrival) {
  Scenario sc;
  sc.name = std::move(name);
  sc.space = space;
  sc.v_max = cfg.v_max;
  sc.a_max = cfg.a_max;
  sc.j_max = cfg.j_max;
  sc.r_safe = cfg.r_safe;
  sc.r_avoid = cfg.r_avoid;
  sc.r_comm = cfg.r_comm;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    UavSpec u;
    u.id = uav_id(i, starts.size());
    u.start.position = starts[i];
    u.waypoints.push_back({arrival, goals[i], Vec3::Zero()});
    sc.uavs.push_back(std::move(u));
  }
  return sc;
}

/// The longest start-to-goal distance squared of the optimal pairing (what `plan --assign` flies).
double farthest_assigned(const std::vector<Vec3>& starts, const std::vector<Vec3>& goals) {
  const std::vector<std::size_t> pick = nearest_pairing(starts, goals);
  double farthest = 0.0;
  for (std::size_t a = 0; a < starts.size(); ++a)
    farthest = std::max(farthest, (goals[pick[a]] - starts[a]).squaredNorm());
  return farthest;
}

}  // namespace

Scenario swarm_case(const SwarmConfig& cfg, std::uint64_t seed, int index) {
  if (cfg.uavs < 1) throw std::invalid_argument("swarm_case: N ≥ 1");
  const std::uint64_t case_seed = mix_seed(seed, static_cast<std::uint64_t>(index));
  Rng rng(case_seed);
  const auto [from, to] = swarm_shapes(seed, index);
  auto place = [&](SwarmShape shape, std::uint64_t stream) {
    std::vector<Vec3> slots =
        shape_slots(shape, cfg.uavs, cfg.spacing, mix_seed(case_seed, stream));
    const double yaw = uniform(rng, 0.0, 2.0 * std::numbers::pi);
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
    for (Vec3& p : slots) p = rot * p;
    return slots;
  };
  std::vector<Vec3> starts = place(from, 1), goals = place(to, 2);
  double extent = 0.0;
  for (const auto* set : {&starts, &goals})
    for (const Vec3& p : *set) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  const double margin = cfg.r_avoid + 2.0;
  const double side = std::max(kTile * std::cbrt(cfg.uavs / static_cast<double>(kPerTile)),
                               2.0 * (extent + margin));
  const Vec3 centre = Vec3::Constant(0.5 * side);
  for (auto* set : {&starts, &goals})
    for (Vec3& p : *set) p += centre;
  for (std::size_t a = goals.size(); a > 1; --a)  // interchangeable UAVs, paired at random
    std::swap(goals[a - 1], goals[uniform_index(rng, a)]);
  const double arrival = arrival_time_for(std::sqrt(farthest_assigned(starts, goals)), cfg);

  char name[64];
  std::snprintf(name, sizeof name, "swarm-%s-to-%s-%03d", std::string(to_string(from)).c_str(),
                std::string(to_string(to)).c_str(), index);
  Scenario sc =
      formation_change(name, {Vec3::Zero(), Vec3::Constant(side)}, cfg, starts, goals, arrival);
  for (int tries = 0; static_cast<int>(sc.obstacles.size()) < cfg.obstacles && tries < 100000;
       ++tries) {
    const double r = uniform(rng, 1.5, 3.0);
    const Sphere s{uniform_vec3(rng, r, side - r), r};
    bool clear = true;
    for (std::size_t i = 0; i < starts.size() && clear; ++i)
      clear =
          clearance(starts[i], s) >= cfg.r_safe + 1.0 && clearance(goals[i], s) >= cfg.r_safe + 1.0;
    if (clear) sc.obstacles.push_back(s);
  }
  return sc;
}

std::string_view to_string(LatticeChange change) {
  switch (change) {
    case LatticeChange::kRotate:
      return "rotate";
    case LatticeChange::kShrink:
      return "shrink";
    case LatticeChange::kShift:
      return "shift";
    case LatticeChange::kTranspose:
      return "transpose";
  }
  return "?";
}

std::optional<LatticeChange> lattice_change_from_string(std::string_view name) {
  for (const LatticeChange c : {LatticeChange::kRotate, LatticeChange::kShrink,
                                LatticeChange::kShift, LatticeChange::kTranspose}) {
    if (to_string(c) == name) return c;
  }
  return std::nullopt;
}

LatticeChange lattice_change(std::uint64_t seed, int index) {
  Rng rng(mix_seed(mix_seed(seed, static_cast<std::uint64_t>(index)), 0x1a77));
  return static_cast<LatticeChange>(uniform_index(rng, 4));
}

namespace {

/// The lattice's slots changed as `change` says, its amount drawn from `rng`.
std::vector<Vec3> changed_slots(std::vector<Vec3> slots, LatticeChange change, double spacing,
                                Rng& rng) {
  switch (change) {
    case LatticeChange::kRotate: {
      const double angle = uniform(rng, 15.0, 45.0) * std::numbers::pi / 180.0;
      const Eigen::Matrix3d rot = Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
      for (Vec3& p : slots) p = rot * p;
      break;
    }
    case LatticeChange::kShrink: {
      const double factor = uniform(rng, 0.75, 0.9);
      for (Vec3& p : slots) p *= factor;
      break;
    }
    case LatticeChange::kShift: {
      const double heading = uniform(rng, 0.0, 2.0 * std::numbers::pi);
      const Vec3 shift =
          uniform(rng, 0.5, 1.5) * spacing * Vec3(std::cos(heading), std::sin(heading), 0.0);
      for (Vec3& p : slots) p += shift;
      break;
    }
    case LatticeChange::kTranspose:
      for (Vec3& p : slots) p = Vec3(p.z(), p.y(), p.x());
      break;
  }
  return slots;
}

}  // namespace

Scenario lattice_case(const LatticeConfig& cfg, std::uint64_t seed, int index) {
  if (cfg.uavs < 1 || !(cfg.spacing > 0.0))
    throw std::invalid_argument("lattice_case: N ≥ 1 and spacing > 0");
  Rng rng(mix_seed(mix_seed(seed, static_cast<std::uint64_t>(index)), 0x1a78));
  const LatticeChange change = cfg.change.value_or(lattice_change(seed, index));
  std::vector<Vec3> starts = lattice_slots(cfg.uavs, cfg.spacing);
  std::vector<Vec3> goals = changed_slots(starts, change, cfg.spacing, rng);
  double farthest = farthest_assigned(starts, goals);
  for (std::size_t i = 0; i < starts.size(); ++i)
    farthest = std::max(farthest, (goals[i] - starts[i]).squaredNorm());
  SwarmConfig timing;
  timing.v_max = cfg.v_max;
  timing.arrival_time_min = cfg.arrival_time_min;
  timing.k_min = cfg.k_min;
  timing.k_max = cfg.k_max;
  const double arrival = arrival_time_for(std::sqrt(farthest), timing);
  Vec3 lo = Vec3::Constant(kInfinity), hi = Vec3::Constant(-kInfinity);
  for (const auto* set : {&starts, &goals}) {
    for (const Vec3& p : *set) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  const Vec3 margin = Vec3::Constant(cfg.r_avoid + 2.0);
  for (auto* set : {&starts, &goals})
    for (Vec3& p : *set) p = p - lo + margin;
  char name[64];
  std::snprintf(name, sizeof name, "lattice-%s-%d-%03d", std::string(to_string(change)).c_str(),
                cfg.uavs, index);
  return formation_change(name, {Vec3::Zero(), hi - lo + 2.0 * margin}, cfg, starts, goals,
                          arrival);
}

}  // namespace tau4d
