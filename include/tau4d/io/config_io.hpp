#pragma once
/// The run configuration file (`tau4d.config/1`, JSON): every tunable of the simulation, each
/// optional (absent keys keep their defaults), unknown keys rejected.
#include <string>
#include <string_view>

#include "tau4d/learning/maql_model.hpp"
#include "tau4d/world/simulation.hpp"

namespace tau4d {

inline constexpr std::string_view kConfigFormat = "tau4d.config/1";

/// Everything a run can be configured with.
struct RunConfig {
  SimulationConfig simulation;
  MaqlConfig maql;  ///< the "maql" section: the learner's configuration (train)
};

/// Applies the settings of a config file to `config`. Throws InputError.
void apply_config_text(std::string_view text, const std::string& file, RunConfig& config);
void apply_config_file(const std::string& path, RunConfig& config);

}  // namespace tau4d
