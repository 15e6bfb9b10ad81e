#pragma once
/// The case generators by name, as `tau4d generate --preset` and the Python module's
/// `generate` offer them: paper, dense, crossing, swarm, tiled, fixedwing, lattice.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "tau4d/problem/scenario.hpp"

namespace tau4d {

struct PresetRequest {
  std::string preset = "paper";
  int uavs = 5;  ///< 1 … 10,000 (swarm, lattice, tiled: kMaxFleetPresetUavs; fixedwing: its 3)
  int obstacles = -1;  ///< < 0: the preset's own (paper and dense 3, swarm 0, crossing none);
                       ///< crossing: > 0 puts a sphere at the centre
  std::optional<double> spacing;  ///< lattice only: m between neighbours, [2, 1000]
  std::string transform;          ///< lattice only: rotate, shrink, shift or transpose; empty:
                                  ///< drawn from the seed and the index
  /// crossing only: m, the sphere the UAVs start on, [2, 1000] (default 10); the cube grows to
  /// 2·radius + 5 m where that exceeds its 25 m
  std::optional<double> radius;
};

/// At most this many UAVs in a case of the fleet-scale presets (swarm, lattice, tiled).
inline constexpr int kMaxFleetPresetUavs = 20000;

/// "paper, dense, crossing, swarm, tiled, fixedwing or lattice".
inline constexpr std::string_view kPresetNames =
    "paper, dense, crossing, swarm, tiled, fixedwing or lattice";
[[nodiscard]] bool is_preset_name(std::string_view name);

/// Throws std::invalid_argument, naming the field ("preset: …", "uavs: …"), for a request out of
/// range.
void validate(const PresetRequest& request);

/// Case `index` of `seed` for the request (validated first); no value when the generator finds no
/// admissible case.
std::optional<Scenario> preset_case(const PresetRequest& request, std::uint64_t seed, int index);

}  // namespace tau4d
