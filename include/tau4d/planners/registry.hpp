#pragma once
/// One place that names the planners (`itaug`, `maql`, `drho`) and builds one by name. Nothing
/// else spells a planner's name.
#include <memory>
#include <string>
#include <string_view>

#include "tau4d/planners/drho_planner.hpp"
#include "tau4d/planners/maql_planner.hpp"
#include "tau4d/planners/planner_names.hpp"

namespace tau4d {

struct PlannerChoice {
  std::string name{kItaugPlanner};                               ///< one of kPlannerNames
  CouplingCoefficients k = CouplingCoefficients::Constant(0.3);  ///< itaug's fixed coefficients
  const MaqlModel* model = nullptr;                              ///< maql's trained model
  DrhoConfig drho;                                               ///< drho's optimiser
};

/// A planner ready to run, with the simulation settings it runs under (maql decides once per leg
/// by default). A maql planner only reads the model: many may share it.
struct PreparedPlanner {
  std::unique_ptr<Planner> planner;
  SimulationConfig simulation;
};

[[nodiscard]] bool is_planner_name(std::string_view name);
/// "itaug, maql or drho": the names for a help text or an error.
[[nodiscard]] std::string planner_name_list();
/// Whether the planner needs a trained model (maql).
[[nodiscard]] bool needs_model(std::string_view name);
/// Whether the planner has decision modes (maql: one-shot or event).
[[nodiscard]] bool has_decision_modes(std::string_view name);

/// Throws std::invalid_argument for an unknown name or maql without a model.
PreparedPlanner make_planner(const PlannerChoice& choice, const SimulationConfig& base);

}  // namespace tau4d
