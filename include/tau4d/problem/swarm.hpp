#pragma once
/// Fleet-scale scenarios (docs/DESIGN.md "Scale"):
/// - `tiled_case`: the paper's density at any N. Paper cases of five UAVs and three obstacles are
///   laid side by side in 25 m tiles (a near-cubic block of ⌈N/5⌉ tiles), so the airspace grows
///   like 25 m·(N/5)^(1/3), every mission lasts the paper's 20 s, and UAVs of neighbouring tiles
///   sense and avoid each other across the tile borders.
/// - `swarm_case` (`generate --preset swarm`): drone-show transitions between two shapes (grid,
///   sphere, ring, line, random blob) with one common arrival time, hovering at both ends.
/// - `lattice_case` (`generate --preset lattice`): a 3-D lattice at the paper's density rotated,
///   shrunk, shifted or transposed, where every UAV feels its neighbours all the way.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tau4d/problem/generator.hpp"
#include "tau4d/problem/scenario.hpp"

namespace tau4d {

/// Case `index` of the tiled family for `uavs` UAVs (≥ 1), seeded from `seed` and `index`.
std::optional<Scenario> tiled_case(int uavs, std::uint64_t seed, int index);

enum class SwarmShape : std::uint8_t { kGrid, kSphere, kRing, kLine, kRandom };
std::string_view to_string(SwarmShape shape);

struct SwarmConfig {
  int uavs = 100;                     ///< N ≥ 1
  int obstacles = 0;                  ///< spheres kept clear of every start and goal
  double spacing = 4.0;               ///< m, neighbour distance inside a shape
  double v_max = 6.0;                 ///< m/s
  double r_safe = 1.0;                ///< m
  double r_avoid = 3.0;               ///< m, below the spacing: a shape at rest feels no repulsion
  double r_comm = 10.0;               ///< m
  double arrival_time_min = 20.0;     ///< s; longer where the farthest start–goal pair needs it
  double k_min = 0.05, k_max = 0.45;  ///< every pairing flies within v_max for k in this box
  std::optional<double> a_max = kMultirotorAMax;  ///< m/s²
  std::optional<double> j_max = kMultirotorJMax;  ///< m/s³
};

/// A formation change: N hovering UAVs in one shape fly to the slots of another, all arriving
/// at once. The airspace is a cube of side max(25 m·(N/5)^(1/3), what the shapes need), the
/// paper's density or sparser. Starts and slots are paired at random: the UAVs are
/// interchangeable and `plan --assign` pairs them optimally. The arrival time is the shortest
/// (≥ arrival_time_min) at which the optimal pairing flies within v_max for every k of the action
/// box; planned without --assign, the random pairing may well break v_max (and the plan says so).
Scenario swarm_case(const SwarmConfig& config, std::uint64_t seed, int index);

enum class LatticeChange : std::uint8_t { kRotate, kShrink, kShift, kTranspose };
std::string_view to_string(LatticeChange change);
/// The change named "rotate", "shrink", "shift" or "transpose"; none for another name.
std::optional<LatticeChange> lattice_change_from_string(std::string_view name);

struct LatticeConfig {
  int uavs = 1000;  ///< N ≥ 1: the first N slots of the most cube-like nx ≥ ny ≥ nz block
  /// m between neighbours; the default is the paper's density, 5 UAVs per (25 m)³
  double spacing = 14.620088691064328;
  double v_max = 6.0;                 ///< m/s
  double r_safe = 1.0;                ///< m
  double r_avoid = 15.0;              ///< m, the paper's: every UAV feels its lattice neighbours
  double r_comm = 20.0;               ///< m
  double arrival_time_min = 20.0;     ///< s; longer where the farthest UAV needs it
  double k_min = 0.05, k_max = 0.45;  ///< every UAV flies within v_max for k in this box
  std::optional<double> a_max = kMultirotorAMax;  ///< m/s²
  std::optional<double> j_max = kMultirotorJMax;  ///< m/s³
  std::optional<LatticeChange> change;            ///< unset: drawn from the seed and the index
};

/// A 3-D lattice formation change (`generate --preset lattice`): N hovering UAVs on a cubic
/// lattice fly, all arriving at once, to the same lattice changed by one of: a rotation about the
/// vertical through its centre (15°–45°), a shrink about its centre (to 0.75–0.9 of its size),
/// a horizontal shift (0.5–1.5 spacings), or its layers transposed (x and z exchanged). The change
/// (unless `config.change` names it) and its amount are drawn from the seed and the index. UAV i
/// flies to slot i changed (the formation keeps its order); `plan --assign` pairs them optimally
/// instead. The arrival time is the shortest (≥ arrival_time_min) at which the farthest UAV flies
/// within v_max for every k of the action box, for both pairings.
Scenario lattice_case(const LatticeConfig& config, std::uint64_t seed, int index);

/// The change drawn for case `index` (what `lattice_case` flies unless the config names one).
LatticeChange lattice_change(std::uint64_t seed, int index);

/// The shapes of case `index` (what `swarm_case` flies from and to).
std::pair<SwarmShape, SwarmShape> swarm_shapes(std::uint64_t seed, int index);

/// The N slots of a shape, spaced `spacing` apart, centred on the origin.
std::vector<Vec3> shape_slots(SwarmShape shape, int uavs, double spacing, std::uint64_t seed);

}  // namespace tau4d
