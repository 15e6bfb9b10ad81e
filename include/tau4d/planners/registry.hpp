#pragma once
/// One place that builds a planner by name: `itaug`, `maql`, `drho`.
#include <memory>
#include <string>
#include <string_view>

#include "tau4d/planners/drho_planner.hpp"
#include "tau4d/planners/maql_planner.hpp"

namespace tau4d {

struct PlannerChoice {
  std::string name = "itaug";                                    ///< itaug, maql or drho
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

/// Throws std::invalid_argument for an unknown name or maql without a model.
PreparedPlanner make_planner(const PlannerChoice& choice, const SimulationConfig& base);

}  // namespace tau4d
