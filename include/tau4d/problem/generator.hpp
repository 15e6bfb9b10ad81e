#pragma once
/// Random cases of the paper's §4 kind (docs/ALGORITHMS.md §5.1): N hovering UAVs at random starts
/// in a cube, formation-aggregation goals with one common goal velocity, spherical obstacles kept
/// clear of every start and goal. A case is kept only if no axis is degenerate and every
/// coefficient vector in the action box flies within v_max, so the generator never emits an
/// infeasible case.
#include <cstdint>
#include <optional>
#include <string>

#include "tau4d/core/status.hpp"
#include "tau4d/problem/scenario.hpp"

namespace tau4d {

/// The limits of the multirotor presets (dense, crossing, swarm): a multirotor of the size the
/// cases imply manages 5–10 m/s² and a jerk of tens of m/s³ (docs/INTERFACES.md, "Presets").
inline constexpr double kMultirotorAMax = 8.0;   ///< m/s²
inline constexpr double kMultirotorJMax = 20.0;  ///< m/s³

struct GeneratorConfig {
  int uavs = 5;                ///< N ≥ 1
  int obstacles = 3;           ///< ≥ 0
  double size = 25.0;          ///< m, edge of the cube [0, size]³
  double arrival_time = 20.0;  ///< s, T
  double v_max = 6.0;          ///< m/s
  double r_safe = 1.0;         ///< m
  double r_avoid = 15.0;       ///< m
  double r_comm = 20.0;        ///< m
  double wall_margin = 1.0;    ///< m, starts and goals keep this far from the walls
  double start_spacing = 3.0;  ///< m, minimum pairwise distance of the starts
  double formation_spacing_min =
      3.0;  ///< m, slot spacing of the goal formation, drawn in [min, max]
  double formation_spacing_max = 5.0;
  double goal_speed_max = 1.0;       ///< m/s, ‖v_T‖ drawn in [0, max] with a random direction
  double obstacle_radius_min = 1.5;  ///< m
  double obstacle_radius_max = 3.0;  ///< m
  double obstacle_margin = 1.0;      ///< m, extra clearance beyond r_safe from starts and goals
  double cruise_speed = 0.0;  ///< m/s; 0: hovering starts (the paper). > 0: fixed-wing-like cases,
                              ///< each UAV starts at this speed toward its goal
  double goal_speed_min = 0.0;  ///< m/s, ‖v_T‖ drawn in [min, max]; for cruise cases v_T points
                                ///< horizontally from the starts' centroid to the aggregation point
  double average_speed_min = 0.0;  ///< m/s, a case is kept only if every UAV's ‖Δp‖/T is in
  double average_speed_max =
      kInfinity;                ///< [min, max] (keeps fixed-wing cases flyable above stall)
  std::optional<double> a_max;  ///< m/s², written into the scenario when set
  std::optional<double> v_min;  ///< m/s, written into the scenario when set
  std::optional<double> j_max;  ///< m/s³, written into the scenario when set
  double k_min = 0.05;          ///< action box checked for speed feasibility
  double k_max = 0.45;
  bool lattice_fallback = false;  ///< goals on a cubic lattice when a ring or line does not fit
                                  ///< (dense cases of 10–40 UAVs)
  int max_attempts = 100000;
};

/// The dense preset (`generate --preset dense`): the paper's cube and limits with `uavs` UAVs
/// (10–40 in campaigns), formations that fall back to a lattice when a ring or a line does not fit,
/// and the multirotor limits a_max and j_max.
GeneratorConfig dense_preset(int uavs);

/// Antipodal swaps (`generate --preset crossing`): N hovering UAVs on a sphere of `radius` around
/// the centre of the paper's cube (evenly spread, randomly rotated), each flying to the opposite
/// point in T, all arriving at once; optionally a sphere obstacle of `obstacle_radius` at the
/// centre that every straight path would cross. The paper's limits otherwise.
struct CrossingConfig {
  int uavs = 8;          ///< N ≥ 2
  double radius = 10.0;  ///< m
  bool central_obstacle = false;
  double obstacle_radius = 2.5;  ///< m
  double size = 25.0;            ///< m, cube edge
  double arrival_time = 20.0;    ///< s
  double v_max = 6.0, r_safe = 1.0, r_avoid = 15.0, r_comm = 20.0;
  std::optional<double> a_max = kMultirotorAMax;  ///< m/s²
  std::optional<double> j_max = kMultirotorJMax;  ///< m/s³
};
Scenario crossing_case(const CrossingConfig& config, std::uint64_t seed, int index);

/// The fixed-wing preset (`tau4d generate --preset fixedwing`): three UAVs at 150 m/s in a 30 km
/// cube, formation goals 400–600 m apart at 150–190 m/s after 150 s, r_safe 100 m, r_avoid 400 m,
/// r_comm 5 km, v_max 220 m/s, a_max 10 m/s², no obstacles: missions of the §5 scale to train on.
GeneratorConfig fixedwing_preset();

/// Case `index` of the family with base seed `seed` (its RNG is seeded from both). Returns no value
/// when no admissible case was found within max_attempts (e.g. a cube too small for N UAVs).
std::optional<Scenario> generate_case(const GeneratorConfig& config, std::uint64_t seed, int index);

/// Whether every UAV of a single-leg scenario is non-degenerate and within v_max for every k in
/// [k_min, k_max]³ (checked on a 9-point grid per axis with the exact per-axis speed maxima).
bool speed_feasible_for_action_box(const Scenario& scenario, double k_min, double k_max);

}  // namespace tau4d
