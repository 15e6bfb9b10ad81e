#include "tau4d/problem/presets.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "tau4d/problem/assignment.hpp"
#include "tau4d/problem/generator.hpp"
#include "tau4d/problem/swarm.hpp"

namespace tau4d {

bool is_preset_name(std::string_view name) {
  constexpr std::array<std::string_view, 7> kNames = {"paper", "dense",     "crossing", "swarm",
                                                      "tiled", "fixedwing", "lattice"};
  return std::find(kNames.begin(), kNames.end(), name) != kNames.end();
}

void validate(const PresetRequest& r) {
  if (!is_preset_name(r.preset))
    throw std::invalid_argument("preset: must be " + std::string(kPresetNames) + ", not '" +
                                r.preset + "'");
  if (r.uavs < 1) throw std::invalid_argument("uavs: must be at least 1");
  if (r.preset != "lattice" && (r.spacing || !r.transform.empty()))
    throw std::invalid_argument(std::string(r.spacing ? "spacing" : "transform") +
                                ": only the lattice preset has it");
  if (r.preset != "crossing" && r.radius)
    throw std::invalid_argument("radius: only the crossing preset has it");
  if (r.radius && !(*r.radius >= 2.0 && *r.radius <= 1000.0))
    throw std::invalid_argument("radius: must be in [2, 1000] m");
  if (r.spacing && !(*r.spacing >= 2.0 && *r.spacing <= 1000.0))
    throw std::invalid_argument("spacing: must be in [2, 1000] m");
  if (!r.transform.empty() && !lattice_change_from_string(r.transform))
    throw std::invalid_argument("transform: must be rotate, shrink, shift or transpose, not '" +
                                r.transform + "'");
  const bool fleet_scale = r.preset == "swarm" || r.preset == "lattice" || r.preset == "tiled";
  const int most = fleet_scale ? kMaxFleetPresetUavs : 10000;
  if (r.uavs > most)
    throw std::invalid_argument("uavs: at most " + std::to_string(most) + " for the " + r.preset +
                                " preset");
}

std::optional<Scenario> preset_case(const PresetRequest& r, std::uint64_t seed, int index) {
  validate(r);
  if (r.preset == "swarm") {
    SwarmConfig swarm;
    swarm.uavs = r.uavs;
    swarm.obstacles = std::max(0, r.obstacles);
    return swarm_case(swarm, seed, index);
  }
  if (r.preset == "tiled") return tiled_case(r.uavs, seed, index);
  if (r.preset == "lattice") {
    LatticeConfig lattice;
    lattice.uavs = r.uavs;
    if (r.spacing) lattice.spacing = *r.spacing;
    if (!r.transform.empty()) lattice.change = lattice_change_from_string(r.transform);
    return lattice_case(lattice, seed, index);
  }
  if (r.preset == "crossing") {
    CrossingConfig crossing;
    crossing.uavs = std::max(2, r.uavs);
    crossing.central_obstacle = r.obstacles > 0;
    if (r.radius) {
      crossing.radius = *r.radius;
      crossing.size = std::max(crossing.size, 2.0 * *r.radius + 5.0);
    }
    return crossing_case(crossing, seed, index);
  }
  GeneratorConfig cfg;
  if (r.preset == "fixedwing") {
    cfg = fixedwing_preset();
  } else {
    cfg = r.preset == "dense" ? dense_preset(r.uavs) : GeneratorConfig{};
    cfg.uavs = r.uavs;
    if (r.obstacles >= 0) cfg.obstacles = r.obstacles;
  }
  return generate_case(cfg, seed, index);
}

}  // namespace tau4d
