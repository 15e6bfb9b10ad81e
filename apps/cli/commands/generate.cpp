// tau4d generate: random cases of a preset, one scenario file each.
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <optional>

#include "commands.hpp"
#include "tau4d/io/files.hpp"
#include "tau4d/io/scenario_io.hpp"
#include "tau4d/problem/presets.hpp"

namespace tau4d::cli {

namespace {

struct GenerateArgs {
  int count = 0, uavs = 5, obstacles = 3;
  std::uint64_t seed = 1;
  std::string out, preset = "paper", transform;
  std::optional<double> spacing, radius;
  CLI::Option* obstacles_option = nullptr;  // swarm: 0 obstacles unless given
};

void bind(CLI::App* c, GenerateArgs& a) {
  c->add_option("--count", a.count, "number of cases")->required();
  c->add_option("--seed", a.seed, "base seed (same seed, same files)")->required();
  c->add_option("--out", a.out, "output folder")->required();
  c->add_option("--uavs", a.uavs, "UAVs per case")->capture_default_str();
  a.obstacles_option =
      c->add_option("--obstacles", a.obstacles, "obstacles per case (swarm: 0 unless given)")
          ->capture_default_str();
  c->add_option("--preset", a.preset,
                "paper (§4 cases), dense (paper cube, lattice formations for many UAVs), "
                "crossing (antipodal swaps on a 10 m sphere; --obstacles > 0 puts a sphere at "
                "the centre), swarm (drone-show formation changes of N UAVs: grid, sphere, "
                "ring, line, random), tiled (paper cases side by side: the paper's density at "
                "any N), lattice (a 3-D lattice at the paper's density rotated, shrunk, "
                "shifted or transposed) or fixedwing (§5-scale cases: 3 UAVs at 150 m/s, km "
                "scale)")
      ->capture_default_str();
  c->add_option("--spacing", a.spacing,
                "lattice: metres between neighbours (default the paper's density, 14.62)");
  c->add_option("--radius", a.radius,
                "crossing: metres from the centre to the starts (default 10; the cube grows to "
                "2·radius + 5 m beyond 25 m)");
  c->add_option("--transform", a.transform,
                "lattice: rotate, shrink, shift or transpose (default drawn per case)");
  c->footer(
      "Example: tau4d generate --count 100 --seed 1 --out cases\n"
      "         tau4d generate --preset lattice --uavs 1000 --transform rotate --count 1 --seed 1 "
      "--out lattice");
}

void write_preset_cases(const PresetRequest& request, std::uint64_t seed, int count,
                        const std::string& out_dir) {
  for (int c = 0; c < count; ++c) {
    const std::optional<Scenario> sc = preset_case(request, seed, c);
    if (!sc) {
      throw InfeasibleError(fmt::format(
          "case {}: no admissible case found (too many UAVs or obstacles for the cube?)", c));
    }
    const std::string path = (std::filesystem::path(out_dir) / (sc->name + ".json")).string();
    write_file_atomic(path, scenario_to_json(*sc));
  }
}

int generate(const GenerateArgs& a) {
  if (a.count < 0) throw UsageError("--count: must be at least 0");
  if (a.obstacles < 0) throw UsageError("--obstacles: must be at least 0");
  const bool swarm_default = a.preset == "swarm" && a.obstacles_option->count() == 0;
  const PresetRequest request{a.preset,  a.uavs,      swarm_default ? 0 : a.obstacles,
                              a.spacing, a.transform, a.radius};
  try {
    validate(request);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--") + e.what());
  }
  write_preset_cases(request, a.seed, a.count, a.out);
  std::fprintf(stderr, "wrote %d case(s) to %s\n", a.count, a.out.c_str());
  return 0;
}

}  // namespace

Command add_generate(CLI::App& app) {
  return make_command<GenerateArgs>(
      app.add_subcommand("generate", "write random cases of the paper's kind"), bind, generate);
}

}  // namespace tau4d::cli
