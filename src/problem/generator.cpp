#include "tau4d/problem/generator.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tau4d/core/random.hpp"
#include "tau4d/guidance/itaug_axis.hpp"

namespace tau4d {
namespace {

Vec3 random_unit(Rng& rng) {
  const Vec3 v = normal_vec3(rng);
  const double n = v.norm();
  return n > 1e-12 ? Vec3(v / n) : Vec3::UnitX();
}

Eigen::Matrix3d random_rotation(Rng& rng) {
  const Vec3 xyz = normal_vec3(rng);  // drawn before w (see uniform_vec3)
  const Eigen::Quaterniond q(normal01(rng), xyz.x(), xyz.y(), xyz.z());
  if (q.norm() < 1e-12) return Eigen::Matrix3d::Identity();
  return q.normalized().toRotationMatrix();
}

/// Formation slots around the origin: a ring (regular polygon) or a line abreast.
std::vector<Vec3> formation_slots(int n, double spacing, bool ring, const Eigen::Matrix3d& rot) {
  std::vector<Vec3> slots;
  if (n == 1) return {Vec3::Zero()};
  if (ring && n >= 3) {
    const double radius = spacing / (2.0 * std::sin(std::numbers::pi / n));
    for (int i = 0; i < n; ++i) {
      const double phi = 2.0 * std::numbers::pi * i / n;
      slots.push_back(rot * Vec3(radius * std::cos(phi), radius * std::sin(phi), 0.0));
    }
  } else {
    for (int i = 0; i < n; ++i)
      slots.push_back(rot * Vec3((i - 0.5 * (n - 1)) * spacing, 0.0, 0.0));
  }
  return slots;
}

/// Slots on a cubic lattice of the given spacing, centred on the origin and rotated.
std::vector<Vec3> lattice_slots(int n, double spacing, const Eigen::Matrix3d& rot) {
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n)) - 1e-9));
  std::vector<Vec3> slots;
  for (int i = 0; i < side && static_cast<int>(slots.size()) < n; ++i) {
    for (int j = 0; j < side && static_cast<int>(slots.size()) < n; ++j) {
      for (int k = 0; k < side && static_cast<int>(slots.size()) < n; ++k) {
        const Vec3 q = spacing * (Vec3(i, j, k) - Vec3::Constant(0.5 * (side - 1)));
        slots.push_back(rot * q);
      }
    }
  }
  return slots;
}

/// A scenario named "<stem>-<index>" in the cube [0, size]³ with the given limits and no UAVs yet.
Scenario empty_case(const char* stem, int index, double size, double v_max, double r_safe,
                    double r_avoid, double r_comm) {
  Scenario sc;
  char name[48];
  std::snprintf(name, sizeof name, "%s-%03d", stem, index);
  sc.name = name;
  sc.space.min = Vec3::Zero();
  sc.space.max = Vec3::Constant(size);
  sc.v_max = v_max;
  sc.r_safe = r_safe;
  sc.r_avoid = r_avoid;
  sc.r_comm = r_comm;
  return sc;
}

Vec3 extent_of(const std::vector<Vec3>& slots) {
  Vec3 extent = Vec3::Zero();
  for (const Vec3& s : slots) extent = extent.cwiseMax(s.cwiseAbs());
  return extent;
}

}  // namespace

GeneratorConfig dense_preset(int uavs) {
  GeneratorConfig c;
  c.uavs = uavs;
  c.lattice_fallback = true;
  c.a_max = kMultirotorAMax;
  c.j_max = kMultirotorJMax;
  return c;
}

Scenario crossing_case(const CrossingConfig& cfg, std::uint64_t seed, int index) {
  Rng rng(mix_seed(seed, static_cast<std::uint64_t>(index)));
  Scenario sc =
      empty_case("crossing", index, cfg.size, cfg.v_max, cfg.r_safe, cfg.r_avoid, cfg.r_comm);
  const Vec3 centre = Vec3::Constant(0.5 * cfg.size);
  if (cfg.central_obstacle) sc.obstacles.push_back({centre, cfg.obstacle_radius});
  sc.a_max = cfg.a_max;
  sc.j_max = cfg.j_max;
  const Eigen::Matrix3d rot = random_rotation(rng);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < cfg.uavs; ++i) {
    // Fibonacci points: evenly spread directions on the unit sphere.
    const double z = 1.0 - 2.0 * (i + 0.5) / cfg.uavs;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Vec3 dir = rot * Vec3(r * std::cos(golden * i), r * std::sin(golden * i), z);
    UavSpec u;
    u.id = "uav" + std::to_string(i + 1);
    u.start.position = centre + cfg.radius * dir;
    u.waypoints.push_back({cfg.arrival_time, centre - cfg.radius * dir, Vec3::Zero()});
    sc.uavs.push_back(std::move(u));
  }
  return sc;
}

bool speed_feasible_for_action_box(const Scenario& sc, double k_min, double k_max) {
  constexpr int kGrid = 9;
  for (const UavSpec& u : sc.uavs) {
    const Waypoint& goal = u.waypoints.front();
    const double T = goal.time - u.start.time;
    double bound2 = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      double worst = 0.0;
      for (int g = 0; g < kGrid; ++g) {
        const double k = k_min + (k_max - k_min) * g / (kGrid - 1);
        const ItaugAxis law(u.start.position[axis], u.start.velocity[axis], goal.position[axis],
                            goal.velocity[axis], T, k);
        if (law.mode() == AxisMode::kHermite) return false;
        worst = std::max(worst, law.max_abs_velocity());
      }
      bound2 += worst * worst;
    }
    if (std::sqrt(bound2) > sc.v_max) return false;
  }
  return true;
}

GeneratorConfig fixedwing_preset() {
  GeneratorConfig c;
  c.uavs = 3;
  c.obstacles = 0;
  c.size = 30000.0;
  c.arrival_time = 150.0;
  c.v_max = 220.0;
  c.r_safe = 100.0;
  c.r_avoid = 400.0;
  c.r_comm = 5000.0;
  c.wall_margin = 500.0;
  c.start_spacing = 1000.0;
  c.formation_spacing_min = 400.0;
  c.formation_spacing_max = 600.0;
  c.cruise_speed = 150.0;
  c.goal_speed_min = 150.0;
  c.goal_speed_max = 190.0;
  c.average_speed_min = 140.0;
  c.average_speed_max = 190.0;
  c.a_max = 10.0;
  c.v_min = 120.0;
  // Admit a case when the middle of the action box flies within v_max (the whole box at k = 0.05
  // is far too aggressive for 150 s legs at 150–190 m/s; the tau-MAQL shield guards the rest).
  c.k_min = 0.2;
  c.k_max = 0.45;
  return c;
}

namespace {

/// Starts: hovering, uniform in the cube, pairwise apart; none when they do not fit.
std::optional<std::vector<Vec3>> draw_starts(Rng& rng, const GeneratorConfig& cfg) {
  const double lo = cfg.wall_margin, hi = cfg.size - cfg.wall_margin;
  const auto n = static_cast<std::size_t>(cfg.uavs);
  std::vector<Vec3> starts;
  for (int tries = 0; starts.size() < n && tries < 1000 * cfg.uavs; ++tries) {
    const Vec3 p = uniform_vec3(rng, lo, hi);
    bool ok = true;
    for (const Vec3& q : starts) ok = ok && (p - q).norm() >= cfg.start_spacing;
    if (ok) starts.push_back(p);
  }
  if (starts.size() < n) return std::nullopt;
  return starts;
}

struct Goals {
  std::vector<Vec3> slots;  // about the centre
  Vec3 centre, velocity;    // one common goal velocity
};

/// Goals: formation slots around a random aggregation point; none when the formation does not
/// fit the cube (or, cruising, when the heading is undefined).
std::optional<Goals> draw_goals(Rng& rng, const GeneratorConfig& cfg,
                                const std::vector<Vec3>& starts) {
  const double lo = cfg.wall_margin, hi = cfg.size - cfg.wall_margin;
  const double spacing = uniform(rng, cfg.formation_spacing_min, cfg.formation_spacing_max);
  const bool ring = uniform01(rng) < 0.5;
  const Eigen::Matrix3d rot = random_rotation(rng);
  Goals g;
  g.slots = formation_slots(cfg.uavs, spacing, ring, rot);
  Vec3 extent = extent_of(g.slots);
  if (cfg.lattice_fallback && ((hi - lo) * Vec3::Ones() - 2.0 * extent).minCoeff() <= 0.0) {
    g.slots = lattice_slots(cfg.uavs, spacing, rot);
    extent = extent_of(g.slots);
  }
  if (((hi - lo) * Vec3::Ones() - 2.0 * extent).minCoeff() <= 0.0) return std::nullopt;
  for (int a = 0; a < 3; ++a) g.centre[a] = uniform(rng, lo + extent[a], hi - extent[a]);
  const Vec3 goal_direction = random_unit(rng);  // drawn before the speed
  g.velocity = uniform(rng, cfg.goal_speed_min, cfg.goal_speed_max) * goal_direction;
  if (cfg.cruise_speed > 0.0) {
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& p : starts) centroid += p / static_cast<double>(starts.size());
    Vec3 heading = g.centre - centroid;
    heading.z() = 0.0;
    if (heading.norm() < 1e-9) return std::nullopt;
    g.velocity = uniform(rng, cfg.goal_speed_min, cfg.goal_speed_max) * heading.normalized();
  }
  return g;
}

/// Obstacles: spheres inside the cube, clear of every start and goal (`anchors`); as many as fit
/// in 1,000 draws.
std::vector<Sphere> draw_obstacles(Rng& rng, const GeneratorConfig& cfg,
                                   const std::vector<Vec3>& anchors) {
  std::vector<Sphere> out;
  for (int o = 0, tries = 0; o < cfg.obstacles && tries < 1000; ++tries) {
    const double r = uniform(rng, cfg.obstacle_radius_min, cfg.obstacle_radius_max);
    const Vec3 c = uniform_vec3(rng, r, cfg.size - r);
    const Sphere sphere{c, r};
    bool ok = true;
    for (const Vec3& p : anchors)
      ok = ok && clearance(p, sphere) >= cfg.r_safe + cfg.obstacle_margin;
    if (!ok) continue;
    out.push_back(sphere);
    ++o;
  }
  return out;
}

/// The UAVs from their starts to their slots; false when an average speed is outside the range.
bool add_uavs(const GeneratorConfig& cfg, const std::vector<Vec3>& starts, const Goals& g,
              Scenario& sc) {
  bool flyable = true;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    UavSpec u;
    u.id = "uav" + std::to_string(i + 1);
    u.start.time = 0.0;
    u.start.position = starts[i];
    const Vec3 goal = g.centre + g.slots[i];
    if (cfg.cruise_speed > 0.0)
      u.start.velocity = cfg.cruise_speed * (goal - starts[i]).normalized();
    const double average = (goal - starts[i]).norm() / cfg.arrival_time;
    flyable = flyable && average >= cfg.average_speed_min && average <= cfg.average_speed_max;
    u.waypoints.push_back({cfg.arrival_time, goal, g.velocity});
    sc.uavs.push_back(std::move(u));
  }
  return flyable;
}

}  // namespace

std::optional<Scenario> generate_case(const GeneratorConfig& cfg, std::uint64_t seed, int index) {
  Rng rng(mix_seed(seed, static_cast<std::uint64_t>(index)));
  for (int attempt = 0; attempt < cfg.max_attempts; ++attempt) {
    Scenario sc =
        empty_case("case", index, cfg.size, cfg.v_max, cfg.r_safe, cfg.r_avoid, cfg.r_comm);
    const std::optional<std::vector<Vec3>> starts = draw_starts(rng, cfg);
    if (!starts) continue;
    const std::optional<Goals> goals = draw_goals(rng, cfg, *starts);
    if (!goals) continue;
    std::vector<Vec3> anchors = *starts;
    for (const Vec3& s : goals->slots) anchors.push_back(goals->centre + s);
    sc.obstacles = draw_obstacles(rng, cfg, anchors);
    if (static_cast<int>(sc.obstacles.size()) < cfg.obstacles) continue;
    if (!add_uavs(cfg, *starts, *goals, sc)) continue;
    sc.a_max = cfg.a_max;
    sc.v_min = cfg.v_min;
    sc.j_max = cfg.j_max;
    if (!speed_feasible_for_action_box(sc, cfg.k_min, cfg.k_max)) continue;
    if (!validate(sc).empty()) continue;
    return sc;
  }
  return std::nullopt;
}

}  // namespace tau4d
