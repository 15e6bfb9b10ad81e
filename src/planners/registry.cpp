#include "tau4d/planners/registry.hpp"

#include <stdexcept>

#include "tau4d/planners/itaug_planner.hpp"

namespace tau4d {

bool is_planner_name(std::string_view name) {
  return name == "itaug" || name == "maql" || name == "drho";
}

PreparedPlanner make_planner(const PlannerChoice& choice, const SimulationConfig& base) {
  PreparedPlanner out;
  out.simulation = base;
  if (choice.name == "itaug") {
    out.planner = std::make_unique<ItaugPlanner>(choice.k);
  } else if (choice.name == "drho") {
    out.planner = std::make_unique<DrhoPlanner>(choice.drho);
  } else if (choice.name == "maql") {
    if (choice.model == nullptr)
      throw std::invalid_argument("the maql planner needs a trained model");
    out.planner = std::make_unique<MaqlPlanner>(*choice.model);
    out.simulation = maql_simulation_config(base, choice.model->config);
  } else {
    throw std::invalid_argument("unknown planner '" + choice.name + "' (itaug, maql, drho)");
  }
  return out;
}

}  // namespace tau4d
