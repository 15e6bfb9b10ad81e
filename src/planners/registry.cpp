#include "tau4d/planners/registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "tau4d/planners/itaug_planner.hpp"

namespace tau4d {

bool is_planner_name(std::string_view name) {
  return std::find(kPlannerNames.begin(), kPlannerNames.end(), name) != kPlannerNames.end();
}

std::string planner_name_list() {
  std::string out;
  for (std::size_t i = 0; i < kPlannerNames.size(); ++i) {
    if (i > 0) out += i + 1 == kPlannerNames.size() ? " or " : ", ";
    out += kPlannerNames[i];
  }
  return out;
}

bool needs_model(std::string_view name) { return name == kMaqlPlanner; }

bool has_decision_modes(std::string_view name) { return name == kMaqlPlanner; }

PreparedPlanner make_planner(const PlannerChoice& choice, const SimulationConfig& base) {
  PreparedPlanner out;
  out.simulation = base;
  if (choice.name == kItaugPlanner) {
    out.planner = std::make_unique<ItaugPlanner>(choice.k);
  } else if (choice.name == kDrhoPlanner) {
    out.planner = std::make_unique<DrhoPlanner>(choice.drho);
    out.simulation.guard.k_floor = choice.drho.k_min;  // the k it executes stays in its box
  } else if (choice.name == kMaqlPlanner) {
    if (choice.model == nullptr)
      throw std::invalid_argument("the maql planner needs a trained model");
    out.planner = std::make_unique<MaqlPlanner>(*choice.model);
    out.simulation = maql_simulation_config(base, choice.model->config);
  } else {
    throw std::invalid_argument("unknown planner '" + choice.name + "' (" + planner_name_list() +
                                ")");
  }
  return out;
}

}  // namespace tau4d
