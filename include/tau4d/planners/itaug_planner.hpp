#pragma once
/// The fixed-coefficient I-tau-G planner: every UAV uses the same k at every decision (after the
/// per-axis feasibility cap). With one UAV and no obstacles it flies the exact closed form.
#include "tau4d/planners/planner.hpp"
#include "tau4d/planners/planner_names.hpp"

namespace tau4d {

class ItaugPlanner final : public Planner {
 public:
  explicit ItaugPlanner(const CouplingCoefficients& k = CouplingCoefficients::Constant(0.3))
      : k_(k) {}
  [[nodiscard]] std::string_view name() const override { return kItaugPlanner; }
  void decide(const SimulationView& view, std::span<const std::size_t> deciding,
              std::span<Decision> out) override;

 private:
  CouplingCoefficients k_;
};

}  // namespace tau4d
