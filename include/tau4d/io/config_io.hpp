#pragma once
/// The run configuration file (`tau4d.config/1`, JSON): every tunable of the simulation, the
/// learner and the optimiser, each optional (absent keys keep their defaults), unknown keys
/// rejected. The keys and ranges are declared once, in one table per struct (docs/CONFIG.md).
#include <string>
#include <string_view>

#include "tau4d/learning/maql_model.hpp"
#include "tau4d/planners/drho_planner.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

inline constexpr std::string_view kConfigFormat = "tau4d.config/1";

/// Everything a run can be configured with.
struct RunConfig {
  SimulationConfig simulation;
  MaqlConfig maql;  ///< the "maql" section: the learner's configuration (train)
  DrhoConfig drho;  ///< the "drho" section: the optimiser of the drho planner
};

/// Applies the settings of a config file to `config`. Throws InputError.
void apply_config_text(std::string_view text, const std::string& file, RunConfig& config);
void apply_config_file(const std::string& path, RunConfig& config);

/// The configuration as a `tau4d.config/1` file that apply_config_text reads back to the same.
std::string run_config_to_json(const RunConfig& config);

/// The same for the settings of one run: the simulation's, and the maql and drho sections
/// where given (a plan's provenance.config).
std::string run_config_to_json(const SimulationConfig& simulation, const MaqlConfig* maql,
                               const DrhoConfig* drho);

/// The learner's settings as the "maql" section (and a model's "config") writes them.
std::string maql_config_to_json(const MaqlConfig& maql);

/// A result file's "provenance" as JSON text: tau4d's version and git revision, the host's CPU
/// model and cores, and `config_json`, the run's resolved configuration (any JSON object).
std::string provenance_to_json(const std::string& config_json);

/// Every setting of a run configuration (key, range, default) as the Markdown of docs/CONFIG.md.
std::string config_reference();

}  // namespace tau4d
