#include "tau4d/planners/itaug_planner.hpp"

#include <chrono>

namespace tau4d {

void ItaugPlanner::decide(const SimulationView& /*view*/, std::span<const std::size_t> deciding,
                          std::span<Decision> out) {
  for (std::size_t d = 0; d < deciding.size(); ++d) {
    const auto start = std::chrono::steady_clock::now();
    out[d].k = k_;
    out[d].compute_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
}

}  // namespace tau4d
